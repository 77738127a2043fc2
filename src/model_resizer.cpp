// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/internal/nearest_point_tree.h>
#include <CGAL/Content_aware_resizing_3/internal/used_vertices.h>
#include <CGAL/Content_aware_resizing_3/fold_repair.h>
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>
#include <CGAL/Content_aware_resizing_3/mean_value_interpolation.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The change of a scale that makes the span of `base + change * slope` (a
// value per point) `wanted`; none if the span grows by less than
// `least_slope` per unit there (a model too stiff to follow the box). The
// span is the largest of affine functions of the change minus the smallest,
// convex and piecewise linear, so Newton's method reaches its root once on
// the root's piece (bench/RESULTS.md, "Newton steps for the box").
std::optional<double> span_change(const std::vector<double>& base, const std::vector<double>& slope,
                                  double wanted, double least_slope, double close_enough) {
  double change = 0;
  for (int step = 0; step < 32; ++step) {
    double high = -std::numeric_limits<double>::infinity(), low = -high;
    double high_slope = 0, low_slope = 0;
    for (std::size_t i = 0; i < base.size(); ++i) {
      const double x = base[i] + change * slope[i];
      if (x > high) high = x, high_slope = slope[i];
      if (x < low) low = x, low_slope = slope[i];
    }
    const double span_slope = high_slope - low_slope, excess = high - low - wanted;
    if (!(span_slope > least_slope)) return std::nullopt;
    if (std::abs(excess) <= close_enough) break;
    change -= excess / span_slope;
  }
  return change;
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

// Whether a reflection on a mid-plane of the model's box might pass
// is_global(): whether, for some mid-plane, `fraction` of an even sample of
// the used vertices have a vertex within the pairing distance plus the mean
// edge length (about how far a surface point lies from its nearest vertex)
// of their mirror image. A cheap guess, not a bound: a detected plane up to
// `axis_tolerance` off the mid-plane snaps to it, and long triangles leave
// surface points farther from their vertices. The points are taken
// relative to the box, in units of its diagonal, so that squared distances
// neither overflow nor underflow.
bool may_be_global_about_a_mid_plane(const std::vector<Vec3>& points,
                                     const std::vector<std::array<std::size_t, 3>>& triangles,
                                     const Axis_box& box, double fraction) {
  const auto used = internal::used_vertices<Input_error>(points, triangles, "the model");
  const double diagonal = box.diagonal();
  if (used.empty() || !(diagonal > 0)) return false;
  std::vector<Vec3> unit;  // the used points, the box's centre at the origin
  for (std::size_t v : used)
    unit.push_back({(points[v][0] - box.center(0)) / diagonal,
                    (points[v][1] - box.center(1)) / diagonal,
                    (points[v][2] - box.center(2)) / diagonal});
  double edges = 0;  // in diagonals
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
      edges +=
          ((internal::vec(points[t[k]]) - internal::vec(points[t[(k + 1) % 3]])) / diagonal).norm();
  const double reach = 0.005 + edges / (3.0 * double(triangles.size()));
  const internal::Nearest_point_tree tree(unit);
  constexpr std::size_t samples = 2000;
  const std::size_t stride = std::max<std::size_t>(1, unit.size() / samples);
  for (int a = 0; a < 3; ++a) {
    std::size_t tested = 0, mirrored = 0;
    for (std::size_t i = 0; i < unit.size(); i += stride, ++tested) {
      Vec3 image = unit[i];
      image[a] = -image[a];
      mirrored += tree.squared_distance(image, 2 * reach * reach) <= reach * reach;
    }
    if (double(mirrored) >= fraction * double(tested)) return true;
  }
  return false;
}

}  // namespace

// The centroid to its place in the resized box, plus the translation; the
// shape scaled, then turned.
namespace {

Eigen::Vector3d centroid_of(const std::vector<Vec3>& points,
                            const std::vector<std::size_t>& subset) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t v : subset) centroid += internal::vec(points[v]);
  return centroid / double(subset.size());
}

}  // namespace

Region_motion region_motion(const Region_target& target, const std::vector<Vec3>& points,
                            const Axis_box& model_box, const Vec3& scale) {
  const Axis_box target_box = model_box.scaled(scale);
  const Eigen::Vector3d centroid = centroid_of(points, target.points);
  Region_motion m;
  for (int a = 0; a < 3; ++a) {
    m.destination[a] = target_box.center(a) + scale[a] * (centroid(a) - model_box.center(a)) +
                       target.translation[a];
    for (int b = 0; b < 3; ++b) m.linear[a][b] = target.scale * target.rotation[a][b];
  }
  return m;
}

void validate_scale(const Vec3& scale) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(scale[a]) || !(scale[a] > 0) || scale[a] > 1000) {
      std::ostringstream what;
      what << "the " << "xyz"[a] << " scale factor (" << scale[a]
           << ") must be finite, positive and at most 1000";
      throw Input_error(what.str());
    }
}

namespace {

void validate_options(const Resizing_options& o) {
  if (!(o.protective_mesh.margin > 0) || o.protective_mesh.margin > 10)
    throw Input_error("margin must be positive and at most 10");
  if (!(o.exterior_importance >= 0 && o.exterior_importance <= 1))
    throw Input_error("exterior importance must lie in [0,1]");
  if (!(o.extent_tolerance > 0) || o.extent_iterations < 1)
    throw Input_error("extent tolerance must be positive, with at least one iteration");
  if (!(o.symmetry_weight >= 0) || !std::isfinite(o.symmetry_weight))
    throw Input_error("the symmetry weight must be finite and non-negative");
  if (!(o.mirror_support >= 0 && o.mirror_support <= 1))
    throw Input_error("the mirror support must lie in [0,1]");
  validate_linear_solver(o.solver.linear_solver);  // before the protective mesh
  if (!(o.solver.pcg_tolerance > 0 && o.solver.pcg_tolerance < 1) || o.solver.pcg_max_iterations < 1)
    throw Input_error("the PCG tolerance must lie in (0, 1), with at least one iteration");
  for (const Symmetry_relation& r : o.symmetries)
    if (!(r.weight >= 0) || !std::isfinite(r.weight))
      throw Input_error("symmetry relation weights must be finite and non-negative");
}

void validate_region_targets(const std::vector<Region_target>& targets, std::size_t points) {
  std::vector<bool> used(points, false);
  for (const Region_target& t : targets) {
    if (t.points.empty()) throw Input_error("a region target selects no point");
    for (std::size_t v : t.points) {
      if (v >= points) throw Input_error("a region target's point is out of range");
      if (used[v]) throw Input_error("point " + std::to_string(v) + " is in two region targets");
      used[v] = true;
    }
    if (!(t.scale > 0) || !std::isfinite(t.scale) || !(t.weight > 0) || !std::isfinite(t.weight))
      throw Input_error("region scales and weights must be finite and positive");
    const Eigen::Matrix3d R = internal::mat(t.rotation);
    if (!((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0))
      throw Input_error("a region target's rotation is not a rotation");
  }
}

void validate_importance(const std::vector<double>& importance, std::size_t points) {
  if (importance.size() != points)
    throw std::invalid_argument("Model_resizer: one importance value per point expected");
  for (double w : importance)
    if (!(w >= 0 && w <= 1)) throw Input_error("importance values must lie in [0,1]");
}

bool same_relations(const std::vector<Symmetry_relation>& a,
                    const std::vector<Symmetry_relation>& b) {
  auto key = [](const Symmetry_relation& r) {
    return std::tie(r.type, r.normal, r.offset, r.rotation, r.translation, r.pairs, r.weight);
  };
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [&](const auto& x, const auto& y) { return key(x) == key(y); });
}

// whether the region targets differ only in their motions
bool same_regions(const std::vector<Region_target>& a, const std::vector<Region_target>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.points == y.points && x.weight == y.weight;
  });
}

