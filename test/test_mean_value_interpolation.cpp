// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed-component detection on soups with holes, fins and inward parts; the
// fast winding numbers against analytic inside/outside and a brute-force sum
// of solid angles; the fast mean value interpolation against the exact
// mean_value_coordinates_3(), on a sphere, an L-shaped polycube, a torus and
// several components.
#include <CGAL/Content_aware_resizing_3/mean_value_coordinates_3.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "closed_mesh_support.h"

namespace {

namespace CAR = CGAL::Content_aware_resizing_3;
using namespace car_test;
using Interpolator = CAR::Mean_value_interpolator;

constexpr double pi = 3.14159265358979323846;

Mesh from_soup(const CAR::Polygon_soup& soup) {
  Mesh m{soup.points, {}};
  for (const auto& p : soup.polygons) m.triangles.push_back({{p[0], p[1], p[2]}});
  return m;
}

Mesh sphere(const Vec3& centre, double radius, int subdivisions) {
  return from_soup(CAR::make_icosphere(centre, radius, subdivisions));
}

void append(Mesh& into, const Mesh& part) {
  const std::size_t offset = into.vertices.size();
  into.vertices.insert(into.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (Triangle t : part.triangles) {
    for (std::size_t& v : t) v += offset;
    into.triangles.push_back(t);
  }
}

// The boundary of a union of voxels of side `h` in an n^3 grid from the
// origin, every face split into two triangles, oriented outward; vertices
// are the lattice points, shared. Closed and edge-manifold unless two voxels
// share only an edge.
Mesh voxel_surface(const std::function<bool(int, int, int)>& filled, int n, double h) {
  Mesh m;
  const int l = n + 1;
  for (int k = 0; k < l; ++k)
    for (int j = 0; j < l; ++j)
      for (int i = 0; i < l; ++i) m.vertices.push_back({{i * h, j * h, k * h}});
  auto id = [l](const std::array<int, 3>& c) { return std::size_t((c[2] * l + c[1]) * l + c[0]); };
  auto is_filled = [&](std::array<int, 3> c) {
    for (int a = 0; a < 3; ++a)
      if (c[a] < 0 || c[a] >= n) return false;
    return filled(c[0], c[1], c[2]);
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        if (!filled(i, j, k)) continue;
        for (int a = 0; a < 3; ++a)
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> next{{i, j, k}};
            next[a] += side == 0 ? -1 : 1;
            if (is_filled(next)) continue;
            // the face's corners, counterclockwise about +e_a
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            std::array<int, 3> p{{i, j, k}};
            p[a] += side;
            std::array<std::size_t, 4> q;
            for (int corner = 0; corner < 4; ++corner) {
              std::array<int, 3> v = p;
              v[b] += corner == 1 || corner == 2;
              v[c] += corner >= 2;
              q[corner] = id(v);
            }
            if (side == 0) std::swap(q[1], q[3]);  // facing -e_a
            m.triangles.push_back({{q[0], q[1], q[2]}});
            m.triangles.push_back({{q[0], q[2], q[3]}});
          }
      }
  return m;
}

// [0, 2] x [0, 2] x [0, 1] without its quarter [1, 2] x [1, 2] x [0, 1]
Mesh l_shape(int per_unit) {
  return voxel_surface(
      [per_unit](int i, int j, int k) { return k < per_unit && (i < per_unit || j < per_unit); },
      2 * per_unit, 1.0 / per_unit);
}

// signed distance to the L shape's boundary planes, positive inside; only
// its sign and whether it exceeds a margin are used
double l_shape_depth(const Vec3& p) {
  const double in_box = std::min({p[0], 2 - p[0], p[1], 2 - p[1], p[2], 1 - p[2]});
  const double out_of_notch = std::max(1 - p[0], 1 - p[1]);
  return std::min(in_box, out_of_notch);
}

// the torus of radii `big` and `small` about the z axis
Mesh torus(double big, double small, int segments, int tube_segments) {
  Mesh m;
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < tube_segments; ++j) {
      const double u = 2 * pi * i / segments, v = 2 * pi * j / tube_segments;
      m.vertices.push_back({{(big + small * std::cos(v)) * std::cos(u),
                             (big + small * std::cos(v)) * std::sin(u), small * std::sin(v)}});
    }
  auto id = [&](int i, int j) {
    return std::size_t((i % segments) * tube_segments + j % tube_segments);
  };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < tube_segments; ++j) {
      m.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      m.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return signed_volume(m) < 0 ? reversed(m) : m;
}

double torus_depth(const Vec3& p, double big, double small) {
  return small - std::hypot(std::hypot(p[0], p[1]) - big, p[2]);
}

