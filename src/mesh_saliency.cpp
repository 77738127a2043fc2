// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/internal/index_point_map.h>
#include <CGAL/Content_aware_resizing_3/internal/parallel_progress.h>
#include <CGAL/Content_aware_resizing_3/internal/point_grid.h>
#include <CGAL/Content_aware_resizing_3/internal/used_vertices.h>
#include <CGAL/Content_aware_resizing_3/mesh_saliency.h>
#include <CGAL/Content_aware_resizing_3/surface_geometry.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <boost/iterator/counting_iterator.hpp>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool is_zero(const Vec3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

Vec3 normalized(const Vec3& v) {
  const double n = std::sqrt(dot(v, v));
  if (!(n > 0)) return {0, 0, 0};
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Below this many same-facing neighbours the quadric is not worth fitting.
constexpr int min_fit_neighbors = 3;

// Vertices at exactly the same position (every corner of a soup whose
// triangles have their own vertices, the seams of a file that splits them)
// form one site, so that neighbourhoods count positions, not copies.
struct Sites {
  std::vector<Vec3> position;
  std::vector<std::size_t> start;   // site s: member[start[s]] to member[start[s + 1] - 1]
  std::vector<std::size_t> member;  // vertex indices
  std::size_t size() const { return position.size(); }
};

Sites make_sites(const std::vector<Vec3>& points, std::vector<std::size_t> vertices) {
  std::sort(vertices.begin(), vertices.end(), [&](std::size_t a, std::size_t b) {
    return points[a] != points[b] ? points[a] < points[b] : a < b;
  });
  Sites sites;
  for (std::size_t v : vertices) {
    if (sites.position.empty() || points[v] != sites.position.back()) {
      sites.position.push_back(points[v]);
      sites.start.push_back(sites.member.size());
    }
    sites.member.push_back(v);
  }
  sites.start.push_back(sites.member.size());
  return sites;
}

// the area-weighted mean of the normals of the copies at site `s` that face
// like `n` (n_q . n > 0.5); zero if there are none
Vec3 facing_normal(const Sites& sites, std::size_t s, const Surface_geometry& geometry,
                   const Vec3& n) {
  Vec3 sum{0, 0, 0};
  for (std::size_t k = sites.start[s]; k < sites.start[s + 1]; ++k) {
    const std::size_t q = sites.member[k];
    const Vec3& m = geometry.vertex_normals[q];
    if (dot(m, n) > 0.5)
      for (int a = 0; a < 3; ++a) sum[a] += geometry.vertex_areas[q] * m[a];
  }
  return normalized(sum);
}

// ---------------------------------------------------------------- k nearest

using Kernel = CGAL::Simple_cartesian<double>;
using Point_3 = Kernel::Point_3;

using Index_point_map = internal::Index_point_map<Point_3>;

using Base_traits = CGAL::Search_traits_3<Kernel>;
using Knn_traits = CGAL::Search_traits_adapter<std::size_t, Index_point_map, Base_traits>;
using Knn_distance =
    CGAL::Distance_adapter<std::size_t, Index_point_map, CGAL::Euclidean_distance<Base_traits>>;
using Knn_search = CGAL::Orthogonal_k_neighbor_search<Knn_traits, Knn_distance>;
using Knn_tree = Knn_search::Tree;

// a neighbour in the local frame: position and the slopes of its normal
struct Fit_sample {
  double x, y, z, slope_x, slope_y;
};

// The quadric z = 1/2 (a x^2 + 2 b x y + c y^2) + d x + e y fitted at a copy
// of a site, in the frame (t1, t2, n) centred there, with lengths in units
// of `h`, the mean neighbour distance (see mean_curvature()).
struct Local_quadric {
  Vec3 t1, t2, n;
  double h, a, b, c;
};

// fits the quadric at the copy `v` of site `s` to the positions and normal
// slopes of the `neighbor_sites` that have copies facing like `v`; false if
// they are too few or leave it undetermined. `samples` is scratch space.
bool fit_local_quadric(const Sites& sites, const Surface_geometry& geometry, std::size_t s,
                       std::size_t v, const std::vector<std::size_t>& neighbor_sites,
                       std::vector<Fit_sample>& samples, Local_quadric& quadric) {
  const Vec3 n = facing_normal(sites, s, geometry, geometry.vertex_normals[v]);
  // crossed with the axis n is farthest from, t1 is well defined
  const int k = std::abs(n[0]) < std::abs(n[1]) ? (std::abs(n[0]) < std::abs(n[2]) ? 0 : 2)
                                                : (std::abs(n[1]) < std::abs(n[2]) ? 1 : 2);
  Vec3 axis{0, 0, 0};
  axis[k] = 1;
  const Vec3 t1 = normalized(cross(n, axis)), t2 = cross(n, t1);

  samples.clear();
  double mean_distance = 0;
  for (std::size_t q : neighbor_sites) {
    if (q == s) continue;
    const Vec3 m = facing_normal(sites, q, geometry, n);
    if (is_zero(m)) continue;
    const Vec3 p = minus(sites.position[q], sites.position[s]);
    const double m3 = dot(m, n);
    samples.push_back({dot(p, t1), dot(p, t2), dot(p, n), -dot(m, t1) / m3, -dot(m, t2) / m3});
    mean_distance += std::sqrt(dot(p, p));
  }
  if (samples.size() < std::size_t(min_fit_neighbors)) return false;
  // in units of the mean distance the position and slope equations weigh alike
  const double h = mean_distance / double(samples.size());
  // normal equations of the unknowns (a, b, c, d, e), upper triangle
  double matrix[5][5] = {}, rhs[5] = {};
  auto add_row = [&](const double(&row)[5], double value) {
    for (int r = 0; r < 5; ++r) {
      rhs[r] += row[r] * value;
      for (int c = r; c < 5; ++c) matrix[r][c] += row[r] * row[c];
    }
  };
  for (const Fit_sample& sample : samples) {
    const double x = sample.x / h, y = sample.y / h;
    add_row({0.5 * x * x, x * y, 0.5 * y * y, x, y}, sample.z / h);
    add_row({x, y, 0, 1, 0}, sample.slope_x);
    add_row({0, x, y, 0, 1}, sample.slope_y);
  }
  // Cholesky, refusing pivots that show the neighbours leave the quadric
  // undetermined (for example all on one line)
  double largest = 0;
  for (int r = 0; r < 5; ++r) largest = std::max(largest, matrix[r][r]);
  for (int r = 0; r < 5; ++r) {
    for (int j = 0; j < r; ++j) matrix[r][r] -= matrix[j][r] * matrix[j][r];
    if (!(matrix[r][r] > 1e-10 * largest)) return false;
    matrix[r][r] = std::sqrt(matrix[r][r]);
    for (int c = r + 1; c < 5; ++c) {
      for (int j = 0; j < r; ++j) matrix[r][c] -= matrix[j][r] * matrix[j][c];
      matrix[r][c] /= matrix[r][r];
    }
  }
  double solution[5];
  for (int r = 0; r < 5; ++r) {  // U^T y = rhs
    solution[r] = rhs[r];
    for (int j = 0; j < r; ++j) solution[r] -= matrix[j][r] * solution[j];
    solution[r] /= matrix[r][r];
  }
  for (int r = 4; r >= 0; --r) {  // U x = y
    for (int j = r + 1; j < 5; ++j) solution[r] -= matrix[r][j] * solution[j];
    solution[r] /= matrix[r][r];
  }
  quadric = {t1, t2, n, h, solution[0], solution[1], solution[2]};
  return true;
}

// calls `f(v, quadric)` for every vertex with a normal whose local quadric
// could be fitted to its `neighbors` nearest sites, in parallel (each vertex
// once, so `f` may write to per-vertex slots)
template <typename F>
void for_each_local_quadric(const Sites& sites, const Surface_geometry& geometry, int neighbors,
                            F&& f, const Progress& progress = {}, const std::string& stage = "") {
  // only sites with a normal can be fitted to, so only they are searched
  std::vector<Point_3> tree_points;
  std::vector<std::size_t> tree_sites;
  for (std::size_t s = 0; s < sites.size(); ++s)
    for (std::size_t k = sites.start[s]; k < sites.start[s + 1]; ++k)
      if (!is_zero(geometry.vertex_normals[sites.member[k]])) {
        tree_points.emplace_back(sites.position[s][0], sites.position[s][1], sites.position[s][2]);
        tree_sites.push_back(s);
        break;
      }
  if (tree_sites.empty()) return;
  const Index_point_map point_map{&tree_points};
  Knn_tree tree(boost::counting_iterator<std::size_t>(0),
                boost::counting_iterator<std::size_t>(tree_points.size()), Knn_tree::Splitter(),
                Knn_traits(point_map));
  tree.build();  // before the threads query it
  const Knn_distance distance(point_map);
  internal::parallel_for_reporting(
      tree_sites.size(), progress, stage, [&](const tbb::blocked_range<std::size_t>& range) {
        std::vector<std::size_t> found_sites;
        std::vector<Fit_sample> samples;
        Local_quadric quadric;
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          // one more than wanted: the site finds itself; the fit needs no order
          const Knn_search search(tree, tree_points[i], unsigned(neighbors) + 1, 0, true, distance,
                                  false);
          found_sites.clear();
          for (const auto& found : search) found_sites.push_back(tree_sites[found.first]);
          const std::size_t s = tree_sites[i];
          for (std::size_t k = sites.start[s]; k < sites.start[s + 1]; ++k) {
            const std::size_t v = sites.member[k];
            if (!is_zero(geometry.vertex_normals[v]) &&
                fit_local_quadric(sites, geometry, s, v, found_sites, samples, quadric))
              f(v, quadric);
          }
        }
      });
}

