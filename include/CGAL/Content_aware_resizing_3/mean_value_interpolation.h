// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fast inside/outside tests and mean value interpolation for many points with
// respect to a closed triangle surface: the importance of the model moved
// onto the vertices of the protective mesh that lie inside the model. A
// Barnes-Hut hierarchy over the triangles replaces far groups of triangles
// by one term, so that a query costs about O(log #triangles) instead of the
// O(#triangles) of `mean_value_coordinates_3()`.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_MEAN_VALUE_INTERPOLATION_H
#define CGAL_CONTENT_AWARE_RESIZING_3_MEAN_VALUE_INTERPOLATION_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Which triangles of a soup form closed surfaces, as found by
/// `closed_components()`.
struct Closed_components {
  /// component of every triangle; triangles are connected through shared
  /// vertices (so also through shared edges), components numbered in the
  /// order of their first triangle
  std::vector<std::size_t> component_of_triangle;
  /// one flag per component: every undirected edge of its triangles is used
  /// by exactly two of them, in opposite directions
  std::vector<bool> component_is_closed;
  /// one flag per component: closed, with a negative enclosed volume (the
  /// triangles face inward); false for open components
  std::vector<bool> component_is_inward;
  /// one flag per triangle: a triangle with three distinct vertex indices of
  /// a closed component
  std::vector<bool> triangle_is_closed;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief finds the triangles of `triangles` that belong to closed,
/// consistently oriented components, and the orientation of each.
///
/// A component is closed if every undirected edge of its triangles is used
/// by exactly two of them in opposite directions: it is watertight,
/// edge-manifold and consistently oriented, so that its winding number and
/// mean value weights are well defined. Consequences:
/// - a component with a hole, a boundary, an edge shared by three or more
///   triangles (a fin on a box, two boxes sharing an edge) or two triangles
///   of the same orientation on an edge is open as a whole: none of its
///   triangles is flagged, because no part of it bounds a solid reliably;
/// - closed surfaces that touch only at vertices form one closed component;
/// - a closed component facing inward (negative enclosed volume) is closed
///   and flagged `component_is_inward`; `outward_closed_triangles()` reverses
///   it; volume zero (for example a sheet and its reverse) counts as outward;
/// - triangles with a repeated vertex index have no area and no edges that
///   count: they are ignored for the test and never flagged, and their
///   component is that of their vertices.
///
/// @pre every index in `triangles` is `< points.size()`.
Closed_components closed_components(const std::vector<Vec3>& points,
                                    const std::vector<std::array<std::size_t, 3>>& triangles);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief returns the flagged triangles of `closed_components(points,
/// triangles)`, in input order, those of inward components reversed: a valid
/// input for `Mean_value_interpolator`.
///
/// Every component is oriented as a solid of its own, so a shell modelled as
/// two nested surfaces (the inner one facing into the cavity) becomes two
/// overlapping solids: its cavity has winding number 2, not 0.
std::vector<std::array<std::size_t, 3>> outward_closed_triangles(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief evaluates generalised winding numbers and mean value interpolation
/// with respect to a closed triangle surface fast, for many query points.
///
/// The triangles are kept in a bounding-volume hierarchy (median splits of
/// the centroids, leaves of at most 16 triangles). Each node stores the
/// area-weighted centroid `c` of its triangles, the radius `r` of the ball
/// about `c` holding them, `N = sum a_t n_t` (area times outward unit
/// normal) and the first and second moments of `a_t n_t` about `c`. A query
/// at `x` descends the hierarchy; a node with `r < theta |c - x|` is
/// replaced by the Taylor expansion about `c`, to second order, of the
/// integral over its triangles of `n . g(p)` for the kernel `g(p) = (p - x)
/// / |p - x|^k` (Barill et al., "Fast winding numbers for soups and
/// clouds", SIGGRAPH 2018: the dipole term `N . g(c)`, then gradient and
/// Hessian terms), and the triangles of the leaves that are reached are
/// evaluated exactly:
/// - winding number (\cgalCite{cgal:jdsk-rispg-13}): `k = 3`, the solid
///   angle over `4 pi`; exact near triangles by Van Oosterom & Strackee's
///   formula;
/// - mean value interpolation (\cgalCite{cgal:jsw-mvcctm-05}): `sum_j w_j
///   f_j / sum_j w_j`. The weights of a triangle integrate `1 / |p - x|`
///   over its projection on the unit sphere about `x`, which is `k = 4`, so
///   a small far triangle adds `a n . (c - x) / |c - x|^4` to the
///   denominator and that times the mean of `f` over it to the numerator
///   (positive seen from inside, as Ju et al.'s weights); in the expansion
///   `f` is linear over each triangle. Exact near triangles by the robust
///   per-triangle weights of `mean_value_coordinates_3()`.
/// With `theta = 0` every triangle is exact and the results equal those of
/// `mean_value_coordinates_3()` up to rounding (measured: below `2e-14`).
///
/// The default `theta = 0.5` (Barill et al.'s `beta = 2`) is where lowering
/// theta starts to cost more than it gains. Measured on CGAL's bunny00.off
/// (75408 triangles, interpolated values of range 1), max error against the
/// exact evaluation at 600 points (uniform in the bounding box for the
/// winding numbers, inside for the interpolation of a smooth field and of a
/// 0/1 step), and the time to build, evaluate 10^4 winding numbers and
/// interpolate at 10^4 points (one thread):
///
/// theta | winding | smooth  | step    | time
/// ----- | ------- | ------- | ------- | ------
/// 0.3   | 5.1e-4  | 1.1e-4  | 3.1e-4  | 272 ms
/// 0.4   | 1.9e-3  | 4.9e-4  | 1.2e-3  | 193 ms
/// 0.5   | 5.0e-3  | 1.3e-3  | 3.0e-3  | 123 ms
/// 0.6   | 9.7e-3  | 3.6e-3  | 6.7e-3  |  93 ms
/// 0.7   | 2.0e-2  | 7.7e-3  | 2.0e-2  |  82 ms
///
/// The mean interpolation errors are 6 to 14 times smaller, and the errors
/// on CGAL's elephant.off (5558 triangles) alike. With the dipole term alone
/// (a first-order Barnes-Hut method) the errors at theta 0.5 are 10 to 15
/// times larger; its accuracy would need theta below 0.1.
///
/// On or extremely near the surface no NaN or infinity is returned: within
/// about `1e-12` times a triangle's size of it, the interpolation returns
/// the linear interpolation over that triangle, and at a vertex the vertex's
/// value, as `mean_value_coordinates_3()` does. The winding number exactly
/// on the surface is finite but says nothing (0 or 1 on a face, the fraction
/// of a small ball lying inside at a vertex); just off it, it is right.
///
/// Construction costs O(n log n) for n triangles and keeps a copy of the
/// vertices and triangles: nothing refers to the input afterwards. Queries
/// are const and thread-safe, and the batch functions run in parallel with
/// TBB, with results that do not depend on the number of threads.
///
/// Outside the surface the mean value denominator `sum_j w_j` is negative
/// and can vanish near non-convex parts or between components; interpolate
/// there only if you accept that (the package gives outside points a
/// constant instead, found with `winding_numbers()`).
class Mean_value_interpolator {
 public:
  /// the vertex indices of a triangle, into the constructor's `vertices`
  using Triangle = std::array<std::size_t, 3>;

  /// far-field criterion `node radius < theta * distance` used by default
  static constexpr double default_theta = 0.5;

  /// @brief builds the hierarchy over (`vertices`, `triangles`).
  ///
  /// The orientation is found from the sign of the enclosed volume, so an
  /// inward-oriented surface gives the same results as the outward one
  /// (winding number about 1 inside).
  ///
  /// @pre every index in `triangles` is `< vertices.size()`; the triangles
  ///      form a closed surface, consistently oriented (all components facing
  ///      the same way, as `outward_closed_triangles()` returns); `triangles`
  ///      is not empty; `0 <= theta < 1`.
  Mean_value_interpolator(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles,
                          double theta = default_theta);

  /// the far-field criterion given to the constructor
  double theta() const { return m_theta; }

  /// @brief returns the generalised winding number of `x`: about 1 inside the
  /// surface, 0 outside, k where k components overlap.
  double winding_number(const Vec3& x) const;

  /// @brief returns the winding numbers of `points`, computed in parallel.
  std::vector<double> winding_numbers(const std::vector<Vec3>& points) const;

  /// @brief returns the mean value interpolation of the per-vertex values
  /// `values[k]` at every point of `points`, computed in parallel:
  /// `result[k][i]` is array `k` at `points[i]`.
  ///
  /// Each call first sums every array over the hierarchy, O(n) per array
  /// (about 10 ms for one array on the bunny): pass all the arrays and all
  /// the points of a batch together rather than one point at a time.
  ///
  /// @pre `values[k].size() == vertices.size()` for the vertices given to
  ///      the constructor.
  std::vector<std::vector<double>> interpolate(
      const std::vector<Vec3>& points, const std::vector<std::vector<double>>& values) const;

  /// @brief returns the mean value interpolation of the per-vertex values
  /// `values` at every point of `points`: `interpolate(points, {values})[0]`.
  std::vector<double> interpolate(const std::vector<Vec3>& points,
                                  const std::vector<double>& values) const;

 private:
  // sums over triangles of area times outward unit normal (times a value)
  // and their first and second moments about the node's centre
  struct Moments {
    double normal[3] = {0, 0, 0};
    double moment[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // [normal axis][offset axis]
    double second[3][6] = {};  // [normal axis][symmetric pair of offset axes]
  };
  struct Node {
    Vec3 centre;               // area-weighted centroid of the triangles
    double radius2;            // squared radius of the ball about `centre` holding them
    double area;               // sum of the triangle areas
    Moments moments;           // of the unweighted normals
    std::uint32_t begin, end;  // the triangles, in `m_triangles` order
    std::uint32_t right;       // index of the right child, 0 for a leaf; left = this + 1
  };
  struct Triangle_terms {
    double area;
    Vec3 area_normal;  // outward
    Vec3 centroid;
    Vec3 corners[3];       // relative to the centroid
    double covariance[6];  // 1/12 sum of corners corners^T, symmetric pairs
  };

  Triangle_terms triangle_terms(std::uint32_t t) const;
  // calls `near(t)` for the triangles evaluated exactly (stopping if it
  // returns false) and `far(node, index, centre - x, |centre - x|^2)` for
  // the nodes replaced by their expansion
  template <class Near, class Far>
  void traverse(const Vec3& x, Near& near, Far& far) const;
  // calls `f(index)` for every node of the subtree at `index`, children
  // before their parent, large subtrees in parallel
  template <class F>
  void bottom_up(const F& f, std::uint32_t index = 0) const;

  std::vector<Node> m_nodes;
  std::vector<Vec3> m_vertices;       // a copy of the input's
  std::vector<Triangle> m_triangles;  // in hierarchy order
  double m_orientation = 1;           // -1 if the input faces inward
  double m_theta;
  Axis_box m_box;  // of the triangles' vertices
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief returns the mean value interpolation of the per-vertex `values` at
/// every point of `points`, with respect to the closed surface (`vertices`,
/// `triangles`): a `Mean_value_interpolator` built and used once.
///
/// @pre as for `Mean_value_interpolator` and its `interpolate()`.
std::vector<double> mean_value_interpolation(
    const std::vector<Vec3>& vertices, const std::vector<std::array<std::size_t, 3>>& triangles,
    const std::vector<Vec3>& points, const std::vector<double>& values,
    double theta = Mean_value_interpolator::default_theta);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