Vec3 random_in(std::mt19937& rng, const Vec3& lo, const Vec3& hi) {
  Vec3 p;
  for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
  return p;
}

// `count` random points of the box [lo, hi] at which `depth` exceeds `margin`
std::vector<Vec3> random_points(const std::function<double(const Vec3&)>& depth, double margin,
                                const Vec3& lo, const Vec3& hi, std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Vec3> points;
  while (points.size() < count) {
    const Vec3 p = random_in(rng, lo, hi);
    if (depth(p) > margin) points.push_back(p);
  }
  return points;
}

// The winding number by the sum of exact solid angles (the half-angle form
// of Van Oosterom & Strackee, written independently of the library's).
double brute_force_winding_number(const Mesh& m, const Vec3& x) {
  double total = 0;
  for (const Triangle& t : m.triangles) {
    const Vec3 a = sub(m.vertices[t[0]], x), b = sub(m.vertices[t[1]], x),
               c = sub(m.vertices[t[2]], x);
    const double la = norm(a), lb = norm(b), lc = norm(c);
    total += 2 * std::atan2(dot(a, cross(b, c)),
                            la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb);
  }
  return total / (4 * pi);
}

// the exact mean value interpolation of `f` at `x`
double exact_interpolation(const Mesh& m, const std::vector<double>& f, const Vec3& x) {
  std::vector<double> w;
  CAR::mean_value_coordinates_3(m.vertices, m.triangles, x, w);
  double s = 0;
  for (std::size_t i = 0; i < w.size(); ++i) s += w[i] * f[i];
  return s;
}

std::vector<double> linear_values(const Mesh& m, const Vec3& gradient, double constant) {
  std::vector<double> f;
  for (const Vec3& v : m.vertices) f.push_back(dot(gradient, v) + constant);
  return f;
}

std::vector<double> smooth_values(const Mesh& m) {
  std::vector<double> f;
  for (const Vec3& v : m.vertices)
    f.push_back(0.5 + 0.5 * std::sin(3 * v[0]) * std::cos(2 * v[1] + 1.5 * v[2]));
  return f;
}

std::vector<double> random_values(const Mesh& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> f(m.vertices.size());
  for (double& v : f) v = std::uniform_real_distribution<double>(0, 1)(rng);
  return f;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

std::size_t count(const std::vector<bool>& flags) {
  return std::size_t(std::count(flags.begin(), flags.end(), true));
}

const Vec3 origin{{0, 0, 0}};

// Error bounds of the default theta (0.5), 1.5 to 2 times the worst measured
// below (the printed lines give the values; 6.4e-3 for the winding numbers,
// 2.6e-3 for the interpolation): on meshes of 1280 to 9216 triangles, at
// random points at least 0.01 from the surface for the winding numbers and
// 0.001 for the interpolation, of values of range 1 to 2.
constexpr double winding_tolerance = 1e-2;
constexpr double interpolation_tolerance = 5e-3;

// ---------------------------------------------------------------------------
// closed components

TEST(ClosedComponents, IcosphereIsClosed) {
  const Mesh m = sphere(origin, 1, 3);
  const auto c = CAR::closed_components(m.vertices, m.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 1u);
  EXPECT_TRUE(c.component_is_closed[0]);
  EXPECT_FALSE(c.component_is_inward[0]);
  EXPECT_EQ(count(c.triangle_is_closed), m.triangles.size());
  EXPECT_EQ(CAR::outward_closed_triangles(m.vertices, m.triangles), m.triangles);
}

TEST(ClosedComponents, IcosphereWithHoleIsOpen) {
  Mesh m = sphere(origin, 1, 3);
  m.triangles.erase(m.triangles.begin() + 17);
  const auto c = CAR::closed_components(m.vertices, m.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 1u);
  EXPECT_FALSE(c.component_is_closed[0]);
  EXPECT_EQ(count(c.triangle_is_closed), 0u);
  EXPECT_TRUE(CAR::outward_closed_triangles(m.vertices, m.triangles).empty());
}

TEST(ClosedComponents, OnlyTheBoxOfBoxAndOpenGrid) {
  Mesh m = from_soup(CAR::make_box({{{0, 0, 0}}, {{1, 1, 1}}}, 0.25));
  const std::size_t box_triangles = m.triangles.size();
  Mesh grid;  // a flat 5 x 5 grid of split squares beside the box
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 5; ++i) grid.vertices.push_back({{2 + 0.2 * i, 0.2 * j, 0.5}});
  for (std::size_t j = 0; j < 5; ++j)
    for (std::size_t i = 0; i < 5; ++i) {
      const std::size_t v = j * 6 + i;
      grid.triangles.push_back({{v, v + 1, v + 7}});
      grid.triangles.push_back({{v, v + 7, v + 6}});
    }
  append(m, grid);
  const auto c = CAR::closed_components(m.vertices, m.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 2u);
  EXPECT_TRUE(c.component_is_closed[0]);
  EXPECT_FALSE(c.component_is_closed[1]);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    EXPECT_EQ(c.component_of_triangle[t], t < box_triangles ? 0u : 1u);
    EXPECT_EQ(c.triangle_is_closed[t], t < box_triangles) << "triangle " << t;
  }
  EXPECT_EQ(CAR::outward_closed_triangles(m.vertices, m.triangles).size(), box_triangles);
}

