// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed-component detection, and winding numbers and mean value
// interpolation accelerated by a Barnes-Hut hierarchy (Barill et al. 2018).
#include <CGAL/Content_aware_resizing_3/internal/mean_value_triangle.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace CGAL {
namespace Content_aware_resizing_3 {

namespace {

using namespace internal;

// Leaves of at most this many triangles: larger leaves mean fewer nodes to
// allocate and sum (memory is slow to obtain on small virtual machines) but
// more exact near-field triangles per query.
constexpr std::uint32_t leaf_size = 16;
// subtrees of more triangles than this are built and summed in parallel
constexpr std::uint32_t parallel_size = 4096;

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

bool is_degenerate(const std::array<std::size_t, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

// the number of nodes of the hierarchy over `size` triangles (median splits)
std::size_t node_count(std::size_t size) {
  return size <= leaf_size ? 1 : 1 + node_count(size / 2) + node_count(size - size / 2);
}

// symmetric pairs (b, c) of axes, and the pair of (b, c)
constexpr int pair_b[6] = {0, 1, 2, 0, 0, 1};
constexpr int pair_c[6] = {0, 1, 2, 1, 2, 2};
constexpr int pair_of[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};

// The Taylor expansion to second order, about a node's centre c, of the sum
// over its triangles t of the integral over t of n_t . g(p) dA for the kernel
// g(p) = (p - x) / |p - x|^k, times |y|^k where y = c - x:
//   N . g(c) + M : grad g(c) + 1/2 T : grad grad g(c), with
//   grad g = (I - k y y^T / |y|^2) / |y|^k,
//   (grad grad g)_abc = k / |y|^(k+2) ((k+2) y_a y_b y_c / |y|^2
//                                      - delta_ab y_c - delta_ac y_b - delta_bc y_a).
// The gradient term vanishes for a flat node, the Hessian term does not: with
// it the error falls as about theta^4 instead of theta^2. Measured on the
// bunny at theta = 0.5, max errors: winding numbers 5.0e-3 (7.7e-2 with the
// dipole term N . g alone, 4.0e-2 with the gradient term too), interpolation
// of a smooth field of range 1 1.3e-3 (1.3e-2, 8.5e-3).
template <int k, class Moments>
double far_field(const Moments& m, const Vec3& y, double inverse_d2) {
  double value = m.normal[0] * y[0] + m.normal[1] * y[1] + m.normal[2] * y[2];
  double ymy = 0;
  for (int a = 0; a < 3; ++a)
    ymy += y[a] * (m.moment[a][0] * y[0] + m.moment[a][1] * y[1] + m.moment[a][2] * y[2]);
  value += m.moment[0][0] + m.moment[1][1] + m.moment[2][2] - k * ymy * inverse_d2;
  const double yy[6] = {y[0] * y[0],     y[1] * y[1],     y[2] * y[2],
                        2 * y[0] * y[1], 2 * y[0] * y[2], 2 * y[1] * y[2]};
  double tyyy = 0, contracted = 0;
  for (int a = 0; a < 3; ++a) {
    const double* t = m.second[a];
    double tyy = 0;
    for (int p = 0; p < 6; ++p) tyy += t[p] * yy[p];
    tyyy += y[a] * tyy;
    // the three Kronecker terms: 2 sum_c T_aac y_c + y_a sum_b T_abb
    const int* row = pair_of[a];
    contracted +=
        2 * (t[row[0]] * y[0] + t[row[1]] * y[1] + t[row[2]] * y[2]) + y[a] * (t[0] + t[1] + t[2]);
  }
  return value + 0.5 * k * inverse_d2 * ((k + 2) * tyyy * inverse_d2 - contracted);
}

// Adds a triangle of area times outward unit normal `an`, at `offset` from the
// node's centre, carrying a value linear over it of mean `f`: `spread` = 1/12
// sum_j e_j (f_j - f) and `covariance` = 1/12 sum_j e_j e_j^T for its corners
// e_j relative to its centroid are the integrals of (f - mean) (p - centroid)
// and (p - centroid) (p - centroid)^T over the triangle divided by its area.
// Terms of third order in the triangle's size are left out.
template <class Moments>
void add(Moments& into, const Vec3& an, double f, const Vec3& spread, const Vec3& offset,
         const double covariance[6]) {
  for (int a = 0; a < 3; ++a) {
    into.normal[a] += f * an[a];
    for (int b = 0; b < 3; ++b) into.moment[a][b] += an[a] * (f * offset[b] + spread[b]);
    for (int p = 0; p < 6; ++p) {
      const int b = pair_b[p], c = pair_c[p];
      into.second[a][p] += an[a] * (f * (offset[b] * offset[c] + covariance[p]) +
                                    offset[b] * spread[c] + spread[b] * offset[c]);
    }
  }
}

// adds the sums of a child to those of its parent, moved to the parent's
// centre (`offset` = child centre - parent centre)
template <class Moments>
void combine(Moments& into, const Moments& child, const Vec3& offset) {
  for (int a = 0; a < 3; ++a) {
    into.normal[a] += child.normal[a];
    for (int b = 0; b < 3; ++b)
      into.moment[a][b] += child.moment[a][b] + child.normal[a] * offset[b];
    for (int p = 0; p < 6; ++p) {
      const int b = pair_b[p], c = pair_c[p];
      into.second[a][p] += child.second[a][p] + child.moment[a][b] * offset[c] +
                           child.moment[a][c] * offset[b] + child.normal[a] * offset[b] * offset[c];
    }
  }
}

}  // namespace

Closed_components closed_components(const std::vector<Vec3>& points,
                                    const std::vector<std::array<std::size_t, 3>>& triangles) {
  Closed_components result;
  const std::size_t n = triangles.size();
  if (n == 0) return result;
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (const auto& t : triangles) {
    parent[find_root(parent, t[1])] = find_root(parent, t[0]);
    parent[find_root(parent, t[2])] = find_root(parent, t[0]);
  }
  constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> component_of_root(points.size(), none);
  result.component_of_triangle.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t& c = component_of_root[find_root(parent, triangles[i][0])];
    if (c == none) {
      c = result.component_is_closed.size();
      result.component_is_closed.push_back(false);
    }
    result.component_of_triangle[i] = c;
    // closed until an edge says otherwise, if it has a triangle that counts
    if (!is_degenerate(triangles[i])) result.component_is_closed[c] = true;
  }
  const std::size_t n_components = result.component_is_closed.size();

