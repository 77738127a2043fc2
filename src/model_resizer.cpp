// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/internal/used_vertices.h>
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Samples on the model closer than this (fraction of the diagonal) make sure
// that every tetrahedron a large face crosses receives the face's importance.
constexpr double sample_spacing = 0.01;

// the triangles flagged in `keep`, on their own vertices, with their importance
std::pair<Polygon_soup, std::vector<double>> sub_soup(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
    const std::vector<double>& importance, const std::vector<bool>& keep) {
  Polygon_soup soup;
  std::vector<double> values;
  std::vector<std::size_t> index(points.size(), std::size_t(-1));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!keep[t]) continue;
    std::vector<std::size_t> polygon;
    for (std::size_t v : triangles[t]) {
      if (index[v] == std::size_t(-1)) {
        index[v] = soup.points.size();
        soup.points.push_back(points[v]);
        values.push_back(importance[v]);
      }
      polygon.push_back(index[v]);
    }
    soup.polygons.push_back(polygon);
  }
  return {soup, values};
}

// Makes a relation whose linear part is within the angle `tolerance` of a
// diagonal one (a reflection in an axis-aligned plane, a half-turn about an
// axis, a translation) exactly diagonal: the solver then keeps it exactly
// in every solve, and a new target is still a precomputed step. The plane's
// offset or the translation is refitted to the pairs, so that the snap turns
// the relation about its pairs, not about the origin.
void snap_to_axes(Symmetry_relation& r, double tolerance) {
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero(), mean_q = Eigen::Vector3d::Zero();
  for (const auto& [p, q] : r.pairs) {
    mean_p += internal::vec(p) / double(r.pairs.size());
    mean_q += internal::vec(q) / double(r.pairs.size());
  }
  if (r.type == Symmetry_type::reflection) {
    for (int a = 0; a < 3; ++a)
      if (std::acos(std::min(1.0, std::abs(r.normal[a]))) <= tolerance) {
        const double sign = r.normal[a] < 0 ? -1 : 1;
        r.normal = {0, 0, 0};
        r.normal[a] = sign;
        if (!r.pairs.empty()) r.offset = sign * 0.5 * (mean_p(a) + mean_q(a));
      }
    return;
  }
  Mat3 diagonal{};
  double trace = 0;  // of diagonal^T rotation
  for (int a = 0; a < 3; ++a) {
    diagonal[a][a] = r.rotation[a][a] < 0 ? -1 : 1;
    trace += diagonal[a][a] * r.rotation[a][a];
  }
  const double det = diagonal[0][0] * diagonal[1][1] * diagonal[2][2];
  if (!(det > 0 && std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) <= tolerance)) return;
  r.rotation = diagonal;
  if (!r.pairs.empty())
    for (int a = 0; a < 3; ++a) r.translation[a] = mean_q(a) - diagonal[a][a] * mean_p(a);
}

// The axis whose mid-plane of `box` the (axis-aligned) reflection is, within
// the distance `tolerance` (fraction of the diagonal), or -1.
int mid_plane_axis(const Symmetry_relation& r, const Axis_box& box, double tolerance) {
  if (r.type != Symmetry_type::reflection) return -1;
  for (int a = 0; a < 3; ++a)
    if (std::abs(r.normal[a]) == 1 &&
        std::abs(r.normal[a] * r.offset - box.center(a)) <= tolerance * box.diagonal())
      return a;
  return -1;
}

// M T M for the reflection M in the plane x_axis = plane: the relation the
// mirror image of a relation's pairs obeys, with those pairs.
Symmetry_relation mirrored_relation(const Symmetry_relation& r, int axis, double plane) {
  auto mirror = [&](Vec3 p) {
    p[axis] = 2 * plane - p[axis];
    return p;
  };
  Symmetry_relation m = r;
  if (r.type == Symmetry_type::reflection) {
    m.normal[axis] = -m.normal[axis];
    const Vec3 on_plane = mirror({r.offset * r.normal[0], r.offset * r.normal[1],
                                  r.offset * r.normal[2]});
    m.offset = m.normal[0] * on_plane[0] + m.normal[1] * on_plane[1] + m.normal[2] * on_plane[2];
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m.rotation[i][j] *= (i == axis) == (j == axis) ? 1 : -1;
    m.translation = mirror(image(r, mirror({0, 0, 0})));
  }
  for (auto& [p, q] : m.pairs) {
    p = mirror(p);
    q = mirror(q);
  }
  m.support.clear();
  return m;
}