// An inward-oriented closed component counts as closed, is flagged inward,
// and outward_closed_triangles() reverses it (and only it).
TEST(ClosedComponents, InwardSphereIsClosedAndReversed) {
  Mesh m = sphere(origin, 1, 2);
  append(m, reversed(sphere({{3, 0, 0}}, 1, 2)));
  const auto c = CAR::closed_components(m.vertices, m.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 2u);
  EXPECT_TRUE(c.component_is_closed[0] && c.component_is_closed[1]);
  EXPECT_FALSE(c.component_is_inward[0]);
  EXPECT_TRUE(c.component_is_inward[1]);
  EXPECT_EQ(count(c.triangle_is_closed), m.triangles.size());

  Mesh outward = m;
  outward.triangles = CAR::outward_closed_triangles(m.vertices, m.triangles);
  ASSERT_EQ(outward.triangles.size(), m.triangles.size());
  const std::size_t half = m.triangles.size() / 2;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    Triangle expected = m.triangles[t];
    if (t >= half) std::swap(expected[1], expected[2]);
    EXPECT_EQ(outward.triangles[t], expected);
  }
  const Interpolator interpolator(outward.vertices, outward.triangles);
  EXPECT_NEAR(interpolator.winding_number({{0, 0, 0}}), 1, winding_tolerance);
  EXPECT_NEAR(interpolator.winding_number({{3, 0, 0}}), 1, winding_tolerance);

  // as documented, a hollow ball (inner sphere facing the cavity) becomes
  // two solids: its cavity counts twice
  Mesh shell = sphere(origin, 1, 2);
  append(shell, reversed(sphere(origin, 0.5, 2)));
  const Interpolator solids(shell.vertices,
                            CAR::outward_closed_triangles(shell.vertices, shell.triangles));
  EXPECT_NEAR(solids.winding_number({{0, 0, 0}}), 2, winding_tolerance);
  EXPECT_NEAR(solids.winding_number({{0.75, 0, 0}}), 1, winding_tolerance);
}

// Non-manifold input: decided to be open as a whole (an edge shared by more
// than two triangles bounds no solid reliably); surfaces touching only at a
// vertex are closed.
TEST(ClosedComponents, NonManifoldEdgesAreOpenTouchingAtVertexIsClosed) {
  // two voxels sharing an edge: that edge has four triangles
  const Mesh edge = voxel_surface(
      [](int i, int j, int k) { return k == 0 && ((i == 0 && j == 0) || (i == 1 && j == 1)); }, 2,
      1);
  auto c = CAR::closed_components(edge.vertices, edge.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 1u);
  EXPECT_FALSE(c.component_is_closed[0]);
  EXPECT_EQ(count(c.triangle_is_closed), 0u);

  // a fin on a box: a box edge with three triangles, fin edges with one
  Mesh fin = from_soup(CAR::make_box({{{0, 0, 0}}, {{1, 1, 1}}}));
  const std::size_t box_triangles = fin.triangles.size();
  const Triangle& first = fin.triangles[0];
  fin.vertices.push_back({{-1, -1, -1}});
  fin.triangles.push_back({{first[0], first[1], fin.vertices.size() - 1}});
  c = CAR::closed_components(fin.vertices, fin.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 1u);
  EXPECT_FALSE(c.component_is_closed[0]);
  EXPECT_EQ(count(c.triangle_is_closed), 0u);
  fin.triangles.resize(box_triangles);
  EXPECT_EQ(count(CAR::closed_components(fin.vertices, fin.triangles).triangle_is_closed),
            box_triangles);

  // a triangle repeated with the same orientation: its edges are not paired
  Mesh twice = sphere(origin, 1, 1);
  twice.triangles.push_back(twice.triangles[5]);
  EXPECT_FALSE(CAR::closed_components(twice.vertices, twice.triangles).component_is_closed[0]);

  // one triangle reversed: its edges are used twice in the same direction
  Mesh flipped = sphere(origin, 1, 1);
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_FALSE(CAR::closed_components(flipped.vertices, flipped.triangles).component_is_closed[0]);

  // two voxels sharing only a corner: one component, closed
  const Mesh corner = voxel_surface(
      [](int i, int j, int k) {
        return (i == 0 && j == 0 && k == 0) || (i == 1 && j == 1 && k == 1);
      },
      2, 1);
  c = CAR::closed_components(corner.vertices, corner.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 1u);
  EXPECT_TRUE(c.component_is_closed[0]);
  EXPECT_EQ(count(c.triangle_is_closed), corner.triangles.size());
}

