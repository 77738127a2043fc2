// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Per-vertex importance of a model from its geometry (the paper's section
// 3.1): mesh saliency, vulnerability to the requested stretch, and the
// user's regions, combined into one value in [0,1].

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_MODEL_IMPORTANCE_H
#define CGAL_CONTENT_AWARE_RESIZING_3_MODEL_IMPORTANCE_H

#include <CGAL/Content_aware_resizing_3/mesh_saliency.h>
#include <CGAL/Content_aware_resizing_3/stretch_vulnerability.h>

#include <optional>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Which measures make up the importance.
enum class Importance_source {
  user,          ///< the user's regions only
  automatic,     ///< saliency and vulnerability combined
  saliency,      ///< mesh saliency only
  vulnerability  ///< vulnerability to the stretch only
};

/// \ingroup PkgContentAwareResizing3Ref
/// Parameters of `compute_model_importance()`.
struct Importance_options {
  /// which measures make up the importance (default: saliency and vulnerability)
  Importance_source source = Importance_source::automatic;
  /// weights of saliency and vulnerability in the automatic combination
  /// (the paper's `ws`, `wv`); only their ratio matters. Chosen by the sweep
  /// in bench/RESULTS.md: on the synthetic scenes saliency marks creases
  /// and junctions, which stiffens what should stretch, so a small weight
  /// protected the scenes' important parts best short of none
  double saliency_weight = 0.1;
  double vulnerability_weight = 0.9;  ///< the paper's `wv`, see `saliency_weight`
  Saliency_options saliency;          ///< parameters of `mesh_saliency()`
  /// parameters of `stretch_vulnerability()` and `vulnerability()`
  Vulnerability_options vulnerability;
};

/// \ingroup PkgContentAwareResizing3Ref
/// The measures behind an importance map, one value per vertex each.
struct Model_importance {
  std::vector<double> saliency;       ///< empty unless computed
  std::vector<double> vulnerability;  ///< empty unless computed
  std::vector<double> importance;     ///< the combination, in [0,1]
  double saliency_seconds = 0;        ///< wall-clock seconds `saliency` took, 0 if not computed
  double vulnerability_seconds = 0;  ///< wall-clock seconds `vulnerability` took, 0 if not computed
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief computes the importance of every vertex of the soup (`points`,
/// `triangles`) for resizing by `scale` (without `scale`: for a stretch
/// along any one axis, see `vulnerability()`).
///
/// `importance = (ws * saliency + wv * vulnerability) / (ws + wv)` for the
/// automatic source, each measure being in [0,1] already; then the user's
/// regions take precedence: `max(importance, user_importance)`, so a marked
/// region is fully important whatever the geometry says.
///
/// @pre `user_importance` is empty or holds one value in [0,1] per point
///      (throws `std::invalid_argument` if it holds another number of
///      values); the weights are finite, non-negative and not both 0 (throws
///      `Input_error` otherwise).
Model_importance compute_model_importance(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::size_t, 3>>& triangles,
                                          const std::optional<Vec3>& scale,
                                          const std::vector<double>& user_importance,
                                          const Importance_options& options = {});

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