  // Every directed edge as (larger vertex, reversed), bucketed by its smaller
  // vertex: a closed component has each undirected edge exactly twice, once
  // in each direction. Buckets, not a sort of all edges: bunny00 Loop 1's
  // transfer 0.266 -> 0.206 s (bench/RESULTS.md, "What a target's solves share").
  std::vector<std::size_t> first(points.size() + 1, 0);
  for (const auto& t : triangles)
    if (!is_degenerate(t))
      for (int k = 0; k < 3; ++k) ++first[std::min(t[k], t[(k + 1) % 3]) + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<std::pair<std::size_t, bool>> edges(first.back());
  std::vector<std::size_t> filled(first.begin(), first.end() - 1);
  for (const auto& t : triangles)
    if (!is_degenerate(t))
      for (int k = 0; k < 3; ++k) {
        const std::size_t a = t[k], b = t[(k + 1) % 3];
        edges[filled[std::min(a, b)]++] = {std::max(a, b), b < a};
      }
  for (std::size_t v = 0; v < points.size(); ++v) {
    const auto begin = edges.begin() + std::ptrdiff_t(first[v]);
    const auto end = edges.begin() + std::ptrdiff_t(first[v + 1]);
    std::sort(begin, end);  // a vertex's few edges
    for (auto i = begin; i != end;) {
      auto j = i + 1;
      while (j != end && j->first == i->first) ++j;
      if (j - i != 2 || i->second == (i + 1)->second)
        result.component_is_closed[component_of_root[find_root(parent, v)]] = false;
      i = j;
    }
  }

  // the orientation from the sign of the enclosed volume, summed about the
  // centre of the bounding box to keep the terms small
  const Axis_box box = bounding_box(points);
  const Vec3 o{{box.center(0), box.center(1), box.center(2)}};
  std::vector<double> volume6(n_components, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = triangles[i];
    volume6[result.component_of_triangle[i]] +=
        mvc_dot(mvc_minus(points[t[0]], o),
                mvc_cross(mvc_minus(points[t[1]], o), mvc_minus(points[t[2]], o)));
  }
  result.component_is_inward.resize(n_components);
  for (std::size_t c = 0; c < n_components; ++c)
    result.component_is_inward[c] = result.component_is_closed[c] && volume6[c] < 0;
  result.triangle_is_closed.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    result.triangle_is_closed[i] =
        result.component_is_closed[result.component_of_triangle[i]] && !is_degenerate(triangles[i]);
  return result;
}

std::vector<std::array<std::size_t, 3>> outward_closed_triangles(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles) {
  const Closed_components components = closed_components(points, triangles);
  std::vector<std::array<std::size_t, 3>> result;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (!components.triangle_is_closed[i]) continue;
    result.push_back(triangles[i]);
    if (components.component_is_inward[components.component_of_triangle[i]])
      std::swap(result.back()[1], result.back()[2]);
  }
  return result;
}

Mean_value_interpolator::Mean_value_interpolator(const std::vector<Vec3>& vertices,
                                                 const std::vector<Triangle>& triangles,
                                                 double theta)
    : m_vertices(vertices), m_theta(theta) {
  if (triangles.empty()) throw std::invalid_argument("Mean_value_interpolator: no triangles");
  if (!(theta >= 0 && theta < 1))
    throw std::invalid_argument("Mean_value_interpolator: theta not in [0, 1)");
  if (triangles.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("Mean_value_interpolator: too many triangles");
  const std::size_t n = triangles.size();
  std::vector<Vec3> centroids(n);
  m_box = Axis_box{vertices[triangles[0][0]], vertices[triangles[0][0]]};
  for (std::size_t i = 0; i < n; ++i) {
    // summed in the order of the vertex indices, so that reversing or
    // rotating a triangle does not change the hierarchy
    Triangle sorted = triangles[i];
    std::sort(sorted.begin(), sorted.end());
    centroids[i] = {{0, 0, 0}};
    for (std::size_t v : sorted)
      for (int a = 0; a < 3; ++a) {
        centroids[i][a] += vertices[v][a] / 3;
        m_box.min[a] = std::min(m_box.min[a], vertices[v][a]);
        m_box.max[a] = std::max(m_box.max[a], vertices[v][a]);
      }
  }
  // summed about the centre of the box to keep the terms small
  const Vec3 o{{m_box.center(0), m_box.center(1), m_box.center(2)}};
  double volume6 = 0;
  for (const Triangle& t : triangles)
    volume6 += mvc_dot(mvc_minus(vertices[t[0]], o),
                       mvc_cross(mvc_minus(vertices[t[1]], o), mvc_minus(vertices[t[2]], o)));
  m_orientation = volume6 < 0 ? -1.0 : 1.0;

  // The topology by median splits of the centroids along the longest axis of
  // their box, nodes in preorder; node indices follow from the sizes alone,
  // so that subtrees can be built in parallel into the same result...
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), std::uint32_t(0));
  m_nodes.resize(node_count(n));
  auto split = [&](auto& self, std::uint32_t index, std::uint32_t begin,
                   std::uint32_t end) -> void {
    Node& node = m_nodes[index];
    node.begin = begin;
    node.end = end;
    node.right = 0;
    if (end - begin <= leaf_size) return;
    Axis_box box{centroids[order[begin]], centroids[order[begin]]};
    for (std::uint32_t i = begin; i < end; ++i)
      for (int a = 0; a < 3; ++a) {
        box.min[a] = std::min(box.min[a], centroids[order[i]][a]);
        box.max[a] = std::max(box.max[a], centroids[order[i]][a]);
      }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (box.extent(a) > box.extent(axis)) axis = a;
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(
        order.begin() + begin, order.begin() + middle, order.begin() + end,
        [&](std::uint32_t i, std::uint32_t j) { return centroids[i][axis] < centroids[j][axis]; });
    node.right = index + 1 + std::uint32_t(node_count(middle - begin));
    auto left_half = [&] { self(self, index + 1, begin, middle); };
    auto right_half = [&] { self(self, node.right, middle, end); };
    if (end - begin > parallel_size) {
      tbb::parallel_invoke(left_half, right_half);
    } else {
      left_half();
      right_half();
    }
  };
  split(split, 0, 0, std::uint32_t(n));

