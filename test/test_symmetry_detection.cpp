// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cgal_sample_data.h"

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

using Triangles = std::vector<std::array<std::size_t, 3>>;

constexpr double pi = 3.14159265358979323846;
// what the relations must meet: 0.5 degree, 0.2% of the diagonal
constexpr double max_angle = 0.5 * pi / 180, max_offset = 0.002;

struct Model {
  CAR::Scene scene;
  Triangles triangles;
  double diagonal;
  explicit Model(const std::string& name)
      : scene(CAR::make_scene(name)),
        triangles(CAR::triangulate_polygons(scene.soup).triangles),
        diagonal(CAR::bounding_box(scene.soup.points).diagonal()) {}
  const std::vector<CAR::Vec3>& points() const { return scene.soup.points; }
  std::vector<std::size_t> part(const std::string& name) const {
    const auto at = std::find(scene.part_names.begin(), scene.part_names.end(), name);
    std::vector<std::size_t> vertices;
    for (std::size_t v = 0; v < scene.part_of_vertex.size(); ++v)
      if (scene.part_of_vertex[v] == std::size_t(at - scene.part_names.begin()))
        vertices.push_back(v);
    return vertices;
  }
};

double dot(const CAR::Vec3& a, const CAR::Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// the angle (radians) between the planes' normals and the gap between their
// offsets (fraction of the diagonal), the normals' signs matched
std::pair<double, double> plane_error(const CAR::Symmetry_relation& r, const CAR::Vec3& normal,
                                      double offset, double diagonal) {
  const double sign = dot(r.normal, normal) < 0 ? -1 : 1;
  const double angle = std::acos(std::min(1.0, sign * dot(r.normal, normal)));
  return {angle, std::abs(sign * r.offset - offset) / diagonal};
}

bool has_plane(const std::vector<CAR::Symmetry_relation>& relations, const CAR::Vec3& normal,
               double offset, double diagonal) {
  return std::any_of(relations.begin(), relations.end(), [&](const CAR::Symmetry_relation& r) {
    if (r.type != CAR::Symmetry_type::reflection) return false;
    const auto [angle, gap] = plane_error(r, normal, offset, diagonal);
    return angle < max_angle && gap < max_offset;
  });
}

double rotation_angle(const CAR::Mat3& R) {
  return std::acos(std::clamp((R[0][0] + R[1][1] + R[2][2] - 1) / 2, -1.0, 1.0));
}

// a rigid relation that is the translation `t` or its inverse
bool has_translation(const std::vector<CAR::Symmetry_relation>& relations, const CAR::Vec3& t,
                     double diagonal) {
  return std::any_of(relations.begin(), relations.end(), [&](const CAR::Symmetry_relation& r) {
    if (r.type != CAR::Symmetry_type::rigid || rotation_angle(r.rotation) > max_angle) return false;
    for (double sign : {1.0, -1.0}) {
      const CAR::Vec3 d{r.translation[0] - sign * t[0], r.translation[1] - sign * t[1],
                        r.translation[2] - sign * t[2]};
      if (std::sqrt(dot(d, d)) < max_offset * diagonal) return true;
    }
    return false;
  });
}

void expect_pairs_related(const CAR::Symmetry_relation& r, double tolerance) {
  ASSERT_FALSE(r.pairs.empty());
  for (const auto& [p, q] : r.pairs) {
    const CAR::Vec3 image = CAR::image(r, p);
    const CAR::Vec3 d{image[0] - q[0], image[1] - q[1], image[2] - q[2]};
    ASSERT_LE(std::sqrt(dot(d, d)), tolerance);
  }
  ASSERT_TRUE(std::is_sorted(r.support.begin(), r.support.end()));
}

}  // namespace

