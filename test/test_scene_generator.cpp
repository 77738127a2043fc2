// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <utility>

namespace car3 = CGAL::Content_aware_resizing_3;
using car3::Polygon_soup;
using car3::Scene;
using car3::Vec3;

namespace {

const double pi = 3.14159265358979323846;

double signed_volume(const Polygon_soup& soup, const std::vector<std::size_t>& triangles) {
  double six_v = 0;
  for (std::size_t f : triangles) {
    const Vec3& a = soup.points[soup.polygons[f][0]];
    const Vec3& b = soup.points[soup.polygons[f][1]];
    const Vec3& c = soup.points[soup.polygons[f][2]];
    six_v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return six_v / 6;
}

std::vector<std::size_t> all_faces(const Polygon_soup& soup) {
  std::vector<std::size_t> faces(soup.polygons.size());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = f;
  return faces;
}

double volume(const Polygon_soup& soup) { return signed_volume(soup, all_faces(soup)); }

// Checks that `faces` form one closed, oriented, genus-0 triangle surface
// without degenerate triangles or coincident vertices.
void expect_closed_sphere_like(const Polygon_soup& soup, const std::vector<std::size_t>& faces,
                               const std::string& what) {
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  std::set<std::size_t> vertices;
  for (std::size_t f : faces) {
    const auto& t = soup.polygons[f];
    ASSERT_EQ(t.size(), 3u) << what << ": face " << f << " is not a triangle";
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(t[k], soup.points.size());
      vertices.insert(t[k]);
      ++directed[{t[k], t[(k + 1) % 3]}];
    }
    const Vec3 &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    EXPECT_GT(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1e-12)
        << what << ": degenerate face " << f;
  }
  std::size_t undirected_edges = 0;
  for (const auto& [edge, count] : directed) {
    // each directed edge exactly once and its opposite exactly once: every
    // undirected edge is shared by two triangles that traverse it oppositely
    EXPECT_EQ(count, 1) << what << ": edge " << edge.first << "-" << edge.second;
    const auto opposite = directed.find({edge.second, edge.first});
    EXPECT_TRUE(opposite != directed.end() && opposite->second == 1)
        << what << ": edge " << edge.first << "-" << edge.second << " is a boundary";
    if (edge.first < edge.second) ++undirected_edges;
  }
  const long euler = long(vertices.size()) - long(undirected_edges) + long(faces.size());
  EXPECT_EQ(euler, 2) << what << ": not a single genus-0 surface";
  EXPECT_GT(signed_volume(soup, faces), 0) << what << ": oriented inward";
  std::vector<Vec3> positions;
  for (std::size_t v : vertices) positions.push_back(soup.points[v]);
  std::sort(positions.begin(), positions.end());
  EXPECT_TRUE(std::adjacent_find(positions.begin(), positions.end()) == positions.end())
      << what << ": two vertices at the same position";
}

double distance(const Vec3& p, const Vec3& q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

// true if `map` sends every point of `from` within 1e-9 of some point of `to`
bool maps_into(const std::vector<Vec3>& from, const std::vector<Vec3>& to,
               const std::function<Vec3(const Vec3&)>& map) {
  for (const Vec3& p : from) {
    const Vec3 q = map(p);
    const bool hit = std::any_of(to.begin(), to.end(),
                                 [&](const Vec3& r) { return distance(q, r) < 1e-9; });
    if (!hit) return false;
  }
  return true;
}

std::vector<Vec3> points_of(const Scene& scene, const std::vector<std::size_t>& ids) {
  std::vector<Vec3> points;
  for (std::size_t v : ids) points.push_back(scene.soup.points[v]);
  return points;
}

std::vector<Vec3> points_of_part(const Scene& scene, const std::string& name) {
  const auto at = std::find(scene.part_names.begin(), scene.part_names.end(), name);
  EXPECT_TRUE(at != scene.part_names.end()) << "no part " << name;
  const std::size_t part = std::size_t(at - scene.part_names.begin());
  std::vector<Vec3> points;
  for (std::size_t v = 0; v < scene.soup.points.size(); ++v)
    if (scene.part_of_vertex[v] == part) points.push_back(scene.soup.points[v]);
  return points;
}

Vec3 reflect_x(const Vec3& p) { return {-p[0], p[1], p[2]}; }
Vec3 reflect_y(const Vec3& p) { return {p[0], -p[1], p[2]}; }

std::vector<std::string> important_names(const Scene& scene) {
  std::vector<std::string> names;
  for (std::size_t p = 0; p < scene.part_names.size(); ++p)
    if (scene.part_is_important[p]) names.push_back(scene.part_names[p]);
  return names;
}

}  // namespace

TEST(SceneShapes, IcosphereVerticesLieOnTheSphere) {
  const Vec3 centre{0.3, -1.2, 2.5};
  for (int s = 0; s <= 3; ++s) {
    const Polygon_soup sphere = car3::make_icosphere(centre, 0.7, s);
    const std::size_t power = std::size_t(1) << (2 * s);
    EXPECT_EQ(sphere.points.size(), 10 * power + 2);
    EXPECT_EQ(sphere.polygons.size(), 20 * power);
    for (const Vec3& p : sphere.points) EXPECT_NEAR(distance(p, centre), 0.7, 1e-12);
    expect_closed_sphere_like(sphere, all_faces(sphere), "icosphere " + std::to_string(s));
  }
  // the inscribed polyhedron approaches the ball from below
  const double ball = 4.0 / 3 * pi * 0.7 * 0.7 * 0.7;
  const double v3 = volume(car3::make_icosphere(centre, 0.7, 3));
  EXPECT_LT(v3, ball);
  EXPECT_GT(v3, 0.98 * ball);
}

TEST(SceneShapes, BoxIsTwelveTrianglesOrAGrid) {
  const car3::Axis_box b{{{-1, 0, 2}}, {{0.5, 0.4, 2.3}}};
  const Polygon_soup plain = car3::make_box(b);
  EXPECT_EQ(plain.points.size(), 8u);
  EXPECT_EQ(plain.polygons.size(), 12u);
  EXPECT_NEAR(volume(plain), 1.5 * 0.4 * 0.3, 1e-12);
  expect_closed_sphere_like(plain, all_faces(plain), "box");

  // 15 x 4 x 3 cells: vertices of the lattice surface, two triangles per face cell
  const Polygon_soup grid = car3::make_box(b, 0.1);
  EXPECT_EQ(grid.points.size(), 16u * 5 * 4 - 14u * 3 * 2);
  EXPECT_EQ(grid.polygons.size(), 4u * (15 * 4 + 4 * 3 + 3 * 15));
  EXPECT_NEAR(volume(grid), 1.5 * 0.4 * 0.3, 1e-12);
  expect_closed_sphere_like(grid, all_faces(grid), "grid box");
  const car3::Axis_box bounds = car3::bounding_box(grid.points);
  EXPECT_EQ(bounds.min, b.min);
  EXPECT_EQ(bounds.max, b.max);

  EXPECT_THROW(car3::make_box(car3::Axis_box{{{0, 0, 0}}, {{1, 0, 1}}}), std::invalid_argument);
  EXPECT_THROW(car3::make_box(b, -1), std::invalid_argument);
}

TEST(SceneShapes, CylinderAlongEachAxisIsAClosedPrism) {
  const double r = 0.3, h = 0.8;
  const int n = 20, levels = 3;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 centre{1, 2, 3};
    const Polygon_soup c = car3::make_cylinder(centre, axis, r, h, n, levels);
    EXPECT_EQ(c.points.size(), std::size_t(n * (levels + 1) + 2));
    EXPECT_EQ(c.polygons.size(), std::size_t(2 * n * levels + 2 * n));
    expect_closed_sphere_like(c, all_faces(c), "cylinder " + std::to_string(axis));
    EXPECT_NEAR(volume(c), 0.5 * n * r * r * std::sin(2 * pi / n) * 2 * h, 1e-12);
    const car3::Axis_box bounds = car3::bounding_box(c.points);
    EXPECT_NEAR(bounds.min[axis], centre[axis] - h, 1e-15);
    EXPECT_NEAR(bounds.max[axis], centre[axis] + h, 1e-15);
    for (const Vec3& p : c.points) {
      Vec3 radial = p;
      radial[axis] = centre[axis];
      const double d = distance(radial, centre);
      EXPECT_TRUE(std::abs(d - r) < 1e-12 || d < 1e-12);
    }
  }
  EXPECT_THROW(car3::make_cylinder({{0, 0, 0}}, 3, r, h, n), std::invalid_argument);
  EXPECT_THROW(car3::make_cylinder({{0, 0, 0}}, 0, r, h, 2), std::invalid_argument);
  EXPECT_THROW(car3::make_cylinder({{0, 0, 0}}, 0, -r, h, n), std::invalid_argument);
  EXPECT_THROW(car3::make_cylinder({{0, 0, 0}}, 0, r, h, n, 0), std::invalid_argument);
}

