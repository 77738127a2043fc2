// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Automatic importance: what it protects on the synthetic scenes (against
// the parts a person would protect, and against the user-marked result), and
// how fast each analysis stage is on a real model. Markdown rows for
// bench/RESULTS.md.
//   bench_importance quality [TETS [TRANSFER...]]   (mean-value, paper, neighbourhood)
//   bench_importance sweep [TETS]
//   bench_importance timing MODEL [RUNS] [TETS]
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "median.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using car3_bench::median;
using Triangles = std::vector<std::array<std::size_t, 3>>;

namespace {

double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// mean anisotropy of the parts a person would protect, ours and naive; ours
// is NaN when every attempt folded
std::pair<double, double> protected_anisotropy(const CAR::Scene& scene, const Triangles& triangles,
                                               const std::vector<double>& importance,
                                               const CAR::Vec3& scale, std::size_t tets,
                                               CAR::Importance_transfer transfer) {
  const auto truth = scene.important_vertices();
  std::vector<bool> in_truth(scene.soup.points.size(), false), selected(triangles.size());
  for (std::size_t v : truth) in_truth[v] = true;
  for (std::size_t t = 0; t < triangles.size(); ++t) selected[t] = in_truth[triangles[t][0]];
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = tets;
  options.transfer = transfer;
  if (transfer == CAR::Importance_transfer::paper)
    options.exterior_importance = 0.3;  // as the paper
  const CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
  const auto& p = scene.soup.points;
  const double naive =
      CAR::summarize_anisotropy(
          p, triangles, CAR::face_anisotropy(p, CAR::naive_scaling(p, scale), triangles), selected)
          .mean;
  try {
    const auto result = resizer.resize(scale);
    return {CAR::summarize_anisotropy(p, triangles,
                                      CAR::face_anisotropy(p, result.points, triangles), selected)
                .mean,
            naive};
  } catch (const CAR::Resizing_failure&) {
    return {std::nan(""), naive};
  }
}

const char* name_of(CAR::Importance_transfer t) {
  return t == CAR::Importance_transfer::mean_value ? "mean-value"
         : t == CAR::Importance_transfer::paper    ? "paper"
                                                   : "neighbourhood";
}

int quality(std::size_t tets, const std::vector<CAR::Importance_transfer>& transfers) {
  std::printf(
      "| scene | scale | importance | transfer | protected parts' anisotropy | naive | "
      "naive / ours |\n|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"barbell", "car", "table_vase"}) {
    const CAR::Scene scene = CAR::make_scene(name);
    const Triangles triangles = CAR::triangulate_polygons(scene.soup).triangles;
    std::vector<double> user(scene.soup.points.size(), 0.0);
    for (std::size_t v : scene.important_vertices()) user[v] = 1;
    for (const CAR::Vec3 s : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 1.4, 1}, CAR::Vec3{2, 1.2, 1}}) {
      struct Variant {
        const char* label;
        std::vector<double> importance;
      };
      CAR::Importance_options saliency_only, vulnerability_only;
      saliency_only.source = CAR::Importance_source::saliency;
      vulnerability_only.source = CAR::Importance_source::vulnerability;
      const std::vector<Variant> variants{
          {"user (the protected parts)", user},
          {"auto", CAR::compute_model_importance(scene.soup.points, triangles, s, {}).importance},
          {"saliency",
           CAR::compute_model_importance(scene.soup.points, triangles, s, {}, saliency_only)
               .importance},
          {"vulnerability",
           CAR::compute_model_importance(scene.soup.points, triangles, s, {}, vulnerability_only)
               .importance}};
      for (const auto& v : variants)
        for (const auto transfer : transfers) {
          const auto [ours, naive] =
              protected_anisotropy(scene, triangles, v.importance, s, tets, transfer);
          std::printf("| %s | %g %g %g | %s | %s | %.4f | %.4f | %.1f |\n", name.c_str(), s[0],
                      s[1], s[2], v.label, name_of(transfer), ours, naive, naive / ours);
          std::fflush(stdout);
        }
    }
  }
  return 0;
}

