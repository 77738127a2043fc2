// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// User control: region targets (the paper's F_U) against what was asked,
// what a change to a resizer costs, repeated resizing, carried meshes.
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <string>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

using Triangles = std::vector<std::array<std::size_t, 3>>;

double max_distance(const std::vector<CAR::Vec3>& a, const std::vector<CAR::Vec3>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::hypot(a[i][0] - b[i][0], a[i][1] - b[i][1], a[i][2] - b[i][2]));
  return worst;
}

// A scene prepared once, its important parts marked.
struct Prepared {
  CAR::Scene scene;
  Triangles triangles;
  std::vector<double> importance;
  std::unique_ptr<CAR::Model_resizer> resizer;

  Prepared(CAR::Scene s, bool symmetry) : scene(std::move(s)) {
    triangles = CAR::triangulate_polygons(scene.soup).triangles;
    importance.assign(scene.soup.points.size(), 0.0);
    for (std::size_t v : scene.important_vertices()) importance[v] = 1;
    CAR::Resizing_options options;
    if (symmetry) {
      options.symmetries = CAR::detect_symmetries(scene.soup.points, triangles);
      CAR::weight_by_importance(options.symmetries, importance);
    }
    resizer =
        std::make_unique<CAR::Model_resizer>(scene.soup.points, triangles, importance, options);
  }
  std::vector<std::size_t> part(const std::string& name) const { return scene.part_vertices(name); }
};

// One prepared scene per suite (each test runs in its own process under
// ctest, so a suite builds only the scene it needs); every test starts
// without region targets.
template <bool car_scene>
class Prepared_scene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene = new Prepared(car_scene ? CAR::make_car() : CAR::make_barbell(), car_scene);
  }
  static void TearDownTestSuite() { delete scene; }
  void SetUp() override { scene->resizer->set_region_targets({}); }
  static Prepared* scene;
};
template <bool car_scene>
Prepared* Prepared_scene<car_scene>::scene = nullptr;
// the car with its detected symmetries, the barbell without
using CarControl = Prepared_scene<true>;
using BarbellControl = Prepared_scene<false>;

}  // namespace

// The paper's Fig. 12: one wheel turned on request, about its axle and
// steered, while the symmetry term keeps the other wheels congruent.
TEST_F(CarControl, ATurnedWheelLandsWhereAskedAndTheOtherWheelsStayCongruent) {
  const CAR::Vec3 scale{1.4, 1, 1};
  const std::vector<std::string> others{"wheel_front_left", "wheel_front_right",
                                        "wheel_rear_right"};
  for (const auto& [axis, degrees] :
       {std::pair<CAR::Vec3, double>{{0, 1, 0}, 20}, {{0, 0, 1}, 10}}) {
    CAR::Region_target turn;
    turn.points = scene->part("wheel_rear_left");
    turn.rotation = CAR::axis_rotation(axis, degrees);
    scene->resizer->set_region_targets({turn});
    const CAR::Resizing_result r = scene->resizer->resize(scale);
    const std::string name = axis[1] == 1 ? "about the axle" : "steered";
    EXPECT_EQ(r.mesh.inverted_tets, 0u) << name;
    const CAR::Region_target_error e =
        CAR::region_target_error(scene->scene.soup.points, r.points, turn, scale);
    RecordProperty(name + "_centroid_error", std::to_string(e.centroid));
    RecordProperty(name + "_angle_error_deg", std::to_string(e.angle_deg));
    RecordProperty(name + "_retries", std::to_string(r.retries_used));
    EXPECT_LE(e.centroid, 0.01) << name;
    EXPECT_LE(e.angle_deg, 1.0) << name;
    for (std::size_t i = 0; i < others.size(); ++i) {
      EXPECT_LT(CAR::part_shape_error(scene->scene.soup.points, r.points, scene->part(others[i])),
                1e-3)
          << name << " " << others[i];
      for (std::size_t j = i + 1; j < others.size(); ++j)
        EXPECT_LT(
            CAR::congruence_residual(r.points, scene->part(others[i]), scene->part(others[j])),
            1e-3)
            << name << " " << others[i] << " " << others[j];
    }
  }
  scene->resizer->set_region_targets({});
}

