// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/types.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace CGAL {
namespace Content_aware_resizing_3 {

double Axis_box::diagonal() const {
  double s = 0;
  for (int a = 0; a < 3; ++a) s += extent(a) * extent(a);
  return std::sqrt(s);
}

Axis_box Axis_box::enlarged(double fraction) const {
  const double d = fraction * diagonal();
  Axis_box b = *this;
  for (int a = 0; a < 3; ++a) {
    b.min[a] -= d;
    b.max[a] += d;
  }
  return b;
}

Axis_box Axis_box::scaled(const Vec3& scale) const {
  Axis_box b;
  for (int a = 0; a < 3; ++a) {
    const double half = 0.5 * extent(a) * scale[a];
    b.min[a] = center(a) - half;
    b.max[a] = center(a) + half;
  }
  return b;
}

Axis_box bounding_box(const std::vector<Vec3>& points) {
  if (points.empty()) throw std::invalid_argument("bounding_box: no points");
  Axis_box b{points[0], points[0]};
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) {
      b.min[a] = std::min(b.min[a], p[a]);
      b.max[a] = std::max(b.max[a], p[a]);
    }
  return b;
}

namespace {
std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace

std::vector<std::size_t> connected_components(const Polygon_soup& soup,
                                              std::size_t* number_of_components) {
  const std::size_t n = soup.points.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (const auto& polygon : soup.polygons)
    for (std::size_t k = 1; k < polygon.size(); ++k) {
      const std::size_t a = find_root(parent, polygon[0]), b = find_root(parent, polygon[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[find_root(parent, i)];
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < n; ++i)
    if (parent[i] == i) roots.push_back(i);
  // decreasing size; ties by first vertex, so the numbering is deterministic
  std::stable_sort(roots.begin(), roots.end(),
                   [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
  std::vector<std::size_t> rank(n, 0);
  for (std::size_t r = 0; r < roots.size(); ++r) rank[roots[r]] = r;
  std::vector<std::size_t> component(n);
  for (std::size_t i = 0; i < n; ++i) component[i] = rank[find_root(parent, i)];
  if (number_of_components) *number_of_components = roots.size();
  return component;
}

Triangulated_faces triangulate_polygons(const Polygon_soup& soup) {
  Triangulated_faces out;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
      out.triangles.push_back({p[0], p[k], p[k + 1]});
      out.polygon_of_triangle.push_back(f);
    }
  }
  return out;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
