// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "sparse_spd_solver.h"

#include <CGAL/Content_aware_resizing_3/internal/bytes.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#ifdef CAR3_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <dlfcn.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <type_traits>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {
namespace {

#ifdef CAR3_HAS_CHOLMOD
// CHOLMOD's supernodal LL^T, whose factor can be written as bytes and taken
// back (a cached run then skips the factorisations, about half its time)
class Supernodal_llt : public Eigen::CholmodSupernodalLLT<Sparse_spd_solver::Matrix> {
 public:
  /// Eigen's analyzePattern(), eliminating in `order` if it is not empty;
  /// false if CHOLMOD could not (out of memory: its status is kept)
  bool analyze_in_order(const Sparse_spd_solver::Matrix& A,
                        const std::vector<std::int32_t>& order) {
    if (order.empty()) {
      analyzePattern(A);
      return m_cholmodFactor != nullptr;
    }
    if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &cholmod());
    cholmod_sparse view = Eigen::viewAsCholmod(A.selfadjointView<UpLo>());
    const int methods = cholmod().nmethods, ordering = cholmod().method[0].ordering;
    cholmod().nmethods = 1;
    cholmod().method[0].ordering = CHOLMOD_GIVEN;
    m_cholmodFactor = cholmod_analyze_p(&view, const_cast<std::int32_t*>(order.data()), nullptr,
                                        0, &cholmod());
    cholmod().nmethods = methods;
    cholmod().method[0].ordering = ordering;
    m_isInitialized = true;
    m_analysisIsOk = m_cholmodFactor != nullptr;
    m_info = m_analysisIsOk ? Eigen::Success : Eigen::InvalidInput;
    m_factorizationIsOk = false;
    return m_analysisIsOk;
  }

  // the factor, if it is one that adopt() takes
  const cholmod_factor* keepable_factor() const {
    const cholmod_factor* L = m_cholmodFactor;
    if (!L || !m_factorizationIsOk || !L->is_super || !L->is_ll || L->itype != CHOLMOD_INT ||
        L->xtype != CHOLMOD_REAL || L->dtype != CHOLMOD_DOUBLE)
      return nullptr;
    return L;
  }
  // The bytes of a factor of these sizes as write_factor() lays it out and
  // adopt() reads it: six sizes, the ordering, six int arrays and the
  // values, each array after its count
  static std::uint64_t layout_size(std::uint64_t rows, std::uint64_t nsuper, std::uint64_t ssize,
                                   std::uint64_t xsize) {
    return 8 * 6 + 4 + 8 * 7 + 4 * (2 * rows + 3 * (nsuper + 1) + ssize) + 8 * xsize;
  }
  std::size_t factor_size() const {
    const cholmod_factor* L = keepable_factor();
    return L ? std::size_t(layout_size(L->n, L->nsuper, L->ssize, L->xsize)) : 0;
  }
  bool write_factor(Writer& w) const {
    const cholmod_factor* L = keepable_factor();
    if (!L) return false;
    const std::size_t size = factor_size(), start = w.bytes().size() + sizeof(std::uint64_t);
    w.value(std::uint64_t(size));
    for (const std::size_t n : {L->n, L->nsuper, L->ssize, L->xsize, L->maxcsize, L->maxesize})
      w.value(std::uint64_t(n));
    w.value(std::int32_t(L->ordering));
    const std::size_t supernodes = L->nsuper + 1;
    for (const auto& [array, n] : {std::pair{L->Perm, L->n}, {L->ColCount, L->n},
                                   {L->super, supernodes}, {L->pi, supernodes},
                                   {L->px, supernodes}, {L->s, L->ssize}})
      w.array(static_cast<const int*>(array), n);
    w.array(static_cast<const double*>(L->x), L->xsize);
    if (w.bytes().size() - start != size)
      throw std::logic_error("write_factor: the layout and factor_size() disagree");
    return true;
  }