TEST(SymmetryDetection, BarbellHasItsPlanesAndTheSphereTranslation) {
  const Model model("barbell");
  const auto relations = CAR::detect_symmetries(model.points(), model.triangles);
  EXPECT_TRUE(has_plane(relations, {1, 0, 0}, 0, model.diagonal));
  EXPECT_TRUE(has_plane(relations, {0, 1, 0}, 0, model.diagonal));
  EXPECT_TRUE(has_translation(relations, {2, 0, 0}, model.diagonal));
  for (std::size_t i = 0; i < relations.size(); ++i) {
    expect_pairs_related(relations[i], 0.01 * model.diagonal);
    if (i > 0) EXPECT_LE(relations[i].support.size(), relations[i - 1].support.size() + 0u) << i;
  }
}

TEST(SymmetryDetection, CarHasItsPlanesAndTheWheelTranslation) {
  const Model model("car");
  const auto relations = CAR::detect_symmetries(model.points(), model.triangles);
  EXPECT_TRUE(has_plane(relations, {1, 0, 0}, 0, model.diagonal));
  EXPECT_TRUE(has_plane(relations, {0, 1, 0}, 0, model.diagonal));
  EXPECT_TRUE(has_translation(relations, {1.3, 0, 0}, model.diagonal));
  for (const auto& r : relations) expect_pairs_related(r, 0.01 * model.diagonal);
}

TEST(SymmetryDetection, ContinuousSymmetriesDoNotFloodTheOutput) {
  // a lone sphere and a lone cylinder: every plane through the centre (axis)
  // and every rotation about it is a symmetry; none is reported, nor the
  // identity. (A sphere still gives translations: a band of it shifted
  // stays within the tolerance of the surface; see the limits.)
  for (const CAR::Polygon_soup& soup :
       {CAR::make_icosphere({0, 0, 0}, 1, 3), CAR::make_cylinder({0, 0, 0}, 2, 0.5, 1, 48, 8)}) {
    const Triangles triangles = CAR::triangulate_polygons(soup).triangles;
    const double diagonal = CAR::bounding_box(soup.points).diagonal();
    for (const auto& r : CAR::detect_symmetries(soup.points, triangles)) {
      if (r.type == CAR::Symmetry_type::rigid) {
        EXPECT_LT(rotation_angle(r.rotation), 0.01);
        EXPECT_GT(std::sqrt(dot(r.translation, r.translation)), 0.02 * diagonal);
      } else {
        // the cylinder's plane through its middle is isolated, and kept
        EXPECT_GT(std::abs(r.normal[2]), 0.999) << r.normal[0] << " " << r.normal[1];
      }
    }
  }
}

TEST(SymmetryDetection, IsDeterministicAndIndependentOfTheThreadCount) {
  const Model model("car");
  const auto first = CAR::detect_symmetries(model.points(), model.triangles);
  std::vector<CAR::Symmetry_relation> second;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    second = CAR::detect_symmetries(model.points(), model.triangles);
  }
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].type, second[i].type);
    EXPECT_EQ(first[i].normal, second[i].normal);
    EXPECT_EQ(first[i].offset, second[i].offset);
    EXPECT_EQ(first[i].rotation, second[i].rotation);
    EXPECT_EQ(first[i].translation, second[i].translation);
    EXPECT_EQ(first[i].support, second[i].support);
    EXPECT_EQ(first[i].pairs, second[i].pairs);
  }
}

