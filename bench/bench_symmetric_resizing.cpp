// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the symmetry term and the mirrored protective mesh keep: the
// residual of every detected relation (DESIGN.md, "How a result is judged")
// after resizing with automatic importance, without symmetry, with the term
// alone and with the term and the mirrored mesh, next to the input's own
// residual and naive scaling; and what it costs in protection and time.
// Markdown rows for bench/RESULTS.md.
//   bench_symmetric_resizing MODEL|barbell|car|table SX SY SZ [TETS [W,W,...]]
// (W: the symmetry weights lambda3 of the "term only" rows; default 2)
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

CAR::Polygon_soup load(const std::string& name) {
  if (name == "barbell") return CAR::make_barbell().soup;
  if (name == "car") return CAR::make_car().soup;
  if (name == "table") return CAR::make_table_with_vase().soup;
  return CAR::read_model(name);
}

std::string describe(const CAR::Symmetry_relation& r) {
  char text[160];
  if (r.type == CAR::Symmetry_type::reflection)
    std::snprintf(text, sizeof text, "reflection n=(%.3f,%.3f,%.3f) d=%.3f", r.normal[0],
                  r.normal[1], r.normal[2], r.offset);
  else
    std::snprintf(text, sizeof text, "rigid t=(%.3f,%.3f,%.3f)", r.translation[0], r.translation[1],
                  r.translation[2]);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CAR::use_one_blas_thread();  // as car_resize: the three axes factorised at once
  if (argc < 5) {
    std::fprintf(stderr,
                 "usage: bench_symmetric_resizing MODEL|barbell|car|table SX SY SZ [TETS]\n");
    return 2;
  }
  try {
    const CAR::Polygon_soup soup = load(argv[1]);
    const CAR::Vec3 scale{std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])};
    const std::size_t tets = argc > 5 ? std::size_t(std::atol(argv[5])) : 30000;
    const auto triangles = CAR::triangulate_polygons(soup).triangles;
    const auto importance =
        CAR::compute_model_importance(soup.points, triangles, scale, {}, {}).importance;
    const auto t0 = std::chrono::steady_clock::now();
    auto relations = CAR::detect_symmetries(soup.points, triangles);
    CAR::weight_by_importance(relations, importance);
    std::vector<double> weights;
    for (std::string list = argc > 6 ? argv[6] : "2"; !list.empty();) {
      const auto comma = list.find(',');
      weights.push_back(std::atof(list.substr(0, comma).c_str()));
      list = comma == std::string::npos ? "" : list.substr(comma + 1);
    }
    const double detect_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s at %g %g %g, %zu tets aimed at: %zu relations detected in %.2f s\n", argv[1],
                scale[0], scale[1], scale[2], tets, relations.size(), detect_seconds);

    struct Variant {
      std::string name;
      bool symmetry, mirror;
      double weight;
    };
    std::vector<Variant> variants{{"no symmetry", false, false, 0}};
    for (double w : weights)
      variants.push_back({"term only, lambda3 " + std::to_string(w), true, false, w});
    variants.push_back({"term + mirrored mesh", true, true, 2});
    std::vector<std::vector<double>> residuals;
    std::printf(
        "\n| variant | important anisotropy / naive | solve ms | mirrored axes "
        "|\n|---|---|---|---|\n");
    const auto naive = CAR::naive_scaling(soup.points, scale);
    std::vector<bool> important(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
      important[t] = importance[triangles[t][0]] >= 0.5;
    const double naive_anisotropy =
        CAR::summarize_anisotropy(soup.points, triangles,
                                  CAR::face_anisotropy(soup.points, naive, triangles), important)
            .mean;
    std::vector<std::vector<CAR::Surface_pair>> pairs;  // of every relation, on the input
    for (const auto& r : relations)
      pairs.push_back(CAR::symmetric_surface_pairs(soup.points, triangles, r));
    for (const Variant& v : variants) {
      CAR::Resizing_options options;
      options.protective_mesh.target_tets = tets;
      if (v.symmetry) options.symmetries = relations;
      options.mirror_mesh = v.mirror;
      options.symmetry_weight = v.weight;
      const CAR::Model_resizer resizer(soup.points, triangles, importance, options);
      const auto result = resizer.resize(scale);
      const double anisotropy =
          CAR::summarize_anisotropy(soup.points, triangles,
                                    CAR::face_anisotropy(soup.points, result.points, triangles),
                                    important)
              .mean;
      std::string axes;
      for (int a = 0; a < 3; ++a)
        if (!resizer.protective_mesh().mirror_vertex[a].empty()) axes += "xyz"[a];
      std::printf("| %s | %.4f / %.4f (%.1fx) | %.1f | %s |\n", v.name.c_str(), anisotropy,
                  naive_anisotropy, naive_anisotropy / anisotropy, 1e3 * result.mesh.solve_seconds,
                  axes.empty() ? "-" : axes.c_str());
      residuals.emplace_back();
      for (std::size_t k = 0; k < relations.size(); ++k)
        residuals.back().push_back(
            CAR::symmetry_residual(result.points, triangles, relations[k], pairs[k]));
    }
    std::printf(
        "\nResidual of each relation over the diagonal (columns: input, naive, then the "
        "variants above in order):\n\n| relation | pairs | input | naive |");
    for (std::size_t i = 0; i < variants.size(); ++i) std::printf(" %zu |", i + 1);
    std::printf("\n|---|---|---|---|");
    for (std::size_t i = 0; i < variants.size(); ++i) std::printf("---|");
    std::printf("\n");
    for (std::size_t k = 0; k < relations.size(); ++k) {
      const auto& r = relations[k];
      std::printf("| %s | %zu | %.2e | %.2e |", describe(r).c_str(), pairs[k].size(),
                  CAR::symmetry_residual(soup.points, triangles, r, pairs[k]),
                  CAR::symmetry_residual(naive, triangles, r, pairs[k]));
      for (const auto& variant : residuals) std::printf(" %.2e |", variant[k]);
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_symmetric_resizing: %s\n", e.what());
    return 1;
  }
}
