// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a progress callback costs: mesh_saliency of a model with and without
// one, alternating, medians of RUNS each.
//   bench_progress_cost MODEL RUNS
#include <CGAL/Content_aware_resizing_3/mesh_saliency.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
namespace CAR = CGAL::Content_aware_resizing_3;
int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_progress_cost MODEL RUNS\n");
    return 2;
  }
  const CAR::Polygon_soup m = CAR::read_model(argv[1]);
  const auto t = CAR::triangulate_polygons(m).triangles;
  const int runs = std::max(1, std::atoi(argv[2]));
  std::vector<double> plain, told;
  std::size_t calls = 0;
  for (int r = 0; r < runs; ++r)
    for (int with = 0; with < 2; ++with) {
      CAR::Saliency_options o;
      if (with) o.progress = [&](const std::string&, double) { ++calls; };
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = CAR::mesh_saliency(m.points, t, o);
      const double sec =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      (with ? told : plain).push_back(sec);
    }
  std::sort(plain.begin(), plain.end());
  std::sort(told.begin(), told.end());
  std::printf("%zu vertices: median without progress %.3f s, with %.3f s, ratio %.3f (%zu calls)\n",
              m.points.size(), plain[plain.size() / 2], told[told.size() / 2],
              told[told.size() / 2] / plain[plain.size() / 2], calls);
}
