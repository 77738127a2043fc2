// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// User control (issue 5), printed as Markdown for bench/RESULTS.md:
// 1. what each change to a prepared resizer costs on the barbell (new
//    target, new region motions, new regions, repeated resizing), medians;
// 2. a turned wheel on the car (the paper's Fig. 12): where it lands, and
//    how congruent the other wheels stay, with and without the symmetry term.
//   bench_user_control [TETS] [RUNS]
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "median.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using Clock = std::chrono::steady_clock;

namespace {

// the median time of `runs` calls of `f`, each after an untimed `setup`
double median_ms(
    int runs, const std::function<void()>& f, const std::function<void()>& setup = [] {}) {
  std::vector<double> ms;
  for (int k = 0; k < runs; ++k) {
    setup();
    const auto t0 = Clock::now();
    f();
    ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return car3_bench::median(ms);
}

void costs(std::size_t tets, int runs) {
  const CAR::Scene scene = CAR::make_barbell();
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = tets;
  auto t0 = Clock::now();
  CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
  const double build = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf(
      "barbell, %zu tets, built in %.2f s (%s)\n\n| change | cost | median ms |\n|---|---|---|\n",
      resizer.protective_mesh().tets.size(), build,
      CAR::linear_solver_name(options.solver.linear_solver));
  const char* cost_name[] = {"re-solve", "refactor", "rebuild"};
  // each row: what the setter reported it cost, and the median time
  auto row = [&](const char* what, CAR::Update_cost cost, double ms) {
    std::printf("| %s | %s | %.2f |\n", what, cost_name[int(cost)], ms);
  };
  CAR::Update_cost cost = CAR::Update_cost::re_solve;
  double ms = median_ms(runs, [&] { resizer.resize({1.5, 1, 1}); });
  row("new target, no regions", cost, ms);
  CAR::Region_target lift;
  lift.points = scene.part_vertices("right_sphere");
  lift.translation = {0, 0, 0.05};
  ms = median_ms(
      3, [&] { cost = resizer.set_region_targets({lift}); },
      [&] { resizer.set_region_targets({}); });
  row("new regions (set_region_targets)", cost, ms);
  ms = median_ms(runs, [&] { resizer.resize({1.2, 1.1, 1}); });
  row("new target, one region", CAR::Update_cost::re_solve, ms);
  int k = 0;
  ms = median_ms(runs, [&] {
    lift.translation = {0, 0, 0.01 * (++k % 5)};
    cost = resizer.set_region_targets({lift});
    resizer.resize({1.5, 1, 1});
  });
  row("new translation of the region + resize", cost, ms);
  ms = median_ms(runs, [&] {
    lift.scale = 1 + 0.02 * (++k % 5);
    cost = resizer.set_region_targets({lift});
    resizer.resize({1.5, 1, 1});
  });
  row("new scale of the region + resize", cost, ms);
  lift.scale = 1;
  ms = median_ms(runs, [&] {
    lift.rotation = CAR::axis_rotation({0, 1, 0}, 5.0 * (1 + ++k % 4));
    cost = resizer.set_region_targets({lift});
    resizer.resize({1.5, 1, 1});
  });
  row("new turn of the region + resize (rotation-aware, 2 iterations)", cost, ms);
  resizer.set_region_targets({});
  const CAR::Resizing_result first = resizer.resize({1, 0.8, 1});
  ms = median_ms(3, [&] { resizer.continued(first, importance); });
  row("continued(): the next step of repeated resizing", CAR::Update_cost::refactor, ms);
  std::printf("\n");
}

// Repeated resizing: the second step from the deformed protective mesh
// (continued(), no Mesh_3 run) against a fresh resizer of the first
// result, measured on the spheres from the first result on.
void repeated(std::size_t tets) {
  const CAR::Scene scene = CAR::make_barbell();
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  std::vector<bool> spheres(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) spheres[t] = importance[triangles[t][0]] > 0.5;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = tets;
  const CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
  const CAR::Resizing_result first = resizer.resize({1, 0.8, 1});
  const CAR::Vec3 second{1, 1, 1.3};
  std::printf(
      "barbell, spheres marked, 1 0.8 1 then 1 1 1.3\n\n| second step | prepare s | "
      "sphere anisotropy | naive | right sphere shape error | tets |\n|---|---|---|---|---|---|\n");
  for (bool fresh : {false, true}) {
    const auto t0 = Clock::now();
    const CAR::Model_resizer next =
        fresh ? CAR::Model_resizer(first.points, triangles, importance, options)
              : resizer.continued(first, importance);
    const double prepare = std::chrono::duration<double>(Clock::now() - t0).count();
    const CAR::Resizing_result r = next.resize(second);
    const auto ours = CAR::summarize_anisotropy(
        first.points, triangles, CAR::face_anisotropy(first.points, r.points, triangles), spheres);
    const auto naive_points = CAR::naive_scaling(first.points, second);
    const auto naive = CAR::summarize_anisotropy(
        first.points, triangles, CAR::face_anisotropy(first.points, naive_points, triangles),
        spheres);
    std::printf("| %s | %.2f | %.4f | %.4f | %.1e | %zu |\n",
                fresh ? "fresh resizer (Mesh_3 again)" : "continued()", prepare, ours.mean,
                naive.mean,
                CAR::part_shape_error(first.points, r.points, scene.part_vertices("right_sphere")),
                next.protective_mesh().tets.size());
  }
  std::printf("\n");
}

void turned_wheel(std::size_t tets) {
  const CAR::Scene scene = CAR::make_car();
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  const auto rear_left = scene.part_vertices("wheel_rear_left");
  const std::vector<std::vector<std::size_t>> others{scene.part_vertices("wheel_front_left"),
                                                     scene.part_vertices("wheel_front_right"),
                                                     scene.part_vertices("wheel_rear_right")};
  std::printf(
      "car, wheels marked, scale 1.4 1 1, rear left wheel turned\n\n"
      "| symmetry | turn | retries | ms | centroid error | angle error deg | "
      "turned wheel shape | other wheels: worst shape | worst congruence |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (bool symmetric : {false, true}) {
    CAR::Resizing_options options;
    options.protective_mesh.target_tets = tets;
    if (symmetric) {
      options.symmetries = CAR::detect_symmetries(scene.soup.points, triangles);
      CAR::weight_by_importance(options.symmetries, importance);
    }
    CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
    for (const auto& [axis, degrees] :
         {std::pair<int, double>{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 15}, {0, 10}}) {
      CAR::Region_target turn;
      turn.points = rear_left;
      CAR::Vec3 unit{0, 0, 0};
      unit[std::size_t(axis)] = 1;
      turn.rotation = CAR::axis_rotation(unit, degrees);
      resizer.set_region_targets({turn});
      const auto t0 = Clock::now();
      try {
        const CAR::Resizing_result r = resizer.resize({1.4, 1, 1});
        const double ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
        const auto e = CAR::region_target_error(scene.soup.points, r.points, turn, {1.4, 1, 1});
        double shape = 0, congruent = 0;
        for (std::size_t i = 0; i < others.size(); ++i) {
          shape = std::max(shape, CAR::part_shape_error(scene.soup.points, r.points, others[i]));
          for (std::size_t j = i + 1; j < others.size(); ++j)
            congruent =
                std::max(congruent, CAR::congruence_residual(r.points, others[i], others[j]));
        }
        std::printf("| %s | %g deg about %c | %d | %.0f | %.4f | %.3f | %.1e | %.1e | %.1e |\n",
                    symmetric ? "detected" : "none", degrees, "xyz"[axis], r.retries_used, ms,
                    e.centroid, e.angle_deg, e.shape, shape, congruent);
      } catch (const CAR::Resizing_failure& f) {
        std::printf("| %s | %g deg about %c | failed: %s |\n", symmetric ? "detected" : "none",
                    degrees, "xyz"[axis], f.what());
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CAR::use_one_blas_thread();  // as car_resize: the three axes factorised at once
  const std::size_t tets = argc > 1 ? std::stoul(argv[1]) : 50000;
  const int runs = argc > 2 ? std::stoi(argv[2]) : 7;
  costs(tets, runs);
  repeated(30000);
  turned_wheel(30000);
}