// A triangle with a repeated vertex is ignored: the rest stays closed.
TEST(ClosedComponents, RepeatedVertexTriangleIsIgnored) {
  Mesh m = sphere(origin, 1, 1);
  const Triangle first = m.triangles[0];
  m.triangles.push_back({{first[0], first[0], first[1]}});
  const auto c = CAR::closed_components(m.vertices, m.triangles);
  ASSERT_EQ(c.component_is_closed.size(), 1u);
  EXPECT_TRUE(c.component_is_closed[0]);
  EXPECT_EQ(count(c.triangle_is_closed), m.triangles.size() - 1);
  EXPECT_FALSE(c.triangle_is_closed.back());
}

// ---------------------------------------------------------------------------
// winding numbers

struct Winding_check {
  double fast_vs_exact = 0;
  double fast_vs_analytic = 0;
  std::size_t points = 0;
};

Winding_check check_winding(const std::string& name, const Mesh& m,
                            const std::function<double(const Vec3&)>& depth, double margin,
                            const Vec3& lo, const Vec3& hi, std::size_t count) {
  const Interpolator fast(m.vertices, m.triangles);
  std::mt19937 rng(7);
  std::vector<Vec3> points;
  while (points.size() < count) {
    const Vec3 p = random_in(rng, lo, hi);
    if (std::abs(depth(p)) > margin) points.push_back(p);
  }
  const std::vector<double> w = fast.winding_numbers(points);
  Winding_check r;
  r.points = points.size();
  std::size_t inside = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double expected = depth(points[i]) > 0 ? 1 : 0;
    inside += depth(points[i]) > 0;
    r.fast_vs_analytic = std::max(r.fast_vs_analytic, std::abs(w[i] - expected));
    r.fast_vs_exact =
        std::max(r.fast_vs_exact, std::abs(w[i] - brute_force_winding_number(m, points[i])));
    EXPECT_EQ(w[i] > 0.5, expected == 1) << name << " at " << points[i][0] << " " << points[i][1]
                                         << " " << points[i][2] << ": " << w[i];
  }
  std::printf(
      "[ %-30s ] %zu triangles, %zu points (%zu inside, margin %g): max |fast - exact| "
      "%.2e, max |fast - analytic| %.2e\n",
      name.c_str(), m.triangles.size(), r.points, inside, margin, r.fast_vs_exact,
      r.fast_vs_analytic);
  return r;
}

TEST(WindingNumber, Sphere) {
  const Mesh m = sphere(origin, 1, 3);  // vertices at radius 1, faces beyond 0.995
  const auto r = check_winding(
      "winding: sphere", m, [](const Vec3& p) { return 1 - norm(p); }, 0.01, {{-1.5, -1.5, -1.5}},
      {{1.5, 1.5, 1.5}}, 3000);
  EXPECT_LE(r.fast_vs_exact, winding_tolerance);
}

TEST(WindingNumber, NonConvexLShape) {
  const Mesh m = l_shape(8);
  const auto r = check_winding("winding: L shape", m, l_shape_depth, 0.01, {{-0.3, -0.3, -0.3}},
                               {{2.3, 2.3, 1.3}}, 3000);
  EXPECT_LE(r.fast_vs_exact, winding_tolerance);
}

TEST(WindingNumber, NonConvexTorus) {
  const Mesh m = torus(1, 0.4, 64, 32);  // chords within 0.004 of the torus
  const auto r = check_winding(
      "winding: torus", m, [](const Vec3& p) { return torus_depth(p, 1, 0.4); }, 0.01,
      {{-1.6, -1.6, -0.6}}, {{1.6, 1.6, 0.6}}, 3000);
  EXPECT_LE(r.fast_vs_exact, winding_tolerance);
}

