// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Content_aware_resizing_3 {

Importance_samples sample_importance(const Polygon_soup& soup,
                                     const std::vector<double>& vertex_importance,
                                     double spacing) {
  Importance_samples s{soup.points, vertex_importance};
  const auto faces = triangulate_polygons(soup);
  for (const auto& t : faces.triangles) {
    const Vec3 &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]];
    double longest = 0;
    for (const auto& [p, q] : {std::pair{&a, &b}, {&b, &c}, {&c, &a}})
      longest = std::max(longest, std::hypot((*p)[0] - (*q)[0], (*p)[1] - (*q)[1],
                                             (*p)[2] - (*q)[2]));
    if (!(longest > spacing)) continue;
    const int m = int(std::min(std::ceil(longest / spacing), 200.0));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const int k = m - i - j;
        if (i == m || j == m || k == m) continue;  // the corners are vertices already
        const double u = double(i) / m, v = double(j) / m, w = double(k) / m;
        s.points.push_back({u * a[0] + v * b[0] + w * c[0], u * a[1] + v * b[1] + w * c[1],
                            u * a[2] + v * b[2] + w * c[2]});
        s.importance.push_back(u * vertex_importance[t[0]] + v * vertex_importance[t[1]] +
                               w * vertex_importance[t[2]]);
      }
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

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
