// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sparse_spd_solver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#ifdef CAR3_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <dlfcn.h>

#include <cstdio>
#include <type_traits>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {
namespace {

template <class Factorization>
class Direct_solver final : public Sparse_spd_solver {
 public:
  Direct_solver() {
#ifdef CAR3_HAS_CHOLMOD
    // AMD alone: CHOLMOD's default also tries METIS, which on the 8k-vertex
    // systems of 47k tets cost more than it saved (the whole solver setup
    // 0.96-0.97 s against 1.14-1.18 s, back-substitutions no slower)
    if constexpr (std::is_same_v<Factorization, Eigen::CholmodSupernodalLLT<Matrix>>) {
      m_factor.cholmod().nmethods = 1;
      m_factor.cholmod().method[0].ordering = CHOLMOD_AMD;
    }
#endif
  }
  void compute(const Matrix& A) override {
    m_factor.compute(A);
    if (m_factor.info() != Eigen::Success)
      throw Resizing_failure("the resizing system could not be factorised (not positive definite)");
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd&) const override {
    return m_factor.solve(b);
  }

 private:
  Factorization m_factor;
};

class Pcg_solver final : public Sparse_spd_solver {
 public:
  Pcg_solver(double tolerance, int max_iterations) {
    m_cg.setTolerance(tolerance);
    m_cg.setMaxIterations(max_iterations);
  }
  void compute(const Matrix& A) override {
    m_matrix = A;  // Eigen's iterative solvers keep a reference to their matrix
    m_cg.compute(m_matrix);
    if (m_cg.info() != Eigen::Success)
      throw Resizing_failure(
          "the resizing system has no incomplete Cholesky factorisation (not positive definite)");
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd& guess) const override {
    Eigen::VectorXd x = m_cg.solveWithGuess(b, guess);
    // a solve short of the tolerance would be a visibly wrong result
    if (m_cg.info() != Eigen::Success) {
      char message[120];
      std::snprintf(message, sizeof message,
                    "PCG did not converge: relative residual %.1e after %ld iterations",
                    double(m_cg.error()), long(m_cg.iterations()));
      throw Resizing_failure(message);
    }
    return x;
  }
  std::size_t iterations() const override { return std::size_t(m_cg.iterations()); }

 private:
  Matrix m_matrix;
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>
      m_cg;
};

// One of OpenBLAS's own controls, or null: CHOLMOD calls whichever BLAS is
// the system's libblas.so.3 (Debian's alternatives), so it is looked up by
// name when the program runs.
template <class Function>
Function* openblas_control(const char* name) {
  return reinterpret_cast<Function*>(dlsym(RTLD_DEFAULT, name));
}

// A threaded OpenBLAS locks what its calls share, and at one thread runs
// each call on the caller's thread; a serial one has no locks
// (OpenMathLib/OpenBLAS#2164), and its OpenMP build resets its thread count
// on every call (OpenMathLib/OpenBLAS#5806).
bool blas_takes_concurrent_calls() {
  const auto parallel = openblas_control<int()>("openblas_get_parallel");
  const auto threads = openblas_control<int()>("openblas_get_num_threads");
  constexpr int pthreads_build = 1;
  return parallel && threads && parallel() == pthreads_build && threads() == 1;
}

}  // namespace

bool may_solve_concurrently(const Solver_options& options) {
  return options.linear_solver != Linear_solver::cholmod || blas_takes_concurrent_calls();
}

std::unique_ptr<Sparse_spd_solver> make_sparse_spd_solver(const Solver_options& options) {
  validate_linear_solver(options.linear_solver);
  using Matrix = Sparse_spd_solver::Matrix;
#ifdef CAR3_HAS_CHOLMOD
  if (options.linear_solver == Linear_solver::cholmod)
    return std::make_unique<Direct_solver<Eigen::CholmodSupernodalLLT<Matrix>>>();
#endif
  if (options.linear_solver == Linear_solver::pcg)
    return std::make_unique<Pcg_solver>(options.pcg_tolerance, options.pcg_max_iterations);
  return std::make_unique<Direct_solver<Eigen::SimplicialLDLT<Matrix>>>();
}

}  // namespace internal

bool use_one_blas_thread() {
  if (const auto set_threads = internal::openblas_control<void(int)>("openblas_set_num_threads"))
    set_threads(1);
  return internal::blas_takes_concurrent_calls();
}

Linear_solver default_linear_solver() {
#ifdef CAR3_HAS_CHOLMOD
  return Linear_solver::cholmod;
#else
  return Linear_solver::simplicial_ldlt;
#endif
}

void validate_linear_solver(Linear_solver solver) {
#ifndef CAR3_HAS_CHOLMOD
  if (solver == Linear_solver::cholmod)
    throw Input_error("the linear solver cholmod is not available: this build has no CHOLMOD");
#endif
  if (solver != Linear_solver::cholmod && solver != Linear_solver::simplicial_ldlt &&
      solver != Linear_solver::pcg)
    throw Input_error("unknown linear solver");
}

const char* linear_solver_name(Linear_solver solver) {
  switch (solver) {
    case Linear_solver::cholmod:
      return "CHOLMOD supernodal LLT";
    case Linear_solver::simplicial_ldlt:
      return "Eigen SimplicialLDLT";
    case Linear_solver::pcg:
      return "Eigen ConjugateGradient + IncompleteCholesky";
  }
  return "unknown";
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
