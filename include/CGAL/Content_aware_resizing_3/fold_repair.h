// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Local untangling of a deformed protective mesh: the few tetrahedra a
// linear solve turns over are put right by moving their own vertices (and,
// if need be, a ring or two around them), instead of solving the whole mesh
// again at a lower contrast.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_FOLD_REPAIR_H
#define CGAL_CONTENT_AWARE_RESIZING_3_FOLD_REPAIR_H

#include <CGAL/Content_aware_resizing_3/protective_mesh.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// A part kept in shape at a scale of its own, such as a region target
/// scaled on request: its det J is its scale cubed.
struct Fold_repair_part {
  std::vector<std::size_t> tets;  ///< its tetrahedra, indices into `Protective_mesh::tets`
  double scale = 1;               ///< its uniform scale (> 0)
};

/// \ingroup PkgContentAwareResizing3Ref
/// Options of `repair_folds()`.
struct Fold_repair_options {
  /// the det J the repair lifts every tetrahedron around a moved vertex
  /// towards, its floor, as a fraction (> 0) of s^3: the det J of a part
  /// scaled uniformly by s, as a part kept in shape is. s is the smallest
  /// of the box's scales, or for a tetrahedron of `parts` the smallest of
  /// its parts' scales if that is smaller. The box's extent along an axis
  /// is measured on the vertices of its two faces normal to it (on all
  /// vertices if the mesh marks no vertex on one of them). A repaired
  /// tetrahedron ends with det J > 0, not necessarily this much
  double det_floor = 0.1;
  /// parts kept in shape at their own scale (none: every part at the box's)
  std::vector<Fold_repair_part> parts;
  /// times the moved set may grow when the inverted tetrahedra's own
  /// vertices are not enough, each time by the neighbours of the vertices
  /// of its tetrahedra still below their floors (up to two rings)
  int max_rings = 3;
  /// the repair gives up (and changes nothing) rather than move more
  /// vertices than this: a fold that large is the energy's, not a few
  /// tetrahedra's, and wants a solve at a lower contrast
  std::size_t max_vertices = 2000;
};

/// \ingroup PkgContentAwareResizing3Ref
/// What `repair_folds()` did.
struct Fold_repair_result {
  std::size_t inverted_before = 0;  ///< tetrahedra with det J <= 0 (or not a number) on entry
  std::size_t moved_vertices = 0;   ///< vertices moved (0 if none was inverted or it gave up)
  bool repaired = false;            ///< whether no tetrahedron is inverted on return
  /// the smallest det J on return (of the positions as given if it gave
  /// up): NaN if a det J is not a number, infinity for a mesh without
  /// tetrahedra
  double min_det_J = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief moves the vertices of the inverted tetrahedra of `positions` (a
/// deformation of `mesh`) until none is inverted, the other vertices
/// untouched.
///
/// Each vertex in turn goes to the least-squares point that lifts its
/// tetrahedra's det J, which is linear in the vertex, to their floors (a
/// convex piecewise-quadratic problem in three unknowns, solved by its
/// active set), held near where it was; the move is kept only if it raises
/// the smallest det J over its floor among its tetrahedra. A vertex on a
/// box face keeps its coordinate normal to that face, so the box is met as
/// before. When sweeps over the set no longer help, the set grows by the
/// neighbours of the vertices of its tetrahedra still below their floors,
/// up to `options.max_rings` times.
///
/// If the repair cannot make every tetrahedron positive within the limits
/// of `options`, or a position is not finite, or the box has no extent
/// along an axis (in `mesh` or in `positions`), or a floor is not a
/// positive number (a part's scale so small that its cube underflows),
/// `positions` is left as it was and `repaired` is false.
/// @pre `positions.size() == mesh.points.size()`, `mesh.box_faces.size() ==
/// mesh.points.size()`, `options.det_floor` and every part's scale
/// positive, and every part's tetrahedra in `mesh` (else
/// `std::invalid_argument`)
Fold_repair_result repair_folds(const Protective_mesh& mesh, std::vector<Vec3>& positions,
                                const Fold_repair_options& options = {});

/// \ingroup PkgContentAwareResizing3Ref
/// `repair_folds()` of many deformations of one mesh: what depends on the
/// mesh alone (the tetrahedra around each vertex, their rest volumes) is
/// gathered once. `mesh` must outlive the repairer and its copies, unchanged;
/// copies share that data, and `repair()` may be called from several
/// threads at once on distinct `positions`.
class Fold_repairer {
 public:
  /// gathers the tetrahedra around each vertex of `mesh`, their rest
  /// volumes and the vertices on each box face
  /// @pre `mesh.box_faces.size() == mesh.points.size()` (else `std::invalid_argument`)
  explicit Fold_repairer(const Protective_mesh& mesh);
  /// not from a temporary: the repairer would keep a dangling reference
  explicit Fold_repairer(const Protective_mesh&& mesh) = delete;
  /// `repair_folds(mesh, positions, options)`, with its preconditions
  Fold_repair_result repair(std::vector<Vec3>& positions,
                            const Fold_repair_options& options = {}) const;

 private:
  struct Mesh_data;
  std::shared_ptr<const Mesh_data> m_mesh;
};

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
