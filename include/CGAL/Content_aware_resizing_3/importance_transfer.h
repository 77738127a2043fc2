// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Moving per-vertex importance of the model onto the protective mesh.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_IMPORTANCE_TRANSFER_H
#define CGAL_CONTENT_AWARE_RESIZING_3_IMPORTANCE_TRANSFER_H

#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <CGAL/Content_aware_resizing_3/types.h>

#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Points on the model carrying importance: its vertices, then points on
/// its large faces so that no tetrahedron a face crosses is missed.
struct Importance_samples {
  std::vector<Vec3> points;  ///< the model's vertices, in order, then the face samples
  /// the importance of each of `points`: the vertex's, or on a face the
  /// linear interpolation of its vertices'
  std::vector<double> importance;
};

/// \ingroup PkgContentAwareResizing3Ref
/// the model's vertices (first, in order) plus, on every triangle longer than
/// `spacing`, samples about `spacing` apart (`for_each_triangle_sample()`)
/// with importance interpolated linearly
Importance_samples sample_importance(const Polygon_soup& soup,
                                     const std::vector<double>& vertex_importance, double spacing);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief importance of every protective-mesh vertex: the largest importance
/// of the samples in its incident tetrahedra (the fast neighbourhood
/// transfer, valid for open and non-manifold input).
std::vector<double> transfer_importance(const Protective_mesh& mesh, const Embedding& samples,
                                        const std::vector<double>& sample_importance);

/// \ingroup PkgContentAwareResizing3Ref
/// How model importance reaches the protective mesh.
enum class Importance_transfer {
  /// inside the model's closed components by mean value interpolation of
  /// the closed surface, outside a low constant, and every tetrahedron the
  /// surface crosses by the neighbourhood transfer: the paper's, plus the
  /// band without which the surface itself is not protected
  mean_value,
  /// the paper's as written: mean value inside closed components, outside
  /// them `Resizing_options::exterior_importance` (the paper: 1/4 to 1/3,
  /// which `car_resize --transfer paper` sets to 0.3); open components by
  /// the neighbourhood transfer
  paper,
  /// the neighbourhood transfer everywhere
  neighbourhood
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief importance of every protective-mesh vertex by mean value
/// interpolation inside the model, as the paper transfers it (its section
/// 3.2), plus the neighbourhood transfer of `band_samples`.
///
/// Each closed component of the soup (`points`, `triangles`) found by
/// `closed_components()` (`closed`) is taken on its own, facing outward: a
/// vertex inside it (generalised winding number above 1/2) gets the mean
/// value interpolation (Ju, Schaefer & Warren 2005) of `vertex_importance`
/// over it, clamped to [0,1], and the largest such value if it is inside
/// several. Taken together, nested or hollow parts would make the mean value
/// weights change sign between their surfaces; taken apart, a hollow part's
/// cavity counts as inside it, so the part is protected as a solid. The
/// vertices inside no closed component get `exterior_fraction` times the
/// area-weighted mean surface importance (the paper uses 1/4 to 1/3). Where
/// the neighbourhood transfer of `band_samples` (`transfer_importance()`)
/// gives more, it is kept: with the samples of the open components this is
/// the paper's rule, with all samples of the model it also protects every
/// tetrahedron the surface crosses (the default of `Model_resizer`).
std::vector<double> transfer_importance_mean_value(
    const Protective_mesh& mesh, const std::vector<Vec3>& points,
    const std::vector<std::array<std::size_t, 3>>& triangles, const Closed_components& closed,
    const std::vector<double>& vertex_importance, double exterior_fraction,
    const Embedding& band_samples, const std::vector<double>& band_importance);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