// 0 if `a` and `b` are the same map, 1 if `b` is `a`'s inverse, -1 if
// neither: linear parts within `linear_tolerance` (Frobenius), affine parts
// within `tolerance`.
int same_or_inverse(const Symmetry_relation& a, const Symmetry_relation& b, double tolerance,
                    double linear_tolerance) {
  if (a.type != b.type) return -1;
  using internal::affine_part;
  using internal::linear_part;
  if ((linear_part(a) - linear_part(b)).norm() <= linear_tolerance &&
      (affine_part(a) - affine_part(b)).norm() <= tolerance)
    return 0;
  const Eigen::Matrix3d inverse = linear_part(a).transpose();
  if ((inverse - linear_part(b)).norm() <= linear_tolerance &&
      (-inverse * affine_part(a) - affine_part(b)).norm() <= tolerance)
    return 1;
  return -1;
}

// How close two detected maps must be to be one relation: the accuracy of
// detect_symmetries() (0.5 degree, 0.2% of the diagonal).
constexpr double same_linear_part = 0.0087, same_affine_part = 0.002;

// Makes the relations, with their pairs, invariant under the mirrors of a
// mirrored protective mesh: each relation's mirrored pairs join the
// relation they obey (itself, its inverse with the pairs swapped, or
// another detected one), or a new relation. Otherwise the symmetry term
// alone would break the mesh's symmetry (boeing: 9e-4 of the diagonal
// instead of 1e-4; bench/RESULTS.md).
void close_under_mirrors(std::vector<Symmetry_relation>& relations,
                         const std::array<bool, 3>& axes, const Axis_box& box) {
  const double tolerance = same_affine_part * box.diagonal();
  for (int a = 0; a < 3; ++a) {
    if (!axes[a]) continue;
    const std::size_t count = relations.size();
    for (std::size_t k = 0; k < count; ++k) {
      Symmetry_relation m = mirrored_relation(relations[k], a, box.center(a));
      auto joined = relations.end();
      int relation = -1;
      for (auto it = relations.begin(); it != relations.end() && relation < 0; ++it)
        if ((relation = same_or_inverse(m, *it, tolerance, same_linear_part)) >= 0) joined = it;
      if (relation < 0) {
        relations.push_back(std::move(m));
        continue;
      }
      for (auto [p, q] : m.pairs) {
        if (relation == 1) std::swap(p, q);
        joined->pairs.push_back({p, q});
      }
    }
  }
}

// Whether the mirrors of a mirrored mesh (`axes`, about the centre of
// `box`) compose to the relation's map: a mirrored mesh with mirrored
// importance keeps it exactly, without rows of its own, whose pairs far
// apart in the mesh would only add fill-in to the factorisation.
bool kept_by_mirrors(const Symmetry_relation& r, const std::array<bool, 3>& axes,
                     const Axis_box& box) {
  for (int subset = 1; subset < 8; ++subset) {
    Symmetry_relation composed;  // the reflections about the axes in `subset`
    composed.type = Symmetry_type::rigid;
    int count = 0;
    bool available = true;
    for (int a = 0; a < 3; ++a) {
      if (!(subset >> a & 1)) continue;
      available = available && axes[a];
      composed.rotation[a][a] = -1;
      composed.translation[a] = 2 * box.center(a);
      ++count;
    }
    if (!available) continue;
    if (count == 1) {  // a single mirror is a reflection
      const int a = subset == 1 ? 0 : subset == 2 ? 1 : 2;
      composed.type = Symmetry_type::reflection;
      composed.normal = {0, 0, 0};
      composed.normal[a] = 1;
      composed.offset = box.center(a);
    }
    if (count == 3) continue;  // a point reflection is not a rotation
    // linear parts exactly (both snapped), affine parts within detection
    // accuracy: a snapped half-turn's axis is fitted to pairs that were not
    // yet closed under the mirrors
    if (same_or_inverse(r, composed, same_affine_part * box.diagonal(), 1e-9) >= 0) return true;
  }
  return false;
}

// Whether at least `fraction` of the vertices the triangles use have their
// image on the surface: a global relation, not a partial one.
bool is_global(const Symmetry_relation& r, const std::vector<Vec3>& points,
               const std::vector<std::array<std::size_t, 3>>& triangles, double fraction) {
  Symmetry_relation probe = r;
  probe.support.clear();
  find_symmetric_pairs(points, triangles, probe, 0.005, false, 1);
  const auto used = internal::used_vertices<Input_error>(points, triangles, "symmetry");
  return double(probe.support.size()) >= fraction * double(used.size());
}

}  // namespace

