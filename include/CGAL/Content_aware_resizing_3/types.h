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

using Vec3 = std::array<double, 3>;

/// \ingroup PkgContentAwareResizing3Ref
/// Told how far a long stage is: its name and the fraction done, in [0, 1],
/// from the thread that called the stage, a few dozen times per stage.
/// Empty: nothing is told.
using Progress = std::function<void(const std::string& stage, double fraction)>;

/// \ingroup PkgContentAwareResizing3Ref
/// An axis-aligned box.
struct Axis_box {
  Vec3 min{{0, 0, 0}};
  Vec3 max{{0, 0, 0}};

  double extent(int axis) const { return max[axis] - min[axis]; }
  double center(int axis) const { return 0.5 * (max[axis] + min[axis]); }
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

/// the bounding box of `points`; throws `std::invalid_argument` if empty
Axis_box bounding_box(const std::vector<Vec3>& points);

/// \ingroup PkgContentAwareResizing3Ref
/// A model as read from a file: points and polygons (vertex indices), with no
/// assumption of manifoldness, orientation or connectivity. Resizing moves
/// `points` and never touches `polygons`.
struct Polygon_soup {
  std::vector<Vec3> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// connected component of every vertex (components joined through shared
/// polygon vertices), numbered by decreasing vertex count (0 = largest)
std::vector<std::size_t> connected_components(const Polygon_soup& soup,
                                              std::size_t* number_of_components = nullptr);

/// the polygons split into triangles (fans), with the polygon each came from
struct Triangulated_faces {
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> polygon_of_triangle;
};
Triangulated_faces triangulate_polygons(const Polygon_soup& soup);

/// Thrown for input that cannot be processed (bad file, bad value); `what()`
/// is one line naming the problem. Tools map it to exit code 2.
struct Input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown when no acceptable result could be computed (for example every
/// retry still folded a tetrahedron). Tools map it to exit code 1.
struct Resizing_failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
