// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The linear solver back ends side by side on one protective mesh of the
// barbell, or of MODEL with its automatic importance for a stretch along any
// axis (every back end gets the same mesh): factorisation, a new target
// with the precomputed first step, and 3 iterations x 2 progressive steps,
// with PCG cold and warm and CHOLMOD also given the vertex order an earlier
// solver made (as a retry is), printed as a Markdown table for
// bench/RESULTS.md.
//   bench_linear_solvers [TETS] [RUNS] [MODEL]
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "median.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using car3_bench::median;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double max_difference(const std::vector<CAR::Vec3>& a, const std::vector<CAR::Vec3>& b) {
  double d = 0;
  for (std::size_t v = 0; v < a.size(); ++v)
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[v][c] - b[v][c]));
  return d;
}

// `runs` solves of one target: the median solve time and the last result
struct Timed_solve {
  double median_ms;
  CAR::Solve_result result;
};

Timed_solve time_solves(const CAR::Resizing_solver& solver, const CAR::Vec3& scale, int runs) {
  std::vector<double> ms;
  Timed_solve t{0, {}};
  for (int k = 0; k < runs; ++k) {
    t.result = solver.solve(scale, {});
    ms.push_back(1e3 * t.result.solve_seconds);
  }
  t.median_ms = median(ms);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CAR::use_one_blas_thread();  // as car_resize: the three axes factorised at once
  const std::size_t tets = argc > 1 ? std::stoul(argv[1]) : 50000;
  const int runs = argc > 2 ? std::stoi(argv[2]) : 5;
  CAR::Scene scene;
  if (argc > 3) scene.soup = CAR::read_model(argv[3]);
  else scene = CAR::make_barbell();
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  if (argc > 3)
    importance = CAR::compute_model_importance(scene.soup.points, triangles, std::nullopt, {})
                     .importance;
  else
    for (std::size_t v : scene.important_vertices()) importance[v] = 1;

  CAR::Resizing_options options;
  options.protective_mesh.target_tets = tets;
  const CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
  const CAR::Protective_mesh& mesh = resizer.protective_mesh();
  const double diagonal = mesh.box.diagonal();
  const CAR::Vec3 scale{1.5, 1, 1};
  // `order`: the vertex order of an earlier solver, which a later solver on
  // the mesh (a retry) is given
  auto make_solver = [&](CAR::Linear_solver linear_solver, int iterations, int steps, bool warm,
                         const CAR::Vertex_order& order = {}) {
    CAR::Solver_options s = options.solver;
    s.linear_solver = linear_solver;
    s.iterations = iterations;
    s.steps = steps;
    s.pcg_warm_start = warm;
    return CAR::Resizing_solver(mesh, resizer.mesh_importance(), options.contrast, {}, s, {}, "",
                                order);
  };
  std::printf(
      "protective mesh: %zu tets, %zu vertices; target %g %g %g; medians of %d runs; "
      "differences from CHOLMOD in fractions of the box diagonal\n\n",
      mesh.tets.size(), mesh.points.size(), scale[0], scale[1], scale[2], runs);
  std::printf(
      "| back end | factor s | factor MB | setup s | setup PCG its | new target, 1 it: ms | diff | "
      "3 it x 2 steps: ms | PCG its | diff |\n|---|---|---|---|---|---|---|---|---|---|\n");

  std::vector<CAR::Vec3> reference_one, reference_many;  // CHOLMOD's
  // CHOLMOD's vertex order, made by the first CHOLMOD solver
  const CAR::Vertex_order cholmod_order =
      CAR::default_linear_solver() == CAR::Linear_solver::cholmod
          ? make_solver(CAR::Linear_solver::cholmod, 1, 1, true).vertex_order()
          : CAR::Vertex_order{};
  const struct {
    CAR::Linear_solver solver;
    const char* name;
    bool order_given;
  } back_ends[] = {{CAR::Linear_solver::cholmod, "CHOLMOD", false},
                   {CAR::Linear_solver::cholmod, "CHOLMOD, vertex order given", true},
                   {CAR::Linear_solver::simplicial_ldlt, "SimplicialLDLT", false},
                   {CAR::Linear_solver::pcg, "PCG + IC", false}};
  for (const auto& back_end : back_ends) {
    if (back_end.solver == CAR::Linear_solver::cholmod &&
        CAR::default_linear_solver() != CAR::Linear_solver::cholmod) {
      std::printf("| %s | not in this build | | | | | | | | |\n", back_end.name);
      continue;
    }
    const CAR::Vertex_order order = back_end.order_given ? cholmod_order : CAR::Vertex_order{};
    // setup: the three matrices, their factorisations and the precomputed
    // first step (what a new solver costs once the mesh exists)
    std::vector<double> factor, setup;
    std::size_t setup_iterations = 0;
    for (int k = 0; k < runs; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const CAR::Resizing_solver solver = make_solver(back_end.solver, 1, 1, true, order);
      setup.push_back(seconds_since(t0));
      factor.push_back(solver.factor_seconds());
      setup_iterations = solver.precompute_iterations();
    }
    const CAR::Resizing_solver first_step_solver =
        make_solver(back_end.solver, 1, 1, true, order);
    const std::size_t factor_bytes = first_step_solver.factorisations().size();
    const Timed_solve one = time_solves(first_step_solver, scale, runs);
    if (reference_one.empty()) reference_one = one.result.positions;
    const bool pcg = back_end.solver == CAR::Linear_solver::pcg;
    for (const bool warm : pcg ? std::vector<bool>{false, true} : std::vector<bool>{true}) {
      const Timed_solve many =
          time_solves(make_solver(back_end.solver, 3, 2, warm, order), scale, runs);
      if (reference_many.empty()) reference_many = many.result.positions;
      const std::string name = std::string(back_end.name) + (!pcg   ? ""
                                                             : warm ? ", warm"
                                                                    : ", cold");
      const std::string megabytes =
          factor_bytes ? std::to_string(int(std::lround(factor_bytes / 1e6))) : "-";
      std::printf("| %s | %.3f | %s | %.3f | %zu | %.3f | %.1e | %.1f | %zu | %.1e |\n",
                  name.c_str(), median(factor), megabytes.c_str(), median(setup),
                  setup_iterations, one.median_ms,
                  max_difference(one.result.positions, reference_one) / diagonal, many.median_ms,
                  many.result.linear_iterations,
                  max_difference(many.result.positions, reference_many) / diagonal);
    }
  }
  return 0;
}