TEST(WindingNumber, TwoDisjointSpheres) {
  Mesh m = sphere({{-1.2, 0, 0}}, 1, 3);
  append(m, sphere({{1.5, 0.3, 0}}, 0.8, 3));
  const auto depth = [](const Vec3& p) {
    return std::max(1 - norm(sub(p, {{-1.2, 0, 0}})), 0.8 - norm(sub(p, {{1.5, 0.3, 0}})));
  };
  const auto r = check_winding("winding: two spheres", m, depth, 0.01, {{-2.5, -1.2, -1.2}},
                               {{2.5, 1.2, 1.2}}, 3000);
  EXPECT_LE(r.fast_vs_exact, winding_tolerance);
}

// Overlapping components add up: 2 where both spheres are.
TEST(WindingNumber, OverlappingSpheresCountTwice) {
  Mesh m = sphere({{-0.5, 0, 0}}, 1, 3);
  append(m, sphere({{0.5, 0, 0}}, 1, 3));
  const Interpolator fast(m.vertices, m.triangles);
  EXPECT_NEAR(fast.winding_number({{0, 0, 0}}), 2, winding_tolerance);
  EXPECT_NEAR(fast.winding_number({{-1.2, 0, 0}}), 1, winding_tolerance);
  EXPECT_NEAR(fast.winding_number({{0, 0, 1.5}}), 0, winding_tolerance);
}

// The orientation is found from the enclosed volume; the hierarchy does not
// depend on it, so the fast results agree to rounding too.
TEST(WindingNumber, InwardOrientationGivesTheSame) {
  const Mesh m = torus(1, 0.4, 64, 32);
  const std::vector<Vec3> points = random_points([](const Vec3&) { return 1.0; }, 0,
                                                 {{-1.5, -1.5, -0.5}}, {{1.5, 1.5, 0.5}}, 500, 3);
  const std::vector<double> f = smooth_values(m);
  for (double theta : {0.0, Interpolator::default_theta}) {
    const Interpolator outward(m.vertices, m.triangles, theta);
    const Interpolator inward(m.vertices, reversed(m).triangles, theta);
    EXPECT_LE(max_abs_difference(outward.winding_numbers(points), inward.winding_numbers(points)),
              1e-12);
    const std::vector<Vec3> inside =
        random_points([](const Vec3& p) { return torus_depth(p, 1, 0.4); }, 0.01,
                      {{-1.4, -1.4, -0.4}}, {{1.4, 1.4, 0.4}}, 200, 4);
    EXPECT_LE(max_abs_difference(outward.interpolate(inside, f), inward.interpolate(inside, f)),
              1e-12);
  }
}

// Exactly on the surface the winding number is finite: 0 or 1 on a face,
// the fraction of a small ball about a vertex that lies inside at a vertex
// (the triangles at the vertex count 0), as the exact sum gives. Just inside
// or outside it is right.
TEST(WindingNumber, OnAndNearTheSurface) {
  const Mesh m = sphere(origin, 1, 3);
  const Interpolator fast(m.vertices, m.triangles);
  for (std::size_t t = 0; t < m.triangles.size(); t += 7) {
    const Vec3& a = m.vertices[m.triangles[t][0]];
    const double at_vertex = fast.winding_number(a);
    ASSERT_TRUE(std::isfinite(at_vertex));
    EXPECT_NEAR(at_vertex, brute_force_winding_number(m, a), winding_tolerance);
    Vec3 centroid{{0, 0, 0}};
    for (std::size_t v : m.triangles[t])
      for (int k = 0; k < 3; ++k) centroid[k] += m.vertices[v][k] / 3;
    const double on_face = fast.winding_number(centroid);
    ASSERT_TRUE(std::isfinite(on_face));
    EXPECT_NEAR(on_face, std::round(on_face), winding_tolerance);
    EXPECT_TRUE(std::round(on_face) == 0 || std::round(on_face) == 1);
    for (double delta : {1e-12, 1e-9, 1e-6, 1e-3}) {
      Vec3 in, out;
      for (int k = 0; k < 3; ++k) {
        in[k] = centroid[k] * (1 - delta);
        out[k] = centroid[k] * (1 + delta);
      }
      EXPECT_NEAR(fast.winding_number(in), 1, winding_tolerance) << delta;
      EXPECT_NEAR(fast.winding_number(out), 0, winding_tolerance) << delta;
    }
  }
}

// ---------------------------------------------------------------------------
// mean value interpolation

// With theta = 0 every triangle is exact: the result is that of
// mean_value_coordinates_3() up to rounding.
// A closed test mesh, the signed depth of a point inside it (positive
// inside) and a box around it, for sampling.
struct Closed_case {
  std::string name;
  Mesh mesh;
  std::function<double(const Vec3&)> depth;
  Vec3 lo, hi;
};