std::vector<double> site_curvature(const Sites& sites, const Surface_geometry& geometry,
                                   std::size_t n_points, int neighbors,
                                   const Progress& progress = {}) {
  std::vector<double> curvature(n_points, 0.0);
  for_each_local_quadric(
      sites, geometry, neighbors,
      [&](std::size_t v, const Local_quadric& q) {
        curvature[v] = std::abs(q.a + q.c) / (2 * q.h);
      },
      progress, "saliency: curvature");
  return curvature;
}

// the vertices the triangles use, after checking them
std::vector<std::size_t> used_vertices(const std::vector<Vec3>& points,
                                       const std::vector<std::array<std::size_t, 3>>& triangles) {
  return internal::used_vertices<std::invalid_argument>(points, triangles, "mesh saliency");
}

// exp(-u / 2) for u in [0, 4] (the Gaussian within Lee's cutoff of two
// sigmas, u = d^2 / sigma^2), linearly interpolated: error below 5e-7.
class Gaussian_table {
 public:
  static constexpr int size = 1024;
  static constexpr double scale = size / 4.0;  // entries per unit of u

  Gaussian_table() {
    for (int i = 0; i <= size; ++i) m_value[i] = std::exp(-0.5 * i / scale);
    for (int i = 0; i < size; ++i) m_slope[i] = m_value[i + 1] - m_value[i];
    m_slope[size] = 0;
  }
  /// the weight at `t = u * scale`, for `t` in [0, size]
  double operator()(double t) const {
    const int i = int(t);
    return m_value[i] + m_slope[i] * (t - i);
  }