TEST(SceneShapes, SurfaceOfRevolutionIsClosedAndOutward) {
  // a cone frustum: volume pi h (R^2 + R r + r^2) / 3 in the limit of many segments
  const std::vector<std::array<double, 2>> profile{{{0.5, 0}}, {{0.25, 1}}};
  const Polygon_soup frustum = car3::make_surface_of_revolution({{0, 0, 1}}, profile, 256);
  expect_closed_sphere_like(frustum, all_faces(frustum), "frustum");
  const double exact = pi * (0.25 + 0.125 + 0.0625) / 3;
  EXPECT_NEAR(volume(frustum), exact, 1e-3 * exact);
  const car3::Axis_box bounds = car3::bounding_box(frustum.points);
  EXPECT_DOUBLE_EQ(bounds.min[2], 1);
  EXPECT_DOUBLE_EQ(bounds.max[2], 2);
  EXPECT_THROW(car3::make_surface_of_revolution({{0, 0, 0}}, {{{0.5, 0}}}, 16),
               std::invalid_argument);
  EXPECT_THROW(car3::make_surface_of_revolution({{0, 0, 0}}, {{{0, 0}}, {{0.5, 1}}}, 16),
               std::invalid_argument);
  EXPECT_THROW(car3::make_surface_of_revolution({{0, 0, 0}}, {{{0.5, 0}}, {{0.5, 0}}}, 16),
               std::invalid_argument);
}

