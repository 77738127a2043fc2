// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Deformation of the protective mesh to a target box (DESIGN.md, "The energy").

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_RESIZING_SOLVER_H
#define CGAL_CONTENT_AWARE_RESIZING_3_RESIZING_SOLVER_H

#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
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
/// How the global step solves its sparse symmetric positive definite system
/// (one per coordinate, the matrix fixed, a new right-hand side per solve).
/// On the barbell all three agree within 1e-10 of the diagonal, and
/// bench/RESULTS.md measures PCG with the shortest setup, the factorisations
/// with the fastest iterations, and SimplicialLDLT factoring 12x slower than
/// CHOLMOD at 140k tets.
enum class Linear_solver {
  /// CHOLMOD's supernodal Cholesky factorisation, in the mesh's nested
  /// dissection order (`Resizing_solver::vertex_order()`); only in builds
  /// with CHOLMOD, where it is the default
  cholmod,
  /// Eigen's SimplicialLDLT factorisation (AMD ordering): the default
  /// without CHOLMOD
  simplicial_ldlt,
  /// Eigen's conjugate gradients preconditioned by an incomplete Cholesky
  /// factorisation (the paper's solver), warm-started from the previous
  /// iterate: no fill-in, but iterations in every solve
  pcg
};

/// \ingroup PkgContentAwareResizing3Ref
/// the back end `Solver_options` uses unless told: `cholmod` in builds with
/// CHOLMOD, `simplicial_ldlt` otherwise
Linear_solver default_linear_solver();

/// \ingroup PkgContentAwareResizing3Ref
/// throws `Input_error` if this build lacks `solver` (CHOLMOD without
/// CHOLMOD): no other back end is silently substituted
void validate_linear_solver(Linear_solver solver);

/// \ingroup PkgContentAwareResizing3Ref
/// the name of a back end, for logs and reports
const char* linear_solver_name(Linear_solver solver);

/// \ingroup PkgContentAwareResizing3Ref
/// Solver parameters.
struct Solver_options {
  /// the energy minimised (default: `Energy::similarity`)
  Energy energy = Energy::similarity;
  /// weight of the Jacobian smoothness term (the paper's lambda2) relative
  /// to the content term
  double smoothness = 0.05;
  /// progressive steps from scale 1 to the target (the paper's k)
  int steps = 1;
  /// local/global iterations in every step; the first global step (uniform
  /// targets) is precomputed, so 1 makes a new target nearly free, while 3
  /// protect 20-25% better at about 20x the cost (bench/RESULTS.md)
  int iterations = 1;
  /// fit a rotation in the local step (similarity = scale x rotation);
  /// otherwise a pure scale, which suits axis-aligned resizing
  bool rotations = false;
  /// weight of the frame alignment in the fit of a rigid symmetry (the
  /// paper's kappa1, Eq. 3): 1 weighs the local deformation gradients at the
  /// pairs like their positions' spread about their centroid
  double frame_alignment = 1;
  /// how the global step solves its linear systems
  Linear_solver linear_solver = default_linear_solver();
  /// `pcg` only: relative residual |b - A x| / |b| every solve must reach
  /// (DESIGN.md: 1e-6 is visibly wrong); a solve that does not reach it
  /// within `pcg_max_iterations` throws `Resizing_failure`
  double pcg_tolerance = 1e-10;
  int pcg_max_iterations = 10000;  ///< per solve
  /// `pcg` only: start every global step from the previous iterate (false:
  /// from 0, for measuring what the warm start saves)
  bool pcg_warm_start = true;
  /// factorise and solve the three coordinate systems at once, on TBB's
  /// threads, where the back end may be called from several threads: always
  /// for `simplicial_ldlt` and `pcg`; for `cholmod` only on a threaded
  /// OpenBLAS set to one thread of its own (`use_one_blas_thread()`), since
  /// a serial OpenBLAS has no locks and other BLAS are not known to be
  /// safe. The results are the same either way, bit for bit.
  bool concurrent_axes = true;
};

