// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// car_resize --cache DIR: what a resizing computes before it knows the
// target (the parsed model, its importance, its symmetries and the prepared
// protective space with the systems' factorisations), kept in one binary
// file per model and set of options.

#ifndef CAR3_TOOLS_CACHE_H
#define CAR3_TOOLS_CACHE_H

#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>

#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

/// The target-independent part of a run.
struct Cached_run {
  Polygon_soup soup;  ///< the inputs appended in order
  /// where each input's points and polygons start in `soup`, and the ends
  std::vector<std::size_t> first_point, first_polygon;
  Model_importance importance;  ///< without the seconds
  std::vector<Symmetry_relation> symmetries;
  Prepared_space prepared;
};

/// The cache file for these command-line `arguments` (without the program
/// name) in `dir`: named by a 64-bit hash of the versions (this package's and
/// CGAL's), of the arguments that shape the preparation (all
/// but -o, --scale, --then, --report, --report-up, --timings, --threads,
/// --cache and --quiet) and of the contents of the `inputs` and of every
/// `ids:` file they name. Throws Input_error if one cannot be read.
std::string cache_path(const std::string& dir, const std::vector<std::string>& arguments,
                       const std::vector<std::string>& inputs);

/// the run kept at `path`, of `inputs` input files; nothing if there is
/// none, or if the file is not a complete, intact cache of this format whose
/// model, importance and relations are valid (a truncated, damaged or
/// foreign file is a miss). The prepared space is checked by the resizer
/// that adopts it.
std::optional<Cached_run> load_cached_run(const std::string& path, std::size_t inputs);

/// keeps `run` at `path` atomically (a temporary file, then a rename), the
/// folder made if missing; throws Input_error if it cannot be written
void save_cached_run(const std::string& path, const Cached_run& run);

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