TEST(SceneShapes, AppendShiftsIndices) {
  Polygon_soup into = car3::make_box(car3::Axis_box{{{0, 0, 0}}, {{1, 1, 1}}});
  const Polygon_soup part = car3::make_box(car3::Axis_box{{{2, 0, 0}}, {{3, 1, 1}}});
  car3::append(into, part);
  ASSERT_EQ(into.points.size(), 16u);
  ASSERT_EQ(into.polygons.size(), 24u);
  for (std::size_t f = 12; f < 24; ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(into.polygons[f][k], part.polygons[f - 12][k] + 8);
  std::size_t components = 0;
  car3::connected_components(into, &components);
  EXPECT_EQ(components, 2u);
}

class Every_scene : public ::testing::TestWithParam<std::string> {};

TEST_P(Every_scene, PartsAreClosedOutwardAndDisjoint) {
  const Scene scene = car3::make_scene(GetParam());
  const std::size_t parts = scene.part_names.size();
  ASSERT_EQ(scene.part_is_important.size(), parts);
  ASSERT_EQ(scene.part_of_vertex.size(), scene.soup.points.size());
  EXPECT_GE(scene.soup.points.size(), 2000u);
  EXPECT_LE(scene.soup.points.size(), 12000u);

  std::vector<std::vector<std::size_t>> faces_of_part(parts);
  for (std::size_t f = 0; f < scene.soup.polygons.size(); ++f) {
    const auto& t = scene.soup.polygons[f];
    ASSERT_EQ(t.size(), 3u);
    const std::size_t part = scene.part_of_vertex[t[0]];
    ASSERT_LT(part, parts);
    EXPECT_EQ(scene.part_of_vertex[t[1]], part) << "face " << f << " straddles two parts";
    EXPECT_EQ(scene.part_of_vertex[t[2]], part) << "face " << f << " straddles two parts";
    faces_of_part[part].push_back(f);
  }
  for (std::size_t p = 0; p < parts; ++p)
    expect_closed_sphere_like(scene.soup, faces_of_part[p], GetParam() + "/" + scene.part_names[p]);

  // each part is exactly one connected component
  std::size_t components = 0;
  const std::vector<std::size_t> component = car3::connected_components(scene.soup, &components);
  EXPECT_EQ(components, parts);
  std::map<std::size_t, std::set<std::size_t>> components_of_part;
  for (std::size_t v = 0; v < component.size(); ++v)
    components_of_part[scene.part_of_vertex[v]].insert(component[v]);
  EXPECT_EQ(components_of_part.size(), parts) << "a part has no vertex";
  for (const auto& [part, ids] : components_of_part)
    EXPECT_EQ(ids.size(), 1u) << scene.part_names[part] << " is split";
}

TEST_P(Every_scene, ImportantVerticesAreThoseOfImportantParts) {
  const Scene scene = car3::make_scene(GetParam());
  const std::vector<std::size_t> ids = scene.important_vertices();
  ASSERT_FALSE(ids.empty());
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
  std::size_t expected = 0;
  for (std::size_t v = 0; v < scene.soup.points.size(); ++v)
    if (scene.part_is_important[scene.part_of_vertex[v]]) ++expected;
  EXPECT_EQ(ids.size(), expected);
  for (std::size_t v : ids) EXPECT_TRUE(scene.part_is_important[scene.part_of_vertex[v]]);
  EXPECT_LT(ids.size(), scene.soup.points.size()) << "everything important";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Every_scene, ::testing::ValuesIn(car3::scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(Scenes, NamesAndUnknownName) {
  EXPECT_EQ(car3::scene_names(), (std::vector<std::string>{"barbell", "table_vase", "car"}));
  EXPECT_THROW(car3::make_scene("bicycle"), std::invalid_argument);
  try {
    car3::make_scene("bicycle");
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const std::string& name : car3::scene_names())
      EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(Scenes, Barbell) {
  const Scene scene = car3::make_barbell();
  EXPECT_EQ(scene.part_names,
            (std::vector<std::string>{"bar", "left_sphere", "right_sphere", "mat"}));
  EXPECT_EQ(important_names(scene), (std::vector<std::string>{"left_sphere", "right_sphere"}));
  EXPECT_EQ(scene.important_vertices().size(), 2u * 642);

  const std::vector<Vec3> important = points_of(scene, scene.important_vertices());
  EXPECT_TRUE(maps_into(important, important, reflect_x));
  EXPECT_TRUE(maps_into(important, important, reflect_y));
  EXPECT_TRUE(maps_into(scene.soup.points, scene.soup.points, reflect_x));
  EXPECT_TRUE(maps_into(scene.soup.points, scene.soup.points, reflect_y));
  const std::vector<Vec3> left = points_of_part(scene, "left_sphere");
  const std::vector<Vec3> right = points_of_part(scene, "right_sphere");
  EXPECT_TRUE(maps_into(left, right, [](const Vec3& p) { return Vec3{p[0] + 2, p[1], p[2]}; }));
  // not a symmetry: the check can fail
  EXPECT_FALSE(maps_into(left, right, [](const Vec3& p) { return Vec3{p[0] + 2, p[1], p[2] + 0.1}; }));
  for (const Vec3& p : left) EXPECT_NEAR(distance(p, {{-1, 0, 0.45}}), 0.35, 1e-12);
  for (const Vec3& p : right) EXPECT_NEAR(distance(p, {{1, 0, 0.45}}), 0.35, 1e-12);

  // the mat, not the spheres, gives the y extent
  const car3::Axis_box all = car3::bounding_box(scene.soup.points);
  const car3::Axis_box spheres = car3::bounding_box(important);
  EXPECT_DOUBLE_EQ(all.max[1], 0.6);
  EXPECT_DOUBLE_EQ(all.min[1], -0.6);
  EXPECT_NEAR(spheres.max[1], 0.35, 1e-12);
  EXPECT_GT(all.max[1], spheres.max[1] + 0.2);
  EXPECT_DOUBLE_EQ(all.min[0], -1.6);
  EXPECT_DOUBLE_EQ(all.max[0], 1.6);
  EXPECT_DOUBLE_EQ(all.min[2], -0.05);
  EXPECT_NEAR(all.max[2], 0.8, 1e-12);

  const car3::Axis_box bar = car3::bounding_box(points_of_part(scene, "bar"));
  EXPECT_NEAR(bar.min[0], -1, 1e-15);
  EXPECT_NEAR(bar.max[0], 1, 1e-15);
  EXPECT_NEAR(bar.max[2], 0.45 + 0.08, 1e-12);
}

TEST(Scenes, TableWithVase) {
  const Scene scene = car3::make_table_with_vase();
  EXPECT_EQ(scene.part_names,
            (std::vector<std::string>{"table_top", "leg_front_left", "leg_front_right",
                                      "leg_rear_left", "leg_rear_right", "vase"}));
  EXPECT_EQ(important_names(scene), (std::vector<std::string>{"vase"}));
  std::size_t components = 0;
  car3::connected_components(scene.soup, &components);
  EXPECT_EQ(components, 6u);

  const std::vector<Vec3> vase = points_of_part(scene, "vase");
  EXPECT_EQ(scene.important_vertices().size(), vase.size());
  const car3::Axis_box v = car3::bounding_box(vase);
  EXPECT_NEAR(v.min[2], 0.765, 1e-12);
  EXPECT_NEAR(v.extent(2), 0.5, 1e-12);
  EXPECT_NEAR(v.center(0), 0.3, 1e-3);
  EXPECT_NEAR(0.5 * v.extent(0), 0.18, 0.005);
  // the belly is wider than the neck and the lip
  double neck = 1, lip = 0;
  for (const Vec3& p : vase) {
    const double r = std::hypot(p[0] - 0.3, p[1]);
    if (p[2] > 0.765 + 0.3 && p[2] < 0.765 + 0.45) neck = std::min(neck, r);
    if (p[2] > 0.765 + 0.5 - 1e-9 && r > 1e-9) lip = r;
  }
  EXPECT_LT(neck, 0.08);
  EXPECT_GT(lip, neck + 0.03);
  EXPECT_LT(lip, 0.15);

  const std::vector<Vec3> important = points_of(scene, scene.important_vertices());
  EXPECT_TRUE(maps_into(important, important, reflect_y));
  EXPECT_TRUE(maps_into(scene.soup.points, scene.soup.points, reflect_y));
  EXPECT_FALSE(maps_into(scene.soup.points, scene.soup.points, reflect_x)) << "vase is off centre";

  const car3::Axis_box top = car3::bounding_box(points_of_part(scene, "table_top"));
  EXPECT_EQ(top.min, (Vec3{-1, -0.6, 0.7}));
  EXPECT_EQ(top.max, (Vec3{1, 0.6, 0.76}));
  const car3::Axis_box leg = car3::bounding_box(points_of_part(scene, "leg_rear_right"));
  EXPECT_NEAR(leg.center(0), -0.9, 1e-12);
  EXPECT_NEAR(leg.center(1), -0.5, 1e-12);
  EXPECT_NEAR(leg.extent(0), 0.06, 1e-12);
  EXPECT_NEAR(leg.extent(1), 0.06, 1e-12);
  EXPECT_DOUBLE_EQ(leg.min[2], 0);
  EXPECT_GT(leg.max[2], top.min[2]);
  EXPECT_LT(leg.max[2], top.max[2]);
}

TEST(Scenes, Car) {
  const Scene scene = car3::make_car();
  EXPECT_EQ(scene.part_names,
            (std::vector<std::string>{"body", "cabin", "wheel_front_left", "wheel_front_right",
                                      "wheel_rear_left", "wheel_rear_right"}));
  EXPECT_EQ(important_names(scene),
            (std::vector<std::string>{"wheel_front_left", "wheel_front_right", "wheel_rear_left",
                                      "wheel_rear_right"}));
  EXPECT_EQ(scene.important_vertices().size(), 4u * (48 * 5 + 2));

  const std::vector<Vec3> important = points_of(scene, scene.important_vertices());
  EXPECT_TRUE(maps_into(important, important, reflect_x));
  EXPECT_TRUE(maps_into(important, important, reflect_y));
  EXPECT_TRUE(maps_into(scene.soup.points, scene.soup.points, reflect_x));
  EXPECT_TRUE(maps_into(scene.soup.points, scene.soup.points, reflect_y));
  const auto forward = [](const Vec3& p) { return Vec3{p[0] + 1.3, p[1], p[2]}; };
  EXPECT_TRUE(maps_into(points_of_part(scene, "wheel_rear_left"),
                        points_of_part(scene, "wheel_front_left"), forward));
  EXPECT_TRUE(maps_into(points_of_part(scene, "wheel_rear_right"),
                        points_of_part(scene, "wheel_front_right"), forward));
  EXPECT_FALSE(maps_into(points_of_part(scene, "wheel_rear_left"),
                         points_of_part(scene, "wheel_front_right"), forward));

  const car3::Axis_box body = car3::bounding_box(points_of_part(scene, "body"));
  EXPECT_EQ(body.min, (Vec3{-1, -0.45, 0.25}));
  EXPECT_EQ(body.max, (Vec3{1, 0.45, 0.75}));
  const car3::Axis_box wheel = car3::bounding_box(points_of_part(scene, "wheel_front_left"));
  EXPECT_NEAR(wheel.center(0), 0.65, 1e-12);
  EXPECT_NEAR(wheel.center(1), 0.535, 1e-12);
  EXPECT_NEAR(wheel.center(2), 0.25, 1e-12);
  EXPECT_NEAR(wheel.extent(2), 0.44, 1e-12);
  EXPECT_NEAR(wheel.extent(1), 0.16, 1e-12);
  EXPECT_GT(wheel.min[1], body.max[1]) << "wheel must not touch the body side";
}
