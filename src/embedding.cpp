// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/embedding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace CGAL {
namespace Content_aware_resizing_3 {

std::vector<std::array<std::int64_t, 4>> tet_neighbors(
    const std::vector<std::array<std::size_t, 4>>& tets) {
  struct Face {
    std::array<std::size_t, 3> key;
    std::size_t tet_and_side;
  };
  std::vector<Face> faces;
  faces.reserve(4 * tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      std::array<std::size_t, 3> key{tets[t][(i + 1) % 4], tets[t][(i + 2) % 4],
                                     tets[t][(i + 3) % 4]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, 4 * t + i});
    }
  std::sort(faces.begin(), faces.end(),
            [](const Face& a, const Face& b) { return a.key < b.key; });
  std::vector<std::array<std::int64_t, 4>> neighbor(tets.size(), {-1, -1, -1, -1});
  for (std::size_t k = 0; k + 1 < faces.size(); ++k)
    if (faces[k].key == faces[k + 1].key) {
      const std::size_t a = faces[k].tet_and_side, b = faces[k + 1].tet_and_side;
      neighbor[a / 4][a % 4] = std::int64_t(b / 4);
      neighbor[b / 4][b % 4] = std::int64_t(a / 4);
      ++k;
    }
  return neighbor;
}

namespace {

std::array<double, 4> barycentric(const Protective_mesh& mesh, std::size_t t, const Vec3& p) {
  const auto& v = mesh.tets[t];
  const auto& P = mesh.points;
  const double volume = signed_volume(P, v);
  return {signed_volume(p, P[v[1]], P[v[2]], P[v[3]]) / volume,
          signed_volume(P[v[0]], p, P[v[2]], P[v[3]]) / volume,
          signed_volume(P[v[0]], P[v[1]], p, P[v[3]]) / volume,
          signed_volume(P[v[0]], P[v[1]], P[v[2]], p) / volume};
}

// Weights of a point found inside (up to rounding): clamp and renormalise.
std::array<double, 4> cleaned(std::array<double, 4> w) {
  double sum = 0;
  for (double& x : w) sum += (x = std::max(x, 0.0));
  for (double& x : w) x /= sum;
  return w;
}

constexpr double inside_tolerance = 1e-12;

}  // namespace

Embedding embed_points(const Protective_mesh& mesh,
                       const std::vector<std::array<std::int64_t, 4>>& neighbors,
                       const std::vector<Vec3>& points) {
  // none to embed (a model with no open part, for the paper's transfer);
  // CGAL's make_property_map(vector) below takes the address of its first
  if (points.empty()) return {};
  using K = Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const Vec3& p : points) cgal_points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  using Map = Pointer_property_map<K::Point_3>::const_type;
  const Map point_of_index =
      make_property_map(static_cast<const std::vector<K::Point_3>&>(cgal_points));
  spatial_sort(order.begin(), order.end(), Spatial_sort_traits_adapter_3<K, Map>(point_of_index));

  Embedding e;
  e.tet.assign(points.size(), 0);
  e.weights.assign(points.size(), {0, 0, 0, 0});
  std::minstd_rand random(12345);  // breaks walk cycles; fixed seed keeps runs identical
  std::size_t current = 0;
  for (std::size_t i : order) {
    const Vec3& p = points[i];
    std::array<double, 4> w{};
    bool found = false;
    for (std::size_t steps = 0; steps < mesh.tets.size(); ++steps) {
      w = barycentric(mesh, current, p);
      std::array<int, 4> exits;
      int count = 0;
      for (int k = 0; k < 4; ++k)
        if (w[k] < -inside_tolerance && neighbors[current][k] >= 0) exits[count++] = k;
      if (count == 0) {
        // inside, or outside across boundary faces only: on the box up to rounding
        found = *std::min_element(w.begin(), w.end()) > -1e-9;
        break;
      }
      current = std::size_t(neighbors[current][exits[random() % count]]);
    }
    if (!found) {
      // the walk failed (it should not on a box mesh): scan for the best tet
      double best = -1e300;
      for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
        const auto c = barycentric(mesh, t, p);
        const double worst = *std::min_element(c.begin(), c.end());
        if (worst > best) best = worst, current = t, w = c;
      }
      if (best < -1e-6)
        throw std::invalid_argument("embed_points: a point lies outside the protective mesh");
    }
    e.tet[i] = current;
    e.weights[i] = cleaned(w);
  }
  return e;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> Embedding::matrix(const Protective_mesh& mesh) const {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * size());
  for (std::size_t i = 0; i < size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (weights[i][k] != 0)
        entries.emplace_back(int(i), int(mesh.tets[tet[i]][k]), weights[i][k]);
  Eigen::SparseMatrix<double, Eigen::RowMajor> B(int(size()), int(mesh.points.size()));
  B.setFromTriplets(entries.begin(), entries.end());
  return B;
}

std::vector<Vec3> Embedding::interpolate(const Protective_mesh& mesh,
                                         const std::vector<Vec3>& positions) const {
  std::vector<Vec3> out(size(), {0, 0, 0});
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        for (int k = 0; k < 4; ++k) {
                          const Vec3& q = positions[mesh.tets[tet[i]][k]];
                          for (int a = 0; a < 3; ++a) out[i][a] += weights[i][k] * q[a];
                        }
                    });
  return out;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