void validate_scale(const Vec3& scale) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(scale[a]) || !(scale[a] > 0) || scale[a] > 1000)
      throw Input_error("scale factor " + std::to_string(a + 1) +
                        " must be finite, positive and at most 1000");
}

struct Model_resizer::Impl {
  Resizing_options options;
  Axis_box model_box;
  Protective_mesh mesh;
  Embedding embedding;  // of the model's points
  std::vector<double> mesh_importance;
  std::unique_ptr<Resizing_solver> solver;
  Preparation_timings timings;
  std::vector<Symmetry_relation> symmetries;
  std::vector<Symmetry_constraint> symmetry_constraints;
  std::vector<Symmetry_use> symmetry_uses;

  void prepare_symmetries(const std::vector<std::array<std::int64_t, 4>>& neighbors);

  void log(const std::string& message) const {
    if (options.log) options.log(message);
  }
  Solver_options retry_options(int attempt) const {
    Solver_options s = options.solver;
    s.smoothness *= std::pow(4.0, attempt);
    s.steps *= 1 << attempt;
    return s;
  }
  // the contrast falls geometrically to its cube root over the retries:
  // folds come from stiff narrow regions (the extent correction then
  // stretches the box far beyond the target), which smoothing alone does not
  // relieve (bench/RESULTS.md, the car at 1 1.4 1)
  double retry_contrast(int attempt) const {
    return std::pow(options.contrast, 1 - 2.0 * attempt / (3.0 * std::max(options.retries, 1)));
  }
  Resizing_result solve_to_extent(const Resizing_solver& solver, const Vec3& scale) const;
  std::unique_ptr<Resizing_solver> make_solver(const Solver_options& s, double contrast) const {
    return std::make_unique<Resizing_solver>(mesh, mesh_importance, contrast,
                                             std::vector<Point_constraint>(), s,
                                             symmetry_constraints);
  }
};

Model_resizer::Model_resizer(const std::vector<Vec3>& points,
                             const std::vector<std::array<std::size_t, 3>>& triangles,
                             const std::vector<double>& importance, Resizing_options options)
    : m_impl(std::make_unique<Impl>()) {
  Impl& m = *m_impl;
  m.options = std::move(options);
  if (points.empty()) throw Input_error("the model has no points");
  if (importance.size() != points.size())
    throw std::invalid_argument("Model_resizer: one importance value per point expected");
  for (double w : importance)
    if (!(w >= 0 && w <= 1)) throw Input_error("importance values must lie in [0,1]");
  if (!(m.options.protective_mesh.margin > 0) || m.options.protective_mesh.margin > 10)
    throw Input_error("margin must be positive and at most 10");
  if (!(m.options.exterior_importance >= 0 && m.options.exterior_importance <= 1))
    throw Input_error("exterior importance must lie in [0,1]");
  if (!(m.options.extent_tolerance > 0) || m.options.extent_iterations < 1)
    throw Input_error("extent tolerance must be positive, with at least one iteration");
  m.model_box = bounding_box(points);
  const double diagonal = m.model_box.diagonal();
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    throw Input_error("the model has no extent (all points coincide)");

  if (!(m.options.symmetry_weight >= 0) || !std::isfinite(m.options.symmetry_weight))
    throw Input_error("the symmetry weight must be finite and non-negative");
  if (!(m.options.mirror_support >= 0 && m.options.mirror_support <= 1))
    throw Input_error("the mirror support must lie in [0,1]");
  m.symmetries = m.options.symmetries;
  for (Symmetry_relation& r : m.symmetries) {
    snap_to_axes(r, m.options.axis_tolerance);
    const int a = mid_plane_axis(r, m.model_box, m.options.axis_tolerance);
    if (a < 0 || !m.options.mirror_mesh || !is_global(r, points, triangles, m.options.mirror_support))
      continue;
    m.options.protective_mesh.mirror_axes[a] = true;
    r.normal = {0, 0, 0};
    r.normal[a] = 1;
    r.offset = m.model_box.center(a);
  }
  close_under_mirrors(m.symmetries, m.options.protective_mesh.mirror_axes, m.model_box);

  Polygon_soup soup{points, {}};
  for (const auto& t : triangles) soup.polygons.push_back({t[0], t[1], t[2]});
  const Importance_samples samples = sample_importance(soup, importance, sample_spacing * diagonal);

  m.log("protective mesh");
  auto t0 = std::chrono::steady_clock::now();
  m.mesh = make_protective_mesh(m.model_box.enlarged(m.options.protective_mesh.margin), diagonal,
                                samples.points, samples.importance, m.options.protective_mesh);
  m.timings.tetmesh = seconds_since(t0);

  m.log("embedding");
  t0 = std::chrono::steady_clock::now();
  const auto neighbors = tet_neighbors(m.mesh.tets);
  const Embedding sample_embedding = embed_points(m.mesh, neighbors, samples.points);
  m.embedding.tet.assign(sample_embedding.tet.begin(),
                         sample_embedding.tet.begin() + points.size());
  m.embedding.weights.assign(sample_embedding.weights.begin(),
                             sample_embedding.weights.begin() + points.size());
  m.timings.embed = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  if (m.options.transfer == Importance_transfer::neighbourhood) {
    m.mesh_importance = transfer_importance(m.mesh, sample_embedding, samples.importance);
  } else {
    const Closed_components closed = closed_components(points, triangles);
    if (m.options.transfer == Importance_transfer::mean_value) {
      m.mesh_importance = transfer_importance_mean_value(m.mesh, points, triangles, closed,
                                                         importance, m.options.exterior_importance,
                                                         sample_embedding, samples.importance);
    } else {
      std::vector<bool> open(triangles.size());
      for (std::size_t t = 0; t < triangles.size(); ++t) open[t] = !closed.triangle_is_closed[t];
      const auto [open_soup, open_importance] = sub_soup(points, triangles, importance, open);
      const Importance_samples open_samples =
          sample_importance(open_soup, open_importance, sample_spacing * diagonal);
      m.mesh_importance = transfer_importance_mean_value(
          m.mesh, points, triangles, closed, importance, m.options.exterior_importance,
          embed_points(m.mesh, neighbors, open_samples.points), open_samples.importance);
    }
  }
  // a mirrored mesh gets mirrored importance, so that the energy is symmetric
  for (const auto& mirror : m.mesh.mirror_vertex)
    for (std::size_t v = 0; v < mirror.size(); ++v)
      m.mesh_importance[v] = std::max(m.mesh_importance[v], m.mesh_importance[mirror[v]]);
  m.timings.transfer = seconds_since(t0);
  m.prepare_symmetries(neighbors);

  m.log("factorisation");
  m.solver = m.make_solver(m.options.solver, m.options.contrast);
  m.timings.factor = m.solver->factor_seconds();
}