// The tetrahedra of a region of the model: those that share a vertex with
// a tetrahedron containing one of the region's `samples` (the shell, the
// tetrahedra the transfer makes important through their vertices), and
// those the shell encloses: every one that a walk from the box boundary,
// not crossing the shell, cannot reach.
std::vector<std::size_t> region_tets(const Protective_mesh& mesh, const Embedding& samples,
                                     const std::vector<std::array<std::int64_t, 4>>& neighbors) {
  std::vector<bool> shell_vertex(mesh.points.size(), false);
  for (std::size_t t : samples.tet)
    for (std::size_t v : mesh.tets[t]) shell_vertex[v] = true;
  std::vector<char> state(neighbors.size(), 0);  // 1 shell, 2 reached from outside
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (std::size_t v : mesh.tets[t])
      if (shell_vertex[v]) state[t] = 1;
  std::vector<std::size_t> stack;
  for (std::size_t t = 0; t < neighbors.size(); ++t)
    if (state[t] == 0 && std::count(neighbors[t].begin(), neighbors[t].end(), -1) > 0) {
      state[t] = 2;
      stack.push_back(t);
    }
  while (!stack.empty()) {
    const std::size_t t = stack.back();
    stack.pop_back();
    for (std::int64_t n : neighbors[t])
      if (n >= 0 && state[std::size_t(n)] == 0) {
        state[std::size_t(n)] = 2;
        stack.push_back(std::size_t(n));
      }
  }
  std::vector<std::size_t> region;
  for (std::size_t t = 0; t < neighbors.size(); ++t)
    if (state[t] != 2) region.push_back(t);
  return region;
}

}  // namespace

struct Model_resizer::Impl {
  // the model and the settings, as given
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<double> importance;
  Resizing_options options;
  std::vector<Region_target> region_targets;

  // what is built from them, in the order of the data flow
  Axis_box model_box;
  std::vector<Symmetry_relation> symmetries;  // snapped and closed under the mirrors
  Protective_mesh_options mesh_options;       // with the mirror axes
  // set only while the resizer is built (build_mesh(), adopt()):
  // `fold_repairer` refers to it
  Protective_mesh mesh;
  std::vector<std::array<std::int64_t, 4>> neighbors;
  // of the model's points and samples on its large faces, and of its points
  Embedding sample_embedding, embedding;
  // The model as the samples were drawn on it: a continued resizer's model
  // has moved, and sampling it again would give other samples (their number
  // follows the triangles' sizes), not the embedded ones.
  std::vector<Vec3> sampled_points;
  double sampled_spacing = 0;
  Polygon_soup sampled_soup() const {
    Polygon_soup soup{sampled_points, {}};
    for (const auto& t : triangles) soup.polygons.push_back({t[0], t[1], t[2]});
    return soup;
  }
  std::vector<double> mesh_importance;
  std::vector<Symmetry_constraint> symmetry_constraints;
  std::vector<Symmetry_use> symmetry_uses;
  std::vector<Region_constraint> region_constraints;
  struct Attempt_solver;
  std::unique_ptr<Attempt_solver> solver;
  Preparation_timings timings;

  /// validates and takes the model, its importance, the options and the
  /// targets, and prepares the relations
  void init(const std::vector<Vec3>& model_points,
            const std::vector<std::array<std::size_t, 3>>& model_triangles,
            const std::vector<double>& model_importance, Resizing_options model_options,
            std::vector<Region_target> targets);
  void prepare_relations();
  void build_mesh();
  void adopt(Prepared_space prepared);
  /// the importance samples of the model as it is now, which become the
  /// embedded samples (`sampled_points`, `sampled_spacing`)
  Importance_samples draw_samples() {
    sampled_points = points;
    sampled_spacing = sample_spacing * model_box.diagonal();
    return sample_importance(sampled_soup(), importance, sampled_spacing);
  }
  void slice_embedding() {  // the model's points lead the samples
    embedding.tet.assign(sample_embedding.tet.begin(),
                         sample_embedding.tet.begin() + std::ptrdiff_t(points.size()));
    embedding.weights.assign(sample_embedding.weights.begin(),
                             sample_embedding.weights.begin() + std::ptrdiff_t(points.size()));
  }
  void transfer();
  void prepare_symmetries();
  void prepare_regions();
  void factor() {
    log("factorisation");
    const auto t0 = std::chrono::steady_clock::now();
    solver = make_solver(schedule(), options.contrast, 0);
    timings.factor = seconds_since(t0);
  }
  /// the retries' systems no longer fit the settings
  void drop_retry_systems() {
    retry_solvers.clear();
    kept_factorisations.clear();
  }
  // The mesh vertices' fill-reducing order, made by the last solver that
  // made one and given to the next, which takes it if made for the pattern
  // of its systems (`Resizing_solver::vertex_order()`)
  mutable Vertex_order vertex_order;
  // The factorisations of a prepared space (`Prepared_space::factorisations`),
  // by attempt, each moved into the solver that takes it
  mutable std::vector<std::string> kept_factorisations;
  // The retries' solvers, each built by the first resize() that needs it and
  // kept for the next targets until a setter changes the settings: a model
  // too stiff to follow the box at the full contrast retries on many
  // targets, and each retry factorised its system again (bunny00 Loop 1,
  // then retrying: its first target 889 ms, the next re-solves 131-134 ms;
  // bench/RESULTS.md). Like the solvers, which keep their factorisations'
  // workspaces, resize() is not for concurrent calls.
  mutable std::vector<std::unique_ptr<Attempt_solver>> retry_solvers;  // by attempt - 1
  const Attempt_solver& retry_solver(int attempt) const {
    if (retry_solvers.size() < std::size_t(attempt)) retry_solvers.resize(std::size_t(attempt));
    std::unique_ptr<Attempt_solver>& kept = retry_solvers[std::size_t(attempt - 1)];
    if (!kept) {
      log("retry " + std::to_string(attempt) + ": factorisation");
      kept = make_solver(retry_options(attempt), retry_contrast(attempt), attempt);
    }
    return *kept;
  }
  // A turned region needs rotation-aware local steps: with pure-scale
  // targets the space around it can only shear, which folds tetrahedra
  // (the car's rear wheel turned 30 degrees about its axle folded, and the
  // retry's lower contrast let the other wheels' shape error grow 8x;
  // bench/RESULTS.md)
  Solver_options schedule() const {
    Solver_options s = options.solver;
    for (const Region_target& t : region_targets)
      if (internal::mat(t.rotation) != Eigen::Matrix3d::Identity()) {
        s.rotations = true;
        s.iterations = std::max(s.iterations, 2);
      }
    return s;
  }
  /// everything after the protective mesh
  void build_system() {
    transfer();
    prepare_regions();
    prepare_symmetries();
    factor();
  }
  /// applies `change` to the settings and builds the system again (with the
  /// importance transfer if `transfer_too`); if that throws, the resizer is
  /// left as it was
  template <class Change>
  void rebuild_system(Change&& change, bool transfer_too) {
    // what the rebuild may change (the solver is only replaced on success)
    auto state = [this] {
      return std::tie(options, importance, region_targets, mesh_importance, extent_points,
                      faces_off_regions, fold_check, region_constraints, symmetry_constraints,
                      symmetry_uses, timings);
    };
    auto saved = std::apply([](const auto&... member) { return std::make_tuple(member...); },
                            state());
    // the retries' systems fit the old settings: kept aside until the new ones are built
    auto saved_retries = std::exchange(retry_solvers, {});
    auto saved_kept = std::exchange(kept_factorisations, {});
    try {
      change();
      if (transfer_too) transfer();
      prepare_regions();
      prepare_symmetries();
      factor();
    } catch (...) {
      state() = std::move(saved);
      retry_solvers = std::move(saved_retries);
      kept_factorisations = std::move(saved_kept);
      throw;
    }
  }