TEST(MeanValueInterpolation, ThetaZeroEqualsExact) {
  const std::vector<Closed_case> cases = {{"sphere",
                                    sphere({{0.1, -0.2, 0.3}}, 1.3, 2),
                                    [](const Vec3& p) {
                                      return 1.3 - norm(sub(p, {{0.1, -0.2, 0.3}}));
                                    },
                                    {{-1.5, -1.5, -1.5}},
                                    {{1.7, 1.7, 1.7}}},
                                   {"L shape", l_shape(3), l_shape_depth, {{0, 0, 0}}, {{2, 2, 1}}},
                                   {"torus",
                                    torus(1, 0.4, 24, 12),
                                    [](const Vec3& p) { return torus_depth(p, 1, 0.4); },
                                    {{-1.4, -1.4, -0.4}},
                                    {{1.4, 1.4, 0.4}}}};
  for (const Closed_case& c : cases) {
    const Interpolator exact(c.mesh.vertices, c.mesh.triangles, 0.0);
    // inside points; outside only for the sphere, where sum_j w_j < 0 stays
    // away from 0
    std::vector<Vec3> points = random_points(c.depth, 0.05, c.lo, c.hi, 200, 11);
    if (c.name == "sphere") {
      const auto outside = random_points([&](const Vec3& p) { return -c.depth(p); }, 0.05,
                                         {{-3, -3, -3}}, {{3, 3, 3}}, 100, 12);
      points.insert(points.end(), outside.begin(), outside.end());
    }
    const std::vector<std::vector<double>> values = {smooth_values(c.mesh),
                                                     random_values(c.mesh, 5)};
    const auto result = exact.interpolate(points, values);
    double error = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
      for (std::size_t i = 0; i < points.size(); ++i)
        error = std::max(
            error, std::abs(result[k][i] - exact_interpolation(c.mesh, values[k], points[i])));
    std::printf("[ %-30s ] theta = 0 vs mean_value_coordinates_3: max difference %.2e\n",
                ("interpolation: " + c.name).c_str(), error);
    EXPECT_LE(error, 1e-12) << c.name;
  }
}

// Linear functions are reproduced inside closed meshes: exactly (to rounding)
// by the exact path, within the far-field error by the fast one.
TEST(MeanValueInterpolation, LinearPrecision) {
  const std::vector<Closed_case> cases = {{"sphere",
                                    sphere(origin, 1, 4),
                                    [](const Vec3& p) { return 1 - norm(p); },
                                    {{-1, -1, -1}},
                                    {{1, 1, 1}}},
                                   {"L shape", l_shape(8), l_shape_depth, {{0, 0, 0}}, {{2, 2, 1}}},
                                   {"torus",
                                    torus(1, 0.4, 64, 32),
                                    [](const Vec3& p) { return torus_depth(p, 1, 0.4); },
                                    {{-1.4, -1.4, -0.4}},
                                    {{1.4, 1.4, 0.4}}}};
  const Vec3 gradient{{0.3, -0.7, 0.5}};
  for (const Closed_case& c : cases) {
    const std::vector<Vec3> points = random_points(c.depth, 0.01, c.lo, c.hi, 300, 21);
    const std::vector<double> f = linear_values(c.mesh, gradient, 0.25);
    double exact_error = 0, fast_error = 0;
    const auto exact = Interpolator(c.mesh.vertices, c.mesh.triangles, 0.0).interpolate(points, f);
    const auto fast = Interpolator(c.mesh.vertices, c.mesh.triangles).interpolate(points, f);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = dot(gradient, points[i]) + 0.25;
      exact_error = std::max(exact_error, std::abs(exact[i] - expected));
      fast_error = std::max(fast_error, std::abs(fast[i] - expected));
    }
    std::printf("[ %-30s ] %zu triangles: linear function, max error exact %.2e, fast %.2e\n",
                ("interpolation: " + c.name).c_str(), c.mesh.triangles.size(), exact_error,
                fast_error);
    EXPECT_LE(exact_error, 1e-10) << c.name;
    EXPECT_LE(fast_error, interpolation_tolerance) << c.name;
  }
}

