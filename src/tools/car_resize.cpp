// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// car_resize: content-aware resizing of a model file. Exit 0 on success, 2 for
// bad usage or input, 1 when no valid result could be made.
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <tbb/global_control.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_options.h"
#include "render.h"
#include "report.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// Relations whose images lie within this fraction of the diagonal of the
// surface count as pairs (the user's planes, and the measures of the report).
constexpr double symmetry_tolerance = 0.005;
// Pairs kept per user relation: enough to fix a plane or motion, few
// enough to keep the symmetry rows a small part of the system.
constexpr std::size_t pairs_per_relation = 2000;

// The relations to keep: the user's (weight 1), then the detected ones,
// weighted by the importance of their support.
std::vector<CAR::Symmetry_relation> model_symmetries(
    const CAR::cli::Options& o, const CAR::Polygon_soup& soup,
    const std::vector<std::array<std::size_t, 3>>& triangles,
    const std::vector<std::size_t>& component, std::size_t components,
    const std::vector<double>& importance) {
  std::vector<CAR::Symmetry_relation> relations;
  for (const auto& plane : o.reflections) {
    CAR::Symmetry_relation r;
    const double length = std::hypot(plane[0], plane[1], plane[2]);
    r.normal = {plane[0] / length, plane[1] / length, plane[2] / length};
    r.offset = plane[3] / length;
    CAR::find_symmetric_pairs(soup.points, triangles, r, symmetry_tolerance, false,
                              pairs_per_relation);
    if (r.pairs.empty())
      throw CAR::Input_error("--reflect: no vertex has its mirror image on the model");
    relations.push_back(std::move(r));
  }
  for (const auto& [a, b] : o.rigid_pairs)
    relations.push_back(CAR::fit_rigid_pair(soup.points,
                                            CAR::cli::select_region(a, soup, component, components),
                                            CAR::cli::select_region(b, soup, component, components)));
  if (o.detect_symmetry) {
    auto detected = CAR::detect_symmetries(soup.points, triangles);
    CAR::weight_by_importance(detected, importance);
    for (auto& r : detected) relations.push_back(std::move(r));
  }
  return relations;
}

// The report's list of relations, in the input's coordinates, with the
// residual of the pairs before (and, given a result, after and under naive
// scaling), over the diagonal.
CAR::cli::Json symmetry_report(const std::vector<CAR::Symmetry_relation>& relations,
                               std::size_t user_relations, const std::vector<CAR::Vec3>& input,
                               const std::vector<std::array<std::size_t, 3>>& triangles,
                               const std::vector<CAR::Vec3>* result, const CAR::Vec3& scale,
                               const std::vector<CAR::Symmetry_use>& uses = {}) {
  using CAR::cli::Json;
  Json list = Json::array();
  const std::vector<CAR::Vec3> naive = result ? CAR::naive_scaling(input, scale) : input;
  for (std::size_t k = 0; k < relations.size(); ++k) {
    const CAR::Symmetry_relation& r = relations[k];
    Json entry = Json::object();
    if (r.type == CAR::Symmetry_type::reflection) {
      entry.set("type", "reflection").set("normal", r.normal).set("offset", r.offset);
    } else {
      Json rotation = Json::array();
      for (const CAR::Vec3& row : r.rotation) rotation.push(Json(row));
      entry.set("type", "rigid").set("rotation", rotation).set("translation", r.translation);
    }
    entry.set("pairs", r.pairs.size())
        .set("weight", r.weight)
        .set("support_vertices", r.support.size())
        .set("origin", k < user_relations ? "user" : "detected");
    if (k < uses.size())
      entry.set("kept_by", uses[k] == CAR::Symmetry_use::term            ? "symmetry term"
                           : uses[k] == CAR::Symmetry_use::mirrored_mesh ? "mirrored mesh"
                                                                          : "left out");
    const auto pairs = CAR::symmetric_surface_pairs(input, triangles, r, symmetry_tolerance);
    entry.set("residual_input", CAR::symmetry_residual(input, triangles, r, pairs));
    if (result) {
      entry.set("residual_result", CAR::symmetry_residual(*result, triangles, r, pairs));
      entry.set("residual_naive", CAR::symmetry_residual(naive, triangles, r, pairs));
    }
    list.push(entry);
  }
  return list;
}

