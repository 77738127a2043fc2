// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A TBB parallel loop that reports its progress between slices.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_PARALLEL_PROGRESS_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_PARALLEL_PROGRESS_H

#include <CGAL/Content_aware_resizing_3/types.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// `tbb::parallel_for` of `body` over [0, n); with a `progress`, in 50
/// consecutive slices, `progress(stage, done / n)` after each, from the
/// calling thread. The items are independent, so slicing changes no result.
template <typename Body>
void parallel_for_reporting(std::size_t n, const Progress& progress, const std::string& stage,
                            const Body& body) {
  const std::size_t slices = progress ? 50 : 1;
  for (std::size_t k = 0; k < slices; ++k) {
    const std::size_t begin = n * k / slices, end = n * (k + 1) / slices;
    if (begin < end) tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end), body);
    if (progress) progress(stage, n > 0 ? double(end) / double(n) : 1.0);
  }
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