  /// takes `bytes` as the factor of a matrix of `n` rows; false, changing
  /// nothing, unless they are a supernodal factor of that size whose
  /// structure a solve can rely on and that CHOLMOD's own check passes
  bool adopt(std::string_view bytes, std::size_t n) {
    Reader in(bytes, 0, bytes.size());
    std::uint64_t rows = 0, nsuper = 0, ssize = 0, xsize = 0, maxcsize = 0, maxesize = 0;
    std::int32_t ordering = 0;
    for (std::uint64_t* size : {&rows, &nsuper, &ssize, &xsize, &maxcsize, &maxesize})
      if (!in.value(*size)) return false;
    if (!in.value(ordering) || rows != n) return false;
    // the arrays must fill the bytes (exactly: the read ends at their end)
    // before anything is allocated for them
    for (const std::uint64_t size : {rows, nsuper, ssize, xsize})
      if (size > bytes.size()) return false;
    if (layout_size(rows, nsuper, ssize, xsize) != bytes.size()) return false;
    cholmod_factor* L = cholmod_allocate_factor(n, &cholmod());
    if (!L) return false;
    L->nsuper = nsuper;
    L->ssize = ssize;
    L->xsize = xsize;
    L->maxcsize = maxcsize;
    L->maxesize = maxesize;
    L->ordering = ordering;
    L->super = cholmod_malloc(nsuper + 1, sizeof(int), &cholmod());
    L->pi = cholmod_malloc(nsuper + 1, sizeof(int), &cholmod());
    L->px = cholmod_malloc(nsuper + 1, sizeof(int), &cholmod());
    L->s = cholmod_malloc(ssize, sizeof(int), &cholmod());
    L->x = cholmod_malloc(xsize, sizeof(double), &cholmod());
    L->is_ll = L->is_super = L->is_monotonic = true;
    L->xtype = CHOLMOD_REAL;
    L->minor = n;
    bool read = L->super && L->pi && L->px && L->s && L->x;
    for (const auto& [array, size] : {std::pair{L->Perm, n}, {L->ColCount, n},
                                      {L->super, nsuper + 1}, {L->pi, nsuper + 1},
                                      {L->px, nsuper + 1}, {L->s, ssize}})
      read = read && in.array(static_cast<int*>(array), size);
    read = read && in.array(static_cast<double*>(L->x), xsize) && in.at_end();
    const int print = cholmod().print;
    cholmod().print = 0;  // a rejected factor is a miss, not an error on stdout
    const bool valid = read && solvable_supernodes(*L) && cholmod_check_factor(L, &cholmod());
    cholmod().print = print;
    if (!valid) {
      cholmod_free_factor(&L, &cholmod());
      return false;
    }
    if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &cholmod());
    m_cholmodFactor = L;
    m_info = Eigen::Success;
    m_isInitialized = m_analysisIsOk = m_factorizationIsOk = true;
    return true;
  }

 private:
  // What cholmod_solve indexes with and cholmod_check_factor does not fully
  // check: the supernodes partition the columns, each one's rows and values
  // lie where its neighbours' end, every row index is a row, and the
  // workspace size `maxesize` holds each supernode's rows below its columns.
  static bool solvable_supernodes(const cholmod_factor& L) {
    const auto* super = static_cast<const int*>(L.super);
    const auto* pi = static_cast<const int*>(L.pi);
    const auto* px = static_cast<const int*>(L.px);
    const auto* rows = static_cast<const int*>(L.s);
    const std::int64_t n = std::int64_t(L.n), nsuper = std::int64_t(L.nsuper);
    if (super[0] != 0 || super[nsuper] != n || pi[0] != 0 || px[0] != 0 ||
        pi[nsuper] > std::int64_t(L.ssize) || px[nsuper] > std::int64_t(L.xsize))
      return false;
    std::int64_t below = 0;
    for (std::int64_t s = 0; s < nsuper; ++s) {
      const std::int64_t columns = std::int64_t(super[s + 1]) - super[s];
      const std::int64_t rows_of_s = std::int64_t(pi[s + 1]) - pi[s];
      if (columns < 1 || rows_of_s < columns ||
          std::int64_t(px[s + 1]) - px[s] != columns * rows_of_s)
        return false;
      below = std::max(below, rows_of_s - columns);
    }
    for (std::int64_t k = 0; k < pi[nsuper]; ++k)
      if (rows[k] < 0 || rows[k] >= n) return false;
    return std::int64_t(L.maxesize) >= below;
  }
};
#endif

