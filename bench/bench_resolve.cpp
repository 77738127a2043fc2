// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Re-solve time for a new target on a prepared resizer, and quality on the
// barbell (or a model file, with its automatic importance) against naive
// scaling, printed as Markdown rows for bench/RESULTS.md. The first call for
// a target is timed apart: it builds the systems of the retries it needs
// that no earlier target built.
//   bench_resolve [TETS] [RUNS] [ITERATIONS] [MODEL]
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "median.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using car3_bench::median;

int main(int argc, char** argv) {
  CAR::use_one_blas_thread();  // as car_resize: the three axes factorised at once
  const std::size_t tets = argc > 1 ? std::stoul(argv[1]) : 50000;
  const int runs = argc > 2 ? std::stoi(argv[2]) : 7;
  const bool barbell = argc <= 4;
  CAR::Scene scene;
  if (barbell) scene = CAR::make_barbell();
  else scene.soup = CAR::read_model(argv[4]);
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  if (barbell)
    for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  else  // for a stretch along any axis, as with --cache
    importance = CAR::compute_model_importance(scene.soup.points, triangles, std::nullopt, {})
                     .importance;
  // the faces measured apart: the spheres, or the model's important faces
  std::vector<bool> spheres(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    spheres[t] = (importance[triangles[t][0]] + importance[triangles[t][1]] +
                  importance[triangles[t][2]]) > 1.5;

  CAR::Resizing_options options;
  options.protective_mesh.target_tets = tets;
  if (argc > 3) options.solver.iterations = std::stoi(argv[3]);
  const auto t0 = std::chrono::steady_clock::now();
  const CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
  const double build =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& pm = resizer.protective_mesh();
  std::printf("protective mesh: %zu tets, %zu vertices, min dihedral %.1f deg; %d local/global "
              "iteration(s); build %.2f s (tet mesh %.2f, factor %.3f, %s)\n\n",
              pm.tets.size(), pm.points.size(), pm.min_dihedral_deg, options.solver.iterations, build,
              resizer.timings().tetmesh, resizer.timings().factor,
              CAR::linear_solver_name(options.solver.linear_solver));
  std::printf("| scale | first call ms | re-solve median ms | interpolate median ms | %s "
              "anisotropy | naive | naive / ours | min det J | solves | retries |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n",
              barbell ? "sphere" : "important");
  const std::vector<CAR::Vec3> scales =
      barbell ? std::vector<CAR::Vec3>{{1.5, 1, 1}, {1, 1.4, 1}, {2, 1.2, 1}}
              : std::vector<CAR::Vec3>{{1.5, 1, 1.8}, {1.2, 1.3, 1}, {1.5, 1, 1}};
  for (const CAR::Vec3& s : scales) {
    std::vector<double> solve_ms, interpolate_ms;
    double first_ms = 0;
    CAR::Resizing_result r;
    for (int k = 0; k <= runs; ++k) {
      const auto start = std::chrono::steady_clock::now();
      r = resizer.resize(s);  // everything a new target costs, fold check included
      const double ms =
          1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (k == 0) {
        first_ms = ms;
        continue;
      }
      solve_ms.push_back(ms);
      interpolate_ms.push_back(1e3 * r.interpolate_seconds);
    }
    const auto ours = CAR::summarize_anisotropy(
        scene.soup.points, triangles, CAR::face_anisotropy(scene.soup.points, r.points, triangles),
        spheres);
    const auto naive = CAR::summarize_anisotropy(
        scene.soup.points, triangles,
        CAR::face_anisotropy(scene.soup.points, CAR::naive_scaling(scene.soup.points, s), triangles),
        spheres);
    std::printf("| %g %g %g | %.1f | %.1f | %.2f | %.4f | %.4f | %.1f | %.3f | %d | %d |\n", s[0],
                s[1], s[2], first_ms, median(solve_ms), median(interpolate_ms), ours.mean,
                naive.mean, naive.mean / ours.mean, r.mesh.min_det_J, r.solves, r.retries_used);
  }
  return 0;
}
