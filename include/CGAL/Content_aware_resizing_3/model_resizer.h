// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline on plain arrays: protective mesh, embedding, importance
// transfer, prefactored solver, interpolation, fold-over guard.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_MODEL_RESIZER_H
#define CGAL_CONTENT_AWARE_RESIZING_3_MODEL_RESIZER_H

#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <CGAL/Content_aware_resizing_3/resizing_solver.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Everything that decides a resizing, besides the model, its importance and
/// the target. Lengths are fractions of the model's bounding-box diagonal.
struct Resizing_options {
  /// how the protective mesh is built (a change rebuilds everything)
  Protective_mesh_options protective_mesh;
  /// the solver's energy, schedule and linear back end
  Solver_options solver;
  /// content weight of fully important regions over unimportant ones
  double contrast = 1000;
  /// how the model's importance reaches the protective mesh
  Importance_transfer transfer = Importance_transfer::mean_value;
  /// importance outside closed components (beyond the band the surface
  /// crosses), as a fraction of the model's mean surface importance. The
  /// paper uses 1/4 to 1/3; with the content weights `1 + (contrast - 1) w`
  /// that makes all free space stiff (on the barbell it cuts the spheres'
  /// protection from 165x to 3.9x naive scaling; bench/RESULTS.md), so
  /// free space gets 0 here
  double exterior_importance = 0;
  /// relative tolerance on the model's own extent per axis: the box target
  /// is corrected (Newton steps, back-substitution only) until the model's
  /// extent meets the requested one within it (the extent of the points in
  /// no region target, which go where they are asked). Pulling the extreme
  /// vertices instead acts as point loads and folds tetrahedra around them.
  double extent_tolerance = 0.002;
  /// solves allowed for meeting `extent_tolerance` in each of an attempt's
  /// loops (an iterated attempt corrects its first step, then its rescales)
  int extent_iterations = 5;
  /// attempts after a folded result (one `repair_folds` could not put
  /// right) or an unmet extent, each with 4x the smoothness and 2x the
  /// progressive steps of the one before, and a lower contrast: the last
  /// attempt uses the cube root of `contrast`
  int retries = 2;
  /// put a solve's few inverted tetrahedra right by moving their vertices
  /// (`repair_folds()`) before retrying; a repair that cannot changes
  /// nothing and the retries follow. A mirrored protective mesh is not
  /// repaired: moving its vertices one at a time would break its symmetry
  bool repair_folds = true;
  /// symmetry relations of the model to keep (detected or the user's); an
  /// empty list leaves symmetry to the content term alone
  std::vector<Symmetry_relation> symmetries;
  /// the paper's lambda3: weight of every relation in the symmetry term,
  /// times its own `weight`
  double symmetry_weight = 2;
  /// build the protective mesh mirror-symmetric about every relation plane
  /// that is a mid-plane of the model's box (within `axis_tolerance`),
  /// beyond the paper: the plane is then exact in the mesh, and a
  /// symmetric model resizes symmetrically up to rounding
  bool mirror_mesh = true;
  /// the fraction of the model's vertices whose mirror image lies on the
  /// model (within 0.5% of the diagonal, `find_symmetric_pairs()`) for
  /// `mirror_mesh`: mirroring also makes the importance symmetric (the
  /// larger of a vertex's and its mirror's), which would give the mirror
  /// image of an important part that only a partial plane relates weight
  /// in space that is meant to stretch. CGAL's boeing.off, bilaterally
  /// symmetric to the eye, has 50% (the rest fails the normal test on
  /// differently tessellated creases), the barbell 93%
  double mirror_support = 0.3;
  /// relations within this angle (radians; 0.5 degree, the accuracy asked of
  /// `detect_symmetries()`) of an axis-aligned one (a reflection in an
  /// axis-aligned plane, a half-turn about an axis, a translation) are
  /// snapped to it, which the solver keeps exactly; a reflection whose plane
  /// is then also within this fraction of the diagonal of the box centre is
  /// snapped to the mid-plane for `mirror_mesh`
  double axis_tolerance = 0.0087;
  /// progress messages (stage names); empty for silence
  std::function<void(const std::string&)> log;
};

