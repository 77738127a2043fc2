// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "cache.h"

#include <CGAL/Content_aware_resizing_3/internal/bytes.h>
#include <CGAL/Content_aware_resizing_3/internal/whole_file.h>
#include <CGAL/Content_aware_resizing_3/version.h>
#include <CGAL/version.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <type_traits>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {
namespace {

using internal::Hash64;
using internal::Reader;
using internal::Writer;

// bumped whenever the layout or what is cached changes (3: factors in the
// mesh's nested-dissection order, which a fresh run now gives)
constexpr char magic[] = "car_resize cache 3";

std::string file_contents(const std::string& path) {
  std::optional<std::string> bytes = internal::read_whole_file(path);
  if (!bytes) throw Input_error(path + ": cannot be read");
  return std::move(*bytes);
}

void write_relation(Writer& w, const Symmetry_relation& r) {
  w.value(std::uint8_t(r.type == Symmetry_type::rigid));
  w.value(r.normal);
  w.value(r.offset);
  w.value(r.rotation);
  w.value(r.translation);
  w.values(r.pairs);
  w.values(r.support);
  w.value(r.weight);
}

bool finite(const Vec3& v) { return std::isfinite(v[0] + v[1] + v[2]); }

// a relation as the rest of a run may take it: finite, a unit normal, a
// proper rotation, a weight >= 0, its support among the n points
bool read_relation(Reader& in, std::size_t n, Symmetry_relation& r) {
  std::uint8_t rigid = 0;
  if (!in.value(rigid) || rigid > 1) return false;
  r.type = rigid ? Symmetry_type::rigid : Symmetry_type::reflection;
  if (!(in.value(r.normal) && in.value(r.offset) && in.value(r.rotation) &&
        in.value(r.translation) && in.values(r.pairs) && in.values(r.support) &&
        in.value(r.weight)))
    return false;
  const double norm2 = r.normal[0] * r.normal[0] + r.normal[1] * r.normal[1] +
                       r.normal[2] * r.normal[2];
  bool ok = finite(r.normal) && std::abs(norm2 - 1) < 1e-6 && std::isfinite(r.offset) &&
            finite(r.translation) && r.weight >= 0 && std::isfinite(r.weight);
  for (int i = 0; i < 3 && ok; ++i)
    for (int j = 0; j < 3 && ok; ++j) {
      double dot = 0;
      for (int k = 0; k < 3; ++k) dot += r.rotation[k][i] * r.rotation[k][j];
      ok = std::abs(dot - (i == j)) < 1e-6;
    }
  const Mat3& m = r.rotation;
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  ok = ok && det > 0;
  for (const auto& [p, q] : r.pairs) ok = ok && finite(p) && finite(q);
  for (std::size_t v : r.support) ok = ok && v < n;
  return ok;
}

// what a measure per point must be: absent, or one value in [0,1] per point
bool per_point_measure(const std::vector<double>& values, std::size_t n, bool required) {
  if (values.empty()) return !required;
  if (values.size() != n) return false;
  for (double v : values)
    if (!(v >= 0 && v <= 1)) return false;
  return true;
}

// each input's points and polygons in order, its polygons on its own points
bool valid_parts(const Cached_run& run, std::size_t inputs) {
  const auto& fp = run.first_point;
  const auto& ff = run.first_polygon;
  if (fp.size() != inputs + 1 || ff.size() != inputs + 1 || fp.front() != 0 || ff.front() != 0 ||
      fp.back() != run.soup.points.size() || ff.back() != run.soup.polygons.size())
    return false;
  for (std::size_t k = 0; k < inputs; ++k) {
    if (fp[k] > fp[k + 1] || ff[k] > ff[k + 1]) return false;
    for (std::size_t f = ff[k]; f < ff[k + 1]; ++f)
      for (std::size_t v : run.soup.polygons[f])
        if (v < fp[k] || v >= fp[k + 1]) return false;
  }
  return true;
}

}  // namespace

std::string cache_path(const std::string& dir, const std::vector<std::string>& arguments,
                       const std::vector<std::string>& inputs) {
  // the options that only concern the target or the run, with their values
  static const std::vector<std::pair<std::string, int>> ignored{
      {"-o", 1},        {"--output", 1},  {"--scale", 3}, {"--then", 3},  {"--report", 1},
      {"--report-up", 1}, {"--timings", 1}, {"--threads", 1}, {"--cache", 1}, {"--quiet", 0},
      {"-q", 0}};
  Hash64 hash;
  hash.add(magic);
  // another version may prepare otherwise (its defaults, its Mesh_3)
  hash.add(CGAL_CONTENT_AWARE_RESIZING_3_VERSION " " CGAL_VERSION_STR);
  std::set<std::string> files;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    int skip = -1;
    for (const auto& [name, values] : ignored)
      if (arguments[i] == name) skip = values;
    if (skip >= 0) {
      i += std::size_t(skip);
      continue;
    }
    hash.add(arguments[i]);
    if (arguments[i].rfind("ids:", 0) == 0) files.insert(arguments[i].substr(4));
  }
  for (const std::string& input : inputs) hash.add(file_contents(input));
  for (const std::string& file : files) hash.add(file_contents(file));
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.car3", static_cast<unsigned long long>(hash.value()));
  return (std::filesystem::path(dir) / name).string();
}

