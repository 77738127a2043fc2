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
  Protective_mesh_options protective_mesh;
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
  /// is corrected (secant steps, back-substitution only) until the model's
  /// extent meets the requested one within it. Pulling the extreme vertices
  /// instead acts as point loads and folds tetrahedra around them.
  double extent_tolerance = 0.002;
  /// solves allowed for meeting `extent_tolerance`
  int extent_iterations = 5;
  /// attempts after a folded result, each with 4x the smoothness and 2x the
  /// progressive steps of the one before, and a lower contrast: the last
  /// attempt uses the cube root of `contrast`
  int retries = 2;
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

/// What one resizing produced.
struct Resizing_result {
  std::vector<Vec3> points;   ///< new position of every model point
  Solve_result mesh;          ///< the deformed protective mesh
  Vec3 box_scale{{1, 1, 1}};  ///< scale of the protective box that gave the model its extent
  int solves = 0;             ///< solves made (extent correction and retries)
  int retries_used = 0;
  double contrast = 0;  ///< the contrast of the attempt that gave the result
  double interpolate_seconds = 0;
};

/// How a resizer keeps a symmetry relation.
enum class Symmetry_use {
  term,           ///< by the symmetry term's rows
  mirrored_mesh,  ///< by the mirrored protective mesh (its mirrors compose to the relation)
  left_out        ///< not at all: no pairs, weight 0, or it mixes the axes with fewer than 3 solves
};

/// Time spent building a resizer.
struct Preparation_timings {
  double tetmesh = 0, embed = 0, transfer = 0, factor = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief resizes one model to any number of targets: the protective mesh,
/// the embedding and the factorisation are built once by the constructor;
/// `resize()` only back-substitutes (unless it must retry after a fold).
///
/// The result of `resize(s)` does not depend on earlier calls: a re-solve
/// equals a fresh solve.
class Model_resizer {
 public:
  /// `points` and `triangles` describe the model (any soup); `importance`
  /// holds a value in [0,1] per point.
  Model_resizer(const std::vector<Vec3>& points,
                const std::vector<std::array<std::size_t, 3>>& triangles,
                const std::vector<double>& importance, Resizing_options options = {});
  ~Model_resizer();

  /// the model scaled by `scale` per axis, content-aware; throws
  /// `Resizing_failure` if every attempt folds a tetrahedron
  Resizing_result resize(const Vec3& scale) const;

  const Protective_mesh& protective_mesh() const;
  const Embedding& embedding() const;
  /// importance of the protective mesh's vertices
  const std::vector<double>& mesh_importance() const;
  const Preparation_timings& timings() const;
  /// the model's bounding box (the target box is its scaled copy)
  const Axis_box& model_box() const;
  /// the relations the solver keeps, as given or snapped to a mid-plane the
  /// protective mesh is mirrored about
  const std::vector<Symmetry_relation>& symmetries() const;
  /// how each of `symmetries()` is kept
  const std::vector<Symmetry_use>& symmetry_uses() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// checks a target scale: three finite factors in (0, 1000]; throws `Input_error`
void validate_scale(const Vec3& scale);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
