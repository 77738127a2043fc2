// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the benchmarks quote: the machines are noisy, so medians.

#ifndef CAR3_BENCH_MEDIAN_H
#define CAR3_BENCH_MEDIAN_H

#include <algorithm>
#include <vector>

namespace car3_bench {

/// the median of `values` (the mean of the middle two of an even count);
/// `values` not empty
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace car3_bench

#endif