std::optional<Cached_run> load_cached_run(const std::string& path, std::size_t inputs) {
  std::optional<std::string> bytes = internal::read_whole_file(path);
  // the header, the payload and the payload's hash: a damaged file is a miss
  if (!bytes || bytes->size() < sizeof magic + 8 ||
      std::memcmp(bytes->data(), magic, sizeof magic) != 0)
    return std::nullopt;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes->data() + bytes->size() - 8, 8);
  Hash64 payload_hash;
  payload_hash.add(bytes->data() + sizeof magic, bytes->size() - sizeof magic - 8);
  if (payload_hash.value() != stored) return std::nullopt;
  Reader in(*bytes, sizeof magic, bytes->size() - 8);

  Cached_run run;
  std::vector<std::uint64_t> polygon_sizes;
  std::vector<std::size_t> indices;
  if (!in.values(run.soup.points) || !in.values(polygon_sizes) || !in.values(indices))
    return std::nullopt;
  std::size_t at = 0;
  for (std::uint64_t size : polygon_sizes) {
    if (size > indices.size() - at) return std::nullopt;
    run.soup.polygons.emplace_back(indices.begin() + std::ptrdiff_t(at),
                                   indices.begin() + std::ptrdiff_t(at + size));
    at += std::size_t(size);
  }
  const std::size_t n = run.soup.points.size();
  std::uint64_t relations = 0;
  if (at != indices.size() || !in.values(run.first_point) || !in.values(run.first_polygon) ||
      !in.values(run.importance.saliency) || !in.values(run.importance.vulnerability) ||
      !in.values(run.importance.importance) || !in.value(relations))
    return std::nullopt;
  for (std::uint64_t r = 0; r < relations; ++r) {
    Symmetry_relation relation;
    if (!read_relation(in, n, relation)) return std::nullopt;
    run.symmetries.push_back(std::move(relation));
  }
  Protective_mesh& mesh = run.prepared.mesh;
  if (!in.value(mesh.box) || !in.values(mesh.points) || !in.values(mesh.tets) ||
      !in.values(mesh.box_faces) || !in.value(mesh.min_dihedral_deg))
    return std::nullopt;
  for (auto& mirror : mesh.mirror_vertex)
    if (!in.values(mirror)) return std::nullopt;
  std::uint64_t factorisations = 0;
  if (!in.values(run.prepared.samples.tet) || !in.values(run.prepared.samples.weights) ||
      !in.values(run.prepared.mesh_importance) || !in.value(factorisations) ||
      factorisations > bytes->size() / sizeof(std::uint64_t))  // each at least its count
    return std::nullopt;
  run.prepared.factorisations.resize(std::size_t(factorisations));
  for (std::string& factorisation : run.prepared.factorisations)
    if (!in.text(factorisation)) return std::nullopt;
  if (!in.at_end()) return std::nullopt;
  // what the run indexes with before the resizer checks the prepared space
  try {
    check_polygon_soup(run.soup, path);
  } catch (const Input_error&) {
    return std::nullopt;
  }
  if (!valid_parts(run, inputs) || !per_point_measure(run.importance.importance, n, true) ||
      !per_point_measure(run.importance.saliency, n, false) ||
      !per_point_measure(run.importance.vulnerability, n, false))
    return std::nullopt;
  return run;
}

void save_cached_run(const std::string& path, const Cached_run& run) {
  Writer w;
  w.values(run.soup.points);
  std::vector<std::uint64_t> polygon_sizes;
  std::vector<std::size_t> indices;
  for (const auto& polygon : run.soup.polygons) {
    polygon_sizes.push_back(polygon.size());
    indices.insert(indices.end(), polygon.begin(), polygon.end());
  }
  w.values(polygon_sizes);
  w.values(indices);
  w.values(run.first_point);
  w.values(run.first_polygon);
  w.values(run.importance.saliency);
  w.values(run.importance.vulnerability);
  w.values(run.importance.importance);
  w.value(std::uint64_t(run.symmetries.size()));
  for (const Symmetry_relation& r : run.symmetries) write_relation(w, r);
  const Protective_mesh& mesh = run.prepared.mesh;
  w.value(mesh.box);
  w.values(mesh.points);
  w.values(mesh.tets);
  w.values(mesh.box_faces);
  w.value(mesh.min_dihedral_deg);
  for (const auto& mirror : mesh.mirror_vertex) w.values(mirror);
  w.values(run.prepared.samples.tet);
  w.values(run.prepared.samples.weights);
  w.values(run.prepared.mesh_importance);
  w.value(std::uint64_t(run.prepared.factorisations.size()));
  // the factorisations (most of the bytes) follow as they are, uncopied
  Hash64 payload_hash;
  payload_hash.add(w.bytes().data(), w.bytes().size());
  for (const std::string& factorisation : run.prepared.factorisations) {
    const std::uint64_t size = factorisation.size();
    payload_hash.add(&size, sizeof size);
    payload_hash.add(factorisation.data(), factorisation.size());
  }
  const std::uint64_t checksum = payload_hash.value();

  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(magic, sizeof magic);
    out.write(w.bytes().data(), std::streamsize(w.bytes().size()));
    for (const std::string& factorisation : run.prepared.factorisations) {
      const std::uint64_t size = factorisation.size();
      out.write(reinterpret_cast<const char*>(&size), sizeof size);
      out.write(factorisation.data(), std::streamsize(factorisation.size()));
    }
    out.write(reinterpret_cast<const char*>(&checksum), sizeof checksum);
    if (!out.flush()) {
      std::filesystem::remove(temporary, ec);
      throw Input_error(path + ": the cache cannot be written");
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Input_error(path + ": the cache cannot be written");
  }
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