TEST(SymmetricPairs, AGivenPlaneIsRefittedAndPaired) {
  const Model model("barbell");
  // the plane y = 0 tilted by one degree about x and shifted by 0.5% of the diagonal
  const double tilt = pi / 180;
  CAR::Symmetry_relation plane;
  plane.normal = {0, std::cos(tilt), std::sin(tilt)};
  plane.offset = 0.005 * model.diagonal;
  CAR::Symmetry_relation exact = plane;
  CAR::find_symmetric_pairs(model.points(), model.triangles, plane, 0.01, true, 500);
  const auto [angle, gap] = plane_error(plane, {0, 1, 0}, 0, model.diagonal);
  EXPECT_LT(angle, 0.05 * pi / 180);
  EXPECT_LT(gap, 1e-4);
  EXPECT_LE(plane.pairs.size(), 500u);
  expect_pairs_related(plane, 0.01 * model.diagonal);
  EXPECT_GT(plane.support.size(), 0.9 * model.points().size());

  // without refitting, the given plane is kept and only the close vertices pair
  CAR::find_symmetric_pairs(model.points(), model.triangles, exact, 0.001, false, 100000);
  EXPECT_EQ(exact.normal, (CAR::Vec3{0, std::cos(tilt), std::sin(tilt)}));
  EXPECT_LT(exact.support.size(), plane.support.size());
  EXPECT_EQ(exact.pairs.size(), exact.support.size());  // a reflection pairs both sides

  CAR::Symmetry_relation bad;
  bad.normal = {0, 2, 0};
  EXPECT_THROW(CAR::find_symmetric_pairs(model.points(), model.triangles, bad, 0.01, true, 10),
               CAR::Input_error);
}

TEST(RigidPair, TwoWheelsAreRelatedByTheirTranslation) {
  const Model model("car");
  const auto rear = model.part("wheel_rear_left"), front = model.part("wheel_front_left");
  const CAR::Symmetry_relation motion = CAR::fit_rigid_pair(model.points(), rear, front);
  EXPECT_EQ(motion.type, CAR::Symmetry_type::rigid);
  EXPECT_LT(rotation_angle(motion.rotation), 1e-6);
  EXPECT_NEAR(motion.translation[0], 1.3, 1e-6);
  EXPECT_NEAR(motion.translation[1], 0, 1e-6);
  EXPECT_NEAR(motion.translation[2], 0, 1e-6);
  EXPECT_EQ(motion.pairs.size(), rear.size());
  EXPECT_EQ(motion.support.size(), rear.size() + front.size());
  expect_pairs_related(motion, 1e-6);

  // a left wheel onto a right one: a translation across the car
  const CAR::Symmetry_relation across =
      CAR::fit_rigid_pair(model.points(), rear, model.part("wheel_rear_right"));
  EXPECT_NEAR(std::abs(across.translation[1]), 1.07, 1e-6);
}

TEST(RigidPair, RegionsThatAreNotCongruentAreRefused) {
  const Model model("car");
  // a region and itself, with or without a repeated vertex: the identity
  const auto wheel = model.part("wheel_rear_left");
  auto repeated = wheel;
  repeated.push_back(wheel.front());
  EXPECT_THROW(CAR::fit_rigid_pair(model.points(), wheel, wheel), CAR::Input_error);
  EXPECT_THROW(CAR::fit_rigid_pair(model.points(), wheel, repeated), CAR::Input_error);
  EXPECT_THROW(
      CAR::fit_rigid_pair(model.points(), model.part("wheel_rear_left"), model.part("cabin")),
      CAR::Input_error);
  EXPECT_THROW(CAR::fit_rigid_pair(model.points(), model.part("body"), model.part("cabin")),
               CAR::Input_error);
  EXPECT_THROW(CAR::fit_rigid_pair(model.points(), {}, model.part("cabin")), CAR::Input_error);
  EXPECT_THROW(CAR::fit_rigid_pair(model.points(), {model.points().size()}, {0}), CAR::Input_error);
}

TEST(SymmetryDetection, BadInputIsRejected) {
  const CAR::Polygon_soup sphere = CAR::make_icosphere({0, 0, 0}, 1, 1);
  const Triangles triangles = CAR::triangulate_polygons(sphere).triangles;
  EXPECT_THROW(CAR::detect_symmetries(sphere.points, {{0, 1, 9999}}), CAR::Input_error);
  EXPECT_THROW(CAR::detect_symmetries(sphere.points, {}), CAR::Input_error);
  auto rejects = [&](void (*change)(CAR::Symmetry_detection_options&)) {
    CAR::Symmetry_detection_options options;
    change(options);
    EXPECT_THROW(CAR::detect_symmetries(sphere.points, triangles, options), CAR::Input_error);
  };
  rejects([](CAR::Symmetry_detection_options& o) { o.verification_tolerance = 0; });
  rejects([](CAR::Symmetry_detection_options& o) { o.angle_bandwidth = -1; });
  rejects([](CAR::Symmetry_detection_options& o) { o.umbilic_ratio = 2; });
  rejects([](CAR::Symmetry_detection_options& o) { o.curvature_neighbors = 2; });
}