// Inside a convex mesh the mean value weights are positive: the
// interpolation of values in [0, 1] stays in [0, 1], and that of a vertex's
// indicator (its mean value coordinate) is positive. The fast path keeps
// this up to its error only (measured here: the smallest coordinate is
// 1.7e-6 both exact and fast, but fast coordinates are off by up to 4e-4).
TEST(MeanValueInterpolation, WithinRangeInsideConvexMesh) {
  const Mesh m = sphere(origin, 1, 3);
  std::vector<std::vector<double>> values = {random_values(m, 8)};
  for (std::size_t v = 0; v < m.vertices.size(); v += 97) {
    values.emplace_back(m.vertices.size(), 0.0);
    values.back()[v] = 1;
  }
  const auto [lo, hi] = std::minmax_element(values[0].begin(), values[0].end());
  const std::vector<Vec3> points = random_points([](const Vec3& p) { return 1 - norm(p); }, 0.005,
                                                 {{-1, -1, -1}}, {{1, 1, 1}}, 500, 31);
  const auto exact = Interpolator(m.vertices, m.triangles, 0.0).interpolate(points, values);
  const auto fast = Interpolator(m.vertices, m.triangles).interpolate(points, values);
  double smallest_coordinate = 1, smallest_fast_coordinate = 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_GE(exact[0][i], *lo - 1e-15);
    EXPECT_LE(exact[0][i], *hi + 1e-15);
    EXPECT_GE(fast[0][i], *lo - interpolation_tolerance);
    EXPECT_LE(fast[0][i], *hi + interpolation_tolerance);
    for (std::size_t k = 1; k < values.size(); ++k) {
      smallest_coordinate = std::min(smallest_coordinate, exact[k][i]);
      smallest_fast_coordinate = std::min(smallest_fast_coordinate, fast[k][i]);
    }
  }
  std::printf("[ %-30s ] smallest coordinate: exact %.2e, fast %.2e\n", "interpolation: convex",
              smallest_coordinate, smallest_fast_coordinate);
  EXPECT_GT(smallest_coordinate, 0);
  EXPECT_GE(smallest_fast_coordinate, -interpolation_tolerance);
}

// The error of the default theta at random interior points, against the
// exact interpolation, for a smooth field and random values in [0, 1].
// Measured: sphere (5120 triangles) 1.4e-3 and 9.1e-4, torus (9216) 1.6e-3
// and 8.3e-4, L shape (4032) 1.3e-3 and 8.6e-4.
TEST(MeanValueInterpolation, FastAgainstExact) {
  const std::vector<Closed_case> cases = {
      {"sphere",
       sphere(origin, 1, 4),
       [](const Vec3& p) { return 1 - norm(p); },
       {{-1, -1, -1}},
       {{1, 1, 1}}},
      {"torus",
       torus(1, 0.4, 96, 48),
       [](const Vec3& p) { return torus_depth(p, 1, 0.4); },
       {{-1.4, -1.4, -0.4}},
       {{1.4, 1.4, 0.4}}},
      {"L shape", l_shape(12), l_shape_depth, {{0, 0, 0}}, {{2, 2, 1}}}};
  for (const Closed_case& c : cases) {
    const std::vector<Vec3> points = random_points(c.depth, 1e-3, c.lo, c.hi, 300, 41);
    const std::vector<std::vector<double>> values = {smooth_values(c.mesh),
                                                     random_values(c.mesh, 9)};
    const auto fast = Interpolator(c.mesh.vertices, c.mesh.triangles).interpolate(points, values);
    double error[2] = {0, 0};
    for (std::size_t k = 0; k < 2; ++k)
      for (std::size_t i = 0; i < points.size(); ++i)
        error[k] = std::max(
            error[k], std::abs(fast[k][i] - exact_interpolation(c.mesh, values[k], points[i])));
    std::printf(
        "[ %-30s ] %zu triangles, %zu interior points: max |fast - exact| smooth %.2e, "
        "random %.2e\n",
        ("interpolation: " + c.name).c_str(), c.mesh.triangles.size(), points.size(), error[0],
        error[1]);
    EXPECT_LE(error[0], interpolation_tolerance) << c.name;
    EXPECT_LE(error[1], interpolation_tolerance) << c.name;
  }
}

// The far-field expansion is of second order (Hessian term, with the
// triangles' own second moments and the variation of the values over them):
// the error falls fast with theta. Measured on the torus of 9216 triangles,
// 400 interior points, values a step (0 or 1 by the sign of x - 0.3), at
// theta 0.125: winding numbers 5.2e-6, interpolation 2.4e-6; without the
// triangles' second moments 6.0e-5 and 1.7e-5, without the values'
// variation over the triangles 2.7e-5 for the interpolation, without the
// Hessian term 4.1e-4 and 1.2e-4.
TEST(MeanValueInterpolation, ExpansionIsOfSecondOrder) {
  const Mesh m = torus(1, 0.4, 96, 48);
  const std::vector<Vec3> points =
      random_points([](const Vec3& p) { return torus_depth(p, 1, 0.4); }, 1e-3,
                    {{-1.4, -1.4, -0.4}}, {{1.4, 1.4, 0.4}}, 400, 61);
  std::vector<double> step;
  for (const Vec3& v : m.vertices) step.push_back(v[0] > 0.3 ? 1 : 0);
  const Interpolator exact(m.vertices, m.triangles, 0.0), fast(m.vertices, m.triangles, 0.125);
  const double winding_error =
      max_abs_difference(fast.winding_numbers(points), exact.winding_numbers(points));
  const double interpolation_error =
      max_abs_difference(fast.interpolate(points, step), exact.interpolate(points, step));
  std::printf("[ %-30s ] theta 0.125: max error winding %.2e, interpolation %.2e\n",
              "expansion order", winding_error, interpolation_error);
  EXPECT_LE(winding_error, 2e-5);
  EXPECT_LE(interpolation_error, 1e-5);
}

