// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// car_resize: content-aware resizing of a model file. Exit 0 on success, 2 for
// bad usage or input, 1 when no valid result could be made.
#include <CGAL/Content_aware_resizing_3/internal/space_beside_detection.h>
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <CGAL/Content_aware_resizing_3/version.h>
#include <CGAL/version.h>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/version.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "cache.h"
#include "cli_options.h"
#include "huge_pages.h"
#include "progress.h"
#include "report.h"
#include "report_pictures.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using Clock = std::chrono::steady_clock;

namespace {

// the largest resident set of the process so far, in MiB (Linux: ru_maxrss in KiB)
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

// The relations to keep: the user's (weight 1) and, with --symmetry auto,
// the detected ones, which the caller weights by the importance of their
// support once that is measured (beside the detection).
struct Model_relations {
  std::vector<CAR::Symmetry_relation> given, detected;
};

Model_relations model_relations(const CAR::cli::Options& o, const CAR::Polygon_soup& soup,
                                const std::vector<std::array<std::size_t, 3>>& triangles,
                                const std::vector<std::size_t>& component, std::size_t components,
                                const CAR::Progress& progress) {
  Model_relations relations;
  for (const auto& plane : o.reflections) {
    CAR::Symmetry_relation r;
    const double length = std::hypot(plane[0], plane[1], plane[2]);
    r.normal = {plane[0] / length, plane[1] / length, plane[2] / length};
    r.offset = plane[3] / length;
    CAR::find_symmetric_pairs(soup.points, triangles, r, symmetry_tolerance, false,
                              pairs_per_relation);
    if (r.pairs.empty())
      throw CAR::Input_error("--reflect: no vertex has its mirror image on the model");
    relations.given.push_back(std::move(r));
  }
  for (const auto& [a, b] : o.rigid_pairs)
    relations.given.push_back(
        CAR::fit_rigid_pair(soup.points, CAR::cli::select_region(a, soup, component, components),
                            CAR::cli::select_region(b, soup, component, components)));
  if (o.detect_symmetry) {
    CAR::Symmetry_detection_options detection;
    detection.progress = progress;
    relations.detected = CAR::detect_symmetries(soup.points, triangles, detection);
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
      .set("contrast_used", r.contrast)
      .set("repaired_vertices", r.repaired_vertices)
      .set("extent_met", r.extent_met);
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

// The importance fields of the report: importance always, the measures
// that were computed.
std::vector<CAR::cli::Field> analysis_fields(const CAR::Model_importance& m) {
  std::vector<CAR::cli::Field> fields{{"importance", &m.importance}};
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

// The files of a report: the analysis, then those of a resizing.
struct Report_files {
  std::string json, importance_ply, importance_png, symmetry_png;
  std::string resizing_png, distortion_png, distortion_ply, protective_mesh_png;

  explicit Report_files(const std::string& dir) {
    const std::filesystem::path d(dir);
    const auto in = [&](const char* name) { return (d / name).string(); };
    json = in("report.json");
    importance_ply = in("importance.ply");
    importance_png = in("importance.png");
    symmetry_png = in("symmetry.png");
    resizing_png = in("resizing.png");
    distortion_png = in("distortion.png");
    distortion_ply = in("distortion.ply");
    protective_mesh_png = in("protective_mesh.png");
  }
  std::vector<std::string> all() const {
    return {json,         importance_ply, importance_png, symmetry_png,       resizing_png,
            distortion_png, distortion_ply, protective_mesh_png};
  }
};

// What a report pictures of a resizing by `scale`: the model's result, and
// the protective mesh at rest (that of the first step) with its importance
// and deformed (the last step's positions).
struct Resized {
  const std::vector<CAR::Vec3>& points;
  const CAR::Vec3& scale;
  const CAR::Protective_mesh& mesh;
  const std::vector<double>& mesh_importance;
  const std::vector<CAR::Vec3>& deformed_mesh;
};

// The report's pictures and distortion PLY of a resizing: the input, naive
// scaling and the result side by side, the distortion of each, and the
// protective mesh.
void write_resizing_pictures(const Report_files& files, const CAR::Polygon_soup& input,
                             const CAR::Triangulated_faces& faces, const Resized& resized,
                             int up) {
  const std::vector<CAR::Vec3>& result = resized.points;
  const CAR::Vec3& scale = resized.scale;
  CAR::cli::write_png_file(files.protective_mesh_png,
                           CAR::cli::protective_mesh_picture(resized.mesh, resized.deformed_mesh,
                                                             resized.mesh_importance, up));
  const std::vector<CAR::Vec3> naive = CAR::naive_scaling(input.points, scale);
  const auto& triangles = faces.triangles;
  CAR::cli::write_png_file(
      files.resizing_png,
      CAR::cli::resizing_picture(input.points, naive, result, triangles, scale, up));
  const auto naive_anisotropy = CAR::face_anisotropy(input.points, naive, triangles);
  const auto anisotropy = CAR::face_anisotropy(input.points, result, triangles);
  const double colour_max = CAR::cli::distortion_colour_max(naive_anisotropy);
  CAR::cli::write_png_file(files.distortion_png,
                           CAR::cli::distortion_picture(naive, result, triangles, naive_anisotropy,
                                                        anisotropy, colour_max, up));
  CAR::Polygon_soup triangulated{result, {}};
  for (const auto& t : triangles) triangulated.polygons.push_back({t[0], t[1], t[2]});
  CAR::cli::write_fields_ply(files.distortion_ply, triangulated, {},
                             {{"anisotropy", &anisotropy, colour_max},
                              {"naive_anisotropy", &naive_anisotropy, colour_max}});
}

// One or more model files read as one scene: their soups concatenated, in
// order (vertex ids of `ids:` regions count through them), and where each
// file's points and polygons start.
struct Scene_files {
  CAR::Polygon_soup soup;
  std::vector<std::size_t> first_point{0}, first_polygon{0};

  void add(CAR::Polygon_soup part) {
    if (soup.points.empty())
      soup = std::move(part);  // the first (often the only) file: no copy
    else
      CAR::append(soup, part);
    first_point.push_back(soup.points.size());
    first_polygon.push_back(soup.polygons.size());
  }
  // file k's part of `points`, with its own polygons
  CAR::Polygon_soup part(std::size_t k, const std::vector<CAR::Vec3>& points) const {
    CAR::Polygon_soup out;
    out.points.assign(points.begin() + std::ptrdiff_t(first_point[k]),
                      points.begin() + std::ptrdiff_t(first_point[k + 1]));
    for (std::size_t f = first_polygon[k]; f < first_polygon[k + 1]; ++f) {
      std::vector<std::size_t> polygon = soup.polygons[f];
      for (std::size_t& v : polygon) v -= first_point[k];
      out.polygons.push_back(std::move(polygon));
    }
    return out;
  }
};

// Where each input, then each `--also` mesh, is written: -o itself for one
// model, or the folder -o under the file's own name. Refuses paths that
// would overwrite an input or each other.
std::vector<std::string> output_paths(const CAR::cli::Options& o) {
  namespace fs = std::filesystem;
  std::vector<std::string> sources = o.inputs, paths;
  sources.insert(sources.end(), o.also.begin(), o.also.end());
  if (!CAR::cli::writes_a_folder(o)) {
    paths.push_back(o.output);
  } else {
    std::error_code ec;
    if (!fs::is_directory(o.output, ec))
      throw CAR::Input_error(o.output + ": with several inputs or --also, -o must be an existing folder");
    for (const std::string& source : sources)
      paths.push_back((fs::path(o.output) / fs::path(source).filename()).string());
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!CAR::is_supported_model_path(paths[i]))
      throw CAR::Input_error(paths[i] + ": unknown output format (use .off, .obj, .ply or .stl)");
    std::error_code ec;
    const fs::path out(paths[i]);
    if (out.has_parent_path() && !fs::is_directory(out.parent_path(), ec))
      throw CAR::Input_error(paths[i] + ": output folder does not exist");
    for (const std::string& source : sources)
      if (same_file(source, paths[i]))
        throw CAR::Input_error(paths[i] + ": the output would overwrite the input");
    for (std::size_t j = 0; j < i; ++j)
      if (fs::path(paths[j]).filename() == fs::path(paths[i]).filename())
        throw CAR::Input_error(paths[i] + ": two inputs have this name; the outputs would collide");
  }
  return paths;
}

// Writes every file or none: each goes to a temporary beside its target
// first, and only when all are complete are they renamed over the targets.
void write_models(const std::vector<std::string>& paths,
                  const std::vector<CAR::Polygon_soup>& soups) {
  namespace fs = std::filesystem;
  std::vector<std::string> temporaries;
  auto remove_temporaries = [&] {
    std::error_code ec;
    for (const std::string& t : temporaries) fs::remove(t, ec);
  };
  try {
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const fs::path target(paths[k]);
      temporaries.push_back((target.parent_path() / (".tmp-part-" + std::to_string(::getpid()) +
                                                      "-" + target.filename().string()))
                                .string());
      try {
        CAR::write_model(temporaries.back(), soups[k]);
      } catch (const CAR::Input_error&) {  // named as asked for, not as the temporary
        throw CAR::Input_error(paths[k] + ": cannot be written");
      }
    }
  } catch (...) {
    remove_temporaries();
    throw;
  }
  for (std::size_t k = 0; k < paths.size(); ++k) {
    std::error_code ec;
    fs::rename(temporaries[k], paths[k], ec);
    if (ec) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + std::ptrdiff_t(k));
      remove_temporaries();
      throw CAR::Input_error(paths[k] + ": cannot be written (" + ec.message() + ")");
    }
  }
}

