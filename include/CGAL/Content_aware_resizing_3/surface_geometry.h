// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// First-order differential quantities of a triangle soup, shared by the
// surface analyses (saliency, vulnerability, symmetry).

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_SURFACE_GEOMETRY_H
#define CGAL_CONTENT_AWARE_RESIZING_3_SURFACE_GEOMETRY_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// Normals and areas of a triangle soup. Only shared vertex indices connect
/// triangles, so the soup may be non-manifold, open or of many components.
struct Surface_geometry {
  std::vector<Vec3> face_normals;  ///< unit, from the triangle's orientation; 0 if degenerate
  /// area of every triangle
  std::vector<double> face_areas;
  std::vector<Vec3> vertex_normals;  ///< unit, area-weighted mean of the incident faces'; 0 if none
  std::vector<double> vertex_areas;  ///< a third of the incident faces' area (sums to the total)
  /// the sum of the triangles' areas
  double total_area = 0;
};

/// \ingroup PkgContentAwareResizing3Ref
/// the normals and areas of the triangle soup (`points`, `triangles`), one
/// entry per triangle and per point (a point of no triangle gets 0)
/// @pre every index in `triangles` is `< points.size()` (not checked)
Surface_geometry surface_geometry(const std::vector<Vec3>& points,
                                  const std::vector<std::array<std::size_t, 3>>& triangles);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief calls `f(p, weight, barycentric)` for samples `p` covering the
/// triangle (`a`, `b`, `c`) of area `area`, the weights summing to `area`;
/// `barycentric` are `p`'s coordinates with respect to `a`, `b`, `c`.
///
/// The triangle is cut into strips parallel to its longest edge, at most
/// `spacing` high, and each strip into cells at most `spacing` long; a
/// sample sits at each cell's centre with the cell's area. So every point
/// of the triangle is within about `spacing` of a sample, and a sliver
/// costs what its length needs (about `area / spacing^2 + length / spacing`
/// samples, at most 200 x 200 cells), not the square of it. The corners are taken in
/// lexicographic order of their positions: the samples do not depend on the
/// triangle's orientation or indices.
///
/// The cells' centres leave the tapering ends of the strips (the tips of a
/// sliver) uncovered; with `edge_samples`, points at most `spacing` apart
/// on the three edges (corners excluded, weight 0) are added, so that every
/// point of the triangle is within `spacing` of a sample or a corner.
template <typename F>
void for_each_triangle_sample(const Vec3& a, const Vec3& b, const Vec3& c, double area,
                              double spacing, bool edge_samples, F&& f) {
  std::array<int, 3> order{0, 1, 2};
  const Vec3* corner[3] = {&a, &b, &c};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return *corner[i] < *corner[j]; });
  auto length = [&](int i, int j) {
    const Vec3 &p = *corner[order[i]], &q = *corner[order[j]];
    return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  };
  // the longest edge (first in order on ties) is the base (A, B), C the apex
  int base = 0;  // edge (base, base + 1)
  for (int e = 1; e < 3; ++e)
    if (length(e, (e + 1) % 3) > length(base, (base + 1) % 3)) base = e;
  const int A = order[base], B = order[(base + 1) % 3], C = order[(base + 2) % 3];
  const double width = length(base, (base + 1) % 3);
  const double height = width > 0 ? 2 * area / width : 0;
  const long strips = long(std::clamp(std::ceil(height / spacing), 1.0, 200.0));
  const long cells_at_base = long(std::clamp(std::ceil(width / spacing), 1.0, 200.0));
  for (long j = 0; j < strips; ++j) {
    const double t = (j + 0.5) / double(strips);  // 0 on the base, 1 at the apex
    const long cells = std::max(1L, long(std::ceil(cells_at_base * (1 - t))));
    // the strip between t -+ 1/(2 strips) holds 2 (1 - t) / strips of the area
    const double cell_area = area * 2 * (1 - t) / double(strips) / double(cells);
    for (long i = 0; i < cells; ++i) {
      const double u = (i + 0.5) / double(cells);
      std::array<double, 3> barycentric;
      barycentric[A] = (1 - t) * (1 - u);
      barycentric[B] = (1 - t) * u;
      barycentric[C] = t;
      Vec3 x;
      for (int k = 0; k < 3; ++k)
        x[k] = barycentric[0] * a[k] + barycentric[1] * b[k] + barycentric[2] * c[k];
      f(x, cell_area, barycentric);
    }
  }
  if (!edge_samples) return;
  for (int e = 0; e < 3; ++e) {
    const int from = order[e], to = order[(e + 1) % 3];
    const long pieces = long(std::clamp(std::ceil(length(e, (e + 1) % 3) / spacing), 1.0, 40000.0));
    for (long i = 1; i < pieces; ++i) {
      std::array<double, 3> barycentric{0, 0, 0};
      barycentric[to] = double(i) / double(pieces);
      barycentric[from] = 1 - barycentric[to];
      Vec3 x;
      for (int k = 0; k < 3; ++k)
        x[k] = barycentric[0] * a[k] + barycentric[1] * b[k] + barycentric[2] * c[k];
      f(x, 0.0, barycentric);
    }
  }
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