/// \ingroup PkgContentAwareResizing3Ref
/// Sets a threaded OpenBLAS (Debian's `libopenblas0-pthread`, which
/// `scripts/install-deps.sh` installs) to one thread, for the whole
/// process, so that the CHOLMOD solvers run their three coordinate systems
/// at once on TBB's threads instead (`Solver_options::concurrent_axes`;
/// bench/RESULTS.md: the factorisations of bunny00 Loop 1's 47k
/// tetrahedra 0.59 -> 0.43 s on 2 cores), and its own threads do not compete with
/// TBB's. `car_resize` calls it first thing; `OPENBLAS_NUM_THREADS=1` does
/// the same. Leaves any other BLAS alone. Returns whether the CHOLMOD
/// solvers now run the axes at once.
bool use_one_blas_thread();

/// \ingroup PkgContentAwareResizing3Ref
/// A point located in the protective mesh: the vertices of its tetrahedron
/// and its barycentric weights.
struct Embedded_point {
  std::array<std::size_t, 4> vertices;  ///< the tetrahedron's vertices (protective-mesh indices)
  std::array<double, 4> weights;  ///< the barycentric weight of each of `vertices`, summing to 1
};

/// \ingroup PkgContentAwareResizing3Ref
/// A user target on a region (the paper's F_U, soft): the region's embedded
/// points are pulled to the image of their rest positions under an affine
/// motion given at solve time (`Region_motion`), and its tetrahedra take the
/// motion's linear part as their content target instead of the local step's
/// fit, so that a part turned or scaled on request is not held back by its
/// own stiffness.
struct Region_constraint {
  std::vector<Embedded_point> points;  ///< the region's points, embedded (not empty)
  /// tetrahedra whose content target is the motion's linear part
  std::vector<std::size_t> tets;
  /// the pull of the whole region, spread evenly over its points: 1 is as
  /// strong as content of weight 1 (unimportant space) filling the box, at
  /// one box diagonal of distance
  double weight = 1;
};

/// \ingroup PkgContentAwareResizing3Ref
/// Where a region goes: its points' rest centroid c to `destination`, and
/// every point p to `destination + linear (p - c)`.
struct Region_motion {
  Mat3 linear{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};  ///< rotation x scale
  /// where the region's rest centroid goes
  Vec3 destination{{0, 0, 0}};
};

/// \ingroup PkgContentAwareResizing3Ref
/// A symmetry relation between embedded points, the paper's F_S term
/// `weight / #pairs * sum |T(p) - q|^2`, T the best transformation of the
/// relation's type for the current pairs.
///
/// The global step keeps the factorisation fixed: the part of T that acts
/// within one coordinate (the diagonal of the rest transformation's linear
/// part) is in the matrix, its affine part is an unknown of the solve, and
/// the rest (what rotates the coordinates into each other) comes from the
/// fit to the previous iterate (the local step). Relations whose linear part
/// is diagonal (reflections in axis-aligned planes, translations) are thus
/// exact in every solve; the others converge over iterations and
/// progressive steps.
struct Symmetry_constraint {
  /// the type and the transformation relating the pairs at rest (its
  /// `pairs` and `support` are not used)
  Symmetry_relation relation;
  /// `{p, q}` with q at the image of p at rest
  std::vector<std::array<Embedded_point, 2>> pairs;
  /// the relation's weight, the paper's lambda3 w_i: 1 is as strong as the
  /// content term of the whole mesh spread over the pairs at one box
  /// diagonal of asymmetry
  double weight = 2;
};