 private:
  double m_value[size + 1], m_slope[size + 1];
};

}  // namespace

std::vector<double> mean_curvature(const std::vector<Vec3>& points,
                                   const std::vector<std::array<std::size_t, 3>>& triangles,
                                   int neighbors) {
  const std::vector<std::size_t> used = used_vertices(points, triangles);
  if (neighbors < min_fit_neighbors)
    throw Input_error("curvature neighbours must be at least " + std::to_string(min_fit_neighbors));
  return site_curvature(make_sites(points, used), surface_geometry(points, triangles),
                        points.size(), neighbors);
}

Principal_curvatures principal_curvatures(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::size_t, 3>>& triangles,
                                          int neighbors, const Progress& progress) {
  const std::vector<std::size_t> used = used_vertices(points, triangles);
  if (neighbors < min_fit_neighbors)
    throw Input_error("curvature neighbours must be at least " + std::to_string(min_fit_neighbors));
  const std::size_t n = points.size();
  Principal_curvatures result;
  result.k1.assign(n, 0.0);
  result.k2.assign(n, 0.0);
  result.direction1.assign(n, Vec3{0, 0, 0});
  result.direction2.assign(n, Vec3{0, 0, 0});
  result.normal.assign(n, Vec3{0, 0, 0});
  for_each_local_quadric(
      make_sites(points, used), surface_geometry(points, triangles), neighbors,
      [&](std::size_t v, const Local_quadric& q) {
        // eigen-decomposition of the Hessian [[a, b], [b, c]]; the surface
        // bends away from n where it is negative, hence the minus sign
        const double half_trace = 0.5 * (q.a + q.c), half_gap = 0.5 * (q.a - q.c);
        const double radius = std::hypot(half_gap, q.b);
        const double low = half_trace - radius, high = half_trace + radius;
        // direction of the eigenvalue `high` in (t1, t2): angle phi with tan 2
        // phi = 2b / (a - c)
        const double phi = 0.5 * std::atan2(q.b, half_gap);
        const Vec3 along_high{std::cos(phi) * q.t1[0] + std::sin(phi) * q.t2[0],
                              std::cos(phi) * q.t1[1] + std::sin(phi) * q.t2[1],
                              std::cos(phi) * q.t1[2] + std::sin(phi) * q.t2[2]};
        const bool high_first = std::abs(high) >= std::abs(low);
        result.k1[v] = -(high_first ? high : low) / q.h;
        result.k2[v] = -(high_first ? low : high) / q.h;
        result.direction1[v] = high_first ? along_high : cross(q.n, along_high);
        result.direction2[v] = cross(q.n, result.direction1[v]);
        result.normal[v] = q.n;
      },
      progress, "curvature");
  return result;
}