  void log(const std::string& message) const {
    if (options.log) options.log(message);
  }
  Solver_options retry_options(int attempt) const {
    Solver_options s = schedule();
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
  std::vector<Region_motion> region_motions(const Vec3& scale) const;
  // The box whose extent the resizing meets: of the points in no region
  // target (all points if every one is in one), since a region moved or
  // grown on request may leave the box (lifting the barbell's right sphere
  // by 1.5% of the diagonal folded as the correction squeezed the box
  // back to the requested height)
  std::vector<std::size_t> extent_points;
  template <class Visit>
  void for_each_extent_point(std::size_t points, Visit&& visit) const {
    if (extent_points.empty())
      for (std::size_t v = 0; v < points; ++v) visit(v);
    else
      for (std::size_t v : extent_points) visit(v);
  }
  Axis_box extent_box(const std::vector<Vec3>& positions) const {
    if (extent_points.empty()) return bounding_box(positions);
    std::vector<Vec3> subset;
    for (std::size_t v : extent_points) subset.push_back(positions[v]);
    return bounding_box(subset);
  }
  /// a flat model (no extent on an axis) keeps that coordinate exactly: no
  /// scale applies to it, and the solve would only add rounding
  void keep_flat_axes(std::vector<Vec3>& moved) const {
    for (int a = 0; a < 3; ++a)
      if (model_box.extent(a) == 0)
        for (std::size_t i = 0; i < moved.size(); ++i) moved[i][a] = points[i][a];
  }
  // The faces whose flips against the naive scaling count as folds: those
  // with no vertex in a region target (a region may be turned on request).
  // No tetrahedron need be inverted for a flip: a small unimportant part
  // inside one sheared tetrahedron turned 146 faces (random scene 21,
  // bench/RESULTS.md).
  const std::vector<std::array<std::size_t, 3>>& guarded_faces() const {
    return region_targets.empty() ? triangles : faces_off_regions;
  }
  std::vector<std::array<std::size_t, 3>> faces_off_regions;  // with region targets only
  // the guarded faces' normals at rest, which give those of every target's
  // naive scaling (made per target, they took 1.2 ms of armadillo Loop 1's
  // 21 ms re-solve; bench/RESULTS.md, "A re-solve's checks"). Made by
  // prepare_regions(), it points to `triangles` or `faces_off_regions`.
  std::optional<Flipped_face_counter> fold_check;

  // what a target's solves share, whichever attempt makes them
  struct Target {
    Vec3 scale;
    std::vector<Region_motion> motions;
    Axis_box rest_extent;
  };
  Target target(const Vec3& scale) const {
    return {scale, region_motions(scale), extent_box(points)};
  }
  // How a solver's solves move the model's extent points with the box: its
  // Box_scale_response, carried to `extent_points` and laid out by axis,
  // each when a Newton step first needs it
  struct Extent_response {
    Resizing_solver::Box_scale_response of_mesh;
    std::array<std::vector<double>, 3> per_axis, per_smallest_scale;
  };
  std::array<std::vector<double>, 3> carried_to_extent_points(
      const std::vector<Vec3>& of_mesh) const {
    const std::vector<Vec3> moved = embedding.interpolate(mesh, of_mesh);
    std::array<std::vector<double>, 3> by_axis;
    for (int a = 0; a < 3; ++a)
      for_each_extent_point(moved.size(), [&](std::size_t v) { by_axis[a].push_back(moved[v][a]); });
    return by_axis;
  }
  // A solver, with how its solves move the model's extent points: kept with
  // it from its first correction (0.8 ms a target on bunny00 Loop 1's 151k
  // points; the extent points change only with a new solver)
  struct Attempt_solver {
    explicit Attempt_solver(Resizing_solver made) : solver(std::move(made)) {}
    Resizing_solver solver;
    mutable std::optional<Extent_response> extent_response;
  };
  // The box scale at which the next solve meets the model's extent along
  // the axes that `missed` it in `r` (whose extent is `got`), by Newton's
  // method on the extent as the attempt's solves move `r`'s points;
  // `first_step`: whether that solve is a first global step, whose uniform
  // scale is the smallest of the box's scales. Changing that scale moves
  // every axis, so then every axis is corrected. A scale tied for the
  // smallest changes it only by shrinking (a first step that grows it is
  // left to the next solve to show). False if the model barely follows the
  // box along one of them.
  bool next_box_scale(const Resizing_result& r, const Axis_box& got, const Attempt_solver& attempt,
                      bool first_step, const Target& target, std::array<bool, 3> missed,
                      Vec3& next) const {
    if (!attempt.extent_response)
      attempt.extent_response = Extent_response{attempt.solver.box_scale_response(), {}, {}};
    Extent_response& response = *attempt.extent_response;
    const Vec3& at = r.box_scale;
    next = at;
    auto shrinks = [&](int a) {
      return missed[a] && got.extent(a) > target.scale[a] * target.rest_extent.extent(a);
    };
    // of the scales tied for the smallest, one that shrinks, if any
    const double least = *std::min_element(at.begin(), at.end());
    int smallest = -1, tied = 0;
    for (int a = 0; a < 3; ++a)
      if (at[a] == least) {
        ++tied;
        if (smallest < 0 || (shrinks(a) && !shrinks(smallest))) smallest = a;
      }
    if (smallest < 0) return false;  // a scale that is not a number
    const bool moves_all = first_step && missed[smallest] &&
                           !response.of_mesh.per_smallest_scale.empty() &&
                           (tied == 1 || shrinks(smallest));
    if (response.per_axis[0].empty())
      response.per_axis = carried_to_extent_points(response.of_mesh.per_axis);
    if (moves_all && response.per_smallest_scale[0].empty())
      response.per_smallest_scale = carried_to_extent_points(response.of_mesh.per_smallest_scale);
    const std::array<bool, 3> was_missed = missed;
    if (moves_all)
      for (int a = 0; a < 3; ++a) missed[a] = target.rest_extent.extent(a) > 0;
    double smallest_change = 0;
    std::vector<double> base, slope;
    for (int a : {smallest, (smallest + 1) % 3, (smallest + 2) % 3}) {
      if (!missed[a]) continue;
      base.clear();
      for_each_extent_point(r.points.size(), [&](std::size_t v) { base.push_back(r.points[v][a]); });
      if (response.per_axis[a].size() != base.size())
        throw std::logic_error("Model_resizer: an extent response of other points");
      const std::vector<double>* slopes = &response.per_axis[a];
      if (moves_all && a == smallest) {
        slope = response.per_axis[a];
        for (std::size_t i = 0; i < slope.size(); ++i) slope[i] += response.per_smallest_scale[a][i];
        slopes = &slope;
      }
      if (moves_all && a != smallest)
        for (std::size_t i = 0; i < base.size(); ++i)
          base[i] += smallest_change * response.per_smallest_scale[a][i];
      const double rest = target.rest_extent.extent(a), wanted = target.scale[a] * rest;
      // far within the tolerance: the solve, not this, sets how close it gets
      const std::optional<double> change =
          span_change(base, *slopes, wanted, 0.05 * rest, 0.01 * options.extent_tolerance * wanted);
      if (!change && !was_missed[a]) continue;  // met, and too stiff to move with the rest
      if (!change) return false;
      next[a] = std::max(at[a] + *change, 0.05 * target.scale[a]);
      if (a == smallest) smallest_change = next[a] - at[a];
    }
    return true;
  }
  // made at the first fold, for every later one (the mesh does not change)
  mutable std::optional<Fold_repairer> fold_repairer;
  // A linear solve at full contrast turns over a few free tetrahedra beside
  // the stiff ones on fine meshes (bench/RESULTS.md, "Why the finer meshes
  // fold"); moving their vertices puts them right at a fraction of the cost
  // of a retry, whose lower contrast also protects less.
  // The repair moves vertices one at a time, which would break a mirrored
  // mesh's symmetry: there the retries stay.
  void repair(Resizing_result& r) const {
    r.repaired_vertices = 0;
    const bool mirrored = std::any_of(mesh.mirror_vertex.begin(), mesh.mirror_vertex.end(),
                                      [](const auto& m) { return !m.empty(); });
    if (!options.repair_folds || r.mesh.inverted_tets == 0 || mirrored) return;
    const auto t0 = std::chrono::steady_clock::now();
    if (!fold_repairer) fold_repairer.emplace(mesh);
    Fold_repair_options o;  // a region scaled on request is kept in shape at its scale
    if (region_constraints.size() != region_targets.size())
      throw std::logic_error("Model_resizer: region constraints of other targets");
    for (std::size_t k = 0; k < region_targets.size(); ++k)
      o.parts.push_back({region_constraints[k].tets, region_targets[k].scale});
    const Fold_repair_result repair = fold_repairer->repair(r.mesh.positions, o);
    if (repair.repaired) {
      log("fold repair: " + std::to_string(repair.inverted_before) +
          " inverted tetrahedra put right by moving " + std::to_string(repair.moved_vertices) +
          " vertices");
      r.repaired_vertices = repair.moved_vertices;
      r.mesh.min_det_J = repair.min_det_J;
      r.mesh.inverted_tets = 0;
    }
    r.mesh.solve_seconds += seconds_since(t0);
  }
  static bool folded(const Resizing_result& r) {
    return r.mesh.inverted_tets > 0 || r.flipped_faces > 0;
  }
  // Faces are counted (`fold_check`: 0.85 ms on armadillo Loop 1's 208k
  // faces) on a solve that meets the extent, on the one an attempt returns,
  // on every later solve of its correction, and on the one kept to fall
  // back on once something depends on it. Not on the correction's first
  // solve when it misses and another follows, nor on an iterated attempt's
  // first global steps that miss: flipped faces alone do not end the
  // correction there (inverted tetrahedra, which every solve measures, do).
  // Until counted, `r.flipped_faces` is 0.
  void count_flipped_faces(Resizing_result& r, const Vec3& scale) const {
    if (r.mesh.inverted_tets == 0) r.flipped_faces = fold_check->count(r.points, scale);
  }
  // a solve kept to fall back on (no tetrahedron inverted), and whether its
  // faces are counted yet: it is fold-free once they are
  struct Kept_solve {
    Resizing_result result;
    bool counted = false;
  };
  /// whether `kept` holds a fold-free solve, its faces counted first if they
  /// are not yet; a solve with flipped faces is dropped
  bool keep_if_fold_free(std::optional<Kept_solve>& kept, const Vec3& scale) const {
    if (kept && !kept->counted) {
      count_flipped_faces(kept->result, scale);
      kept->counted = true;
      if (folded(kept->result)) kept.reset();
    }
    return kept.has_value();
  }
  // a folded result's folds: its faces are not checked while tetrahedra are inverted
  static std::string folds(const Resizing_result& r) {
    return r.mesh.inverted_tets > 0 ? std::to_string(r.mesh.inverted_tets) + " inverted tetrahedra"
                                    : std::to_string(r.flipped_faces) + " flipped faces";
  }
  /// `last_valid`: the last solve before the result that missed the extent
  /// with no tetrahedron inverted, if any; fold-free if `counted`
  Resizing_result solve_to_extent(const Attempt_solver& attempt, const Target& target,
                                  std::optional<Kept_solve>& last_valid) const;
  /// the solver of `attempt` (0: the first), with its kept factorisation
  std::unique_ptr<Attempt_solver> make_solver(const Solver_options& s, double contrast,
                                              int attempt) const {
    std::string kept;
    if (std::size_t(attempt) < kept_factorisations.size())
      kept = std::exchange(kept_factorisations[std::size_t(attempt)], {});
    auto made = std::make_unique<Attempt_solver>(
        Resizing_solver(mesh, mesh_importance, contrast, region_constraints, s,
                        symmetry_constraints, kept, vertex_order));
    const Resizing_solver& solver = made->solver;
    if (!solver.vertex_order().vertices.empty()) vertex_order = solver.vertex_order();
    if (!kept.empty())
      log(solver.factorisations_taken() == 3
              ? "the prepared space's factorisations taken"
              : "the prepared space's factorisations do not fit: factorised");
    return made;
  }
};

Model_resizer::Model_resizer(const std::vector<Vec3>& points,
                             const std::vector<std::array<std::size_t, 3>>& triangles,
                             const std::vector<double>& importance, Resizing_options options,
                             std::vector<Region_target> region_targets)
    : m_impl(std::make_unique<Impl>()) {
  m_impl->init(points, triangles, importance, std::move(options), std::move(region_targets));
  m_impl->build_mesh();
  m_impl->build_system();
}

void Model_resizer::Impl::init(const std::vector<Vec3>& model_points,
                               const std::vector<std::array<std::size_t, 3>>& model_triangles,
                               const std::vector<double>& model_importance,
                               Resizing_options model_options,
                               std::vector<Region_target> targets) {
  if (model_points.empty()) throw Input_error("the model has no points");
  validate_importance(model_importance, model_points.size());
  validate_options(model_options);
  validate_region_targets(targets, model_points.size());
  region_targets = std::move(targets);
  points = model_points;
  triangles = model_triangles;
  importance = model_importance;
  options = std::move(model_options);
  model_box = bounding_box(points);
  const double diagonal = model_box.diagonal();
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    throw Input_error("the model has no extent (all points coincide)");
  prepare_relations();
}

Model_resizer::Model_resizer(const std::vector<Vec3>& points,
                             const std::vector<std::array<std::size_t, 3>>& triangles,
                             const std::vector<double>& importance, Resizing_options options,
                             std::vector<Region_target> region_targets, Prepared_space prepared)
    : m_impl(std::make_unique<Impl>()) {
  m_impl->init(points, triangles, importance, std::move(options), std::move(region_targets));
  m_impl->adopt(std::move(prepared));
  m_impl->prepare_regions();
  m_impl->prepare_symmetries();
  m_impl->factor();
}

// Takes over a prepared space after checking that it fits: the checks are
// those a stale or foreign cache would fail, not a proof that it is this
// model's.
void Model_resizer::Impl::adopt(Prepared_space prepared) {
  const auto unfit = [](const std::string& what) {
    throw Input_error("the prepared space does not fit the model: " + what);
  };
  const Protective_mesh& pm = prepared.mesh;
  const std::size_t n = pm.points.size();
  if (n < 4 || pm.tets.empty() || pm.box_faces.size() != n) unfit("no protective mesh");
  for (const auto& t : pm.tets)
    for (std::size_t v : t)
      if (v >= n) unfit("a tetrahedron's vertex is out of range");
  for (int a = 0; a < 3; ++a) {
    if (mesh_options.mirror_axes[a] != !pm.mirror_vertex[a].empty())
      unfit("it was mirrored about other planes");
    if (!pm.mirror_vertex[a].empty() && pm.mirror_vertex[a].size() != n) unfit("its mirrors");
    for (std::size_t v : pm.mirror_vertex[a])
      if (v >= n) unfit("a mirror vertex is out of range");
  }
  const Axis_box box = model_box.enlarged(mesh_options.margin);
  if (pm.box.min != box.min || pm.box.max != box.max)
    unfit("its box is not the model's with the margin");
  // what the solver relies on: positive tets, vertices in the box, and the
  // box-face flags exactly where the vertices lie on the faces
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& p = pm.points[v];
    if (!pm.box.contains(p)) unfit("a vertex outside its box");
    for (int a = 0; a < 3; ++a)
      if (pm.on_min_face(v, a) != (p[a] == pm.box.min[a]) ||
          pm.on_max_face(v, a) != (p[a] == pm.box.max[a]))
        unfit("the box-face flags");
  }
  for (const auto& t : pm.tets)
    if (!(signed_volume(pm.points, t) > 0)) unfit("a tetrahedron that is not positively oriented");
  const std::size_t samples = draw_samples().points.size();
  const Embedding& e = prepared.samples;
  if (e.tet.size() != samples || e.weights.size() != samples) unfit("the number of samples");
  for (std::size_t k = 0; k < samples; ++k) {
    if (e.tet[k] >= pm.tets.size()) unfit("a sample's tetrahedron is out of range");
    double sum = 0;
    for (double w : e.weights[k]) {
      if (!(w >= -1e-6)) unfit("a negative barycentric weight");
      sum += w;
    }
    if (!(std::abs(sum - 1) <= 1e-6)) unfit("barycentric weights that do not sum to 1");
  }
  if (prepared.mesh_importance.size() != n) unfit("the mesh importance");
  for (double w : prepared.mesh_importance)
    if (!(w >= 0 && w <= 1)) unfit("a mesh importance outside [0,1]");
  mesh = std::move(prepared.mesh);
  neighbors = tet_neighbors(mesh.tets);
  sample_embedding = std::move(prepared.samples);
  slice_embedding();
  mesh_importance = std::move(prepared.mesh_importance);
  kept_factorisations = std::move(prepared.factorisations);
}

