// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

const double pi = 3.14159265358979323846;

using Profile = std::vector<std::array<double, 2>>;

Vec3 unit(const Vec3& p) {
  const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  return {{p[0] / norm, p[1] / norm, p[2] / norm}};
}

void add_triangle(Polygon_soup& soup, std::size_t a, std::size_t b, std::size_t c) {
  soup.polygons.push_back({a, b, c});
}

// Revolves (radius, height) pairs around the line through `centre` along
// `axis`; see make_surface_of_revolution for the orientation rule.
// `caller` names the public function in error messages.
Polygon_soup revolve(const Vec3& centre, int axis, const Profile& profile, int segments,
                     const std::string& caller) {
  auto fail = [&](const std::string& why) { throw std::invalid_argument(caller + ": " + why); };
  if (axis < 0 || axis > 2) fail("axis must be 0, 1 or 2");
  if (segments < 3) fail("fewer than 3 segments");
  if (profile.size() < 2) fail("fewer than 2 profile points");
  for (std::size_t j = 0; j < profile.size(); ++j) {
    if (!(profile[j][0] > 0)) fail("non-positive radius");
    if (j > 0 && profile[j] == profile[j - 1]) fail("repeated profile point");
  }
  // u x v = axis direction, so a profile climbing at constant radius faces outward
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const std::size_t n = std::size_t(segments), m = profile.size();
  Polygon_soup soup;
  soup.points.reserve(n * m + 2);
  for (const auto& [radius, height] : profile)
    for (std::size_t k = 0; k < n; ++k) {
      const double angle = 2 * pi * double(k) / double(n);
      Vec3 p = centre;
      p[axis] += height;
      p[u] += radius * std::cos(angle);
      p[v] += radius * std::sin(angle);
      soup.points.push_back(p);
    }
  auto ring = [n](std::size_t j, std::size_t k) { return j * n + k % n; };
  for (std::size_t j = 0; j + 1 < m; ++j)
    for (std::size_t k = 0; k < n; ++k) {
      add_triangle(soup, ring(j, k), ring(j, k + 1), ring(j + 1, k + 1));
      add_triangle(soup, ring(j, k), ring(j + 1, k + 1), ring(j + 1, k));
    }
  for (const std::size_t end : {std::size_t(0), m - 1}) {
    Vec3 c = centre;
    c[axis] += profile[end][1];
    const std::size_t hub = soup.points.size();
    soup.points.push_back(c);
    for (std::size_t k = 0; k < n; ++k) {
      if (end == 0)
        add_triangle(soup, hub, ring(end, k + 1), ring(end, k));
      else
        add_triangle(soup, hub, ring(end, k), ring(end, k + 1));
    }
  }
  return soup;
}

using Midpoints = std::map<std::pair<std::size_t, std::size_t>, std::size_t>;

// the midpoint of edge ab projected on the unit sphere, created once per edge
std::size_t add_midpoint(Polygon_soup& soup, Midpoints& midpoints, std::size_t a, std::size_t b) {
  const std::pair<std::size_t, std::size_t> key = std::minmax(a, b);
  const auto found = midpoints.find(key);
  if (found != midpoints.end()) return found->second;
  const Vec3& p = soup.points[a];
  const Vec3& q = soup.points[b];
  soup.points.push_back(unit({{p[0] + q[0], p[1] + q[1], p[2] + q[2]}}));
  return midpoints[key] = soup.points.size() - 1;
}

// Number of grid segments along an extent; the tolerance keeps 2 / 0.05 at 40.
int segments_along(double extent, double cell_size) {
  if (cell_size == 0) return 1;
  return std::max(1, int(std::ceil(extent / cell_size - 1e-9)));
}

void add_part(Scene& scene, const std::string& name, bool important, const Polygon_soup& part) {
  scene.part_of_vertex.insert(scene.part_of_vertex.end(), part.points.size(),
                              scene.part_names.size());
  scene.part_names.push_back(name);
  scene.part_is_important.push_back(important);
  append(scene.soup, part);
}

Axis_box box(double x0, double x1, double y0, double y1, double z0, double z1) {
  return Axis_box{{{x0, y0, z0}}, {{x1, y1, z1}}};
}

}  // namespace

