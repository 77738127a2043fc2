// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The protective mesh, the embedding, the transfer and the first
// factorisation built while the symmetry detection still runs.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_SPACE_BESIDE_DETECTION_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_SPACE_BESIDE_DETECTION_H

#include <CGAL/Content_aware_resizing_3/internal/concurrently.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>

#include <array>
#include <atomic>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// The space needs the importance, and the relations only for the planes
/// they mirror the protective mesh about, which only a global reflection on
/// a mid-plane of the box does: it is built for none while the detection
/// runs, and a resizer takes it if the relations found mirror none either.
/// If the detection still runs when the space is ready, the resizer for no
/// relation is factorised too, and taken if the detection finds none.
class Space_beside_detection {
 public:
  /// whether the space is worth building beside the detection: the model
  /// does not look mirror-symmetric (`Model_resizer::may_mirror()`; false
  /// for options or a model it refuses, which the resizer then reports)
  static bool worth_building(const std::vector<Vec3>& points,
                             const std::vector<std::array<std::size_t, 3>>& triangles,
                             const Resizing_options& options) {
    try {
      return !Model_resizer::may_mirror(points, triangles, options);
    } catch (const Input_error&) {
      return false;
    }
  }

  /// Runs `analyse`, which fills `importance` (the caller's vector, read
  /// after `analyse` returns), and `detect`. With `build_space` (from
  /// `worth_building()`) the model is analysed first, on every core, and
  /// the space is then built beside the detection, which takes the other
  /// core while Mesh_3 runs sequentially (bunny00 Loop 1, end to end: 4.47
  /// -> 4.03 s against the analysis beside the detection and the space
  /// after it; bench/RESULTS.md, "The detection beside the space"); with
  /// `factorise_too`, the resizer for no relation is then factorised if the
  /// detection still runs (pass false where `resizer()` could not take it:
  /// relations given, or region targets). Otherwise the analysis runs
  /// beside the detection (each has sequential parts) and the space waits
  /// for the relations. `analyse` runs on the calling thread, `detect` on a
  /// TBB worker or, with one thread, after the builds; errors as
  /// `concurrently()` gives them.
  template <class Analyse, class Detect>
  void run(const std::vector<Vec3>& points,
           const std::vector<std::array<std::size_t, 3>>& triangles,
           const std::vector<double>& importance, const Resizing_options& options,
           bool build_space, bool factorise_too, Analyse&& analyse, Detect&& detect) {
    if (!build_space) {
      concurrently(analyse, detect);
      return;
    }
    analyse();
    // "still runs": started, on a worker, and not ended (returned or thrown)
    std::atomic<bool> started{false}, ended{false};
    struct End {
      std::atomic<bool>& ended;
      ~End() { ended = true; }
    };
    concurrently(
        [&] {
          prepare(points, triangles, importance, options);
          if (factorise_too && started && !ended) factorise(points, triangles, importance, options);
        },
        [&] {
          started = true;
          const End end{ended};
          detect();
        });
  }
  /// builds the space for no mirror plane, if `worth_building()`; a failure
  /// leaves it unbuilt, for the resizer's own build to report
  void build(const std::vector<Vec3>& points,
             const std::vector<std::array<std::size_t, 3>>& triangles,
             const std::vector<double>& importance, const Resizing_options& options) {
    if (worth_building(points, triangles, options)) prepare(points, triangles, importance, options);
  }
  /// the resizer for no relation on the space `build()` made (if it made
  /// one, which it keeps for `resizer()`: a copy of its mesh and embedding),
  /// factorised; a failure leaves it unbuilt
  void factorise(const std::vector<Vec3>& points,
                 const std::vector<std::array<std::size_t, 3>>& triangles,
                 const std::vector<double>& importance, Resizing_options options) {
    if (!m_space) return;
    options.symmetries.clear();
    try {
      m_resizer.emplace(points, triangles, importance, options, std::vector<Region_target>{},
                        *m_space);
      m_resizer_importance = importance;
    } catch (const std::exception&) {  // left to the resizer's own build
      m_resizer.reset();
    }
  }
  /// the resizer for the model and importance given to `build()` and for
  /// `options` (with the relations found): the one `factorise()` made if
  /// there are no relations, no targets and the same importance (given
  /// `options` through `set_options()`, which rebuilds what they change);
  /// else on the space if it was built and `options` mirror no plane; else
  /// built anew (also if the space does not fit, which `options.log` then
  /// says)
  Model_resizer resizer(const std::vector<Vec3>& points,
                        const std::vector<std::array<std::size_t, 3>>& triangles,
                        const std::vector<double>& importance, const Resizing_options& options,
                        std::vector<Region_target> targets = {}) {
    std::optional<Model_resizer> factorised = std::exchange(m_resizer, std::nullopt);
    const std::vector<double> factorised_importance = std::exchange(m_resizer_importance, {});
    if (factorised && options.symmetries.empty() && targets.empty() &&
        importance == factorised_importance) {
      const Update_cost cost = factorised->set_options(options);
      m_taken = cost != Update_cost::rebuild;
      m_factorised_taken = cost == Update_cost::re_solve;
      m_space.reset();
      return std::move(*factorised);
    }
    factorised.reset();  // not held while another resizer builds
    std::optional<Prepared_space> space = std::exchange(m_space, std::nullopt);
    std::string misfit;
    if (space && Model_resizer::mirror_planes(points, triangles, options) ==
                     std::array<bool, 3>{false, false, false}) {
      try {
        Model_resizer on_space(points, triangles, importance, options, targets, std::move(*space));
        m_taken = true;
        return on_space;
      } catch (const Input_error& e) {  // the space's, or the input's: a fresh build tells
        misfit = e.what();
      }
    }
    space.reset();  // not held while the resizer builds its own
    Model_resizer fresh(points, triangles, importance, options, std::move(targets));
    if (!misfit.empty() && options.log)
      options.log("the space built beside the detection did not fit (" + misfit +
                  "): it was built again");
    return fresh;
  }
  /// whether `resizer()` took the space
  bool taken() const { return m_taken; }
  /// whether `resizer()` took the factorisation `factorise()` made
  bool factorised_taken() const { return m_factorised_taken; }
  /// the stages of the build (`tetmesh`, `embed`, `transfer`)
  const Preparation_timings& timings() const { return m_timings; }

 private:
  // the space for no mirror plane; a failure leaves it unbuilt
  void prepare(const std::vector<Vec3>& points,
               const std::vector<std::array<std::size_t, 3>>& triangles,
               const std::vector<double>& importance, Resizing_options options) {
    options.symmetries.clear();
    try {
      m_space = Model_resizer::prepare_space(points, triangles, importance, options, &m_timings);
    } catch (const std::exception&) {  // left to the resizer's own build
    }
  }

  std::optional<Prepared_space> m_space;
  Preparation_timings m_timings;
  std::optional<Model_resizer> m_resizer;
  std::vector<double> m_resizer_importance;
  bool m_taken = false, m_factorised_taken = false;
};

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