// The report's quality block: the result and the naive scaling, measured alike.
CAR::cli::Json quality_report(const CAR::Polygon_soup& input, const std::vector<CAR::Vec3>& result,
                              const std::vector<double>& importance, const CAR::Vec3& scale,
                              const CAR::Axis_box& target, const CAR::Resizing_result& r) {
  const auto faces = CAR::triangulate_polygons(input);
  const auto naive = CAR::naive_scaling(input.points, scale);
  std::vector<bool> important(faces.triangles.size()), other(faces.triangles.size());
  for (std::size_t t = 0; t < faces.triangles.size(); ++t) {
    const auto& f = faces.triangles[t];
    important[t] = importance[f[0]] + importance[f[1]] + importance[f[2]] >= 1.5;
    other[t] = !important[t];
  }
  const auto ours = CAR::face_anisotropy(input.points, result, faces.triangles);
  const auto theirs = CAR::face_anisotropy(input.points, naive, faces.triangles);
  auto summary = [&](const std::vector<double>& a, const std::vector<bool>& s) {
    return CAR::summarize_anisotropy(input.points, faces.triangles, a, s);
  };
  const auto imp = summary(ours, important), imp_naive = summary(theirs, important);
  const auto rest = summary(ours, other), rest_naive = summary(theirs, other);
  return CAR::cli::Json::object()
      .set("min_det_J", r.mesh.min_det_J)
      .set("inverted_tets", r.mesh.inverted_tets)
      .set("flipped_faces", CAR::flipped_faces(naive, result, faces.triangles))
      .set("bbox_error", CAR::extent_error(result, target))
      .set("important_faces", imp.triangles)
      .set("important_anisotropy_mean", imp.mean)
      .set("important_anisotropy_max", imp.max)
      .set("naive_important_anisotropy_mean", imp_naive.mean)
      .set("naive_important_anisotropy_max", imp_naive.max)
      .set("other_anisotropy_mean", rest.mean)
      .set("naive_other_anisotropy_mean", rest_naive.mean)
      .set("retries", r.retries_used)
      .set("contrast_used", r.contrast);
}

const char* transfer_name(CAR::Importance_transfer t) {
  switch (t) {
    case CAR::Importance_transfer::mean_value:
      return "mean-value";
    case CAR::Importance_transfer::paper:
      return "paper";
    case CAR::Importance_transfer::neighbourhood:
      break;
  }
  return "neighbourhood";
}

const char* source_name(CAR::Importance_source s) {
  switch (s) {
    case CAR::Importance_source::user:
      return "user";
    case CAR::Importance_source::saliency:
      return "saliency";
    case CAR::Importance_source::vulnerability:
      return "vulnerability";
    case CAR::Importance_source::automatic:
      break;
  }
  return "auto";
}

// the model coloured by each field, side by side from one camera, one legend
CAR::cli::Image fields_picture(const std::vector<CAR::Vec3>& points,
                               const std::vector<std::array<std::size_t, 3>>& triangles,
                               const std::vector<CAR::cli::Vertex_field>& fields) {
  const CAR::Axis_box frame = CAR::bounding_box(points);
  const CAR::cli::View view;
  const int width = 520, height = CAR::cli::fitting_height(frame, view, width);
  std::vector<CAR::cli::Image> panels;
  std::vector<std::string> titles;
  for (const auto& f : fields) {
    panels.push_back(
        CAR::cli::render_mesh(points, triangles, CAR::cli::heat_colours(*f.values, 0, 1),
                              CAR::cli::Colour_binding::per_vertex, frame, view, width, height));
    titles.push_back(f.name);
  }
  return CAR::cli::append_legend(CAR::cli::compose_panels(panels, titles), "per-vertex value", 0,
                                 1);
}