Mesh_saliency mesh_saliency(const std::vector<Vec3>& points,
                            const std::vector<std::array<std::size_t, 3>>& triangles,
                            const Saliency_options& options) {
  const std::vector<std::size_t> used = used_vertices(points, triangles);
  if (!(options.base_scale > 0) || !std::isfinite(options.base_scale))
    throw Input_error("saliency base scale must be positive");
  if (options.scale_factors.empty()) throw Input_error("saliency needs at least one scale");
  for (double f : options.scale_factors)
    if (!(f > 0) || !std::isfinite(f)) throw Input_error("saliency scales must be positive");
  if (!(options.noise_floor >= 0) || !std::isfinite(options.noise_floor))
    throw Input_error("saliency noise floor must be non-negative");
  if (options.curvature_neighbors < min_fit_neighbors)
    throw Input_error("curvature neighbours must be at least " + std::to_string(min_fit_neighbors));

  const Surface_geometry geometry = surface_geometry(points, triangles);
  const Sites sites = make_sites(points, used);
  Mesh_saliency result;
  result.curvature =
      site_curvature(sites, geometry, points.size(), options.curvature_neighbors, options.progress);
  result.saliency.assign(points.size(), 0.0);
  if (!(geometry.total_area > 0)) return result;

  // a site weighs as much as its copies together: G depends on positions only
  const std::size_t n = sites.size();
  std::vector<double> site_area(n, 0.0), site_area_h(n, 0.0);
  double area_h = 0;
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t k = sites.start[s]; k < sites.start[s + 1]; ++k) {
      const std::size_t v = sites.member[k];
      site_area[s] += geometry.vertex_areas[v];
      site_area_h[s] += geometry.vertex_areas[v] * result.curvature[v];
    }
  for (std::size_t s = 0; s < n; ++s) area_h += site_area_h[s];
  const double mean_h = area_h / geometry.total_area;
  const double e = options.base_scale * bounding_box(sites.position).diagonal();
  if (!(e > 0)) return result;

  // every G(., s) needed, s = sigma_i and 2 sigma_i, ascending
  const std::vector<double>& factors = options.scale_factors;
  std::vector<double> sigmas;
  for (double f : factors) {
    sigmas.push_back(f * e);
    sigmas.push_back(2 * f * e);
  }
  std::sort(sigmas.begin(), sigmas.end());
  sigmas.erase(std::unique(sigmas.begin(), sigmas.end()), sigmas.end());
  const std::size_t m = sigmas.size();
  std::vector<double> cutoff2(m), table_scale(m);
  for (std::size_t j = 0; j < m; ++j) {
    cutoff2[j] = 4 * sigmas[j] * sigmas[j];
    table_scale[j] = Gaussian_table::scale / (sigmas[j] * sigmas[j]);
  }

  // Gaussian pass: one ball query per site at the largest cutoff. The
  // neighbours are sorted into shells between consecutive cutoffs, so that
  // each G(v, s) is a branch-free loop over the shells within its cutoff.
  // Sites are visited in grid order, so consecutive queries share cache.
  const double radius = 2 * sigmas.back();
  const internal::Point_grid grid(sites.position, radius / 4);
  std::vector<double> slot_area(n), slot_area_h(n);
  for (std::size_t s = 0; s < n; ++s) {
    slot_area[s] = site_area[grid.id[s]];
    slot_area_h[s] = site_area_h[grid.id[s]];
  }
  const Gaussian_table gaussian;
  // the shell of d^2 from a table of the shell at the start of its bin
  const std::size_t shell_bins = 1024;
  const double shell_bins_scale = (shell_bins - 1) / cutoff2.back();
  std::vector<std::size_t> shell_below(shell_bins);
  for (std::size_t b = 0; b < shell_bins; ++b)
    while (shell_below[b] + 1 < m && b / shell_bins_scale > cutoff2[shell_below[b]])
      ++shell_below[b];
  std::vector<double> blurred(n * m, 0.0);  // G at site grid.id[s], sigmas[j]: s * m + j
  internal::parallel_for_reporting(
      n, options.progress, "saliency: scales", [&](const tbb::blocked_range<std::size_t>& range) {
        std::vector<std::size_t> slots, shell, shell_end(m);
        std::vector<double> d2, sorted_d2, sorted_area, sorted_area_h;
        for (std::size_t s = range.begin(); s != range.end(); ++s) {
          const std::size_t count = grid.ball(grid.position(s), radius, slots, d2);
          shell.resize(count);
          std::fill(shell_end.begin(), shell_end.end(), 0);
          for (std::size_t q = 0; q < count; ++q) {
            std::size_t k = shell_below[std::size_t(d2[q] * shell_bins_scale)];
            while (k + 1 < m && d2[q] > cutoff2[k]) ++k;  // rarely taken: few bins hold a cutoff
            shell[q] = k;
            ++shell_end[k];
          }
          for (std::size_t k = 1; k < m; ++k) shell_end[k] += shell_end[k - 1];
          sorted_d2.resize(count);
          sorted_area.resize(count);
          sorted_area_h.resize(count);
          for (std::size_t q = count; q-- > 0;) {  // backwards: stable, so the order is fixed
            const std::size_t at = --shell_end[shell[q]];
            sorted_d2[at] = d2[q];
            sorted_area[at] = slot_area[slots[q]];
            sorted_area_h[at] = slot_area_h[slots[q]];
          }
          // shell_end[k] is now where shell k starts; two sums hide the add latency
          const double *sd2 = sorted_d2.data(), *sa = sorted_area.data(),
                       *sah = sorted_area_h.data();
          for (std::size_t j = 0; j < m; ++j) {
            const std::size_t end = j + 1 < m ? shell_end[j + 1] : count;
            const double scale = table_scale[j];
            double weight0 = 0, weight1 = 0, weighted_h0 = 0, weighted_h1 = 0;
            std::size_t q = 0;
            for (; q + 1 < end; q += 2) {
              const double w0 = gaussian(sd2[q] * scale), w1 = gaussian(sd2[q + 1] * scale);
              weight0 += sa[q] * w0;
              weighted_h0 += sah[q] * w0;
              weight1 += sa[q + 1] * w1;
              weighted_h1 += sah[q + 1] * w1;
            }
            if (q < end) {
              const double w0 = gaussian(sd2[q] * scale);
              weight0 += sa[q] * w0;
              weighted_h0 += sah[q] * w0;
            }
            if (weight0 + weight1 > 0)
              blurred[s * m + j] = (weighted_h0 + weighted_h1) / (weight0 + weight1);
          }
        }
      });

  // S_i, normalised by its maximum but never by less than the noise floor,
  // stored in the order of a grid fine enough for the local maxima
  const std::size_t n_scales = factors.size();
  const double reach = *std::max_element(factors.begin(), factors.end()) * e;
  const internal::Point_grid fine_grid(sites.position, reach / 2);
  std::vector<std::size_t> slot_of(n);
  for (std::size_t s = 0; s < n; ++s) slot_of[grid.id[s]] = s;
  std::vector<std::size_t> fine(n_scales), coarse(n_scales);
  for (std::size_t i = 0; i < n_scales; ++i) {
    auto index = [&](double sigma) {
      return std::size_t(std::lower_bound(sigmas.begin(), sigmas.end(), sigma) - sigmas.begin());
    };
    fine[i] = index(factors[i] * e);
    coarse[i] = index(2 * factors[i] * e);
  }
  // S_i at site fine_grid.id[s] at s * n_scales + i
  std::vector<double> scale_saliency(n * n_scales);
  std::vector<double> scale_divisor(n_scales, options.noise_floor * mean_h);
  for (std::size_t s = 0; s < n; ++s) {
    const double* g = &blurred[slot_of[fine_grid.id[s]] * m];
    for (std::size_t i = 0; i < n_scales; ++i) {
      scale_saliency[s * n_scales + i] = std::abs(g[fine[i]] - g[coarse[i]]);
      scale_divisor[i] = std::max(scale_divisor[i], scale_saliency[s * n_scales + i]);
    }
  }
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t i = 0; i < n_scales; ++i)
      scale_saliency[s * n_scales + i] =
          scale_divisor[i] > 0 ? scale_saliency[s * n_scales + i] / scale_divisor[i] : 0.0;

  // local maxima of every S_i, within sigma_i
  std::vector<double> reach2(n_scales);
  for (std::size_t i = 0; i < n_scales; ++i) reach2[i] = factors[i] * e * factors[i] * e;
  std::vector<char> is_maximum(n * n_scales);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& range) {
        std::vector<std::size_t> slots;
        std::vector<double> d2;
        std::vector<int> beaten(n_scales);  // not char: a char store would alias everything
        for (std::size_t s = range.begin(); s != range.end(); ++s) {
          const double* own = &scale_saliency[s * n_scales];
          std::fill(beaten.begin(), beaten.end(), 0);
          const std::size_t count = fine_grid.ball(fine_grid.position(s), reach, slots, d2);
          for (std::size_t q = 0; q < count; ++q) {
            const double* other = &scale_saliency[slots[q] * n_scales];
            for (std::size_t i = 0; i < n_scales; ++i)
              beaten[i] |= (other[i] > own[i]) & (d2[q] <= reach2[i]);
          }
          for (std::size_t i = 0; i < n_scales; ++i)
            is_maximum[s * n_scales + i] = own[i] > 0 && !beaten[i];
        }
      });

  // Lee's weights (M_i - m_i)^2 with M_i = 1, then the sum
  std::vector<double> total(n, 0.0);
  for (std::size_t i = 0; i < n_scales; ++i) {
    std::size_t top = 0;
    for (std::size_t s = 1; s < n; ++s)
      if (scale_saliency[s * n_scales + i] > scale_saliency[top * n_scales + i]) top = s;
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t s = 0; s < n; ++s)
      if (s != top && is_maximum[s * n_scales + i]) {
        sum += scale_saliency[s * n_scales + i];
        ++count;
      }
    const double mean_maximum = count > 0 ? sum / double(count) : 0.0;
    const double w = (1 - mean_maximum) * (1 - mean_maximum);
    for (std::size_t s = 0; s < n; ++s) total[s] += w * scale_saliency[s * n_scales + i];
  }
  const double divisor = std::max(1.0, *std::max_element(total.begin(), total.end()));
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t site = fine_grid.id[s];
    for (std::size_t k = sites.start[site]; k < sites.start[site + 1]; ++k)
      result.saliency[sites.member[k]] = total[s] / divisor;
  }
  return result;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