// Real models nobody here made: the largest detected plane against the one
// ICP (find_symmetric_pairs with refit, no voting) fits from the box's
// mid-plane normal to the axis named here by inspection.
TEST(SymmetryDetection, GlobalPlanesOfCgalSampleModels) {
  const std::pair<const char*, int> models[] = {
      {"boeing.off", 1}, {"triceratops.off", 2}, {"head.off", 2}};  // boeing: 122 components
  for (const auto& [name, axis] : models) {
    const CAR::Polygon_soup soup = car3_test::cgal_sample_model(name);
    const Triangles triangles = CAR::triangulate_polygons(soup).triangles;
    const CAR::Axis_box box = CAR::bounding_box(soup.points);
    CAR::Symmetry_relation independent;
    independent.normal = {0, 0, 0};
    independent.normal[axis] = 1;
    independent.offset = box.center(axis);
    CAR::find_symmetric_pairs(soup.points, triangles, independent, 0.01, true);
    const auto relations = CAR::detect_symmetries(soup.points, triangles);
    const auto plane = std::find_if(relations.begin(), relations.end(), [](const auto& r) {
      return r.type == CAR::Symmetry_type::reflection;
    });
    ASSERT_NE(plane, relations.end()) << name;
    const auto [angle, gap] =
        plane_error(*plane, independent.normal, independent.offset, box.diagonal());
    EXPECT_LT(angle, max_angle) << name;
    EXPECT_LT(gap, max_offset) << name;
  }
}

// An STL-like soup (every triangle on its own vertices) has no adjacency to
// grow patches over: detection welds coincident vertices first, so the
// barbell keeps its planes, with every copy of a vertex in the support.
TEST(SymmetryDetection, ASplitSoupGivesTheSamePlanes) {
  const Model model("barbell");
  std::vector<CAR::Vec3> points;
  Triangles triangles;
  for (const auto& t : model.triangles) {
    triangles.push_back({points.size(), points.size() + 1, points.size() + 2});
    for (std::size_t v : t) points.push_back(model.points()[v]);
  }
  const auto relations = CAR::detect_symmetries(points, triangles);
  EXPECT_TRUE(has_plane(relations, {1, 0, 0}, 0, model.diagonal));
  EXPECT_TRUE(has_plane(relations, {0, 1, 0}, 0, model.diagonal));
  for (const auto& r : relations)
    EXPECT_GT(r.support.size(), 3 * r.pairs.size() / 2) << "copies of each vertex in the support";
}

// A model with no symmetry (CGAL's elephant.off, posed) gives no relation:
// the chance ones fit their pairs too loosely.
TEST(SymmetryDetection, AnAsymmetricModelGivesNoRelation) {
  const CAR::Polygon_soup soup = car3_test::cgal_sample_model("elephant.off");
  EXPECT_TRUE(
      CAR::detect_symmetries(soup.points, CAR::triangulate_polygons(soup).triangles).empty());
}

// A vertex no triangle uses may be anything, NaN included.
TEST(SymmetryDetection, UnusedNonFiniteVerticesAreIgnored) {
  const Model model("barbell");
  std::vector<CAR::Vec3> points = model.points();
  points.push_back({std::nan(""), 0, 0});
  points.push_back({std::nan(""), std::nan(""), std::nan("")});
  EXPECT_EQ(CAR::detect_symmetries(points, model.triangles).size(),
            CAR::detect_symmetries(model.points(), model.triangles).size());
}