/// \ingroup PkgContentAwareResizing3Ref
/// What one resizing produced.
struct Resizing_result {
  std::vector<Vec3> points;   ///< new position of every model point
  Solve_result mesh;          ///< the deformed protective mesh
  Vec3 box_scale{{1, 1, 1}};  ///< scale of the protective box that gave the model its extent
  /// the model's faces turned against the naive scaling (`flipped_faces()`
  /// of quality.h), those of region targets left out: the fold-over guard
  /// retries them as it does inverted tetrahedra
  std::size_t flipped_faces = 0;
  int solves = 0;             ///< solves made (extent correction and retries)
  /// the attempt that gave the result: 0 for the first, at most `Resizing_options::retries`
  int retries_used = 0;
  /// protective-mesh vertices `repair_folds()` moved in the solve that gave
  /// the result (0 if it folded nowhere)
  std::size_t repaired_vertices = 0;
  /// whether the model's extent is within `Resizing_options::extent_tolerance`
  /// of the target on every axis. An attempt that misses it (typically a
  /// model too stiff to follow the box) is retried at a lower contrast, as a
  /// fold is; if no attempt meets it, the last fold-free one is returned.
  bool extent_met = false;
  double contrast = 0;  ///< the contrast of the attempt that gave the result
  /// wall-clock seconds of carrying the model's points into the result's deformed mesh
  double interpolate_seconds = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// A user target on a region of the model (the paper's F_U, soft), in the
/// frame of the resized model: the region keeps its shape, scaled by
/// `scale` and then turned by `rotation` about its centroid, and its
/// centroid goes where naive scaling puts it (its place relative to the
/// resized box), moved by `translation`. With the defaults the region is
/// pinned: unchanged in shape and size, at its relative place.
///
/// The region's tetrahedra (those its surface crosses and those it
/// encloses) take the region's rotation x scale as their content target,
/// and its points are pulled to their targets. Mark the region important
/// too (`car_resize` does), or the space around it is as stiff as the
/// region and the pull alone moves it.
struct Region_target {
  std::vector<std::size_t> points;  ///< model point indices (no point in two regions)
  double scale = 1;                 ///< uniform scale factor of the region (finite, > 0)
  /// rotation of the region about its centroid, row-major (a proper rotation;
  /// default: the identity)
  Mat3 rotation{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
  /// offset of the region's centroid from where naive scaling puts it, in
  /// the resized model's coordinates (default: none)
  Vec3 translation{{0, 0, 0}};
  /// the paper's lambda1: the pull of the whole region, as strong at 1 as
  /// fully important content filling the box (`Region_constraint::weight`
  /// times the contrast)
  double weight = 1;
};

/// \ingroup PkgContentAwareResizing3Ref
/// What a change to a resizer cost.
enum class Update_cost {
  re_solve,  ///< nothing rebuilt: the next `resize()` only back-substitutes
  refactor,  ///< the system was assembled and factorised again (protective mesh kept)
  rebuild    ///< the protective mesh and everything after it were built again
};

/// \ingroup PkgContentAwareResizing3Ref
/// How a resizer keeps a symmetry relation.
enum class Symmetry_use {
  term,           ///< by the symmetry term's rows
  mirrored_mesh,  ///< by the mirrored protective mesh (its mirrors compose to the relation)
  left_out        ///< not at all: no pairs, weight 0, or it mixes the axes with fewer than 3 solves
};

/// \ingroup PkgContentAwareResizing3Ref
/// Wall-clock seconds spent building a resizer, per stage; a stage that a
/// setter runs again is timed again, and one not run is 0 (a `continued()`
/// resizer neither meshes nor embeds).
struct Preparation_timings {
  /// \var tetmesh
  /// the protective mesh (`make_protective_mesh()`, with the importance
  /// samples that grade it)

  /// \var embed
  /// the tetrahedron adjacency and the embedding of the model's samples

  /// \var transfer
  /// the importance transfer to the protective mesh