// The region targets of resizing step `step`, their regions selected.
std::vector<CAR::Region_target> step_targets(const CAR::cli::Options& o, std::size_t step,
                                             const std::vector<std::vector<std::size_t>>& regions) {
  std::vector<CAR::Region_target> targets;
  for (std::size_t k = 0; k < o.region_targets.size(); ++k)
    if (o.region_targets[k].step == step) {
      targets.push_back(o.region_targets[k].target);
      targets.back().points = regions[k];
    }
  return targets;
}

// What one resizing step did, for the report.
struct Step_record {
  CAR::Vec3 scale;
  CAR::Resizing_result result;
  double factor_seconds = 0;
  CAR::Solver_options solver;  ///< as used: a turned region iterates with rotations
  CAR::cli::Json targets = CAR::cli::Json::array();
  double resize_seconds = 0;  ///< all of `resize()`: solves, retries, interpolation
};

int run(const CAR::cli::Options& o) {
  const auto start = Clock::now();
  CAR::cli::Progress_printer printer(std::cerr, ::isatty(STDERR_FILENO) == 1, o.quiet);
  std::mutex printing;  // the importance analysis and the symmetry detection run side by side
  auto log = [&](const std::string& stage) {
    const std::lock_guard<std::mutex> lock(printing);
    printer.stage(stage);
  };
  const CAR::Progress progress = [&](const std::string& stage, double fraction) {
    const std::lock_guard<std::mutex> lock(printing);
    printer.progress(stage, fraction);
  };
  CAR::Importance_options importance_options = o.importance;
  importance_options.saliency.progress = progress;
  importance_options.vulnerability.progress = progress;
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    std::size_t(o.threads));
  const std::vector<std::string> outputs = o.analyze ? std::vector<std::string>{} : output_paths(o);
  // what the run writes besides the outputs (`by` names it) must not be an input or an output
  const auto refuse_overwriting = [&](const std::string& file, const std::string& by) {
    for (const auto* files : {&o.inputs, &o.also})
      for (const std::string& input : *files)
        if (same_file(input, file))
          throw CAR::Input_error(file + ": " + by + " would overwrite the input");
    for (const std::string& output : outputs)
      if (same_file(output, file)) throw CAR::Input_error(file + ": " + by + " would overwrite an output");
  };
  if (!o.timings_file.empty()) refuse_overwriting(o.timings_file, "--timings");
  if (!o.report_dir.empty())
    for (const std::string& file : Report_files(o.report_dir).all())
      refuse_overwriting(file, "the report");

  auto t0 = Clock::now();
  // a cache hit replaces reading, the analysis and the preparation
  const std::string cache_file =
      o.cache_dir.empty() ? "" : CAR::cli::cache_path(o.cache_dir, o.arguments, o.inputs);
  std::optional<CAR::cli::Cached_run> cached;
  if (!cache_file.empty()) {
    cached = CAR::cli::load_cached_run(cache_file, o.inputs.size());
    log(cached ? "reading the cache " + cache_file : "not cached yet: " + cache_file);
  }
  Scene_files scene;
  if (cached) {
    scene.soup = std::move(cached->soup);
    scene.first_point = std::move(cached->first_point);
    scene.first_polygon = std::move(cached->first_polygon);
  } else {
    for (const std::string& input : o.inputs) {
      log("reading " + input);
      scene.add(CAR::read_model(input));
    }
  }
  std::vector<CAR::Polygon_soup> carried;
  for (const std::string& file : o.also) {
    log("reading " + file);
    carried.push_back(CAR::read_model(file));
  }
  const CAR::Polygon_soup& soup = scene.soup;
  const double read_seconds = seconds_since(t0);
  const auto faces = CAR::triangulate_polygons(soup);

  std::size_t components = 0;
  const auto component = CAR::connected_components(soup, &components);
  // the user's regions are important: the marked ones and the targeted ones
  std::vector<double> user;
  std::vector<std::vector<std::size_t>> target_regions;
  for (const auto& op : o.region_targets)
    target_regions.push_back(CAR::cli::select_region(op.region, soup, component, components));
  if (!o.important.empty() || !target_regions.empty()) user.assign(soup.points.size(), 0.0);
  for (const auto& spec : o.important)
    for (std::size_t v : CAR::cli::select_region(spec, soup, component, components)) user[v] = 1;
  for (const auto& region : target_regions)
    for (std::size_t v : region) user[v] = 1;
  // a cached analysis serves every target: vulnerability to any stretch
  const std::optional<CAR::Vec3> analysis_scale =
      o.have_scale && o.cache_dir.empty() ? std::optional<CAR::Vec3>(o.scale) : std::nullopt;
  // The importance analysis and the symmetries do not depend on each other,
  // and the space needs the relations only where they mirror it: the
  // detection runs beside the space where a resizer may take it, else
  // beside the analysis (Space_beside_detection::run(); bench/RESULTS.md).
  // The analysis reports its progress; a detection still running when it
  // is done then says so, and reports its own.
  CAR::Resizing_options options = o.resizing;
  options.log = log;
  CAR::internal::Space_beside_detection beside;
  CAR::Model_importance importance;
  std::vector<CAR::Symmetry_relation> symmetries;
  double symmetry_seconds = 0, analysis_seconds = 0;
  const auto start_init = Clock::now();
  if (cached) {
    importance = cached->importance;
    symmetries = cached->symmetries;
  } else {
    const bool analysing = o.importance.source != CAR::Importance_source::user;
    const bool space_beside =
        o.detect_symmetry && !o.analyze &&
        CAR::internal::Space_beside_detection::worth_building(soup.points, faces.triangles,
                                                              options);
    // the relations given, or region targets, would leave it untaken
    const bool factorise_beside = o.reflections.empty() && o.rigid_pairs.empty() &&
                                  step_targets(o, 0, target_regions).empty();
    if (analysing)  // a detection after the analysis says so when it starts
      log(o.detect_symmetry && !space_beside ? "analysing importance and detecting symmetry"
                                             : "analysing importance");
    else if (o.detect_symmetry)
      log("detecting symmetry");
    std::atomic<bool> analysed{false}, detected{false};
    const CAR::Progress detection_progress = [&](const std::string& stage, double fraction) {
      if (analysed) progress(stage, fraction);
    };
    Model_relations relations;
    const auto start_analysis = Clock::now();
    beside.run(
        soup.points, faces.triangles, importance.importance, options, space_beside,
        factorise_beside,
        [&] {
          importance = CAR::compute_model_importance(soup.points, faces.triangles, analysis_scale,
                                                     user, importance_options);
          analysed = true;
          if (analysing && o.detect_symmetry && !detected) log("detecting symmetry");
        },
        [&] {  // the user's relations too
          const auto start_symmetry = Clock::now();
          relations = model_relations(o, soup, faces.triangles, component, components,
                                      detection_progress);
          symmetry_seconds = seconds_since(start_symmetry);
          detected = true;
        });
    analysis_seconds = seconds_since(start_analysis);
    CAR::weight_by_importance(relations.detected, importance.importance);
    symmetries = std::move(relations.given);
    symmetries.insert(symmetries.end(), relations.detected.begin(), relations.detected.end());
  }
  const std::size_t user_relations = o.reflections.size() + o.rigid_pairs.size();

  using CAR::cli::Json;
  Json report = Json::object();
  if (!o.report_dir.empty()) {
    Json input = Json::object();
    if (o.inputs.size() == 1) {
      input.set("file", o.inputs[0]);
    } else {
      Json files = Json::array();
      for (const std::string& f : o.inputs) files.push(Json(f));
      input.set("files", files);
    }
    report.set("input", input.set("vertices", soup.points.size())
                            .set("faces", soup.polygons.size())
                            .set("components", components));
    if (o.have_scale) report.set("scale", o.scale);
    report.set("analysis", analysis_report(o, importance));
  }
  Json timings = Json::object()
                     .set("read", read_seconds)
                     .set("saliency", importance.saliency_seconds)
                     .set("vulnerability", importance.vulnerability_seconds)
                     .set("symmetry", symmetry_seconds)
                     .set("analysis", analysis_seconds);
  // the stage timings with the sizes that explain them, for --timings
  const auto write_timings = [&](std::size_t tets, int retries) {
    if (o.timings_file.empty()) return;
    Json record = Json::object()
                      .set("vertices", soup.points.size())
                      .set("faces", soup.polygons.size())
                      .set("tets", tets)
                      .set("retries", retries)
                      .set("threads", tbb::this_task_arena::max_concurrency())
                      .set("huge_pages", CAR::cli::malloc_asks_for_huge_pages())
                      .set("timings_s", Json(timings).set("total", seconds_since(start)))
                      .set("peak_memory_mb", CAR::cli::peak_memory_mb());
    CAR::cli::write_text_file(o.timings_file, record.dump() + "\n");
  };
  // written last, so that a failed resizing leaves no report; `resized` null
  // for --analyze, which removes the resizing pictures of an earlier run
  const auto write_report = [&](const Resized* resized) {
    if (o.report_dir.empty()) return;
    std::error_code ec;  // a folder that cannot be made shows as a file that cannot be written
    std::filesystem::create_directories(o.report_dir, ec);
    const Report_files files(o.report_dir);
    if (!resized)
      for (const std::string& stale : {files.resizing_png, files.distortion_png,
                                       files.distortion_ply, files.protective_mesh_png})
        std::filesystem::remove(stale, ec);
    const auto fields = analysis_fields(importance);
    CAR::cli::write_fields_ply(files.importance_ply, soup, fields);
    CAR::cli::write_png_file(files.importance_png,
                             CAR::cli::fields_picture(soup.points, faces.triangles, fields,
                                                      o.report_up));
    CAR::cli::write_png_file(files.symmetry_png,
                             CAR::cli::symmetry_picture(soup.points, faces.triangles, symmetries,
                                                        o.report_up));
    if (resized) write_resizing_pictures(files, soup, faces, *resized, o.report_up);
    report.set("timings_s", timings.set("total", seconds_since(start)));
    report.set("peak_memory_mb", CAR::cli::peak_memory_mb());
    CAR::cli::write_text_file(files.json, report.dump() + "\n");
  };
  if (o.analyze) {
    if (!o.report_dir.empty())
      report.set("symmetries",
                 symmetry_report(symmetries, user_relations, soup.points, faces.triangles,
                                 nullptr, o.scale));
    write_report(nullptr);
    write_timings(0, 0);
    log("done");
    return EXIT_SUCCESS;
  }

  options.symmetries = symmetries;
  bool prepared_from_cache = false;
  // the systems the cache holds factorised: the first and its retries
  const std::size_t cached_systems = cached ? cached->prepared.factorisations.size() : 0;
  CAR::Model_resizer resizer = [&] {
    if (cached) {
      try {
        CAR::Model_resizer adopted(soup.points, faces.triangles, importance.importance, options,
                                   step_targets(o, 0, target_regions),
                                   std::move(cached->prepared));
        prepared_from_cache = true;
        return adopted;
      } catch (const std::exception& e) {  // a cache that does not fit, or a system it breaks
        log(std::string("the cache does not fit (") + e.what() + "): preparing again");
      }
    }
    return beside.resizer(soup.points, faces.triangles, importance.importance, options,
                          step_targets(o, 0, target_regions));
  }();
  const double init_seconds = seconds_since(start_init);
  // after the first target, so that the factorisations of the retries it
  // needed (`systems` in all) are kept too; again when a cached run
  // factorised a retry the cache lacked
  const auto keep_in_cache = [&](std::size_t systems) {
    // only CHOLMOD's factorisations are kept: with another solver a cached
    // run has nothing to add
    const bool new_factorisations =
        options.solver.linear_solver == CAR::Linear_solver::cholmod && systems > cached_systems;
    if (cache_file.empty() || (prepared_from_cache && !new_factorisations)) return;
    log("writing the cache");
    t0 = Clock::now();
    CAR::Model_importance kept = importance;
    kept.saliency_seconds = kept.vulnerability_seconds = 0;
    try {
      CAR::cli::save_cached_run(cache_file, {soup, scene.first_point, scene.first_polygon,
                                             std::move(kept), symmetries, resizer.prepared()});
    } catch (const CAR::Input_error& e) {  // the run needs no cache
      std::cerr << "car_resize: warning: " << e.what() << "\n";
    }
    timings.set("cache_write", seconds_since(t0));
  };
  // what the report tells of the protective mesh, as built for the input
  Json mesh_report = Json::object(), mirrored = Json::array();
  {
    const CAR::Protective_mesh& pm = resizer.protective_mesh();
    mesh_report.set("vertices", pm.points.size())
        .set("tets", pm.tets.size())
        .set("min_dihedral_deg", pm.min_dihedral_deg)
        .set("margin", options.protective_mesh.margin);
    for (int a = 0; a < 3; ++a)
      if (!pm.mirror_vertex[a].empty()) mirrored.push(Json(std::string(1, "xyz"[a])));
  }
  CAR::Preparation_timings preparation = resizer.timings();
  if (beside.taken()) {
    preparation.tetmesh = beside.timings().tetmesh;
    preparation.embed = beside.timings().embed;
    preparation.transfer = beside.timings().transfer;
  }
  const std::size_t rest_tets = resizer.protective_mesh().tets.size();
  // for the report's picture: later steps deform this mesh further
  const CAR::Protective_mesh rest_mesh =
      o.report_dir.empty() ? CAR::Protective_mesh() : resizer.protective_mesh();
  const std::vector<double> rest_mesh_importance =
      o.report_dir.empty() ? std::vector<double>() : resizer.mesh_importance();
  const std::vector<CAR::Symmetry_use> symmetry_uses = resizer.symmetry_uses();
  const CAR::Axis_box model_box = resizer.model_box();

  // Each step resizes the previous result: the resizer of step k > 0
  // continues the previous one (its deformed protective mesh, embedding and
  // relations), with the importance for its own stretch.
  std::vector<CAR::Vec3> scales{o.scale};
  scales.insert(scales.end(), o.then.begin(), o.then.end());
  std::vector<Step_record> steps;
  std::vector<CAR::Vec3> points = soup.points;
  for (std::size_t k = 0; k < scales.size(); ++k) {
    if (k > 0) {
      log("step " + std::to_string(k + 1) + " of " + std::to_string(scales.size()));
      const auto step_importance = CAR::compute_model_importance(
          points, faces.triangles, scales[k], user, importance_options);
      resizer = resizer.continued(steps.back().result, step_importance.importance,
                                  step_targets(o, k, target_regions));
    }
    const std::vector<CAR::Region_target>& targets = resizer.region_targets();
    const auto resize_start = Clock::now();
    std::optional<CAR::Resizing_result> resized;
    try {
      resized = resizer.resize(scales[k]);
    } catch (const CAR::Resizing_failure&) {  // after every retry: the preparation is kept
      if (k == 0) keep_in_cache(std::size_t(options.retries) + 1);
      throw;
    }
    Step_record step{scales[k], std::move(*resized), resizer.timings().factor,
                     resizer.solver_options(), Json::array()};
    step.resize_seconds = seconds_since(resize_start);
    if (k == 0) keep_in_cache(std::size_t(step.result.retries_used) + 1);
    if (!step.result.extent_met)
      std::cerr << "car_resize: warning: the model's extent misses the target after every retry "
                   "(a model too stiff to follow the box: try a lower --contrast)\n";
    std::size_t index = 0;
    for (std::size_t r = 0; r < o.region_targets.size(); ++r) {
      if (o.region_targets[r].step != k) continue;
      const auto e = CAR::region_target_error(points, step.result.points, targets[index++], scales[k]);
      step.targets.push(Json::object()
                            .set("option", o.region_targets[r].region.flag)
                            .set("region", o.region_targets[r].region.text)
                            .set("vertices", target_regions[r].size())
                            .set("centroid_error", e.centroid)
                            .set("angle_error_deg", e.angle_deg)
                            .set("scale_error", e.scale)
                            .set("shape_error", e.shape));
    }
    for (CAR::Polygon_soup& mesh : carried) mesh.points = resizer.carry(mesh.points, step.result);
    points = step.result.points;
    steps.push_back(std::move(step));
  }
  const CAR::Resizing_result& result = steps.back().result;

  log(outputs.size() == 1 ? "writing " + outputs[0]
                          : "writing " + std::to_string(outputs.size()) + " files to " + o.output);
  t0 = Clock::now();
  std::vector<CAR::Polygon_soup> written;
  for (std::size_t k = 0; k < o.inputs.size(); ++k) written.push_back(scene.part(k, points));
  written.insert(written.end(), carried.begin(), carried.end());
  write_models(outputs, written);
  const double write_seconds = seconds_since(t0);

  // solve: all of resize() but its last interpolation (the retries too;
  // the earlier solves' interpolations, a few ms each, count as solving)
  double solve_seconds = 0, interpolate_seconds = 0;
  for (const Step_record& step : steps) {
    solve_seconds += step.resize_seconds - step.result.interpolate_seconds;
    interpolate_seconds += step.result.interpolate_seconds;
  }
  timings.set("tetmesh", preparation.tetmesh)
      .set("embed", preparation.embed)
      .set("transfer", preparation.transfer)
      .set("factor", preparation.factor)
      .set("init", init_seconds)
      .set("space_beside_detection", beside.taken())
      .set("factorised_beside_detection", beside.factorised_taken())
      .set("solve", solve_seconds)
      .set("interpolate", interpolate_seconds)
      .set("write", write_seconds);
  CAR::Vec3 total{1, 1, 1};
  for (const CAR::Vec3& s : scales)
    for (int a = 0; a < 3; ++a) total[a] *= s[a];
  if (!o.report_dir.empty()) {
    report.set("protective_mesh", mesh_report);
    report.set(
        "solver",
        Json::object()
            .set("energy", options.solver.energy == CAR::Energy::paper ? "paper" : "similarity")
            .set("factorization", CAR::linear_solver_name(options.solver.linear_solver))
            .set("linear_iterations", result.mesh.linear_iterations)
            .set("contrast", options.contrast)
            .set("transfer", transfer_name(options.transfer))
            .set("exterior_importance", options.exterior_importance)
            .set("smoothness", options.solver.smoothness)
            .set("steps", options.solver.steps)
            .set("iterations", options.solver.iterations));
    Json step_list = Json::array();
    for (const Step_record& step : steps) {
      step_list.push(Json::object()
                         .set("scale", step.scale)
                         .set("solves", step.result.solves)
                         .set("retries", step.result.retries_used)
                         .set("factor_s", step.factor_seconds)
                         .set("solve_s", step.result.mesh.solve_seconds)
                         .set("iterations", step.solver.iterations)
                         .set("rotations", step.solver.rotations)
                         .set("region_targets", step.targets));
    }
    report.set("steps", step_list);
    report.set("quality", quality_report(soup, points, importance.importance, total,
                                         model_box.scaled(total), result));
    report.set("symmetries",
               symmetry_report(symmetries, user_relations, soup.points, faces.triangles, &points,
                               total, symmetry_uses));
    report.set("protective_mesh_mirrored_about", mirrored);
  }
  const Resized resized{points, total, rest_mesh, rest_mesh_importance, result.mesh.positions};
  write_report(&resized);
  write_timings(rest_tets, result.retries_used);
  log("done");
  return EXIT_SUCCESS;
}

}  // namespace

int main(int argc, char** argv) {
  CAR::cli::restart_with_huge_pages(argv);
  CAR::use_one_blas_thread();  // the solvers' three axes at once, not BLAS's threads beside TBB's
  try {
    const CAR::cli::Options options = CAR::cli::parse_command_line(argc, argv);
    if (options.help) {
      std::cout << CAR::cli::usage();
      return EXIT_SUCCESS;
    }
    if (options.version) {
      std::cout << "car_resize " CGAL_CONTENT_AWARE_RESIZING_3_VERSION
                   " (Content_aware_resizing_3; CGAL " CGAL_VERSION_STR ", Eigen "
                << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.' << EIGEN_MINOR_VERSION
                << ", oneTBB " << TBB_VERSION_STRING << ", Boost " << BOOST_VERSION / 100000 << '.'
                << BOOST_VERSION / 100 % 1000 << '.' << BOOST_VERSION % 100
                << ", linear solver " << CAR::linear_solver_name(CAR::default_linear_solver())
                << ")\n";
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