// the automatic importance at several saliency : vulnerability weights (at
// the default quantile), then at several saturation quantiles (at the
// default weights)
int sweep(std::size_t tets) {
  std::printf(
      "| scene | scale | WS,WV | quantile | protected parts' anisotropy | naive | "
      "naive / ours |\n|---|---|---|---|---|---|---|\n");
  std::vector<CAR::Importance_options> settings;
  for (const auto [ws, wv] :
       {std::pair{1.0, 0.0}, {0.5, 0.5}, {0.25, 0.75}, {0.1, 0.9}, {0.0, 1.0}}) {
    CAR::Importance_options o;
    o.saliency_weight = ws;
    o.vulnerability_weight = wv;
    settings.push_back(o);
  }
  for (const double q : {0.8, 0.95, 0.99}) {
    CAR::Importance_options o;
    o.vulnerability.saturation_quantile = q;
    settings.push_back(o);
  }
  for (const std::string name : {"barbell", "car", "table_vase"}) {
    const CAR::Scene scene = CAR::make_scene(name);
    const Triangles triangles = CAR::triangulate_polygons(scene.soup).triangles;
    for (const CAR::Vec3 s : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 1.4, 1}})
      for (const auto& o : settings) {
        const auto importance =
            CAR::compute_model_importance(scene.soup.points, triangles, s, {}, o).importance;
        const auto [ours, naive] = protected_anisotropy(scene, triangles, importance, s, tets,
                                                        CAR::Importance_transfer::mean_value);
        std::printf("| %s | %g %g %g | %g,%g | %g | %.4f | %.4f | %.1f |\n", name.c_str(), s[0],
                    s[1], s[2], o.saliency_weight, o.vulnerability_weight,
                    o.vulnerability.saturation_quantile, ours, naive, naive / ours);
        std::fflush(stdout);
      }
  }
  return 0;
}

int timing(const std::string& path, int runs, std::size_t tets) {
  const CAR::Polygon_soup soup = CAR::read_model(path);
  const Triangles triangles = CAR::triangulate_polygons(soup).triangles;
  const CAR::Vec3 scale{1.5, 1, 1};
  CAR::Protective_mesh_options mesh_options;
  mesh_options.target_tets = tets;
  const CAR::Axis_box box = CAR::bounding_box(soup.points);
  const std::vector<double> importance =
      CAR::compute_model_importance(soup.points, triangles, scale, {}).importance;
  const CAR::Protective_mesh mesh = CAR::make_protective_mesh(
      box.enlarged(mesh_options.margin), box.diagonal(), soup.points, importance, mesh_options);
  const auto closed = CAR::outward_closed_triangles(soup.points, triangles);
  std::printf(
      "%s: %zu vertices, %zu triangles (%zu in closed components); protective mesh %zu "
      "tets, %zu vertices\n\n| stage | threads | median s | runs |\n|---|---|---|---|\n",
      path.c_str(), soup.points.size(), triangles.size(), closed.size(), mesh.tets.size(),
      mesh.points.size());
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<double> saliency, vulnerability, transfer;
    for (int k = 0; k < runs; ++k) {
      saliency.push_back(seconds([&] { CAR::mesh_saliency(soup.points, triangles); }));
      vulnerability.push_back(seconds(
          [&] { CAR::vulnerability(CAR::stretch_vulnerability(soup.points, triangles), scale); }));
      transfer.push_back(seconds([&] {
        CAR::transfer_importance_mean_value(mesh, soup.points, triangles,
                                            CAR::closed_components(soup.points, triangles),
                                            importance, 0.3, {}, {});
      }));
    }
    std::printf(
        "| saliency | %d | %.3f | %d |\n| vulnerability | %d | %.3f | %d |\n"
        "| mean-value transfer (closed components, winding numbers, interpolation) | %d | %.3f | "
        "%d |\n",
        threads, median(saliency), runs, threads, median(vulnerability), runs, threads,
        median(transfer), runs);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "quality") {
      std::vector<CAR::Importance_transfer> transfers;
      for (int k = 3; k < argc; ++k)
        transfers.push_back(std::string(argv[k]) == "paper" ? CAR::Importance_transfer::paper
                            : std::string(argv[k]) == "neighbourhood"
                                ? CAR::Importance_transfer::neighbourhood
                                : CAR::Importance_transfer::mean_value);
      if (transfers.empty()) transfers.push_back(CAR::Importance_transfer::mean_value);
      return quality(argc > 2 ? std::stoul(argv[2]) : 30000, transfers);
    }
    if (mode == "sweep") return sweep(argc > 2 ? std::stoul(argv[2]) : 30000);
    if (mode == "timing" && argc > 2)
      return timing(argv[2], argc > 3 ? std::stoi(argv[3]) : 5,
                    argc > 4 ? std::stoul(argv[4]) : 50000);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_importance: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr,
               "usage: bench_importance quality [TETS [TRANSFER...]] | sweep [TETS] | timing MODEL "
               "[RUNS] [TETS]\n");
  return 2;
}
