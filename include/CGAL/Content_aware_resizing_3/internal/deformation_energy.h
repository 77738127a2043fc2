// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quadratic part the resizing energy shares between the coordinates:
// per tetrahedron its content term, per pair of face-adjacent tetrahedra the
// Jacobian smoothness (the paper's F_R), as one sparse matrix.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_DEFORMATION_ENERGY_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_DEFORMATION_ENERGY_H

#include <CGAL/Content_aware_resizing_3/protective_mesh.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// Gradients of the four linear basis functions of a tetrahedron, so that
/// its deformation gradient is J = sum_k x_k grad_k^T, and its volume.
struct Tet_gradients {
  std::array<Eigen::Vector3d, 4> grad;
  double volume;
};

/// The tetrahedra around each vertex, each with the vertex's slot in it
/// (0-3): those of vertex v are `around[first[v]]` to `around[first[v + 1] - 1]`.
struct Vertex_tetrahedra {
  std::vector<std::size_t> first;
  std::vector<std::pair<std::size_t, int>> around;
};

/// the tetrahedra around each of the `vertices` vertices of `tets`
Vertex_tetrahedra vertex_tetrahedra(const std::vector<std::array<std::size_t, 4>>& tets,
                                    std::size_t vertices);

/// the gradients of tetrahedron `t` (vertex indices) of `mesh` at rest
Tet_gradients tet_gradients(const Protective_mesh& mesh, const std::array<std::size_t, 4>& t);

/// The matrix A of one coordinate x of the mesh vertices in
///   x^T A x = sum_t content_weight[t] |grad_t x|^2
///           + lambda sum_{t~u} (w_t + w_u) (V_t + V_u) / 4 |grad_t x - grad_u x|^2,
/// the second sum over the pairs of tetrahedra sharing a face (`neighbors`
/// as `tet_neighbors()` gives them), w = `smoothness_weight`, V the volumes.
/// Gathered a column (a vertex) at a time, in parallel, from the vertex's
/// tetrahedra and their neighbours.
Eigen::SparseMatrix<double> content_and_smoothness_matrix(
    const Protective_mesh& mesh, const std::vector<std::array<std::int64_t, 4>>& neighbors,
    const std::vector<Tet_gradients>& gradients, const std::vector<double>& content_weight,
    const std::vector<double>& smoothness_weight, double lambda);

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