std::vector<std::size_t> Scene::important_vertices() const {
  std::vector<std::size_t> ids;
  for (std::size_t v = 0; v < part_of_vertex.size(); ++v)
    if (part_is_important[part_of_vertex[v]]) ids.push_back(v);
  return ids;
}

std::vector<std::size_t> Scene::part_vertices(const std::string& name) const {
  const auto part = std::find(part_names.begin(), part_names.end(), name);
  if (part == part_names.end()) throw std::invalid_argument("no part called " + name);
  std::vector<std::size_t> ids;
  for (std::size_t v = 0; v < part_of_vertex.size(); ++v)
    if (part_of_vertex[v] == std::size_t(part - part_names.begin())) ids.push_back(v);
  return ids;
}

void append(Polygon_soup& into, const Polygon_soup& part) {
  const std::size_t offset = into.points.size();
  into.points.insert(into.points.end(), part.points.begin(), part.points.end());
  for (const auto& polygon : part.polygons) {
    into.polygons.push_back(polygon);
    for (std::size_t& v : into.polygons.back()) v += offset;
  }
}

Polygon_soup make_icosphere(const Vec3& centre, double radius, int subdivisions) {
  if (!(radius > 0)) throw std::invalid_argument("make_icosphere: non-positive radius");
  if (subdivisions < 0) throw std::invalid_argument("make_icosphere: negative subdivisions");
  const double t = (1 + std::sqrt(5.0)) / 2;
  // vertices (0, +-1, +-t) and cyclic permutations: symmetric in each coordinate plane
  Polygon_soup soup;
  soup.points = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  soup.polygons = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& p : soup.points) p = unit(p);
  for (int s = 0; s < subdivisions; ++s) {
    Midpoints midpoints;
    std::vector<std::vector<std::size_t>> finer;
    finer.reserve(4 * soup.polygons.size());
    for (const auto& f : soup.polygons) {
      const std::size_t a = add_midpoint(soup, midpoints, f[0], f[1]);
      const std::size_t b = add_midpoint(soup, midpoints, f[1], f[2]);
      const std::size_t c = add_midpoint(soup, midpoints, f[2], f[0]);
      finer.push_back({f[0], a, c});
      finer.push_back({f[1], b, a});
      finer.push_back({f[2], c, b});
      finer.push_back({a, b, c});
    }
    soup.polygons = std::move(finer);
  }
  for (Vec3& p : soup.points) {
    const Vec3 d = unit(p);
    for (int a = 0; a < 3; ++a) p[a] = centre[a] + radius * d[a];
  }
  return soup;
}

Polygon_soup make_box(const Axis_box& b, double cell_size) {
  for (int a = 0; a < 3; ++a)
    if (!(b.extent(a) > 0)) throw std::invalid_argument("make_box: empty box");
  if (!(cell_size >= 0)) throw std::invalid_argument("make_box: negative cell size");
  const std::array<int, 3> n{segments_along(b.extent(0), cell_size),
                             segments_along(b.extent(1), cell_size),
                             segments_along(b.extent(2), cell_size)};
  // one coordinate formula per (axis, index), so shared edges weld exactly
  auto coordinate = [&](int axis, int i) {
    return i == n[axis] ? b.max[axis] : b.min[axis] + b.extent(axis) * i / n[axis];
  };
  Polygon_soup soup;
  std::map<std::array<int, 3>, std::size_t> vertex_of;
  auto vertex = [&](const std::array<int, 3>& index) {
    const auto found = vertex_of.find(index);
    if (found != vertex_of.end()) return found->second;
    soup.points.push_back(
        {coordinate(0, index[0]), coordinate(1, index[1]), coordinate(2, index[2])});
    return vertex_of[index] = soup.points.size() - 1;
  };
  for (int a = 0; a < 3; ++a) {
    // e_u x e_v = e_a: counter-clockwise (u, v) quads face +a
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (const int side : {0, n[a]})
      for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[v]; ++j) {
          std::array<std::array<int, 3>, 4> corner;
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            corner[c][a] = side;
            corner[c][u] = i + di[c];
            corner[c][v] = j + dj[c];
          }
          if (side == 0) std::swap(corner[1], corner[3]);
          const std::size_t q0 = vertex(corner[0]), q1 = vertex(corner[1]),
                            q2 = vertex(corner[2]), q3 = vertex(corner[3]);
          add_triangle(soup, q0, q1, q2);
          add_triangle(soup, q0, q2, q3);
        }
  }
  return soup;
}

