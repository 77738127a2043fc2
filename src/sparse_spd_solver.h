// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The back ends of `Linear_solver` behind one interface, so that the global
// step picks one at run time; CHOLMOD's headers stay in one translation unit.

#ifndef CAR3_SPARSE_SPD_SOLVER_H
#define CAR3_SPARSE_SPD_SOLVER_H

#include <CGAL/Content_aware_resizing_3/internal/bytes.h>
#include <CGAL/Content_aware_resizing_3/resizing_solver.h>

#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// Solves A x = b for one sparse symmetric positive definite A (both
/// triangles stored) and many b.
class Sparse_spd_solver {
 public:
  using Matrix = Eigen::SparseMatrix<double>;
  virtual ~Sparse_spd_solver() = default;
  /// factorises A (PCG: its preconditioner, and keeps a copy of A); throws
  /// `Resizing_failure` if A is not positive definite or CHOLMOD cannot
  /// analyse it (out of memory). CHOLMOD eliminates A's rows in `order` (a
  /// permutation of them) if it is not empty, else in its own order (AMD);
  /// the other back ends ignore it.
  virtual void compute(const Matrix& A, const std::vector<std::int32_t>& order) = 0;
  /// x with A x = b, iterations from `guess` (the direct solvers ignore it);
  /// throws `Resizing_failure` if PCG does not converge
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd& guess) const = 0;
  /// x with A x = b, iterations from 0
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
    return solve(b, Eigen::VectorXd::Zero(b.size()));
  }
  /// conjugate-gradient iterations of the last solve (0 for direct solvers)
  virtual std::size_t iterations() const { return 0; }
  /// the size of the bytes of the factorisation that `write_factor()`
  /// writes, 0 if this back end keeps none (only CHOLMOD's does)
  virtual std::size_t factor_size() const { return 0; }
  /// appends to `out` the factorisation's `factor_size()` bytes as
  /// `Writer::text()` would (their count, then they), which `adopt()` takes
  /// back (on this build); false, appending nothing, if it keeps none.
  /// Written in place: a factor is tens of megabytes.
  virtual bool write_factor(Writer& /*out*/) const { return false; }
  /// takes the bytes `write_factor()` wrote after their count as the
  /// factorisation of A, which the caller has checked they were made for;
  /// false, changing nothing, unless they are a valid factorisation of A's size
  virtual bool adopt(const Matrix& /*A*/, std::string_view /*bytes*/) { return false; }
};

/// the back end `options.linear_solver`; throws `Input_error` if this build lacks it
std::unique_ptr<Sparse_spd_solver> make_sparse_spd_solver(const Solver_options& options);

/// A fill-reducing order of the rows of the symmetric `A` (its lower
/// triangle is read) for `Sparse_spd_solver::compute()`: METIS's nested
/// dissection, through CHOLMOD. Empty without CHOLMOD, or if it fails.
std::vector<std::int32_t> fill_reducing_order(const Sparse_spd_solver::Matrix& A);

/// whether solvers of `options.linear_solver` may run on several threads at
/// once (see `Solver_options::concurrent_axes`)
bool may_solve_concurrently(const Solver_options& options);

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