  // ... the triangles in leaf order ...
  m_triangles.reserve(n);
  for (std::uint32_t t : order) m_triangles.push_back(triangles[t]);
  // ... and the sums from the leaves up.
  bottom_up([&](std::uint32_t index) {
    Node& node = m_nodes[index];
    if (node.right == 0) {
      node.area = 0;
      Vec3 weighted{{0, 0, 0}}, plain{{0, 0, 0}};
      for (std::uint32_t t = node.begin; t < node.end; ++t) {
        const Triangle_terms terms = triangle_terms(t);
        node.area += terms.area;
        for (int a = 0; a < 3; ++a) {
          weighted[a] += terms.area * terms.centroid[a];
          plain[a] += terms.centroid[a];
        }
      }
      for (int a = 0; a < 3; ++a)
        node.centre[a] =
            node.area > 0 ? weighted[a] / node.area : plain[a] / (node.end - node.begin);
      for (std::uint32_t t = node.begin; t < node.end; ++t) {
        const Triangle_terms terms = triangle_terms(t);
        add(node.moments, terms.area_normal, 1.0, Vec3{{0, 0, 0}},
            mvc_minus(terms.centroid, node.centre), terms.covariance);
      }
    } else {
      const Node& left = m_nodes[index + 1];
      const Node& right = m_nodes[node.right];
      node.area = left.area + right.area;
      for (int a = 0; a < 3; ++a)
        node.centre[a] =
            node.area > 0 ? (left.area * left.centre[a] + right.area * right.centre[a]) / node.area
                          : 0.5 * (left.centre[a] + right.centre[a]);
      combine(node.moments, left.moments, mvc_minus(left.centre, node.centre));
      combine(node.moments, right.moments, mvc_minus(right.centre, node.centre));
    }
    node.radius2 = 0;
    for (std::uint32_t t = node.begin; t < node.end; ++t)
      for (std::size_t v : m_triangles[t]) {
        const Vec3 e = mvc_minus(m_vertices[v], node.centre);
        node.radius2 = std::max(node.radius2, mvc_dot(e, e));
      }
  });
}

