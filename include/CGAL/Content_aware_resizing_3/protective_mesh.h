// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The protective mesh: an adaptive tetrahedral mesh of the model's enlarged
// bounding box (CGAL Mesh_3), handed on as plain arrays.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_PROTECTIVE_MESH_H
#define CGAL_CONTENT_AWARE_RESIZING_3_PROTECTIVE_MESH_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Parameters of the protective mesh. Lengths are fractions of the model's
/// bounding-box diagonal.
struct Protective_mesh_options {
  /// space added around the model's bounding box on every side; the margin
  /// is where the stretch goes when the model itself cannot absorb it
  double margin = 0.1;
  /// number of tetrahedra aimed at (met within about 25%)
  std::size_t target_tets = 30000;
  /// element size far from the model divided by the size at important
  /// regions (>= 1; 1 gives a uniform mesh)
  double refinement = 4.0;
  /// growth of the element size with the distance to the model, as size per
  /// unit distance (the grading of the sizing field)
  double grading = 0.5;
  /// axes `a` whose mid-plane `x_a = box centre` the mesh is made
  /// mirror-symmetric about (the model's reflection planes): one part of the
  /// box is meshed and reflected, so the images of a mesh vertex are mesh
  /// vertices and a symmetric model and importance give a symmetric solve
  std::array<bool, 3> mirror_axes{{false, false, false}};
};

/// \ingroup PkgContentAwareResizing3Ref
/// A tetrahedral mesh of an axis-aligned box. Vertices on a box face have that
/// face's coordinate exactly.
struct Protective_mesh {
  Axis_box box;              ///< the box the tetrahedra fill
  std::vector<Vec3> points;  ///< the vertex positions
  /// vertex indices of each tetrahedron, positively oriented
  std::vector<std::array<std::size_t, 4>> tets;
  /// per vertex: bit 2a set if on the min face of axis a, bit 2a+1 if on the max face
  std::vector<unsigned char> box_faces;
  /// smallest dihedral angle over all tetrahedra, in degrees
  double min_dihedral_deg = 0;
  /// for each axis the mesh is mirrored about (`mirror_axes`), the vertex at
  /// the reflection of every vertex; empty for the other axes
  std::array<std::vector<std::size_t>, 3> mirror_vertex;

  /// whether vertex `v` lies on the box face `x_axis = box.min[axis]` (`axis` 0, 1 or 2)
  bool on_min_face(std::size_t v, int axis) const { return box_faces[v] >> (2 * axis) & 1; }
  /// whether vertex `v` lies on the box face `x_axis = box.max[axis]` (`axis` 0, 1 or 2)
  bool on_max_face(std::size_t v, int axis) const { return box_faces[v] >> (2 * axis + 1) & 1; }
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief meshes `box` with CGAL Mesh_3 (polyhedral box domain with protected
/// edges and corners, perturbation and exudation), with elements finer near
/// `samples` and finest where `sample_importance` is 1.
///
/// `model_diagonal` is the length that `options` are relative to. `samples`
/// are points on the model (its vertices and points on its faces);
/// `sample_importance` holds a value in [0,1] for each.
/// Throws `Input_error` if `options.refinement < 1`,
/// `options.target_tets < 100` or `options.grading` is negative or not
/// finite, and `Resizing_failure` if the mesh does not fill the box.
Protective_mesh make_protective_mesh(const Axis_box& box, double model_diagonal,
                                     const std::vector<Vec3>& samples,
                                     const std::vector<double>& sample_importance,
                                     const Protective_mesh_options& options);

/// \ingroup PkgContentAwareResizing3Ref
/// signed volume of tetrahedron (a, b, c, d): positive if d sees (a, b, c) counter-clockwise
double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// \ingroup PkgContentAwareResizing3Ref
/// signed volume of tetrahedron `tet`, its vertices at `points`
inline double signed_volume(const std::vector<Vec3>& points,
                            const std::array<std::size_t, 4>& tet) {
  return signed_volume(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]]);
}

/// \ingroup PkgContentAwareResizing3Ref
/// smallest dihedral angle of a tetrahedron, in degrees
double min_dihedral_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// \ingroup PkgContentAwareResizing3Ref
/// smallest dihedral angle over the tetrahedra of `mesh`, in degrees (180 if none)
double min_dihedral_angle_deg(const Protective_mesh& mesh);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