template <class Factorization>
class Direct_solver final : public Sparse_spd_solver {
 public:
  Direct_solver() {
#ifdef CAR3_HAS_CHOLMOD
    // Given no order, AMD alone: CHOLMOD's default also tries METIS, which
    // on the 8k-vertex systems of 47k tets cost more than it saved (the
    // whole solver setup 0.96-0.97 s against 1.14-1.18 s) when each system
    // was ordered on its own (now one order serves a mesh's systems)
    if constexpr (keeps_factor) {
      m_factor.cholmod().nmethods = 1;
      m_factor.cholmod().method[0].ordering = CHOLMOD_AMD;
    }
#endif
  }
  void compute(const Matrix& A, [[maybe_unused]] const std::vector<std::int32_t>& order) override {
#ifdef CAR3_HAS_CHOLMOD
    if constexpr (keeps_factor) {
      if (!m_factor.analyze_in_order(A, order))
        throw Resizing_failure("the resizing system could not be analysed (CHOLMOD status " +
                               std::to_string(m_factor.cholmod().status) + ")");
      m_factor.factorize(A);
    }
#endif
    if constexpr (!keeps_factor) m_factor.compute(A);
    if (m_factor.info() != Eigen::Success)
      throw Resizing_failure("the resizing system could not be factorised (not positive definite)");
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd&) const override {
    return m_factor.solve(b);
  }
#ifdef CAR3_HAS_CHOLMOD
  std::size_t factor_size() const override {
    if constexpr (keeps_factor) return m_factor.factor_size();
    return 0;
  }
  bool write_factor(Writer& out) const override {
    if constexpr (keeps_factor) return m_factor.write_factor(out);
    return false;
  }
  bool adopt(const Matrix& A, std::string_view bytes) override {
    if constexpr (keeps_factor) return m_factor.adopt(bytes, std::size_t(A.rows()));
    return false;
  }
#endif

 private:
#ifdef CAR3_HAS_CHOLMOD
  static constexpr bool keeps_factor = std::is_same_v<Factorization, Supernodal_llt>;
#else
  static constexpr bool keeps_factor = false;
#endif
  Factorization m_factor;
};

class Pcg_solver final : public Sparse_spd_solver {
 public:
  Pcg_solver(double tolerance, int max_iterations) {
    m_cg.setTolerance(tolerance);
    m_cg.setMaxIterations(max_iterations);
  }
  void compute(const Matrix& A, const std::vector<std::int32_t>&) override {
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

std::vector<std::int32_t> fill_reducing_order(const Sparse_spd_solver::Matrix& A) {
#ifdef CAR3_HAS_CHOLMOD
  // METIS seeds its random numbers at each call but keeps them in globals,
  // so orderings at once draw each other's (the same 7754-row system,
  // ordered twice beside two others, filled in 1679382 and 1661186
  // entries); one at a time, an ordering is the same every run
  static std::mutex metis;
  std::vector<std::int32_t> order(std::size_t(A.rows()));
  cholmod_common common;
  cholmod_start(&common);
  common.print = 0;  // a failure gives no order, not a message on stdout
  cholmod_sparse view = Eigen::viewAsCholmod(A.selfadjointView<Eigen::Lower>());
  bool ordered;
  {
    const std::lock_guard<std::mutex> lock(metis);
    ordered = cholmod_metis(&view, nullptr, 0, false, order.data(), &common);
  }
  cholmod_finish(&common);
  if (ordered) return order;
#else
  (void)A;
#endif
  return {};
}

bool may_solve_concurrently(const Solver_options& options) {
  return options.linear_solver != Linear_solver::cholmod || blas_takes_concurrent_calls();
}

std::unique_ptr<Sparse_spd_solver> make_sparse_spd_solver(const Solver_options& options) {
  validate_linear_solver(options.linear_solver);
  using Matrix = Sparse_spd_solver::Matrix;
#ifdef CAR3_HAS_CHOLMOD
  if (options.linear_solver == Linear_solver::cholmod)
    return std::make_unique<Direct_solver<Supernodal_llt>>();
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
