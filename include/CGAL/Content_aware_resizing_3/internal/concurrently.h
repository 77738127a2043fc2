// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two independent stages side by side.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_CONCURRENTLY_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_CONCURRENTLY_H

#include <tbb/task_group.h>

#include <exception>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// runs `first` on the calling thread (where a stage's progress callback is
/// promised to run) and `second` as a TBB task beside it, their own parallel
/// loops sharing the workers; waits for both, then rethrows what `first`
/// threw, else what `second` threw, so that a bad input gives the error it
/// gives when they run one after the other (as they do on one thread)
template <class First, class Second>
void concurrently(First&& first, Second&& second) {
  std::exception_ptr first_error, second_error;
  tbb::task_group group;
  group.run([&] {
    try {
      second();
    } catch (...) {
      second_error = std::current_exception();
    }
  });
  try {
    first();
  } catch (...) {
    first_error = std::current_exception();
  }
  group.wait();
  if (first_error) std::rethrow_exception(first_error);
  if (second_error) std::rethrow_exception(second_error);
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