  /// \var factor
  /// the solver: assembly, factorisation (`Resizing_solver::factor_seconds()`)
  /// and the precomputed responses
  double tetmesh = 0, embed = 0, transfer = 0, factor = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// What a resizer builds from the model, its importance and the options
/// alone, whatever the target: the protective mesh, the model located in it
/// and the importance transferred to it. `Model_resizer::prepared()` gives
/// it, and `Model_resizer::prepare_space()` builds it without the system;
/// the constructor that takes it back skips Mesh_3, the embedding and
/// the transfer, and the factorisations it holds (`car_resize --cache DIR`
/// keeps it on disk).
struct Prepared_space {
  Protective_mesh mesh;  ///< as `Model_resizer::protective_mesh()`
  /// the model's points, then the samples drawn on its large faces, located in `mesh`
  Embedding samples;
  std::vector<double> mesh_importance;  ///< as `Model_resizer::mesh_importance()`
  /// the systems' factorisations (`Resizing_solver::factorisations()`) by
  /// attempt: 0 the first system, k the k-th retry's, empty if not built
  /// (or not kept by the linear solver). A resizer given this space takes
  /// each where it was made for exactly its system, and factorises the others.
  std::vector<std::string> factorisations;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief resizes one model to any number of targets: the protective mesh,
/// the embedding and the factorisation are built once by the constructor;
/// `resize()` only back-substitutes. A retry (after a fold, or an extent the
/// model is too stiff to meet) needs a system of its own: the first target
/// that needs it factorises it, and the resizer keeps it for the next
/// targets until a setter changes the settings (so up to `retries` more
/// systems, each as large as the first). `resize()` is const but not for
/// concurrent calls: the factorisations keep their workspaces.
///
/// What a change costs (each setter returns it):
/// - a new target scale (`resize()`), new motions of the same regions
///   (`set_region_targets()` with the same points and weights), new extent
///   or retry options: back-substitution only (the setters drop the kept
///   retry systems, which the next target that retries builds again);
/// - regions with other points or weights, new importance (transferred
///   again to the same protective mesh), the contrast, the solver options,
///   the symmetry weight: the system is assembled and factorised again;
/// - the protective-mesh options, the relations, the transfer, mirroring:
///   everything is built again, as a new resizer would be.
///
/// The result of `resize(s)` depends only on the model, the current
/// settings and `s`, not on earlier calls: a re-solve equals a fresh solve.
class Model_resizer {
 public:
  /// `points` and `triangles` describe the model (any soup); `importance`
  /// holds a value in [0,1] per point; `region_targets` as
  /// `set_region_targets()` takes them, without a second factorisation.
  /// Throws `Input_error` for a model without points or extent, importance
  /// outside [0,1], or invalid options or region targets
  /// (`std::invalid_argument` if `importance` does not hold one value per
  /// point), and `Resizing_failure` if the protective mesh does not fill its
  /// box or the system cannot be factorised.
  Model_resizer(const std::vector<Vec3>& points,
                const std::vector<std::array<std::size_t, 3>>& triangles,
                const std::vector<double>& importance, Resizing_options options = {},
                std::vector<Region_target> region_targets = {});
  /// the same with the space `prepared` by a resizer of this model,
  /// importance and options (`prepared()`, perhaps kept on disk): builds
  /// only the system. Throws as the other constructor does, and
  /// `Input_error` if `prepared` does not fit the model or the options (its
  /// sizes, indices, weights or mirrors)
  Model_resizer(const std::vector<Vec3>& points,
                const std::vector<std::array<std::size_t, 3>>& triangles,
                const std::vector<double>& importance, Resizing_options options,
                std::vector<Region_target> region_targets, Prepared_space prepared);
  ~Model_resizer();

  /// the space the first constructor builds before its system (the
  /// protective mesh, the model embedded in it, the importance transferred
  /// to it), for the constructor that takes it with the same points,
  /// triangles, importance and options but for the relations (which that
  /// constructor cannot all check): so it can be built while the relations
  /// are still being detected, and taken if they mirror the protective mesh
  /// about the same planes (`mirror_planes()`), which only a global
  /// reflection on a mid-plane of the box does. Throws what the first
  /// constructor throws for the model, importance and options, and for the
  /// protective mesh; `timings`, if given, receives the stages' times.
  static Prepared_space prepare_space(const std::vector<Vec3>& points,
                                      const std::vector<std::array<std::size_t, 3>>& triangles,
                                      const std::vector<double>& importance,
                                      const Resizing_options& options,
                                      Preparation_timings* timings = nullptr);
  /// the axes about whose mid-planes a resizer with these options mirrors
  /// its protective mesh: those of the reflections among
  /// `options.symmetries` on a mid-plane of the model's box that hold for
  /// the whole model (`Resizing_options::mirror_mesh`). Throws `Input_error`
  /// for a model without points or extent, or invalid options.
  static std::array<bool, 3> mirror_planes(const std::vector<Vec3>& points,
                                           const std::vector<std::array<std::size_t, 3>>& triangles,
                                           const Resizing_options& options);