/// \ingroup PkgContentAwareResizing3Ref
/// Outcome of one solve.
struct Solve_result {
  std::vector<Vec3> positions;  ///< new position of every protective-mesh vertex
  Vec3 box_scale{{1, 1, 1}};    ///< the scale of the box it solved for
  double min_det_J = 0;         ///< smallest det of a tetrahedron's deformation gradient
  std::size_t inverted_tets = 0;  ///< tetrahedra with det J <= 0 (or not a number)
  /// wall-clock seconds of the solve (in a `Resizing_result`: of all the
  /// solves its target took, retries included)
  double solve_seconds = 0;
  /// conjugate-gradient iterations of the solve's linear systems, all
  /// coordinates and global steps (0 for the direct solvers)
  std::size_t linear_iterations = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// An order in which CHOLMOD eliminates a protective mesh's vertices, and
/// the matrix pattern it was made for (`Resizing_solver::vertex_order()`):
/// a solver on the mesh whose systems have that pattern (which the energy,
/// whether there is a smoothness term and the symmetry pairs change, among
/// others) takes it instead of making its own.
struct Vertex_order {
  /// a permutation of the mesh vertices, in CHOLMOD's index type
  std::vector<std::int32_t> vertices;
  std::uint64_t pattern = 0;  ///< a hash of the pattern it orders
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief the global step of the resizing, prefactored: one sparse Cholesky
/// factorisation (or incomplete Cholesky preconditioner, for
/// `Linear_solver::pcg`) per coordinate, reused by every iteration, every
/// progressive step and every new target.
///
/// What the factorisation depends on: the mesh, the importance and contrast,
/// the options' energy and smoothness, the regions (their points,
/// tetrahedra and weights) and the symmetry relations (pairs, weights, and
/// the rest transformations' linear parts). A new target scale or new
/// region motions only back-substitute (PCG: iterate); anything else needs
/// a new solver.
class Resizing_solver {
 public:
  /// `importance` holds a value in [0,1] per mesh vertex; a tetrahedron's
  /// content weight is 1 + (contrast - 1) x (mean importance of its vertices).
  /// Throws `Input_error` for bad options (`validate_linear_solver()`), a
  /// contrast below 1, an empty region or a weight out of range
  /// (`std::invalid_argument` if `importance` does not hold one value per
  /// mesh vertex or a region's tetrahedron is not one of the mesh), and
  /// `Resizing_failure` if the system is not positive definite or PCG does
  /// not converge on the precomputed first step. Each coordinate system
  /// takes its factorisation from `kept_factorisations` (the
  /// `factorisations()` of an earlier solver, perhaps from disk) instead of
  /// factorising, where they hold one made for exactly its matrix and CHOLMOD's
  /// check of the factor passes; any other bytes are ignored. CHOLMOD
  /// eliminates the mesh vertices in `vertex_order` (the `vertex_order()` of
  /// an earlier solver on the same mesh) if it was made for the pattern of
  /// this solver's systems, else in one it makes; any order gives the same
  /// solution up to rounding. `std::invalid_argument` if its vertices are
  /// neither empty nor an order of the mesh vertices.
  Resizing_solver(const Protective_mesh& mesh, const std::vector<double>& importance,
                  double contrast, std::vector<Region_constraint> regions,
                  const Solver_options& options,
                  std::vector<Symmetry_constraint> symmetries = {},
                  const std::string& kept_factorisations = {},
                  Vertex_order vertex_order = {});
  ~Resizing_solver();
  /// takes over the state of the moved-from solver, which may then only be
  /// destroyed or assigned to
  Resizing_solver(Resizing_solver&&) noexcept;
  /// takes over the state of the moved-from solver, which may then only be
  /// destroyed or assigned to
  Resizing_solver& operator=(Resizing_solver&&) noexcept;

  /// deforms the mesh so its box becomes `mesh.box.scaled(scale)`;
  /// `motions[k]` is where region k goes (one per region, or
  /// `std::invalid_argument` is thrown). Progressive steps ramp each motion
  /// from rest (the rotation by its angle). Throws `Resizing_failure` if PCG
  /// does not converge. With `first_step_only`, the first global step alone,
  /// at the full target: the precomputed one (unless a symmetry mixes the
  /// axes), a cheap estimate of an iterated solve.
  Solve_result solve(const Vec3& scale, const std::vector<Region_motion>& motions = {},
                     bool first_step_only = false) const;