Model_resizer::~Model_resizer() = default;

void Model_resizer::Impl::prepare_symmetries(
    const std::vector<std::array<std::int64_t, 4>>& neighbors) {
  std::size_t mixing_left_out = 0;
  for (const Symmetry_relation& r : symmetries) {
    if (!(r.weight >= 0) || !std::isfinite(r.weight))
      throw Input_error("symmetry relation weights must be finite and non-negative");
    if (kept_by_mirrors(r, options.protective_mesh.mirror_axes, model_box)) {
      symmetry_uses.push_back(Symmetry_use::mirrored_mesh);
      continue;
    }
    if (r.pairs.empty() || options.symmetry_weight * r.weight == 0) {
      symmetry_uses.push_back(Symmetry_use::left_out);
      continue;
    }
    // What mixes the coordinates lags one iterate behind: with fewer than 3
    // iterations such a relation only pulls towards its fit to the naive
    // scaling (measured before this rule on the barbell turned 45 degrees,
    // its plane given, 1.5 1.5 1: the spheres' anisotropy 0.15 -> 0.23 for
    // a 9% smaller residual; bench/RESULTS.md has it with 5 iterations).
    if (options.solver.iterations * options.solver.steps < 3 &&
        !internal::linear_part(r).isDiagonal(1e-12)) {
      symmetry_uses.push_back(Symmetry_use::left_out);
      ++mixing_left_out;
      continue;
    }
    symmetry_uses.push_back(Symmetry_use::term);
    std::vector<Vec3> ends;
    for (const auto& [p, q] : r.pairs) {
      ends.push_back(p);
      ends.push_back(q);
    }
    for (const Vec3& p : ends)
      for (int a = 0; a < 3; ++a)
        if (!(p[a] >= mesh.box.min[a] && p[a] <= mesh.box.max[a]))
          throw Input_error("a symmetric pair lies outside the protective box");
    const Embedding e = embed_points(mesh, neighbors, ends);
    Symmetry_constraint k{r, {}, options.symmetry_weight * r.weight};
    for (std::size_t i = 0; i < r.pairs.size(); ++i)
      k.pairs.push_back({Embedded_point{mesh.tets[e.tet[2 * i]], e.weights[2 * i]},
                         Embedded_point{mesh.tets[e.tet[2 * i + 1]], e.weights[2 * i + 1]}});
    symmetry_constraints.push_back(std::move(k));
  }
  if (mixing_left_out > 0)
    log("symmetry: " + std::to_string(mixing_left_out) +
        " relations that mix the axes left out (they need 3 or more iterations or steps)");
}