template <class F>
void Mean_value_interpolator::bottom_up(const F& f, std::uint32_t index) const {
  const Node& node = m_nodes[index];
  if (node.right != 0) {
    auto left_half = [&] { bottom_up(f, index + 1); };
    auto right_half = [&] { bottom_up(f, node.right); };
    if (node.end - node.begin > parallel_size) {
      tbb::parallel_invoke(left_half, right_half);
    } else {
      left_half();
      right_half();
    }
  }
  f(index);
}

Mean_value_interpolator::Triangle_terms Mean_value_interpolator::triangle_terms(
    std::uint32_t t) const {
  const Triangle& tri = m_triangles[t];
  const Vec3 p[3] = {m_vertices[tri[0]], m_vertices[tri[1]], m_vertices[tri[2]]};
  const Vec3 c = mvc_cross(mvc_minus(p[1], p[0]), mvc_minus(p[2], p[0]));
  Triangle_terms terms;
  terms.area = 0.5 * mvc_norm(c);
  for (int a = 0; a < 3; ++a) {
    terms.area_normal[a] = 0.5 * m_orientation * c[a];
    terms.centroid[a] = (p[0][a] + p[1][a] + p[2][a]) / 3;
  }
  for (int j = 0; j < 3; ++j) terms.corners[j] = mvc_minus(p[j], terms.centroid);
  for (int q = 0; q < 6; ++q) {
    terms.covariance[q] = 0;
    for (int j = 0; j < 3; ++j)
      terms.covariance[q] += terms.corners[j][pair_b[q]] * terms.corners[j][pair_c[q]] / 12;
  }
  return terms;
}

