// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Embedding of the model in the protective mesh: each model point as a
// barycentric combination of the vertices of the tetrahedron containing it.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_EMBEDDING_H
#define CGAL_CONTENT_AWARE_RESIZING_3_EMBEDDING_H

#include <CGAL/Content_aware_resizing_3/protective_mesh.h>

#include <Eigen/Sparse>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// For each tetrahedron, the tetrahedron across the face opposite each of its
/// vertices, or -1 on the boundary.
std::vector<std::array<std::int64_t, 4>> tet_neighbors(
    const std::vector<std::array<std::size_t, 4>>& tets);

/// \ingroup PkgContentAwareResizing3Ref
/// Points located in a tetrahedral mesh.
struct Embedding {
  std::vector<std::size_t> tet;               ///< containing tetrahedron of each point
  /// barycentric weights of each point, one per vertex of its tetrahedron in
  /// the order of `Protective_mesh::tets`, >= 0, summing to 1
  std::vector<std::array<double, 4>> weights;

  /// the number of embedded points
  std::size_t size() const { return tet.size(); }
  /// the sparse matrix B, one row per point and one column per mesh vertex,
  /// with B * P = the embedded points for the mesh's vertex positions P
  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix(const Protective_mesh& mesh) const;
  /// B * positions, for the mesh's vertex `positions` (one per mesh vertex)
  std::vector<Vec3> interpolate(const Protective_mesh& mesh,
                                const std::vector<Vec3>& positions) const;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief locates `points` in `mesh` by a walk from the previous point's
/// tetrahedron, the points visited in spatial (Hilbert) order.
/// `neighbors` is `tet_neighbors(mesh.tets)`.
/// @pre every point lies in the mesh's box (points on its faces are allowed);
///      throws `std::invalid_argument` for a point outside the mesh
Embedding embed_points(const Protective_mesh& mesh,
                       const std::vector<std::array<std::int64_t, 4>>& neighbors,
                       const std::vector<Vec3>& points);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