Polygon_soup make_cylinder(const Vec3& centre, int axis, double radius, double half_length,
                           int segments, int length_segments) {
  if (!(radius > 0) || !(half_length > 0))
    throw std::invalid_argument("make_cylinder: non-positive radius or half length");
  if (length_segments < 1) throw std::invalid_argument("make_cylinder: length_segments < 1");
  Profile profile;
  for (int i = 0; i <= length_segments; ++i)
    // (2i - n) / n is exactly antisymmetric, so the levels mirror exactly
    profile.push_back({radius, half_length * double(2 * i - length_segments) / length_segments});
  return revolve(centre, axis, profile, segments, "make_cylinder");
}

Polygon_soup make_surface_of_revolution(const Vec3& base_centre, const Profile& profile,
                                        int segments) {
  return revolve(base_centre, 2, profile, segments, "make_surface_of_revolution");
}

Scene make_barbell() {
  const double height = 0.45, sphere_radius = 0.35;
  Scene scene;
  add_part(scene, "bar", false, make_cylinder({{0, 0, height}}, 0, 0.08, 1.0, 32, 40));
  add_part(scene, "left_sphere", true, make_icosphere({{-1, 0, height}}, sphere_radius, 3));
  add_part(scene, "right_sphere", true, make_icosphere({{1, 0, height}}, sphere_radius, 3));
  add_part(scene, "mat", false, make_box(box(-1.6, 1.6, -0.6, 0.6, -0.05, 0.0), 0.1));
  return scene;
}

Scene make_table_with_vase() {
  const double top_bottom = 0.7, top_top = 0.76, leg_half = 0.03;
  Scene scene;
  add_part(scene, "table_top", false, make_box(box(-1, 1, -0.6, 0.6, top_bottom, top_top), 0.1));
  const std::pair<const char*, std::array<double, 2>> legs[] = {{"leg_front_left", {{0.9, 0.5}}},
                                                                 {"leg_front_right", {{0.9, -0.5}}},
                                                                 {"leg_rear_left", {{-0.9, 0.5}}},
                                                                 {"leg_rear_right", {{-0.9, -0.5}}}};
  for (const auto& [name, at] : legs)
    add_part(scene, name, false,
             make_box(box(at[0] - leg_half, at[0] + leg_half, at[1] - leg_half, at[1] + leg_half, 0,
                          0.5 * (top_bottom + top_top)),
                      0.1));
  // belly and lip as two bumps over a slim stem
  const double vase_height = 0.5;
  const int profile_intervals = 48;
  Profile profile;
  for (int i = 0; i <= profile_intervals; ++i) {
    const double t = double(i) / profile_intervals;
    const double belly = std::exp(-std::pow((t - 0.32) / 0.24, 2));
    const double lip = std::exp(-std::pow((t - 1.0) / 0.09, 2));
    profile.push_back({0.06 + 0.12 * belly + 0.05 * lip, vase_height * t});
  }
  add_part(scene, "vase", true, make_surface_of_revolution({{0.3, 0, top_top + 0.005}}, profile, 64));
  return scene;
}

Scene make_car() {
  Scene scene;
  add_part(scene, "body", false, make_box(box(-1, 1, -0.45, 0.45, 0.25, 0.75), 0.05));
  add_part(scene, "cabin", false, make_box(box(-0.5, 0.5, -0.38, 0.38, 0.7, 1.05), 0.05));
  const std::pair<const char*, std::array<double, 2>> wheels[] = {
      {"wheel_front_left", {{0.65, 0.535}}},
      {"wheel_front_right", {{0.65, -0.535}}},
      {"wheel_rear_left", {{-0.65, 0.535}}},
      {"wheel_rear_right", {{-0.65, -0.535}}}};
  for (const auto& [name, at] : wheels)
    add_part(scene, name, true, make_cylinder({{at[0], at[1], 0.25}}, 1, 0.22, 0.08, 48, 4));
  return scene;
}

std::vector<std::string> scene_names() { return {"barbell", "table_vase", "car"}; }

Scene make_scene(const std::string& name) {
  if (name == "barbell") return make_barbell();
  if (name == "table_vase") return make_table_with_vase();
  if (name == "car") return make_car();
  std::string valid;
  for (const std::string& n : scene_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown scene '" + name + "' (valid: " + valid + ")");
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