TEST_F(BarbellControl, TranslatedScaledAndPinnedRegionsEndWhereAsked) {
  const CAR::Vec3 scale{1.5, 1, 1};
  CAR::Region_target lift, grow;
  lift.points = scene->part("right_sphere");
  lift.translation = {0, 0, 0.1};  // 3% of the diagonal
  grow.points = scene->part("left_sphere");
  grow.scale = 1.15;  // 1.3 pushes it through the mat, which folds
  scene->resizer->set_region_targets({lift, grow});
  CAR::Resizing_result r = scene->resizer->resize(scale);
  EXPECT_EQ(r.mesh.inverted_tets, 0u);
  const auto& before = scene->scene.soup.points;
  for (const CAR::Region_target& t : {lift, grow}) {
    const auto e = CAR::region_target_error(before, r.points, t, scale);
    EXPECT_LE(e.centroid, 0.01);
    EXPECT_LE(e.scale, 0.01);
    EXPECT_LE(e.angle_deg, 1.0);
  }

  CAR::Region_target pin_left, pin_right;
  pin_left.points = scene->part("left_sphere");
  pin_right.points = scene->part("right_sphere");
  scene->resizer->set_region_targets({pin_left, pin_right});
  r = scene->resizer->resize(scale);
  for (const CAR::Region_target& t : {pin_left, pin_right}) {
    const auto e = CAR::region_target_error(before, r.points, t, scale);
    RecordProperty("pinned_shape_error", std::to_string(e.shape));
    EXPECT_LT(e.shape, 1e-3);
    EXPECT_LE(e.centroid, 0.01);
    EXPECT_LE(e.scale, 0.01);
  }
  scene->resizer->set_region_targets({});
}

