// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Deformation of the protective mesh to a target box (DESIGN.md, "The energy").

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_RESIZING_SOLVER_H
#define CGAL_CONTENT_AWARE_RESIZING_3_RESIZING_SOLVER_H

#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>

#include <array>
#include <memory>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Which energy the solver minimises.
enum class Energy {
  /// importance-weighted similarity of every tetrahedron's deformation
  /// gradient + Jacobian smoothness (the default, see DESIGN.md)
  similarity,
  /// the paper's literal F_M (one-ring mean-value coordinates) + F_R; it is
  /// zero for every affine map, so it returns the naive scaling
  paper
};

/// \ingroup PkgContentAwareResizing3Ref
/// Solver parameters.
struct Solver_options {
  Energy energy = Energy::similarity;
  /// weight of the Jacobian smoothness term (the paper's lambda2) relative
  /// to the content term
  double smoothness = 0.05;
  /// progressive steps from scale 1 to the target (the paper's k)
  int steps = 1;
  /// local/global iterations in every step; the first global step (uniform
  /// targets) is precomputed, so 1 makes a new target nearly free, while 3
  /// protect about 20% better at 45-65x the cost (bench/RESULTS.md)
  int iterations = 1;
  /// fit a rotation in the local step (similarity = scale x rotation);
  /// otherwise a pure scale, which suits axis-aligned resizing
  bool rotations = false;
};

/// A soft constraint on one coordinate of an embedded point:
/// weight * (B_i x - value)^2, the value given at solve time. Weights are
/// relative: 1 is as strong as the content term of the whole mesh spread
/// over one point at one diagonal of distance.
struct Point_constraint {
  std::array<std::size_t, 4> vertices;  ///< protective-mesh vertices of the containing tet
  std::array<double, 4> weights;        ///< barycentric weights
  int axis;
  double weight;
};

/// Outcome of one solve.
struct Solve_result {
  std::vector<Vec3> positions;  ///< new position of every protective-mesh vertex
  double min_det_J = 0;         ///< smallest det of a tetrahedron's deformation gradient
  std::size_t inverted_tets = 0;  ///< tetrahedra with det J <= 0
  double solve_seconds = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief the global step of the resizing, prefactored: one sparse Cholesky
/// factorisation per coordinate, reused by every iteration, every
/// progressive step and every new target.
///
/// What the factorisation depends on: the mesh, the importance and contrast,
/// the options' energy and smoothness, and the set of constraints (points,
/// axes, weights). A new target scale or new constraint values only
/// back-substitute; anything else needs a new solver.
class Resizing_solver {
 public:
  /// `importance` holds a value in [0,1] per mesh vertex; a tetrahedron's
  /// content weight is 1 + (contrast - 1) x (mean importance of its vertices).
  Resizing_solver(const Protective_mesh& mesh, const std::vector<double>& importance,
                  double contrast, std::vector<Point_constraint> constraints,
                  const Solver_options& options);
  ~Resizing_solver();
  Resizing_solver(Resizing_solver&&) noexcept;
  Resizing_solver& operator=(Resizing_solver&&) noexcept;

  /// deforms the mesh so its box becomes `mesh.box.scaled(scale)`;
  /// `constraint_values[k]` is the target of constraint k.
  Solve_result solve(const Vec3& scale, const std::vector<double>& constraint_values) const;

  double factor_seconds() const;
  /// name of the sparse factorisation in use ("CHOLMOD" or "Eigen SimplicialLDLT")
  static const char* factorization_name();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// det of the deformation gradient of every tetrahedron from `mesh.points`
/// to `positions`
std::vector<double> deformation_determinants(const Protective_mesh& mesh,
                                             const std::vector<Vec3>& positions);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