  /// whether some relations could make a resizer with these options mirror
  /// its protective mesh: a guess from the model's vertices alone (whether
  /// `options.mirror_support` of an even sample of about 2000 of them have a
  /// vertex near their mirror image about a mid-plane of the box), for
  /// building the space before the relations are known; false for a model
  /// without triangles. Throws `Input_error` for invalid options, a model
  /// without points, a triangle's missing vertex or a vertex that is not
  /// finite.
  static bool may_mirror(const std::vector<Vec3>& points,
                         const std::vector<std::array<std::size_t, 3>>& triangles,
                         const Resizing_options& options);

  /// takes over the state of the moved-from resizer, which may then only be
  /// destroyed or assigned to
  Model_resizer(Model_resizer&&) noexcept;
  /// takes over the state of the moved-from resizer, which may then only be
  /// destroyed or assigned to
  Model_resizer& operator=(Model_resizer&&) noexcept;

  /// the model scaled by `scale` per axis, content-aware; throws
  /// `Resizing_failure` if every attempt folds a tetrahedron or flips a face
  Resizing_result resize(const Vec3& scale) const;

  /// replaces the region targets (empty: none); throws `Input_error` for an
  /// empty region, a point out of range or in two regions, or a scale or
  /// weight that is not finite and positive, or a `rotation` that is not one.
  /// Every setter leaves the resizer as it was if it throws.
  Update_cost set_region_targets(std::vector<Region_target> targets);
  /// replaces the model's importance (one value in [0,1] per point); the
  /// protective mesh, graded for the importance it was built with, is kept
  Update_cost set_importance(std::vector<double> importance);
  /// replaces the options, rebuilding only what they change
  Update_cost set_options(Resizing_options options);
  /// the options in use: the constructor's or the last `set_options()`'s (a
  /// `continued()` resizer's: its origin's, with the carried relations)
  const Resizing_options& options() const;
  /// the solver options in use: the options', with rotation-aware
  /// iterations (at least 2) while a region target turns its region
  Solver_options solver_options() const;
  /// the region targets in use (empty: none)
  const std::vector<Region_target>& region_targets() const;
  /// a resizer of `result`'s model, for resizing it again (the paper's
  /// repeated resizing, its Fig. 13): the protective mesh as `result`
  /// deformed it (no new Mesh_3 run), the embedding, and the symmetry
  /// relations with their pairs carried along and refitted are reused;
  /// `importance` (one value per point, for the next target) is
  /// transferred and the system factorised. The region targets are not
  /// carried. The mirrors stay where `result` is mirror-symmetric.
  Model_resizer continued(const Resizing_result& result, std::vector<double> importance,
                          std::vector<Region_target> region_targets = {}) const;
  /// the model's points carried by a result: `points` (anywhere in the
  /// protective box, for example another mesh or an animation frame)
  /// moved as the space is; throws `Input_error` for a point outside the box
  std::vector<Vec3> carry(const std::vector<Vec3>& points, const Resizing_result& result) const;

  /// the protective mesh at rest (that of a `continued()` resizer is the
  /// previous result's deformed mesh)
  const Protective_mesh& protective_mesh() const;
  /// the model's points located in `protective_mesh()`, in point order
  const Embedding& embedding() const;
  /// importance of the protective mesh's vertices
  const std::vector<double>& mesh_importance() const;
  /// what the constructor built that no target changes, with the
  /// factorisations of the retries `resize()` has needed so far (and those
  /// of a prepared space this resizer was given and has not needed), for a later
  /// resizer of the same model, importance and options (that of a
  /// `continued()` resizer, whose mesh is a deformed one, is not adopted)
  Prepared_space prepared() const;
  /// the time each stage of building the resizer took
  const Preparation_timings& timings() const;
  /// the model's bounding box (the target box is its scaled copy)
  const Axis_box& model_box() const;
  /// the relations the solver keeps, as given or snapped to a mid-plane the
  /// protective mesh is mirrored about
  const std::vector<Symmetry_relation>& symmetries() const;
  /// how each of `symmetries()` is kept
  const std::vector<Symmetry_use>& symmetry_uses() const;

 private:
  Model_resizer();
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// \ingroup PkgContentAwareResizing3Ref
/// where `target` sends its region of the model `points` (whose bounding
/// box is `model_box`) resized by `scale`
Region_motion region_motion(const Region_target& target, const std::vector<Vec3>& points,
                            const Axis_box& model_box, const Vec3& scale);

/// \ingroup PkgContentAwareResizing3Ref
/// checks a target scale: three finite factors in (0, 1000]; throws `Input_error`
void validate_scale(const Vec3& scale);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