TEST_F(BarbellControl, NewMotionsOfTheSameRegionsOnlyReSolveAndAReSolveEqualsAFreshSolve) {
  CAR::Model_resizer& resizer = *scene->resizer;
  CAR::Region_target a;
  a.points = scene->part("right_sphere");
  a.translation = {0, 0, 0.05};
  CAR::Region_target b = a;
  b.translation = {0.05, 0, -0.05};
  b.rotation = CAR::axis_rotation({1, 0, 0}, 5);
  EXPECT_EQ(resizer.set_region_targets({a}), CAR::Update_cost::refactor);
  const auto first = resizer.resize({1.5, 1, 1});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(resizer.set_region_targets({b}), CAR::Update_cost::re_solve);
  const auto other = resizer.resize({1.2, 1.1, 1});
  RecordProperty(
      "re_solve_ms",
      std::to_string(1e3 *
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
  EXPECT_GT(max_distance(first.points, other.points), 1e-3);
  EXPECT_EQ(resizer.set_region_targets({a}), CAR::Update_cost::re_solve);
  EXPECT_EQ(resizer.resize({1.5, 1, 1}).points, first.points);  // bit for bit
  // other points or weights are other rows in the matrix
  a.weight = 2;
  EXPECT_EQ(resizer.set_region_targets({a}), CAR::Update_cost::refactor);
  EXPECT_EQ(resizer.set_region_targets({}), CAR::Update_cost::refactor);
}

// A region moved and turned pushes the rest of the barbell out along z, the
// smallest scale of 1.2 : 1.1 : 1, so the first global step misses the
// extent along z; that scale is also the step's uniform target, which moves
// every axis. The Newton step that counts this meets the first step's
// extent at once (7.7% off, then 2.6e-16 in a temporary log): one first
// step to correct, one that meets it, and the iterated solve.
TEST_F(BarbellControl, ANewtonStepOnTheSmallestScaleMovesEveryAxis) {
  CAR::Model_resizer& resizer = *scene->resizer;
  CAR::Region_target turned;
  turned.points = scene->part("right_sphere");
  turned.translation = {0.05, 0, -0.05};
  turned.rotation = CAR::axis_rotation({1, 0, 0}, 5);
  resizer.set_region_targets({turned});
  const CAR::Resizing_result r = resizer.resize({1.2, 1.1, 1});
  EXPECT_EQ(r.retries_used, 0);
  EXPECT_TRUE(r.extent_met);
  EXPECT_EQ(r.solves, 3);
  resizer.set_region_targets({});
}

TEST_F(BarbellControl, WhatAChangeCostsIsWhatItSays) {
  CAR::Model_resizer& resizer = *scene->resizer;
  const CAR::Vec3 scale{1.5, 1, 1};
  const auto before = resizer.resize(scale);
  CAR::Resizing_options options = resizer.options();
  options.extent_tolerance = 0.001;
  EXPECT_EQ(resizer.set_options(options), CAR::Update_cost::re_solve);
  options.contrast = 100;
  EXPECT_EQ(resizer.set_options(options), CAR::Update_cost::refactor);
  EXPECT_GT(max_distance(resizer.resize(scale).points, before.points), 1e-3);
  options.contrast = 1000;
  options.extent_tolerance = 0.002;
  EXPECT_EQ(resizer.set_options(options), CAR::Update_cost::refactor);
  EXPECT_EQ(resizer.resize(scale).points, before.points);

  // new importance, and back: the same mesh, the same result
  std::vector<double> flat(scene->importance.size(), 0.5);
  EXPECT_EQ(resizer.set_importance(flat), CAR::Update_cost::refactor);
  EXPECT_GT(max_distance(resizer.resize(scale).points, before.points), 1e-3);
  resizer.set_importance(scene->importance);
  EXPECT_EQ(resizer.resize(scale).points, before.points);

  EXPECT_THROW(resizer.set_importance(std::vector<double>(flat.size(), 2.0)), CAR::Input_error);

  // the linear solver is part of the system
  options = resizer.options();
  options.solver.linear_solver = CAR::Linear_solver::pcg;
  EXPECT_EQ(resizer.set_options(options), CAR::Update_cost::refactor);
  EXPECT_LT(max_distance(resizer.resize(scale).points, before.points),
            1e-8 * resizer.model_box().diagonal());
  // a setter that fails leaves the resizer as it was: PCG capped at one
  // iteration cannot prepare the first step
  CAR::Resizing_options capped = options;
  capped.solver.pcg_max_iterations = 1;
  capped.contrast = 500;
  EXPECT_THROW(resizer.set_options(capped), CAR::Resizing_failure);
  EXPECT_EQ(resizer.options().contrast, 1000);
  EXPECT_LT(max_distance(resizer.resize(scale).points, before.points),
            1e-8 * resizer.model_box().diagonal());
  options.solver.linear_solver = CAR::default_linear_solver();
  EXPECT_EQ(resizer.set_options(options), CAR::Update_cost::refactor);
  EXPECT_EQ(resizer.resize(scale).points, before.points);
  CAR::Region_target empty;
  EXPECT_THROW(resizer.set_region_targets({empty}), CAR::Input_error);
  CAR::Region_target twice;
  twice.points = {0, 0};
  EXPECT_THROW(resizer.set_region_targets({twice}), CAR::Input_error);
  CAR::Region_target sheared;
  sheared.points = {0};
  sheared.rotation[0][1] = 0.5;
  EXPECT_THROW(resizer.set_region_targets({sheared}), CAR::Input_error);
}

TEST_F(BarbellControl, AMeshOptionRebuildsEverything) {
  CAR::Model_resizer resizer(scene->scene.soup.points, scene->triangles, scene->importance);
  CAR::Resizing_options options = resizer.options();
  options.protective_mesh.target_tets = 15000;
  EXPECT_EQ(resizer.set_options(options), CAR::Update_cost::rebuild);
  EXPECT_LT(resizer.protective_mesh().tets.size(), 20000u);
  EXPECT_EQ(resizer.resize({1.5, 1, 1}).mesh.inverted_tets, 0u);
}

// The paper's Fig. 13: resizing the result again, from the deformed mesh.
TEST_F(BarbellControl, RepeatedResizingComposesTheSteps) {
  const auto& input = scene->scene.soup.points;
  const CAR::Resizing_result first = scene->resizer->resize({1, 0.8, 1});
  const CAR::Model_resizer next = scene->resizer->continued(first, scene->importance);
  // a unit step leaves the result where it is
  EXPECT_LT(max_distance(next.resize({1, 1, 1}).points, first.points),
            1e-9 * scene->resizer->model_box().diagonal());
  const CAR::Resizing_result second = next.resize({1, 1, 1.3});
  EXPECT_EQ(second.mesh.inverted_tets, 0u);
  const CAR::Vec3 error =
      CAR::extent_error(second.points, CAR::bounding_box(input).scaled({1, 0.8, 1.3}));
  for (int a = 0; a < 3; ++a) EXPECT_LT(error[a], 0.005) << "axis " << a;
  // the spheres stayed round through both steps
  for (const char* sphere : {"left_sphere", "right_sphere"})
    EXPECT_LT(CAR::part_shape_error(input, second.points, scene->part(sphere)), 0.01) << sphere;
  EXPECT_EQ(next.protective_mesh().tets, scene->resizer->protective_mesh().tets);
  // continuing from a unit step is resizing afresh on the same mesh
  const CAR::Model_resizer same =
      scene->resizer->continued(scene->resizer->resize({1, 1, 1}), scene->importance);
  EXPECT_LT(
      max_distance(same.resize({1, 1, 1.3}).points, scene->resizer->resize({1, 1, 1.3}).points),
      1e-9 * scene->resizer->model_box().diagonal());
}

TEST_F(CarControl, RepeatedResizingCarriesTheSymmetriesAndTheMirrors) {
  const CAR::Resizing_result first = scene->resizer->resize({1.3, 1, 1});
  const CAR::Model_resizer next = scene->resizer->continued(first, scene->importance);
  ASSERT_EQ(next.symmetries().size(), scene->resizer->symmetries().size());
  // kept as they were: a diagonal map stays diagonal, so nothing becomes a
  // relation that mixes the axes and is left out
  EXPECT_EQ(next.symmetry_uses(), scene->resizer->symmetry_uses());
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(next.protective_mesh().mirror_vertex[a].empty(),
              scene->resizer->protective_mesh().mirror_vertex[a].empty());
  // the mid-plane moved with the model and is still its mid-plane
  for (const CAR::Symmetry_relation& r : next.symmetries())
    if (r.type == CAR::Symmetry_type::reflection && std::abs(r.normal[1]) == 1)
      EXPECT_NEAR(r.offset * r.normal[1], next.model_box().center(1), 1e-9);
  const CAR::Resizing_result second = next.resize({1, 1.2, 1});
  EXPECT_EQ(second.mesh.inverted_tets, 0u);
  EXPECT_LT(CAR::congruence_residual(second.points, scene->part("wheel_front_left"),
                                     scene->part("wheel_rear_right")),
            1e-3);
}

TEST_F(BarbellControl, CarriedPointsMoveExactlyAsTheSpace) {
  const CAR::Resizing_result r = scene->resizer->resize({1.5, 1, 1});
  const auto& points = scene->scene.soup.points;
  EXPECT_LT(max_distance(scene->resizer->carry(points, r), r.points),
            1e-12 * scene->resizer->model_box().diagonal());
  // a point in the space around the model follows the space
  const CAR::Axis_box& box = scene->resizer->protective_mesh().box;
  const CAR::Vec3 corner = box.min;
  EXPECT_NEAR(scene->resizer->carry({corner}, r)[0][0], box.scaled(r.box_scale).min[0],
              1e-12 * box.diagonal());
  EXPECT_THROW(scene->resizer->carry({{box.max[0] + 1, 0, 0}}, r), CAR::Input_error);
}

TEST(UserControlMeasures, RotationsCongruenceAndPartsAgainstKnownAnswers) {
  const CAR::Mat3 quarter = CAR::axis_rotation({0, 0, 2}, 90);  // x to y
  EXPECT_NEAR(quarter[1][0], 1, 1e-15);
  EXPECT_NEAR(quarter[0][1], -1, 1e-15);
  EXPECT_NEAR(quarter[2][2], 1, 1e-15);
  EXPECT_THROW(CAR::axis_rotation({0, 0, 0}, 10), std::invalid_argument);

  const CAR::Scene car = CAR::make_car();
  const auto front = car.part_vertices("wheel_front_left"),
             rear = car.part_vertices("wheel_rear_left");
  EXPECT_LT(CAR::congruence_residual(car.soup.points, front, rear), 1e-12);  // translates
  std::vector<CAR::Vec3> bent = car.soup.points;
  bent[rear[0]][2] += 0.05;
  EXPECT_GT(CAR::congruence_residual(bent, front, rear), 1e-3);
  EXPECT_THROW(car.part_vertices("spoiler"), std::invalid_argument);
}