  /// `solved`'s last global step again for the box `mesh.box.scaled(scale)`,
  /// with the content targets and fitted symmetry values of its local step
  /// kept: that step is linear in the box scale, so this is exact and costs
  /// one vector update per axis, which makes the model's extent correction
  /// of an iterated solve cheap. Equal to `solve(scale, motions)` for the
  /// paper's energy (one global step, no targets); otherwise close to it
  /// when `scale` is near `solved.box_scale`. Throws `std::invalid_argument`
  /// if `solved` does not hold one position per mesh vertex.
  Solve_result rescaled(const Solve_result& solved, const Vec3& scale) const;
  /// how a solve's vertices move with the box's scale
  struct Box_scale_response {
    /// coordinate `c` of element `v`: the change of vertex `v`'s
    /// coordinate `c` per unit of `scale[c]`. `rescaled(solved, scale)` is
    /// `solved.positions` plus `scale[c] - solved.box_scale[c]` times it in
    /// every coordinate (up to rounding); so is a solve of the paper's
    /// energy (its own rescale), and the precomputed first global step for
    /// a change of any scale but the smallest.
    std::vector<Vec3> per_axis;
    /// vertex `v`'s move per unit of the first global step's uniform scale,
    /// the smallest of the box's scales, which moves by `per_axis` too.
    /// Only where that step is precomputed (the similarity energy, no
    /// symmetry that mixes the axes); empty otherwise.
    std::vector<Vec3> per_smallest_scale;
  };
  /// how this solver's solves move with the box's scale, which makes the
  /// model's extent correction a Newton step (`Model_resizer`)
  Box_scale_response box_scale_response() const;

  /// changes how `solve()` iterates: the options' `steps`, `iterations` and
  /// `rotations`, which the factorisation does not depend on. Throws
  /// `Input_error` if `steps` or `iterations` is below 1.
  void set_schedule(int steps, int iterations, bool rotations);

  /// the options the solver was built with, with the schedule of the last
  /// `set_schedule()`
  const Solver_options& options() const;
  /// wall-clock seconds the three factorisations (or preconditioners) took
  double factor_seconds() const;
  /// conjugate-gradient iterations of the precomputed first step (0 for the
  /// direct solvers)
  std::size_t precompute_iterations() const;
  /// the three factorisations as bytes, each with a hash of its matrix, for
  /// a later solver (`kept_factorisations`) of this build of the package;
  /// empty unless the back end is `cholmod`. About 18 MB per axis at 47k
  /// tetrahedra (bench/RESULTS.md, "One vertex order per mesh").
  std::string factorisations() const;
  /// how many of the three systems took their factorisation from the
  /// constructor's `kept_factorisations`
  int factorisations_taken() const;
  /// the order in which the factorisations eliminate the mesh vertices:
  /// the constructor's, or METIS's nested dissection of the pattern the
  /// three systems share (their matrix at the mesh vertices, the symmetry
  /// pairs' couplings included), made if a factorisation needed one. Its
  /// vertices are empty if none was given for this pattern and none was
  /// needed (all were taken from `kept_factorisations`), for the other back
  /// ends, and if METIS failed (then CHOLMOD's AMD orders each system).
  /// Making it took 71-82 ms for bunny00 Loop 1's 47.5k tetrahedra
  /// (bench/RESULTS.md, "One vertex order per mesh"): a solver given it
  /// skips that.
  const Vertex_order& vertex_order() const;
  /// whether this solver factorises and solves its three coordinate systems
  /// at once (`Solver_options::concurrent_axes`)
  bool solves_axes_at_once() const;
  /// name of the linear solver in use, `linear_solver_name()` of the options'
  const char* factorization_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// \ingroup PkgContentAwareResizing3Ref
/// det of the deformation gradient of every tetrahedron from `mesh.points`
/// to `positions`
std::vector<double> deformation_determinants(const Protective_mesh& mesh,
                                             const std::vector<Vec3>& positions);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