Prepared_space Model_resizer::prepare_space(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
    const std::vector<double>& importance, const Resizing_options& options,
    Preparation_timings* timings) {
  Impl m;
  m.init(points, triangles, importance, options, {});
  m.build_mesh();
  m.transfer();
  if (timings) *timings = m.timings;
  return {std::move(m.mesh), std::move(m.sample_embedding), std::move(m.mesh_importance)};
}

std::array<bool, 3> Model_resizer::mirror_planes(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
    const Resizing_options& options) {
  Impl m;
  m.init(points, triangles, std::vector<double>(points.size(), 0.0), options, {});
  return m.mesh_options.mirror_axes;
}

bool Model_resizer::may_mirror(const std::vector<Vec3>& points,
                               const std::vector<std::array<std::size_t, 3>>& triangles,
                               const Resizing_options& options) {
  validate_options(options);
  if (points.empty()) throw Input_error("the model has no points");
  return options.mirror_mesh &&
         may_be_global_about_a_mid_plane(points, triangles, bounding_box(points),
                                         options.mirror_support);
}

Prepared_space Model_resizer::prepared() const {
  const Impl& m = *m_impl;
  // those given and not needed yet (the others were taken: empty), then the built ones'
  std::vector<std::string> factorisations = m.kept_factorisations;
  factorisations.resize(std::max(factorisations.size(), m.retry_solvers.size() + 1));
  factorisations[0] = m.solver->solver.factorisations();
  for (std::size_t attempt = 1; attempt <= m.retry_solvers.size(); ++attempt)
    if (const auto& built = m.retry_solvers[attempt - 1])
      factorisations[attempt] = built->solver.factorisations();
  while (!factorisations.empty() && factorisations.back().empty()) factorisations.pop_back();
  return {m.mesh, m.sample_embedding, m.mesh_importance, std::move(factorisations)};
}