// At a vertex: its value; on a face: the linear interpolation over it; just
// off it: close to that, never NaN or infinite.
TEST(MeanValueInterpolation, OnAndNearTheSurface) {
  const Mesh m = sphere(origin, 1, 3);
  const std::vector<double> f = smooth_values(m);
  const Interpolator fast(m.vertices, m.triangles);
  std::vector<Vec3> vertices, centroids, near;
  std::vector<double> vertex_values, centroid_values;
  for (std::size_t t = 0; t < m.triangles.size(); t += 5) {
    const Triangle& tri = m.triangles[t];
    vertices.push_back(m.vertices[tri[0]]);
    vertex_values.push_back(f[tri[0]]);
    Vec3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = (m.vertices[tri[0]][k] + m.vertices[tri[1]][k] + m.vertices[tri[2]][k]) / 3;
    centroids.push_back(c);
    centroid_values.push_back((f[tri[0]] + f[tri[1]] + f[tri[2]]) / 3);
  }
  EXPECT_EQ(fast.interpolate(vertices, f), vertex_values);
  EXPECT_LE(max_abs_difference(fast.interpolate(centroids, f), centroid_values), 1e-12);

  double worst = 0;
  for (double delta : {1e-15, 1e-12, 1e-9, 1e-6, 1e-3})
    for (double side : {-1.0, 1.0}) {
      std::vector<Vec3> points;
      for (const Vec3& c : centroids)
        points.push_back(
            {{c[0] * (1 + side * delta), c[1] * (1 + side * delta), c[2] * (1 + side * delta)}});
      const auto result = fast.interpolate(points, f);
      for (std::size_t i = 0; i < points.size(); ++i) {
        ASSERT_TRUE(std::isfinite(result[i])) << delta << " " << side;
        worst = std::max(worst, std::abs(result[i] - centroid_values[i]));
      }
    }
  std::printf("[ %-30s ] max |f - f(face centroid)| within 1e-3 of the surface: %.2e\n",
              "interpolation: near surface", worst);
  EXPECT_LE(worst, interpolation_tolerance);
}

// Several arrays in one call give what one call per array gives, whatever
// the number of threads.
TEST(MeanValueInterpolation, BatchIsDeterministic) {
  Mesh m = torus(1, 0.4, 64, 32);
  append(m, sphere({{0, 0, 1.5}}, 0.5, 3));
  const Interpolator fast(m.vertices, m.triangles);
  const std::vector<Vec3> points = random_points([](const Vec3&) { return 1.0; }, 0,
                                                 {{-1.5, -1.5, -0.5}}, {{1.5, 1.5, 2}}, 4000, 51);
  const std::vector<std::vector<double>> values = {smooth_values(m), random_values(m, 2),
                                                   linear_values(m, {{1, 2, 3}}, 0)};
  std::vector<std::vector<double>> one_thread;
  std::vector<double> winding_one_thread;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one_thread = fast.interpolate(points, values);
    winding_one_thread = fast.winding_numbers(points);
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  EXPECT_EQ(fast.interpolate(points, values), one_thread);
  EXPECT_EQ(fast.winding_numbers(points), winding_one_thread);
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(fast.interpolate(points, values[k]), one_thread[k]);
  for (std::size_t i = 0; i < points.size(); i += 97)
    EXPECT_EQ(fast.winding_number(points[i]), winding_one_thread[i]);
  EXPECT_EQ(CAR::mean_value_interpolation(m.vertices, m.triangles, points, values[0]),
            one_thread[0]);
}

TEST(MeanValueInterpolation, RejectsBadInput) {
  const Mesh m = sphere(origin, 1, 0);
  EXPECT_THROW(Interpolator(m.vertices, {}), std::invalid_argument);
  EXPECT_THROW(Interpolator(m.vertices, m.triangles, 1.0), std::invalid_argument);
  EXPECT_THROW(Interpolator(m.vertices, m.triangles, -0.1), std::invalid_argument);
}

}  // namespace