template <class Near, class Far>
void Mean_value_interpolator::traverse(const Vec3& x, Near& near, Far& far) const {
  // depth-first, left child first: the same order for every thread count
  const double theta2 = m_theta * m_theta;
  std::uint32_t stack[64];  // median splits: depth <= log2(2^32 / leaf_size) + 1
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Node& node = m_nodes[index];
    const Vec3 r = mvc_minus(node.centre, x);
    const double d2 = mvc_dot(r, r);
    if (node.radius2 < theta2 * d2) {
      far(node, index, r, d2);
    } else if (node.right == 0) {
      for (std::uint32_t t = node.begin; t < node.end; ++t)
        if (!near(t)) return;
    } else {
      stack[top++] = node.right;
      stack[top++] = index + 1;
    }
  }
}

double Mean_value_interpolator::winding_number(const Vec3& x) const {
  double solid_angle = 0;
  auto near = [&](std::uint32_t t) {
    const Triangle& tri = m_triangles[t];
    solid_angle += m_orientation * triangle_solid_angle(m_vertices[tri[0]], m_vertices[tri[1]],
                                                        m_vertices[tri[2]], x);
    return true;
  };
  auto far = [&](const Node& node, std::uint32_t, const Vec3& r, double d2) {
    const double inverse_d2 = 1 / d2;
    solid_angle += far_field<3>(node.moments, r, inverse_d2) * inverse_d2 / std::sqrt(d2);
  };
  traverse(x, near, far);
  return solid_angle / (4 * mvc_pi);
}

std::vector<double> Mean_value_interpolator::winding_numbers(
    const std::vector<Vec3>& points) const {
  std::vector<double> result(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        result[i] = winding_number(points[i]);
                    });
  return result;
}