Model_resizer::~Model_resizer() = default;
Model_resizer::Model_resizer(Model_resizer&&) noexcept = default;
Model_resizer& Model_resizer::operator=(Model_resizer&&) noexcept = default;

// Snaps the relations to the axes and mirrors the protective mesh about
// the global mid-planes among them.
void Model_resizer::Impl::prepare_relations() {
  mesh_options = options.protective_mesh;
  symmetries = options.symmetries;
  for (Symmetry_relation& r : symmetries) {
    snap_to_axes(r, options.axis_tolerance);
    const int a = mid_plane_axis(r, model_box, options.axis_tolerance);
    if (a < 0 || !options.mirror_mesh || !is_global(r, points, triangles, options.mirror_support))
      continue;
    mesh_options.mirror_axes[a] = true;
    r.normal = {0, 0, 0};
    r.normal[a] = 1;
    r.offset = model_box.center(a);
  }
  close_under_mirrors(symmetries, mesh_options.mirror_axes, model_box);
}

void Model_resizer::Impl::build_mesh() {
  log("protective mesh");
  auto t0 = std::chrono::steady_clock::now();
  const double diagonal = model_box.diagonal();
  const Importance_samples samples = draw_samples();
  mesh = make_protective_mesh(model_box.enlarged(mesh_options.margin), diagonal, samples.points,
                              samples.importance, mesh_options);
  timings.tetmesh = seconds_since(t0);

  log("embedding");
  t0 = std::chrono::steady_clock::now();
  neighbors = tet_neighbors(mesh.tets);
  sample_embedding = embed_points(mesh, neighbors, samples.points);
  slice_embedding();
  timings.embed = seconds_since(t0);
}

void Model_resizer::Impl::transfer() {
  const auto t0 = std::chrono::steady_clock::now();
  const double diagonal = model_box.diagonal();
  // the samples as they were drawn, with the values of this importance
  const std::vector<double> sample_values =
      sample_importance(sampled_soup(), importance, sampled_spacing).importance;
  if (options.transfer == Importance_transfer::neighbourhood) {
    mesh_importance = transfer_importance(mesh, sample_embedding, sample_values);
  } else {
    const Closed_components closed = closed_components(points, triangles);
    if (options.transfer == Importance_transfer::mean_value) {
      mesh_importance = transfer_importance_mean_value(mesh, points, triangles, closed, importance,
                                                       options.exterior_importance,
                                                       sample_embedding, sample_values);
    } else {
      std::vector<bool> open(triangles.size());
      for (std::size_t t = 0; t < triangles.size(); ++t) open[t] = !closed.triangle_is_closed[t];
      const auto [open_soup, open_importance] = sub_soup(points, triangles, importance, open);
      const Importance_samples open_samples =
          sample_importance(open_soup, open_importance, sample_spacing * diagonal);
      mesh_importance = transfer_importance_mean_value(
          mesh, points, triangles, closed, importance, options.exterior_importance,
          embed_points(mesh, neighbors, open_samples.points), open_samples.importance);
    }
  }
  // a mirrored mesh gets mirrored importance, so that the energy is symmetric
  for (const auto& mirror : mesh.mirror_vertex)
    for (std::size_t v = 0; v < mirror.size(); ++v)
      mesh_importance[v] = std::max(mesh_importance[v], mesh_importance[mirror[v]]);
  timings.transfer = seconds_since(t0);
}