// Solves for `scale`, correcting the protective box's target per axis until
// the model's own extent is `scale` times its original one: the important
// parts do not stretch, so the box must stretch more (or less) than the model.
Resizing_result Model_resizer::Impl::solve_to_extent(const Resizing_solver& solver,
                                                     const Vec3& scale) const {
  Resizing_result r;
  Vec3 box_scale = scale, previous_scale{}, previous_extent{};
  double solve_seconds = 0;
  for (int it = 0; it < options.extent_iterations; ++it) {
    r.mesh = solver.solve(box_scale, {});
    solve_seconds += r.mesh.solve_seconds;
    r.mesh.solve_seconds = solve_seconds;  // all the solves this target took
    const auto t0 = std::chrono::steady_clock::now();
    r.points = embedding.interpolate(mesh, r.mesh.positions);
    r.interpolate_seconds = seconds_since(t0);
    ++r.solves;
    r.box_scale = box_scale;
    const Axis_box got = bounding_box(r.points);
    bool converged = true;
    Vec3 next = box_scale;
    for (int a = 0; a < 3; ++a) {
      const double wanted = scale[a] * model_box.extent(a);
      if (!(model_box.extent(a) > 0) ||
          std::abs(got.extent(a) - wanted) <= options.extent_tolerance * wanted)
        continue;
      converged = false;
      // secant on the model's extent as a function of the box scale; the first
      // step assumes they change alike
      double slope = model_box.extent(a);
      if (it > 0 && box_scale[a] != previous_scale[a])
        slope = (got.extent(a) - previous_extent[a]) / (box_scale[a] - previous_scale[a]);
      if (!(slope > 0.05 * model_box.extent(a))) slope = model_box.extent(a);
      next[a] = std::max(box_scale[a] + (wanted - got.extent(a)) / slope, 0.05 * scale[a]);
    }
    if (converged || r.mesh.inverted_tets > 0) break;
    for (int a = 0; a < 3; ++a) previous_extent[a] = got.extent(a);
    previous_scale = box_scale;
    box_scale = next;
  }
  return r;
}

Resizing_result Model_resizer::resize(const Vec3& scale) const {
  validate_scale(scale);
  const Impl& m = *m_impl;
  m.log("solve");
  Resizing_result result = m.solve_to_extent(*m.solver, scale);
  result.contrast = m.options.contrast;
  for (int attempt = 1; result.mesh.inverted_tets > 0 && attempt <= m.options.retries; ++attempt) {
    const double contrast = m.retry_contrast(attempt);
    m.log("retry " + std::to_string(attempt) + ": " + std::to_string(result.mesh.inverted_tets) +
          " inverted tetrahedra; more smoothing and steps, contrast " + std::to_string(contrast));
    const int solves = result.solves;
    const double seconds = result.mesh.solve_seconds;
    result = m.solve_to_extent(*m.make_solver(m.retry_options(attempt), contrast), scale);
    result.solves += solves;
    result.mesh.solve_seconds += seconds;
    result.retries_used = attempt;
    result.contrast = contrast;
  }
  if (result.mesh.inverted_tets > 0)
    throw Resizing_failure("no fold-free result: " + std::to_string(result.mesh.inverted_tets) +
                           " tetrahedra still inverted after " + std::to_string(m.options.retries) +
                           " retries (try a smaller stretch, lower --contrast or more --margin)");
  return result;
}

const Protective_mesh& Model_resizer::protective_mesh() const { return m_impl->mesh; }
const Embedding& Model_resizer::embedding() const { return m_impl->embedding; }
const std::vector<double>& Model_resizer::mesh_importance() const {
  return m_impl->mesh_importance;
}
const Preparation_timings& Model_resizer::timings() const { return m_impl->timings; }
const Axis_box& Model_resizer::model_box() const { return m_impl->model_box; }
const std::vector<Symmetry_relation>& Model_resizer::symmetries() const {
  return m_impl->symmetries;
}
const std::vector<Symmetry_use>& Model_resizer::symmetry_uses() const {
  return m_impl->symmetry_uses;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