std::vector<std::vector<double>> Mean_value_interpolator::interpolate(
    const std::vector<Vec3>& points, const std::vector<std::vector<double>>& values) const {
  const std::size_t n_fields = values.size();
  // the node sums of every array, from the leaves up as in the constructor
  std::vector<Moments> field_moments(m_nodes.size() * n_fields);
  bottom_up([&](std::uint32_t index) {
    const Node& node = m_nodes[index];
    Moments* into = &field_moments[index * n_fields];
    if (node.right == 0) {
      for (std::uint32_t t = node.begin; t < node.end; ++t) {
        const Triangle_terms terms = triangle_terms(t);
        const Vec3 offset = mvc_minus(terms.centroid, node.centre);
        const Triangle& tri = m_triangles[t];
        for (std::size_t f = 0; f < n_fields; ++f) {
          const auto& v = values[f];
          const double mean = (v[tri[0]] + v[tri[1]] + v[tri[2]]) / 3;
          Vec3 spread{{0, 0, 0}};
          for (int j = 0; j < 3; ++j)
            for (int a = 0; a < 3; ++a) spread[a] += terms.corners[j][a] * (v[tri[j]] - mean) / 12;
          add(into[f], terms.area_normal, mean, spread, offset, terms.covariance);
        }
      }
    } else {
      const Vec3 left_offset = mvc_minus(m_nodes[index + 1].centre, node.centre);
      const Vec3 right_offset = mvc_minus(m_nodes[node.right].centre, node.centre);
      for (std::size_t f = 0; f < n_fields; ++f) {
        combine(into[f], field_moments[(index + 1) * n_fields + f], left_offset);
        combine(into[f], field_moments[node.right * n_fields + f], right_offset);
      }
    }
  });

  std::vector<std::vector<double>> result(n_fields, std::vector<double>(points.size()));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64), [&](const tbb::
                                                                                   blocked_range<
                                                                                       std::size_t>&
                                                                                       range) {
    std::vector<double> numerator(n_fields);
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Vec3& x = points[i];
      // x at a vertex if nearer to it than mvc_vertex_tolerance times the
      // distance to the farthest corner of the box (about that to the
      // farthest vertex, which mean_value_weights_3() uses)
      double scale2 = 0;
      for (int a = 0; a < 3; ++a)
        scale2 += std::max(std::pow(x[a] - m_box.min[a], 2), std::pow(x[a] - m_box.max[a], 2));
      const double vertex2 = mvc_vertex_tolerance * mvc_vertex_tolerance * scale2;
      std::fill(numerator.begin(), numerator.end(), 0.0);
      double denominator = 0;
      bool exact = false;  // x on the surface: the result is written already
      auto near = [&](std::uint32_t t) {
        const Triangle& tri = m_triangles[t];
        const Vec3* corners[3] = {&m_vertices[tri[0]], &m_vertices[tri[1]], &m_vertices[tri[2]]};
        for (int k = 0; k < 3; ++k) {
          const Vec3 e = mvc_minus(*corners[k], x);
          if (mvc_dot(e, e) <= vertex2) {
            for (std::size_t f = 0; f < n_fields; ++f) result[f][i] = values[f][tri[k]];
            exact = true;
            return false;
          }
        }
        double w[3];
        switch (mean_value_triangle_weights(corners, x, w)) {
          case Mean_value_triangle_case::on_triangle:
            for (std::size_t f = 0; f < n_fields; ++f) {
              const auto& v = values[f];
              result[f][i] = w[0] * v[tri[0]] + w[1] * v[tri[1]] + w[2] * v[tri[2]];
            }
            exact = true;
            return false;
          case Mean_value_triangle_case::skipped:
            return true;
          case Mean_value_triangle_case::weights:
            break;
        }
        for (double& wk : w) wk *= m_orientation;
        denominator += w[0] + w[1] + w[2];
        for (std::size_t f = 0; f < n_fields; ++f) {
          const auto& v = values[f];
          numerator[f] += w[0] * v[tri[0]] + w[1] * v[tri[1]] + w[2] * v[tri[2]];
        }
        return true;
      };
      auto far = [&](const Node& node, std::uint32_t index, const Vec3& r, double d2) {
        const double inverse_d2 = 1 / d2;
        const double scale = inverse_d2 * inverse_d2;
        denominator += far_field<4>(node.moments, r, inverse_d2) * scale;
        const Moments* m = &field_moments[index * n_fields];
        for (std::size_t f = 0; f < n_fields; ++f)
          numerator[f] += far_field<4>(m[f], r, inverse_d2) * scale;
      };
      traverse(x, near, far);
      if (!exact)
        for (std::size_t f = 0; f < n_fields; ++f) result[f][i] = numerator[f] / denominator;
    }
  });
  return result;
}

std::vector<double> Mean_value_interpolator::interpolate(const std::vector<Vec3>& points,
                                                         const std::vector<double>& values) const {
  return std::move(interpolate(points, std::vector<std::vector<double>>{values})[0]);
}

std::vector<double> mean_value_interpolation(
    const std::vector<Vec3>& vertices, const std::vector<std::array<std::size_t, 3>>& triangles,
    const std::vector<Vec3>& points, const std::vector<double>& values, double theta) {
  return Mean_value_interpolator(vertices, triangles, theta).interpolate(points, values);
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
