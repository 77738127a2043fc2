// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mean value coordinates for closed triangle meshes, after Fig. 4 of
// Ju, Schaefer & Warren, SIGGRAPH 2005.
#include <CGAL/Content_aware_resizing_3/mean_value_coordinates_3.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Content_aware_resizing_3 {

namespace {

constexpr double pi = 3.14159265358979323846;

// `x` is at a vertex if nearer to it than this fraction of its distance to
// the farthest vertex (a scale-free test).
constexpr double vertex_tolerance = 1e-14;
// `x` is on a triangle (Fig. 4: pi - h < eps) if pi - h and the triple
// product of the unit vectors are both below this. Together they bound the
// distance from x to the triangle by about this fraction of its size (pi - h
// alone would not: it is only quadratic in the distance above the inside).
constexpr double on_triangle_tolerance = 1e-12;
// A triangle is skipped (Fig. 4: |s_i| <= eps, x on its plane outside it) if
// the solid angle it subtends is below this fraction of its angular size
// (sum of the products of the angles theta_i): a sliver seen edge-on, x at a
// distance delta (relative to the triangle's size) from its plane. Its
// weights would be computed with an error of about 1e-15 / delta; skipping
// it moves the result by about delta. Balanced here, the worst error is
// about 5e-8 at delta ~ 1e-8 (measured against quadruple precision).
// Small but well-shaped triangles (far from x) are never skipped.
constexpr double sliver_tolerance = 3e-9;

inline Vec3 minus(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

void zero_referenced(const std::vector<std::array<std::size_t, 3>>& triangles,
                     std::vector<double>& weights) {
  for (const auto& t : triangles)
    for (std::size_t v : t) weights[v] = 0;
}

}  // namespace

double mean_value_weights_3(const std::vector<Vec3>& vertices,
                            const std::vector<std::array<std::size_t, 3>>& triangles,
                            const Vec3& x, std::vector<double>& weights) {
  // x at a vertex? and the orientation, from the sign of the enclosed volume
  double min_d2 = std::numeric_limits<double>::infinity(), max_d2 = 0;
  std::size_t nearest = 0;
  double volume6 = 0;  // six times the signed enclosed volume
  for (const auto& t : triangles) {
    Vec3 e[3];
    for (int k = 0; k < 3; ++k) {
      weights[t[k]] = 0;
      e[k] = minus(vertices[t[k]], x);
      const double d2 = dot(e[k], e[k]);
      if (d2 < min_d2) {
        min_d2 = d2;
        nearest = t[k];
      }
      max_d2 = std::max(max_d2, d2);
    }
    volume6 += dot(e[0], cross(e[1], e[2]));
  }
  if (triangles.empty()) return 0;
  if (min_d2 <= vertex_tolerance * vertex_tolerance * max_d2) {
    weights[nearest] = 1;
    return 1;
  }
  // Ju et al. weigh by sign(det[u0,u1,u2]), which makes the weights positive
  // inside for the outward orientation; the sign of the volume turns an
  // inward orientation into the outward one.
  const double orientation = volume6 < 0 ? -1.0 : 1.0;

  double total = 0;
  for (const auto& t : triangles) {
    Vec3 u[3];
    double d[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = minus(vertices[t[k]], x);
      d[k] = norm(e);
      u[k] = {{e[0] / d[k], e[1] / d[k], e[2] / d[k]}};
    }
    // theta[k]: the angle at x subtended by the edge opposite vertex k;
    // normal[k] = u[k+1] x u[k+2], of length sin(theta[k])
    Vec3 normal[3];
    double sin_theta[3], theta[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = u[(k + 1) % 3];
      const Vec3& b = u[(k + 2) % 3];
      normal[k] = cross(a, b);
      sin_theta[k] = norm(normal[k]);
      theta[k] = std::atan2(sin_theta[k], dot(a, b));  // accurate over [0, pi]
    }
    const double h = 0.5 * (theta[0] + theta[1] + theta[2]);
    const double det = dot(u[0], normal[0]);  // det[u0, u1, u2]

    if (pi - h < on_triangle_tolerance && std::abs(det) < on_triangle_tolerance) {
      // x on the triangle: its 2D barycentric coordinates
      double b[3], sum = 0;
      for (int k = 0; k < 3; ++k) sum += b[k] = sin_theta[k] * d[(k + 1) % 3] * d[(k + 2) % 3];
      if (sum > 0) {
        zero_referenced(triangles, weights);
        for (int k = 0; k < 3; ++k) weights[t[k]] += b[k] / sum;
        return 1;
      }
      continue;  // a degenerate (zero-area) triangle: ignore it
    }

    // x on the plane of the triangle, outside it, or nearly so: skip it (the
    // |s_i| <= eps case of Fig. 4; near the inside, all s_i are small too,
    // but the solid angle is near 2 pi)
    const double solid_angle =
        2 * std::abs(std::atan2(det, 1 + dot(u[0], u[1]) + dot(u[1], u[2]) + dot(u[2], u[0])));
    const double angular_size = theta[0] * theta[1] + theta[1] * theta[2] + theta[2] * theta[0];
    if (!(solid_angle > sliver_tolerance * angular_size) || det == 0) continue;

    // The mean vector m = 1/2 sum_k theta[k] normal[k] / sin(theta[k]), the
    // integral of the unit vectors over the spherical triangle, written as
    // (u1 - u0) x (u2 - u0) plus small corrections so that it stays accurate
    // for small triangles. The two triangles on an edge contribute opposite
    // normals, so the m of a closed mesh sum to 0 up to rounding: linear
    // precision does not depend on how accurate each triangle's weights are.
    Vec3 m = cross(minus(u[1], u[0]), minus(u[2], u[0]));
    bool on_edge = false;
    for (int k = 0; k < 3; ++k) {
      if (sin_theta[k] > 0) {
        const double f = theta[k] / sin_theta[k] - 1;
        for (int a = 0; a < 3; ++a) m[a] += f * normal[k][a];
      } else {
        on_edge = on_edge || theta[k] > 1;  // theta = pi; theta = 0 needs no correction
      }
    }
    if (on_edge) continue;  // cannot happen: caught as "on the triangle" above
    // Cramer's rule for m = sum_k (w_k d_k) u_k: the weights of the triangle,
    // w_k = (theta_k - c_(k+1) theta_(k-1) - c_(k-1) theta_(k+1)) /
    //       (2 d_k sin(theta_(k+1)) s_(k-1)) in the notation of Fig. 4
    for (int k = 0; k < 3; ++k) {
      const double w = orientation * 0.5 * dot(normal[k], m) / (d[k] * det);
      weights[t[k]] += w;
      total += w;
    }
  }
  return total;
}

void mean_value_coordinates_3(const std::vector<Vec3>& vertices,
                              const std::vector<std::array<std::size_t, 3>>& triangles,
                              const Vec3& x, std::vector<double>& weights) {
  weights.assign(vertices.size(), 0.0);
  const double total = mean_value_weights_3(vertices, triangles, x, weights);
  if (total != 0)
    for (double& w : weights) w /= total;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