void Model_resizer::Impl::prepare_symmetries() {
  symmetry_constraints.clear();
  symmetry_uses.clear();
  // The user's targets govern their regions and what a region drags along:
  // a pair with an end there would pull a turned part back, or tie the
  // dragged neighbourhood to its unmoved partner (the car's rear wheel
  // turned 30 degrees folded the body around it with pairs excluded only
  // in the region's tetrahedra). A region's neighbourhood is its box
  // enlarged by half its diagonal on every side.
  std::vector<Axis_box> neighbourhoods;
  for (const Region_target& target : region_targets) {
    std::vector<Vec3> region;
    for (std::size_t v : target.points) region.push_back(points[v]);
    neighbourhoods.push_back(bounding_box(region).enlarged(0.5));
  }
  auto near_a_region = [&](const Vec3& p) {
    return std::any_of(neighbourhoods.begin(), neighbourhoods.end(),
                       [&](const Axis_box& b) { return b.contains(p); });
  };
  std::size_t mixing_left_out = 0;
  for (const Symmetry_relation& r : symmetries) {
    if (kept_by_mirrors(r, mesh_options.mirror_axes, model_box)) {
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
    std::vector<Vec3> ends;
    for (const auto& [p, q] : r.pairs) {
      ends.push_back(p);
      ends.push_back(q);
    }
    for (const Vec3& p : ends)
      if (!mesh.box.contains(p)) throw Input_error("a symmetric pair lies outside the protective box");
    const Embedding e = embed_points(mesh, neighbors, ends);
    Symmetry_constraint k{r, {}, options.symmetry_weight * r.weight};
    for (std::size_t i = 0; i < r.pairs.size(); ++i)
      if (!near_a_region(r.pairs[i][0]) && !near_a_region(r.pairs[i][1]))
        k.pairs.push_back({Embedded_point{mesh.tets[e.tet[2 * i]], e.weights[2 * i]},
                           Embedded_point{mesh.tets[e.tet[2 * i + 1]], e.weights[2 * i + 1]}});
    symmetry_uses.push_back(k.pairs.empty() ? Symmetry_use::left_out : Symmetry_use::term);
    if (!k.pairs.empty()) symmetry_constraints.push_back(std::move(k));
  }
  if (mixing_left_out > 0)
    log("symmetry: " + std::to_string(mixing_left_out) +
        " relations that mix the axes left out (they need 3 or more iterations or steps)");
}

// Each region's points, embedded, and its tetrahedra: those its triangles'
// samples lie in and those they enclose.
void Model_resizer::Impl::prepare_regions() {
  region_constraints.clear();
  std::vector<bool> targeted(points.size(), false);
  for (const Region_target& target : region_targets)
    for (std::size_t v : target.points) targeted[v] = true;
  extent_points.clear();
  faces_off_regions.clear();
  if (!region_targets.empty()) {
    for (std::size_t v = 0; v < points.size(); ++v)
      if (!targeted[v]) extent_points.push_back(v);
    for (const auto& t : triangles)
      if (!targeted[t[0]] && !targeted[t[1]] && !targeted[t[2]]) faces_off_regions.push_back(t);
  }
  fold_check.emplace(points, guarded_faces());
  for (const Region_target& target : region_targets) {
    Region_constraint k;
    std::vector<bool> in_region(points.size(), false);
    for (std::size_t v : target.points) {
      in_region[v] = true;
      k.points.push_back({mesh.tets[embedding.tet[v]], embedding.weights[v]});
    }
    std::vector<bool> keep(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
      keep[t] = in_region[triangles[t][0]] && in_region[triangles[t][1]] && in_region[triangles[t][2]];
    const auto region_soup = sub_soup(points, triangles, importance, keep).first;
    std::vector<Vec3> samples;
    for (std::size_t v : target.points) samples.push_back(points[v]);
    const auto face_samples =
        sample_importance(region_soup, std::vector<double>(region_soup.points.size(), 0.0),
                          sample_spacing * model_box.diagonal())
            .points;
    samples.insert(samples.end(), face_samples.begin(), face_samples.end());
    k.tets = region_tets(mesh, embed_points(mesh, neighbors, samples), neighbors);
    k.weight = target.weight * options.contrast;
    region_constraints.push_back(std::move(k));
  }
}

// Throws `Input_error` for a target that leaves the protective box resized
// to `scale`: the space cannot carry a region outside itself.
std::vector<Region_motion> Model_resizer::Impl::region_motions(const Vec3& scale) const {
  const Axis_box reachable = mesh.box.scaled(scale);
  std::vector<Region_motion> motions;
  for (std::size_t k = 0; k < region_targets.size(); ++k) {
    const Region_target& target = region_targets[k];
    motions.push_back(region_motion(target, points, model_box, scale));
    const Region_motion& m = motions.back();
    const Eigen::Vector3d rest_centroid = centroid_of(points, target.points);
    for (std::size_t v : target.points) {
      const Eigen::Vector3d p =
          internal::vec(m.destination) +
          internal::mat(m.linear) * (internal::vec(points[v]) - rest_centroid);
      if (!reachable.contains(internal::to_vec3(p)))
        throw Input_error("region target " + std::to_string(k + 1) +
                          " moves its region out of the protective box (raise --margin)");
    }
  }
  return motions;
}

Update_cost Model_resizer::set_region_targets(std::vector<Region_target> targets) {
  Impl& m = *m_impl;
  validate_region_targets(targets, m.points.size());
  if (same_regions(targets, m.region_targets)) {
    m.region_targets = std::move(targets);
    const Solver_options s = m.schedule();
    m.solver->solver.set_schedule(s.steps, s.iterations, s.rotations);
    m.drop_retry_systems();  // built for the old schedule
    return Update_cost::re_solve;
  }
  m.rebuild_system([&] { m.region_targets = std::move(targets); }, false);
  return Update_cost::refactor;
}

Update_cost Model_resizer::set_importance(std::vector<double> importance) {
  Impl& m = *m_impl;
  validate_importance(importance, m.points.size());
  m.rebuild_system([&] { m.importance = std::move(importance); }, true);
  return Update_cost::refactor;
}

Update_cost Model_resizer::set_options(Resizing_options options) {
  Impl& m = *m_impl;
  validate_options(options);
  const Resizing_options& o = m.options;
  const auto& a = o.protective_mesh;
  const auto& b = options.protective_mesh;
  const bool new_mesh = a.margin != b.margin || a.target_tets != b.target_tets ||
                        a.refinement != b.refinement || a.grading != b.grading ||
                        a.mirror_axes != b.mirror_axes || o.mirror_mesh != options.mirror_mesh ||
                        o.mirror_support != options.mirror_support ||
                        o.axis_tolerance != options.axis_tolerance ||
                        !same_relations(o.symmetries, options.symmetries);
  const auto& s = o.solver;
  const auto& t = options.solver;
  const bool new_system =
      s.energy != t.energy || s.smoothness != t.smoothness || s.steps != t.steps ||
      s.iterations != t.iterations || s.rotations != t.rotations ||
      s.frame_alignment != t.frame_alignment || s.linear_solver != t.linear_solver ||
      s.pcg_tolerance != t.pcg_tolerance || s.pcg_max_iterations != t.pcg_max_iterations ||
      s.pcg_warm_start != t.pcg_warm_start || s.concurrent_axes != t.concurrent_axes ||
      o.contrast != options.contrast ||
      o.transfer != options.transfer || o.exterior_importance != options.exterior_importance ||
      o.symmetry_weight != options.symmetry_weight;
  if (new_mesh) {  // built aside, so that a failure leaves this resizer as it was
    *this = Model_resizer(m.points, m.triangles, m.importance, std::move(options),
                          m.region_targets);
    return Update_cost::rebuild;
  }
  if (!new_system) {
    m.options = std::move(options);
    m.drop_retry_systems();  // the number of retries sets their contrasts
    return Update_cost::re_solve;
  }
  m.rebuild_system([&] { m.options = std::move(options); }, true);
  return Update_cost::refactor;
}

const Resizing_options& Model_resizer::options() const { return m_impl->options; }
Solver_options Model_resizer::solver_options() const { return m_impl->schedule(); }
const std::vector<Region_target>& Model_resizer::region_targets() const {
  return m_impl->region_targets;
}

Model_resizer::Model_resizer() : m_impl(std::make_unique<Impl>()) {}

Model_resizer Model_resizer::continued(const Resizing_result& result,
                                       std::vector<double> importance,
                                       std::vector<Region_target> region_targets) const {
  const Impl& m = *m_impl;
  if (result.points.size() != m.points.size() ||
      result.mesh.positions.size() != m.mesh.points.size())
    throw std::invalid_argument("Model_resizer::continued: a result of this resizer expected");
  validate_importance(importance, m.points.size());
  validate_region_targets(region_targets, m.points.size());
  Model_resizer next;
  Impl& n = *next.m_impl;
  n.points = result.points;
  n.triangles = m.triangles;
  n.importance = std::move(importance);
  n.options = m.options;
  n.region_targets = std::move(region_targets);
  n.model_box = bounding_box(n.points);
  n.mesh = m.mesh;
  n.mesh.points = result.mesh.positions;
  n.mesh.box = m.mesh.box.scaled(result.box_scale);
  n.mesh.min_dihedral_deg = min_dihedral_angle_deg(n.mesh);
  // A mirror stays only if the deformed mesh is still its mirror image
  // within 1e-4 of the diagonal, the residual a kept symmetry is allowed
  // (the car's mesh at 1.3 1 1 is symmetric to 4e-5 about x, 3e-13 about
  // y: the rows of its partial relations are not exactly symmetric)
  n.mesh_options = m.mesh_options;
  const double tolerance = 1e-4 * n.mesh.box.diagonal();
  for (int a = 0; a < 3; ++a) {
    auto& mirror = n.mesh.mirror_vertex[a];
    bool symmetric = true;
    for (std::size_t v = 0; v < mirror.size() && symmetric; ++v) {
      Vec3 image = n.mesh.points[v];
      image[a] = 2 * n.mesh.box.center(a) - image[a];
      for (int b = 0; b < 3; ++b)
        symmetric = symmetric && std::abs(image[b] - n.mesh.points[mirror[v]][b]) <= tolerance;
    }
    if (!symmetric) mirror.clear();
    n.mesh_options.mirror_axes[a] = !mirror.empty();
  }
  n.neighbors = m.neighbors;
  n.sample_embedding = m.sample_embedding;
  n.sampled_points = m.sampled_points;
  n.sampled_spacing = m.sampled_spacing;
  n.embedding = m.embedding;
  // the relations, their pairs moved with the space and the maps refitted
  for (const Symmetry_relation& r : m.symmetries) {
    std::vector<Vec3> ends;
    for (const auto& [p, q] : r.pairs) {
      ends.push_back(p);
      ends.push_back(q);
    }
    const std::vector<Vec3> moved =
        embed_points(m.mesh, m.neighbors, ends).interpolate(m.mesh, result.mesh.positions);
    Symmetry_relation carried = r;
    for (std::size_t k = 0; k < r.pairs.size(); ++k) carried.pairs[k] = {moved[2 * k], moved[2 * k + 1]};
    // An axis-aligned resizing keeps a diagonal map diagonal: only its
    // offset or translation moves (snapping refits it to the pairs). A rigid
    // fit to pairs that moved non-rigidly tilted the car's wheel translation
    // by 0.75 degree, past the snap, and the relation was then left out.
    if (!internal::linear_part(r).isDiagonal(1e-12) && !carried.pairs.empty())
      fit_transformation(carried, carried.pairs);
    snap_to_axes(carried, n.options.axis_tolerance);
    n.symmetries.push_back(std::move(carried));
  }
  n.options.symmetries = n.symmetries;
  n.build_system();
  return next;
}

std::vector<Vec3> Model_resizer::carry(const std::vector<Vec3>& points,
                                       const Resizing_result& result) const {
  const Impl& m = *m_impl;
  for (const Vec3& p : points)
    if (!m.mesh.box.contains(p))
      throw Input_error("a carried point lies outside the protective box (raise the margin)");
  return embed_points(m.mesh, m.neighbors, points).interpolate(m.mesh, result.mesh.positions);
}

// Solves for `scale`, correcting the protective box's target per axis until
// the model's own extent is `scale` times its original one: the important
// parts do not stretch, so the box must stretch more (or less) than the model.
// A correction that folds leaves `last_valid`: a region grown on request
// pushes the rest of the model out, and squeezing the box back folded the
// barbell's free space (its left sphere grown by 1.1); if every retry folds
// too, that solve is the result, its extent met as closely as it could be.
Resizing_result Model_resizer::Impl::solve_to_extent(const Attempt_solver& attempt,
                                                     const Target& target,
                                                     std::optional<Kept_solve>& last_valid) const {
  const Resizing_solver& solver = attempt.solver;
  const Vec3& scale = target.scale;
  const Axis_box& rest_extent = target.rest_extent;
  Resizing_result r;
  double solve_seconds = 0;
  std::size_t linear_iterations = 0;
  // the iterated solve the corrections rescale (`Resizing_solver::rescaled`)
  std::optional<Solve_result> iterated;
  enum class Kind { first_step, full, rescale };
  const Solver_options& schedule = solver.options();
  const bool is_iterated =
      schedule.energy == Energy::similarity && (schedule.iterations > 1 || schedule.steps > 1);
  // whether another box can still bring the extent closer. Newton's step is
  // exact but for the fold repairs (and a first step whose smallest scale
  // changes axis), so: not if the model barely follows the box (bunny00 at
  // contrast 1000: 0.04 of the box's stretch in x, so a box 14 times wider),
  // nor once a step has not halved the extent's error or needed a repair of
  // a tenth of the mesh (with the repair's floor at a tenth of the mean det
  // J, bunny00 Loop 1 at 1.2 : 1.3 : 1: a repair of 1435 of 8246 vertices
  // moved the extent by 1% at every box). A retry follows.
  bool steering = true;
  double last_error = std::numeric_limits<double>::infinity();
  bool worse = false;  // whether the last solve missed the extent by more than the one before
  // One solve at `box_scale` into r; returns whether the extent is met, and
  // sets `next` to the box scale at which the next solve should meet it
  auto solve_at = [&](const Vec3& box_scale, Kind kind, Vec3& next) {
    r.mesh = kind == Kind::rescale ? solver.rescaled(*iterated, box_scale)
                                   : solver.solve(box_scale, target.motions,
                                                  kind == Kind::first_step);
    if (kind == Kind::full && is_iterated) iterated = r.mesh;  // rescaled as solved, unrepaired
    repair(r);
    solve_seconds += r.mesh.solve_seconds;
    linear_iterations += r.mesh.linear_iterations;
    r.mesh.solve_seconds = solve_seconds;  // all the solves this target took
    r.mesh.linear_iterations = linear_iterations;
    ++r.solves;
    r.box_scale = box_scale;
    if (r.mesh.inverted_tets > 0) {
      // folded whatever the model does, and never a result: it is not
      // carried (2.2 ms on bunny00 Loop 1's 302k faces)
      r.points.clear();
      r.flipped_faces = 0;
      r.interpolate_seconds = 0;
      r.extent_met = false;
      return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    r.points = embedding.interpolate(mesh, r.mesh.positions);
    keep_flat_axes(r.points);
    r.interpolate_seconds = seconds_since(t0);
    r.flipped_faces = 0;  // until counted (count_flipped_faces())
    const Axis_box got = extent_box(r.points);
    std::array<bool, 3> missed{};
    double error = 0;  // relative, of the worst axis
    for (int a = 0; a < 3; ++a) {
      if (!(rest_extent.extent(a) > 0)) continue;
      const double wanted = scale[a] * rest_extent.extent(a);
      const double off = std::abs(got.extent(a) - wanted) / wanted;
      missed[a] = !(off <= options.extent_tolerance);
      if (std::isnan(off) || (!std::isnan(error) && off > error)) error = off;  // NaN sticks
    }
    r.extent_met = !missed[0] && !missed[1] && !missed[2];
    if (r.extent_met) {
      count_flipped_faces(r, scale);
      return true;
    }
    // a rescale follows an iterated solve; otherwise the same kind again
    const bool next_first_step = kind == Kind::first_step || (kind == Kind::full && !is_iterated);
    if (!(error <= 0.5 * last_error) || 10 * r.repaired_vertices > mesh.points.size() ||
        !next_box_scale(r, got, attempt, next_first_step, target, missed, next))
      steering = false;
    worse = !(error <= last_error);
    last_error = error;
    return false;
  };

  Vec3 box_scale = scale, next;
  // An iterated solve is several global steps. The box is first corrected
  // on the first global step alone (precomputed, about 1 ms on 46k tets),
  // then solved iterated once, and then corrected by rescaling that solve's
  // last global step, which is linear in the box (a turned region's target
  // on the barbell's 46k tets: 48 -> 17 ms; bench/RESULTS.md)
  // the first global step at the corrected box, should the iterations fold
  std::optional<Resizing_result> first_step_met;
  if (is_iterated) {
    Vec3 before = box_scale;
    for (int it = 0; it < options.extent_iterations; ++it) {
      const bool met = solve_at(box_scale, Kind::first_step, next);
      if (met && !folded(r)) first_step_met = r;
      if (!met && !folded(r) && worse && it > 0) {  // the box before missed by less
        box_scale = before;
        break;
      }
      if (met || folded(r) || !steering) break;
      before = box_scale;
      box_scale = next;
    }
    // the iterated solve and its rescales start afresh
    steering = true;
    last_error = std::numeric_limits<double>::infinity();
    worse = false;
  }
  bool counted = false;  // whether r's faces are
  for (int it = 0; it < options.extent_iterations; ++it) {
    const bool converged =
        solve_at(box_scale, it > 0 && is_iterated ? Kind::rescale : Kind::full, next);
    // only the first solve here is left uncounted when it misses: a later
    // one with flipped faces ends the correction, the one before kept
    if (!converged && it > 0) count_flipped_faces(r, scale);
    counted = converged || it > 0;
    if (folded(r) && it > 0) break;
    if (!converged && worse && last_valid) {  // the solve before missed by less
      if (!keep_if_fold_free(last_valid, scale)) break;  // it has flipped faces: r stays
      const int solves = r.solves;
      r = std::move(last_valid->result);
      last_valid.reset();
      r.solves = solves;
      r.mesh.solve_seconds = solve_seconds;
      r.mesh.linear_iterations = linear_iterations;
      break;
    }
    if (converged || folded(r) || !steering || it + 1 == options.extent_iterations) break;
    box_scale = next;
    last_valid = Kept_solve{std::move(r), counted};  // its vectors are replaced by the next solve
  }
  if (!counted) count_flipped_faces(r, scale);
  if (folded(r) && first_step_met) {
    // iterations that fold beyond repair are not taken: the attempt ends
    // at its first iterate (bunny00 Loop 1 at contrast 100 and 2 steps: 214
    // tetrahedra turned over, its first step none that a repair left)
    log("the iterations fold: the first global step is the result");
    first_step_met->solves = r.solves;
    first_step_met->mesh.solve_seconds = r.mesh.solve_seconds;
    first_step_met->mesh.linear_iterations = r.mesh.linear_iterations;
    return std::move(*first_step_met);
  }
  return r;
}

Resizing_result Model_resizer::resize(const Vec3& scale) const {
  validate_scale(scale);
  const Impl& m = *m_impl;
  m.log("solve");
  // a solve to fall back on; an attempt's kept solve may not be counted
  // yet, and is counted once something depends on it (keep_if_fold_free())
  std::optional<Impl::Kept_solve> fallback;
  // made once for every attempt's solves (bench/RESULTS.md, "What a
  // target's solves share")
  const Impl::Target target = m.target(scale);
  Resizing_result result = m.solve_to_extent(*m.solver, target, fallback);
  result.contrast = m.options.contrast;
  if (fallback) fallback->result.contrast = m.options.contrast;
  for (int attempt = 1;
       (Impl::folded(result) || !result.extent_met) && attempt <= m.options.retries; ++attempt) {
    const double contrast = m.retry_contrast(attempt);
    const std::string why =
        Impl::folded(result) ? Impl::folds(result) : "the model's extent not met";
    m.log("retry " + std::to_string(attempt) + ": " + why +
          "; more smoothing and steps, contrast " + std::to_string(contrast));
    const int solves = result.solves;
    const double seconds = result.mesh.solve_seconds;
    const std::size_t linear_iterations = result.mesh.linear_iterations;
    // fold-free, its extent missed: kept should the retries fold
    if (!Impl::folded(result)) fallback = Impl::Kept_solve{result, true};
    std::optional<Impl::Kept_solve> attempt_fallback;
    result = m.solve_to_extent(m.retry_solver(attempt), target, attempt_fallback);
    result.solves += solves;
    result.mesh.solve_seconds += seconds;
    result.mesh.linear_iterations += linear_iterations;
    result.retries_used = attempt;
    result.contrast = contrast;
    if (attempt_fallback && !m.keep_if_fold_free(fallback, scale)) {
      fallback = std::move(attempt_fallback);
      fallback->result.retries_used = attempt;
      fallback->result.contrast = contrast;
    }
  }
  if (Impl::folded(result) && m.keep_if_fold_free(fallback, scale)) {
    // fold-free, its extent as close as it got (bench/RESULTS.md: a region
    // grown on request pushes the rest of the model out)
    m.log("the extent correction folds: the last fold-free solve is the result");
    Resizing_result& kept = fallback->result;
    kept.solves = result.solves;
    kept.mesh.solve_seconds = result.mesh.solve_seconds;
    kept.mesh.linear_iterations = result.mesh.linear_iterations;
    return std::move(kept);
  }
  if (Impl::folded(result))
    throw Resizing_failure("no fold-free result: " + Impl::folds(result) + " after " +
                           std::to_string(m.options.retries) +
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
