// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Moving per-vertex importance of the model onto the protective mesh.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_IMPORTANCE_TRANSFER_H
#define CGAL_CONTENT_AWARE_RESIZING_3_IMPORTANCE_TRANSFER_H

#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/types.h>

#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// Points on the model carrying importance: its vertices, then points on
/// its large faces so that no tetrahedron a face crosses is missed.
struct Importance_samples {
  std::vector<Vec3> points;
  std::vector<double> importance;
};

/// the model's vertices (first, in order) plus, on every triangle longer than
/// `spacing`, a regular grid of points with importance interpolated linearly
Importance_samples sample_importance(const Polygon_soup& soup,
                                     const std::vector<double>& vertex_importance,
                                     double spacing);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief importance of every protective-mesh vertex: the largest importance
/// of the samples in its incident tetrahedra (the fast neighbourhood
/// transfer, valid for open and non-manifold input).
std::vector<double> transfer_importance(const Protective_mesh& mesh, const Embedding& samples,
                                        const std::vector<double>& sample_importance);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
