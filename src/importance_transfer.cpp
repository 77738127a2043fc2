// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <CGAL/Content_aware_resizing_3/surface_geometry.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Content_aware_resizing_3 {

Importance_samples sample_importance(const Polygon_soup& soup,
                                     const std::vector<double>& vertex_importance, double spacing) {
  Importance_samples s{soup.points, vertex_importance};
  const auto faces = triangulate_polygons(soup);
  const Surface_geometry geometry = surface_geometry(soup.points, faces.triangles);
  for (std::size_t f = 0; f < faces.triangles.size(); ++f) {
    const auto& t = faces.triangles[f];
    const Vec3 &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]];
    double longest = 0;
    for (const auto& [p, q] : {std::pair{&a, &b}, {&b, &c}, {&c, &a}})
      longest =
          std::max(longest, std::hypot((*p)[0] - (*q)[0], (*p)[1] - (*q)[1], (*p)[2] - (*q)[2]));
    if (!(longest > spacing)) continue;  // its corners are samples already
    for_each_triangle_sample(a, b, c, geometry.face_areas[f], spacing, true,
                             [&](const Vec3& x, double, const std::array<double, 3>& w) {
                               s.points.push_back(x);
                               // a mean of values in [0,1], but rounded: one ulp above
                               // 1 was an importance the prepared-space check refused
                               s.importance.push_back(std::clamp(
                                   w[0] * vertex_importance[t[0]] + w[1] * vertex_importance[t[1]] +
                                       w[2] * vertex_importance[t[2]],
                                   0.0, 1.0));
                             });
  }
  return s;
}

std::vector<double> transfer_importance(const Protective_mesh& mesh, const Embedding& samples,
                                        const std::vector<double>& sample_importance) {
  std::vector<double> tet_importance(mesh.tets.size(), 0.0);
  for (std::size_t i = 0; i < samples.size(); ++i)
    tet_importance[samples.tet[i]] = std::max(tet_importance[samples.tet[i]], sample_importance[i]);
  std::vector<double> vertex_importance(mesh.points.size(), 0.0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (std::size_t v : mesh.tets[t])
      vertex_importance[v] = std::max(vertex_importance[v], tet_importance[t]);
  return vertex_importance;
}

namespace {

double mean_surface_importance(const std::vector<Vec3>& points,
                               const std::vector<std::array<std::size_t, 3>>& triangles,
                               const std::vector<double>& importance) {
  const Surface_geometry g = surface_geometry(points, triangles);
  double sum = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    sum += g.face_areas[t] * (importance[f[0]] + importance[f[1]] + importance[f[2]]) / 3;
  }
  // a mean of values in [0,1], but rounded
  return g.total_area > 0 ? std::clamp(sum / g.total_area, 0.0, 1.0) : 0;
}

// the triangles of every closed component, facing outward
std::vector<std::vector<std::array<std::size_t, 3>>> closed_parts(
    const std::vector<std::array<std::size_t, 3>>& triangles, const Closed_components& closed) {
  std::vector<std::vector<std::array<std::size_t, 3>>> parts(closed.component_is_closed.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!closed.triangle_is_closed[t]) continue;
    const std::size_t c = closed.component_of_triangle[t];
    auto f = triangles[t];
    if (closed.component_is_inward[c]) std::swap(f[1], f[2]);
    parts[c].push_back(f);
  }
  parts.erase(std::remove_if(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); }),
              parts.end());
  return parts;
}

}  // namespace

std::vector<double> transfer_importance_mean_value(
    const Protective_mesh& mesh, const std::vector<Vec3>& points,
    const std::vector<std::array<std::size_t, 3>>& triangles, const Closed_components& closed,
    const std::vector<double>& vertex_importance, double exterior_fraction,
    const Embedding& band_samples, const std::vector<double>& band_importance) {
  std::vector<double> result = transfer_importance(mesh, band_samples, band_importance);
  const double exterior =
      exterior_fraction * mean_surface_importance(points, triangles, vertex_importance);
  std::vector<bool> inside_any(mesh.points.size(), false);
  // each part on its own: the mean value weights of nested or hollow parts
  // taken together change sign between the surfaces
  for (const auto& part : closed_parts(triangles, closed)) {
    Axis_box box{points[part[0][0]], points[part[0][0]]};
    for (const auto& f : part)
      for (std::size_t v : f)
        for (int a = 0; a < 3; ++a) {
          box.min[a] = std::min(box.min[a], points[v][a]);
          box.max[a] = std::max(box.max[a], points[v][a]);
        }
    std::vector<Vec3> candidates;
    std::vector<std::size_t> candidate_vertex;
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      const Vec3& p = mesh.points[v];
      if (box.contains(p)) {
        candidates.push_back(p);
        candidate_vertex.push_back(v);
      }
    }
    if (candidates.empty()) continue;
    const Mean_value_interpolator interpolator(points, part);
    const std::vector<double> winding = interpolator.winding_numbers(candidates);
    std::vector<Vec3> inside;
    std::vector<std::size_t> inside_vertex;
    for (std::size_t k = 0; k < candidates.size(); ++k)
      if (winding[k] > 0.5) {
        inside.push_back(candidates[k]);
        inside_vertex.push_back(candidate_vertex[k]);
      }
    const std::vector<double> value = interpolator.interpolate(inside, vertex_importance);
    for (std::size_t k = 0; k < inside.size(); ++k) {
      double& r = result[inside_vertex[k]];
      r = std::max(r, std::clamp(value[k], 0.0, 1.0));
      inside_any[inside_vertex[k]] = true;
    }
  }
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (!inside_any[v]) result[v] = std::max(result[v], exterior);
  return result;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
