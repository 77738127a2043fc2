// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Synthetic scenes whose important parts and symmetries are known by
// construction, so that tests and benchmarks can check a resizing against
// what a person would have protected, and analytic shapes to build them from.
//
// Conventions: z is up; in named parts "front" is +x and "left" is +y.
// Every part is a closed, outward-oriented, 2-manifold triangle mesh of genus
// 0, and parts share no vertices. Parts that touch in the real object either
// overlap a little or keep a small gap, never meeting in a shared plane:
// coplanar overlapping faces would make inside/outside tests ill-posed.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_SCENE_GENERATOR_H
#define CGAL_CONTENT_AWARE_RESIZING_3_SCENE_GENERATOR_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// A model made of named parts, each flagged important or not.
struct Scene {
  /// triangles only; every part closed, outward-oriented and 2-manifold
  Polygon_soup soup;
  /// part index of every vertex of `soup`
  std::vector<std::size_t> part_of_vertex;
  /// one name per part, for example "bar" or "left_sphere"
  std::vector<std::string> part_names;
  /// what a person would protect when resizing, one flag per part
  std::vector<bool> part_is_important;

  /// sorted ids of the vertices of the important parts
  std::vector<std::size_t> important_vertices() const;
  /// sorted ids of the vertices of the part called `name`; throws
  /// `std::invalid_argument` if there is none
  std::vector<std::size_t> part_vertices(const std::string& name) const;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief appends the points and polygons of `part` to `into`, shifting the
/// indices of `part` so that it shares no vertex with what `into` held.
void append(Polygon_soup& into, const Polygon_soup& part);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief builds a sphere by subdividing an icosahedron `subdivisions` times
/// (10 * 4^s + 2 vertices, 20 * 4^s triangles) and projecting every vertex
/// onto the sphere. The vertex set is symmetric under the reflections
/// through the three axis-aligned planes through `centre`.
/// Throws `std::invalid_argument` unless `radius > 0` and `subdivisions >= 0`.
Polygon_soup make_icosphere(const Vec3& centre, double radius, int subdivisions);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief builds the surface of `box`. With `cell_size == 0` it has 8
/// vertices and 12 triangles; otherwise each axis is cut into
/// `ceil(extent / cell_size)` equal segments and every face is a grid of
/// split quads, so that a deformation can bend the box.
/// Throws `std::invalid_argument` if the box is empty or `cell_size < 0`.
Polygon_soup make_box(const Axis_box& box, double cell_size = 0);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief builds a closed cylinder of axis `axis` (0, 1 or 2 for x, y, z)
/// through `centre`, spanning `centre[axis] +- half_length`: a regular
/// polygon of `segments` sides, repeated at `length_segments + 1` equally
/// spaced levels, and two caps fanned from a vertex on the axis.
/// Vertex `k` of a ring lies at angle `2 pi k / segments` from the next
/// axis `(axis + 1) % 3` towards `(axis + 2) % 3`, so an even `segments`
/// makes the cylinder symmetric under the reflections through its axis.
/// Throws `std::invalid_argument` for a bad axis, non-positive sizes,
/// `segments < 3` or `length_segments < 1`.
Polygon_soup make_cylinder(const Vec3& centre, int axis, double radius, double half_length,
                           int segments, int length_segments = 1);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief revolves `profile`, a list of (radius, height) pairs from bottom
/// to top, around the vertical line through `base_centre`, heights measured
/// from `base_centre[2]`, with `segments` vertices per ring. Both ends are
/// closed by a fan from a vertex on the axis. Orientation is outward when
/// the profile climbs on the outside of the solid.
/// Throws `std::invalid_argument` for fewer than 2 profile points, a radius
/// that is not positive, two consecutive equal points or `segments < 3`.
Polygon_soup make_surface_of_revolution(const Vec3& base_centre,
                                        const std::vector<std::array<double, 2>>& profile,
                                        int segments);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief a barbell floating above a mat.
///
/// Parts, in order: "bar", a cylinder along x of radius 0.08 from x = -1 to
/// x = 1 at y = 0, z = 0.45 (32 segments, 40 along its length);
/// "left_sphere" and "right_sphere", icospheres (subdivision 3) of radius
/// 0.35 centred at (-1, 0, 0.45) and (1, 0, 0.45), pierced by the bar; "mat",
/// the box [-1.6, 1.6] x [-0.6, 0.6] x [-0.05, 0] gridded at 0.1. The mat is
/// wider than the spheres so that it gives the model's y extent: a y-stretch
/// of the model need not stretch the spheres.
///
/// Important: the two spheres.
/// Symmetries of the whole model: the reflections x = 0 and y = 0. The
/// translation by (2, 0, 0) maps the left sphere onto the right one.
Scene make_barbell();

/// \ingroup PkgContentAwareResizing3Ref
/// @brief a table with a vase standing on it; 6 parts, each its own component.
///
/// Parts, in order: "table_top", the box [-1, 1] x [-0.6, 0.6] x [0.7, 0.76]
/// gridded at 0.1; "leg_front_left", "leg_front_right", "leg_rear_left",
/// "leg_rear_right", boxes 0.06 x 0.06 centred at x = +-0.9, y = +-0.5 (corners
/// inset 0.1) from z = 0 to z = 0.73, half way into the top; "vase", a surface
/// of revolution of height 0.5 (belly of radius 0.18 at a third of its
/// height, neck of radius about 0.06, flared lip of radius 0.11, foot of
/// radius 0.08; 64 segments, 49 profile points) whose foot is at
/// (0.3, 0, 0.765), 0.005 above the top.
///
/// Important: the vase.
/// Symmetries of the whole model: the reflection y = 0. The table alone is
/// also symmetric under x = 0, and the vase under rotations about its axis.
Scene make_table_with_vase();

/// \ingroup PkgContentAwareResizing3Ref
/// @brief a car: a body, a cabin and four wheels.
///
/// Parts, in order: "body", the box [-1, 1] x [-0.45, 0.45] x [0.25, 0.75];
/// "cabin", the box [-0.5, 0.5] x [-0.38, 0.38] x [0.7, 1.05], sunk 0.05 into
/// the body (both gridded at 0.05); "wheel_front_left", "wheel_front_right",
/// "wheel_rear_left", "wheel_rear_right", cylinders along y of radius 0.22
/// and half width 0.08 (48 segments, 4 along the width) centred at
/// x = +-0.65, y = +-0.535, z = 0.25, which leaves a gap of 0.005 between
/// each wheel and the body side.
///
/// Important: the four wheels.
/// Symmetries of the whole model: the reflections y = 0 (left and right
/// wheels) and x = 0 (front and rear wheels). The translation by (1.3, 0, 0)
/// maps each rear wheel onto the front wheel on the same side.
Scene make_car();

/// \ingroup PkgContentAwareResizing3Ref
/// @brief the scene called `name`, one of `scene_names()`.
/// Throws `std::invalid_argument`, listing the valid names, otherwise.
Scene make_scene(const std::string& name);

/// \ingroup PkgContentAwareResizing3Ref
/// the names `make_scene()` accepts: "barbell", "table_vase", "car"
std::vector<std::string> scene_names();

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
