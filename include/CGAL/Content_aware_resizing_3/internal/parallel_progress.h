// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A TBB parallel loop that reports its progress from the calling thread.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_PARALLEL_PROGRESS_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_PARALLEL_PROGRESS_H

#include <CGAL/Content_aware_resizing_3/types.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <string>
#include <thread>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// `tbb::parallel_for` of `body` over [0, n); with a `progress`, told
/// `progress(stage, done / n)` whenever the calling thread (which takes its
/// share of the ranges) finishes a range and another fiftieth is done, and
/// at the end. No barrier is added, so the loop runs as it would without.
template <typename Body>
void parallel_for_reporting(std::size_t n, const Progress& progress, const std::string& stage,
                            const Body& body) {
  const tbb::blocked_range<std::size_t> all(0, n);
  if (!progress) {
    tbb::parallel_for(all, body);
    return;
  }
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<std::size_t> done{0};
  std::size_t told = 0;  // fiftieths told; the calling thread's alone
  tbb::parallel_for(all, [&](const tbb::blocked_range<std::size_t>& range) {
    body(range);
    const std::size_t now = done += range.size();
    if (std::this_thread::get_id() == caller && 50 * now / n > told) {
      told = 50 * now / n;
      progress(stage, double(now) / double(n));
    }
  });
  progress(stage, 1.0);
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