// The importance fields of the report: importance always, the measures
// that were computed.
std::vector<CAR::cli::Vertex_field> analysis_fields(const CAR::Model_importance& m) {
  std::vector<CAR::cli::Vertex_field> fields{{"importance", &m.importance}};
  if (!m.saliency.empty()) fields.push_back({"saliency", &m.saliency});
  if (!m.vulnerability.empty()) fields.push_back({"vulnerability", &m.vulnerability});
  return fields;
}

// The importance block of report.json.
CAR::cli::Json analysis_report(const CAR::cli::Options& o, const CAR::Model_importance& m) {
  using CAR::cli::Json;
  Json report = Json::object()
                    .set("source", source_name(o.importance.source))
                    .set("weights", Json::object()
                                        .set("saliency", o.importance.saliency_weight)
                                        .set("vulnerability", o.importance.vulnerability_weight));
  for (const auto& f : analysis_fields(m))
    report.set(f.name, CAR::cli::value_statistics(*f.values));
  return report;
}

// The files a report holds besides report.json.
std::vector<std::string> report_files(const std::string& dir) {
  const std::filesystem::path d(dir);
  return {(d / "importance.ply").string(), (d / "importance.png").string(),
          (d / "report.json").string()};
}

int run(const CAR::cli::Options& o) {
  const auto start = Clock::now();
  auto log = [&](const std::string& stage) {
    if (!o.quiet) std::cerr << "car_resize: " << stage << " (" << seconds_since(start) << " s)\n";
  };
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    std::size_t(o.threads));
  if (!o.report_dir.empty())
    for (const std::string& file : report_files(o.report_dir))
      if (same_file(o.input, file))
        throw CAR::Input_error(file + ": the report would overwrite the input");
  if (!o.analyze) {
    if (same_file(o.input, o.output))
      throw CAR::Input_error(o.output + ": the output would overwrite the input");
    if (!CAR::is_supported_model_path(o.output))
      throw CAR::Input_error(o.output + ": unknown output format (use .off, .obj, .ply or .stl)");
    std::error_code ec;
    const std::filesystem::path out(o.output);
    if (out.has_parent_path() && !std::filesystem::is_directory(out.parent_path(), ec))
      throw CAR::Input_error(o.output + ": output folder does not exist");
  }

  log("reading " + o.input);
  auto t0 = Clock::now();
  const CAR::Polygon_soup soup = CAR::read_model(o.input);
  const double read_seconds = seconds_since(t0);
  const auto faces = CAR::triangulate_polygons(soup);

  std::size_t components = 0;
  const auto component = CAR::connected_components(soup, &components);
  std::vector<double> user;
  if (!o.important.empty()) user.assign(soup.points.size(), 0.0);
  for (const auto& spec : o.important)
    for (std::size_t v : CAR::cli::select_region(spec, soup, component, components)) user[v] = 1;
  if (o.importance.source != CAR::Importance_source::user) log("analysing importance");
  const std::optional<CAR::Vec3> analysis_scale =
      o.have_scale ? std::optional<CAR::Vec3>(o.scale) : std::nullopt;
  const CAR::Model_importance importance = CAR::compute_model_importance(
      soup.points, faces.triangles, analysis_scale, user, o.importance);
  if (o.detect_symmetry) log("detecting symmetry");
  t0 = Clock::now();
  const auto symmetries =
      model_symmetries(o, soup, faces.triangles, component, components, importance.importance);
  const double symmetry_seconds = seconds_since(t0);
  const std::size_t user_relations = o.reflections.size() + o.rigid_pairs.size();

  using CAR::cli::Json;
  Json report = Json::object();
  if (!o.report_dir.empty()) {
    report.set("input", Json::object()
                            .set("file", o.input)
                            .set("vertices", soup.points.size())
                            .set("faces", soup.polygons.size())
                            .set("components", components));
    if (o.have_scale) report.set("scale", o.scale);
    report.set("analysis", analysis_report(o, importance));
  }
  Json timings = Json::object()
                     .set("read", read_seconds)
                     .set("saliency", importance.saliency_seconds)
                     .set("vulnerability", importance.vulnerability_seconds)
                     .set("symmetry", symmetry_seconds);
  // written last, so that a failed run leaves no report
  const auto write_report = [&] {
    if (o.report_dir.empty()) return;
    std::error_code ec;  // a folder that cannot be made shows as a file that cannot be written
    std::filesystem::create_directories(o.report_dir, ec);
    const auto files = report_files(o.report_dir);
    const auto fields = analysis_fields(importance);
    CAR::cli::write_fields_ply(files[0], soup, fields);
    CAR::cli::write_png_file(files[1], fields_picture(soup.points, faces.triangles, fields));
    report.set("timings_s", timings.set("total", seconds_since(start)));
    CAR::cli::write_text_file(files[2], report.dump() + "\n");
  };
  if (o.analyze) {
    if (!o.report_dir.empty())
      report.set("symmetries",
                 symmetry_report(symmetries, user_relations, soup.points, faces.triangles,
                                 nullptr, o.scale));
    write_report();
    log("done");
    return EXIT_SUCCESS;
  }

  CAR::Resizing_options options = o.resizing;
  options.log = log;
  options.symmetries = symmetries;
  const CAR::Model_resizer resizer(soup.points, faces.triangles, importance.importance, options);
  const CAR::Resizing_result result = resizer.resize(o.scale);

  CAR::Polygon_soup output{result.points, soup.polygons};
  log("writing " + o.output);
  t0 = Clock::now();
  CAR::write_model(o.output, output);
  const double write_seconds = seconds_since(t0);

  if (!o.report_dir.empty()) {
    const auto& pm = resizer.protective_mesh();
    const auto& tm = resizer.timings();
    report.set("protective_mesh", Json::object()
                                      .set("vertices", pm.points.size())
                                      .set("tets", pm.tets.size())
                                      .set("min_dihedral_deg", pm.min_dihedral_deg)
                                      .set("margin", options.protective_mesh.margin));
    report.set(
        "solver",
        Json::object()
            .set("energy", options.solver.energy == CAR::Energy::paper ? "paper" : "similarity")
            .set("factorization", CAR::Resizing_solver::factorization_name())
            .set("contrast", options.contrast)
            .set("transfer", transfer_name(options.transfer))
            .set("exterior_importance", options.exterior_importance)
            .set("smoothness", options.solver.smoothness)
            .set("steps", options.solver.steps)
            .set("iterations", options.solver.iterations));
    timings.set("tetmesh", tm.tetmesh)
        .set("embed", tm.embed)
        .set("transfer", tm.transfer)
        .set("factor", tm.factor)
        .set("solve", result.mesh.solve_seconds)
        .set("interpolate", result.interpolate_seconds)
        .set("write", write_seconds);
    report.set("quality", quality_report(soup, result.points, importance.importance, o.scale,
                                         resizer.model_box().scaled(o.scale), result));
    report.set("symmetries",
               symmetry_report(symmetries, user_relations, soup.points, faces.triangles,
                               &result.points, o.scale, resizer.symmetry_uses()));
    Json mirrored = Json::array();
    for (int a = 0; a < 3; ++a)
      if (!pm.mirror_vertex[a].empty()) mirrored.push(Json(std::string(1, "xyz"[a])));
    report.set("protective_mesh_mirrored_about", mirrored);
  }
  write_report();
  log("done");
  return EXIT_SUCCESS;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const CAR::cli::Options options = CAR::cli::parse_command_line(argc, argv);
    if (options.help) {
      std::cout << CAR::cli::usage();
      return EXIT_SUCCESS;
    }
    return run(options);
  } catch (const CAR::Input_error& e) {
    std::cerr << "car_resize: error: " << e.what() << "\n";
    return 2;
  } catch (const CAR::Resizing_failure& e) {
    std::cerr << "car_resize: failed: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "car_resize: failed: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "car_resize: failed: " << e.what() << "\n";
    return 1;
  }
}
