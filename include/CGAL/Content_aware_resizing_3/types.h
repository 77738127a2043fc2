// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Plain data shared by every stage. The stages exchange these arrays, not
// CGAL or Eigen types, so each can be used (and tested) on its own.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_TYPES_H
#define CGAL_CONTENT_AWARE_RESIZING_3_TYPES_H

#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// A point or vector: its x, y and z coordinates.
using Vec3 = std::array<double, 3>;

/// \ingroup PkgContentAwareResizing3Ref
/// Told how far a long stage is: its name and the fraction done, in [0, 1],
/// from the thread that called the stage, up to about fifty times per stage.
/// Empty: nothing is told.
using Progress = std::function<void(const std::string& stage, double fraction)>;

/// \ingroup PkgContentAwareResizing3Ref
/// An axis-aligned box.
struct Axis_box {
  Vec3 min{{0, 0, 0}};  ///< the corner of smallest coordinates (default: the origin)
  Vec3 max{{0, 0, 0}};  ///< the corner of largest coordinates (default: the origin)

  /// the length of the box along `axis` (0, 1 or 2 for x, y, z): `max[axis] - min[axis]`
  double extent(int axis) const { return max[axis] - min[axis]; }
  /// the coordinate of the box's centre along `axis` (0, 1 or 2 for x, y, z)
  double center(int axis) const { return 0.5 * (max[axis] + min[axis]); }
  /// the length of the box's diagonal
  double diagonal() const;
  /// the box enlarged on every side by `fraction` of its diagonal
  Axis_box enlarged(double fraction) const;
  /// the box scaled by `scale[a]` along each axis about its centre
  Axis_box scaled(const Vec3& scale) const;
  /// whether `p` lies in the box, faces included (false for NaN coordinates)
  bool contains(const Vec3& p) const {
    for (int a = 0; a < 3; ++a)
      if (!(p[a] >= min[a] && p[a] <= max[a])) return false;
    return true;
  }
};

/// \ingroup PkgContentAwareResizing3Ref
/// the bounding box of `points`; throws `std::invalid_argument` if empty
Axis_box bounding_box(const std::vector<Vec3>& points);

/// \ingroup PkgContentAwareResizing3Ref
/// A model as read from a file: points and polygons (vertex indices), with no
/// assumption of manifoldness, orientation or connectivity. Resizing moves
/// `points` and never touches `polygons`.
struct Polygon_soup {
  std::vector<Vec3> points;  ///< the vertex positions
  /// per polygon, the indices into `points` of its vertices, in order around it
  std::vector<std::vector<std::size_t>> polygons;
};

/// \ingroup PkgContentAwareResizing3Ref
/// connected component of every vertex (components joined through shared
/// polygon vertices), numbered by decreasing vertex count (0 = largest; ties
/// by smallest vertex index); a vertex of no polygon is a component of its
/// own. `number_of_components`, if not null, receives the number of components.
/// @pre every index in `soup.polygons` is `< soup.points.size()` (not checked)
std::vector<std::size_t> connected_components(const Polygon_soup& soup,
                                              std::size_t* number_of_components = nullptr);

/// \ingroup PkgContentAwareResizing3Ref
/// the polygons split into triangles (fans), with the polygon each came from
struct Triangulated_faces {
  /// the triangles, vertex indices of the soup: polygon `p` gives
  /// `(p[0], p[k], p[k + 1])` for `k = 1 .. p.size() - 2`, in order
  std::vector<std::array<std::size_t, 3>> triangles;
  /// per triangle, the index in `Polygon_soup::polygons` of its polygon
  std::vector<std::size_t> polygon_of_triangle;
};

/// \ingroup PkgContentAwareResizing3Ref
/// the polygons of `soup` fanned into triangles from their first vertex, in
/// polygon order; polygons of fewer than 3 vertices give none
Triangulated_faces triangulate_polygons(const Polygon_soup& soup);

/// \ingroup PkgContentAwareResizing3Ref
/// Thrown for input that cannot be processed (bad file, bad value); `what()`
/// is one line naming the problem. Tools map it to exit code 2.
struct Input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// \ingroup PkgContentAwareResizing3Ref
/// Thrown when no acceptable result could be computed (for example every
/// retry still folded a tetrahedron). Tools map it to exit code 1.
struct Resizing_failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
