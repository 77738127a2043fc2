// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// With one vertex p of a tetrahedron free, its signed volume is linear in p:
// (1/6) n . (p - b), b a vertex of the opposite face and n that face's
// normal scaled by twice its area. Dividing by the rest volume makes det J
// = a . p + c, and lifting a vertex's tetrahedra to their floors a
// least-squares problem in p with one row per tetrahedron below its floor.
#include <CGAL/Content_aware_resizing_3/fold_repair.h>
#include <CGAL/Content_aware_resizing_3/internal/deformation_energy.h>
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/types.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace CGAL {
namespace Content_aware_resizing_3 {

namespace {

using internal::vec;

struct Linear_det {
  Eigen::Vector3d a;
  double c;
  double at(const Eigen::Vector3d& p) const { return a.dot(p) + c; }
};

// det J of tetrahedron `t` as a function of its k-th vertex, the other three at `x`
Linear_det det_of_vertex(const Protective_mesh& mesh, const std::vector<Vec3>& x, std::size_t t,
                         int k, double rest_volume) {
  const auto& q = mesh.tets[t];
  auto p = [&](int i) { return vec(x[q[std::size_t(i)]]); };
  // the permutations of (0 1 2 3) with k first that keep the orientation
  Eigen::Vector3d base, n;
  switch (k) {
    case 0: base = p(1); n = -(p(2) - p(1)).cross(p(3) - p(1)); break;
    case 1: base = p(0); n = (p(2) - p(0)).cross(p(3) - p(0)); break;
    case 2: base = p(0); n = (p(3) - p(0)).cross(p(1) - p(0)); break;
    default: base = p(0); n = (p(1) - p(0)).cross(p(2) - p(0)); break;
  }
  Linear_det d;
  d.a = n / (6 * rest_volume);
  d.c = -d.a.dot(base);
  return d;
}

// what the repairs of one mesh share
struct Mesh_volumes {
  explicit Mesh_volumes(const Protective_mesh& m)
      : mesh(m), incident(internal::vertex_tetrahedra(m.tets, m.points.size())),
        rest_volume(m.tets.size()) {
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      rest_volume[t] = signed_volume(m.points, m.tets[t]);
    for (int a = 0; a < 3; ++a) {
      for (std::size_t v = 0; v < m.points.size(); ++v) {
        if (m.on_min_face(v, a)) on_min[a].push_back(v);
        if (m.on_max_face(v, a)) on_max[a].push_back(v);
      }
      if (on_min[a].empty() || on_max[a].empty()) on_min[a] = on_max[a] = all_vertices();
    }
    rest_extent = extents(m.points);
  }
  /// the smallest of the box's scales in `x` (not a number if the mesh's
  /// box has no extent along an axis, or an extent is not a number)
  double smallest_box_scale(const std::vector<Vec3>& x) const {
    const Vec3 deformed = extents(x);
    double smallest = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double s = rest_extent[a] > 0 ? deformed[a] / rest_extent[a] : std::nan("");
      if (!(s >= smallest)) smallest = s;  // NaN sticks
      if (std::isnan(smallest)) break;
    }
    return smallest;
  }
  const Protective_mesh& mesh;
  internal::Vertex_tetrahedra incident;
  std::vector<double> rest_volume;

 private:
  std::vector<std::size_t> all_vertices() const {
    std::vector<std::size_t> all(mesh.points.size());
    for (std::size_t v = 0; v < all.size(); ++v) all[v] = v;
    return all;
  }
  // The box's extents in `x`, each measured on the vertices of the box's
  // two faces normal to it, which the solve and the repair keep on their
  // plane (on all vertices for an axis without both faces marked): a
  // folded interior vertex poking out of the box does not widen it
  Vec3 extents(const std::vector<Vec3>& x) const {
    Vec3 e;
    for (int a = 0; a < 3; ++a) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t v : on_min[a]) lo = std::min(lo, x[v][a]);
      for (std::size_t v : on_max[a]) hi = std::max(hi, x[v][a]);
      e[a] = hi - lo;
    }
    return e;
  }
  std::array<std::vector<std::size_t>, 3> on_min, on_max;
  Vec3 rest_extent{};
};

// One repair of `x`
class Repair {
 public:
  Repair(const Mesh_volumes& data, std::vector<Vec3>& x, const Fold_repair_options& o)
      : m_mesh(data.mesh), m_x(x), m_options(o), m_incident(data.incident),
        m_rest_volume(data.rest_volume), m_in_set(data.mesh.points.size(), false) {
    // A part the solve keeps in shape scales by the box's smallest scale s
    // (a region by its own, if smaller), so its det J is near s^3: the
    // floor is a fraction of that. A fraction of the mean det J (18 in bunny00
    // Loop 1's box at 3.4 : 5.4 : 1) put the stiff parts themselves below
    // it, and lifting them moved 1435 vertices (18 ms); 108 put its 36
    // inverted tetrahedra right
    const double s = data.smallest_box_scale(x);
    m_floor.assign(m_mesh.tets.size(), o.det_floor * s * s * s);
    for (const Fold_repair_part& part : o.parts) {
      const double f = std::min(s, part.scale);
      for (std::size_t t : part.tets) m_floor[t] = std::min(m_floor[t], o.det_floor * f * f * f);
    }
  }

  /// whether every floor is a positive number (not for a box without
  /// extent along an axis, or squeezed flat)
  bool has_floor() const {
    return std::all_of(m_floor.begin(), m_floor.end(),
                       [](double f) { return f > 0 && std::isfinite(f); });
  }

  /// the tetrahedra with det J <= 0 (or not a number), and the smallest det
  /// J (NaN if one is not a number)
  std::vector<std::size_t> inverted(double& lowest) const {
    std::vector<std::size_t> out;
    lowest = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < m_mesh.tets.size(); ++t) {
      const double d = det(t);
      if (!std::isnan(lowest) && (std::isnan(d) || d < lowest)) lowest = d;
      if (!(d > 0)) out.push_back(t);
    }
    return out;
  }

  /// moves the vertices of `inverted` (and rings around them) until the
  /// tetrahedra around them are positive; false if the limits come first
  /// (`m_x` then holds the attempt)
  bool run(const std::vector<std::size_t>& inverted) {
    for (std::size_t t : inverted) add_vertices_of(t);
    if (m_set.size() > m_options.max_vertices) return false;
    // each tetrahedron's det J over its floor
    double smallest = lowest_level_around_set();
    // sweeps go on until the smallest det is near its floor (the fit lands
    // just short of it), not just above 0, where a flat tetrahedron would
    // flatten the model inside it; or until they stall
    const double enough = 0.9;
    for (int ring = 0;; ++ring) {
      for (int sweep = 0; sweep < 20 && !(smallest >= enough); ++sweep) {
        for (std::size_t v : m_set) relax(v);
        const double now = lowest_level_around_set();
        const bool stalled = !(now > smallest + 1e-3);
        smallest = now;
        if (stalled) break;
      }
      if (smallest >= enough || ring == m_options.max_rings) break;
      // more room: the neighbours of the vertices of the tetrahedra still
      // below their floors (up to two rings beyond the set)
      std::vector<std::size_t> grown = m_set;
      std::vector<bool> in_grown = m_in_set;
      // a vertex's neighbours are added once: at its second visit all of
      // them are in already (in the order of its first, which sets the sweeps')
      std::vector<bool> expanded(m_in_set.size(), false);
      for (std::size_t v : m_set)
        for (const auto& [t, k] : incident(v))
          if (!(det(t) >= m_floor[t]))
            for (std::size_t w : m_mesh.tets[t]) {
              if (expanded[w]) continue;
              expanded[w] = true;
              for (const auto& [u, slot] : incident(w))
                for (std::size_t z : m_mesh.tets[u])
                  if (!in_grown[z]) {
                    in_grown[z] = true;
                    grown.push_back(z);
                  }
            }
      if (grown.size() > m_options.max_vertices) break;
      m_set = std::move(grown);
      m_in_set = std::move(in_grown);
    }
    return smallest > 0;
  }

 private:
  struct Range {  // of (tetrahedron, slot) pairs
    const std::pair<std::size_t, int>* b;
    const std::pair<std::size_t, int>* e;
    const std::pair<std::size_t, int>* begin() const { return b; }
    const std::pair<std::size_t, int>* end() const { return e; }
  };
  // the tetrahedra around v, each with v's slot in it
  Range incident(std::size_t v) const {
    const auto& r = m_incident;
    return {r.around.data() + r.first[v], r.around.data() + r.first[v + 1]};
  }

  double det(std::size_t t) const { return signed_volume(m_x, m_mesh.tets[t]) / m_rest_volume[t]; }

  void add_vertices_of(std::size_t t) {
    for (std::size_t v : m_mesh.tets[t])
      if (!m_in_set[v]) {
        m_in_set[v] = true;
        m_set.push_back(v);
      }
  }
  double lowest_level_around_set() const {
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t v : m_set)
      for (const auto& [t, k] : incident(v)) {
        const double d = det(t) / m_floor[t];
        if (std::isnan(d)) return d;  // worse than any number
        lowest = std::min(lowest, d);
      }
    return lowest;
  }

  // Moves v to the least-squares point of its rows below their floors,
  // near where it is, in the coordinates no box face fixes; keeps the move
  // if it raises the smallest det J over its floor of v's tetrahedra.
  void relax(std::size_t v) {
    std::vector<Linear_det> dets;
    std::vector<double> floors;
    double scale = 0;  // |a|^2 ~ 1 / edge length^2: what "near" is measured in
    for (const auto& [t, k] : incident(v)) {
      dets.push_back(det_of_vertex(m_mesh, m_x, t, k, m_rest_volume[t]));
      floors.push_back(m_floor[t]);
      scale += dets.back().a.squaredNorm();
    }
    const double proximity = 1e-3 * scale / double(dets.size());
    const Eigen::Vector3d start = vec(m_x[v]);
    auto lowest_at = [&](const Eigen::Vector3d& p) {
      double lowest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < dets.size(); ++i) {
        const double level = dets[i].at(p) / floors[i];
        if (std::isnan(level)) return level;
        lowest = std::min(lowest, level);
      }
      return lowest;
    };
    std::array<bool, 3> free{};
    for (int c = 0; c < 3; ++c) free[c] = !m_mesh.on_min_face(v, c) && !m_mesh.on_max_face(v, c);

    Eigen::Vector3d p = start;
    std::vector<bool> active(dets.size(), false);
    for (int round = 0; round < 10; ++round) {
      bool changed = false;
      for (std::size_t i = 0; i < dets.size(); ++i) {
        const bool below = dets[i].at(p) < floors[i];
        changed |= below != active[i];
        active[i] = below;
      }
      if (!changed) break;
      Eigen::Matrix3d H = proximity * Eigen::Matrix3d::Identity();
      Eigen::Vector3d rhs = proximity * start;
      for (std::size_t i = 0; i < dets.size(); ++i)
        if (active[i]) {
          H += dets[i].a * dets[i].a.transpose();
          rhs += dets[i].a * (floors[i] - dets[i].c);
        }
      // a fixed coordinate stays at its start: its row becomes the identity's
      for (int c = 0; c < 3; ++c)
        if (!free[c]) {
          rhs -= H.col(c) * start(c);
          H.row(c).setZero();
          H.col(c).setZero();
          H(c, c) = 1;
          rhs(c) = start(c);
        }
      p = H.ldlt().solve(rhs);
    }
    if (p.allFinite() && lowest_at(p) > lowest_at(start)) m_x[v] = {p(0), p(1), p(2)};
  }

  const Protective_mesh& m_mesh;
  std::vector<Vec3>& m_x;
  const Fold_repair_options& m_options;  // outlives the repair
  const internal::Vertex_tetrahedra& m_incident;
  const std::vector<double>& m_rest_volume;
  std::vector<double> m_floor;  // of every tetrahedron
  std::vector<bool> m_in_set;
  std::vector<std::size_t> m_set;
};

}  // namespace

// the header's opaque type: Repair, in the anonymous namespace, takes the
// base, which needs no friendship
struct Fold_repairer::Mesh_data : Mesh_volumes {
  using Mesh_volumes::Mesh_volumes;
};

Fold_repair_result repair_folds(const Protective_mesh& mesh, std::vector<Vec3>& positions,
                                const Fold_repair_options& options) {
  return Fold_repairer(mesh).repair(positions, options);
}

Fold_repairer::Fold_repairer(const Protective_mesh& mesh) {
  if (mesh.box_faces.size() != mesh.points.size())
    throw std::invalid_argument("fold repair: one box-face mark per mesh vertex expected");
  m_mesh = std::make_shared<const Mesh_data>(mesh);
}

Fold_repair_result Fold_repairer::repair(std::vector<Vec3>& positions,
                                         const Fold_repair_options& options) const {
  if (positions.size() != m_mesh->mesh.points.size())
    throw std::invalid_argument("fold repair: one position per mesh vertex expected");
  if (!(options.det_floor > 0 && std::isfinite(options.det_floor)))
    throw std::invalid_argument("fold repair: the floor must be positive");
  for (const Fold_repair_part& part : options.parts) {
    if (!(part.scale > 0))
      throw std::invalid_argument("fold repair: a part's scale must be positive");
    for (std::size_t t : part.tets)
      if (t >= m_mesh->mesh.tets.size())
        throw std::invalid_argument("fold repair: a part's tetrahedron is not the mesh's");
  }
  Fold_repair_result result;
  Repair repair(*m_mesh, positions, options);
  const std::vector<std::size_t> bad = repair.inverted(result.min_det_J);
  result.inverted_before = bad.size();
  if (bad.empty()) {
    result.repaired = true;
    return result;
  }
  // a position that is not finite is never moved: nothing to try
  const bool finite = std::all_of(positions.begin(), positions.end(), [](const Vec3& p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  });
  if (!finite || !repair.has_floor()) return result;
  const std::vector<Vec3> original = positions;
  const double min_det_before = result.min_det_J;
  // the sweeps only look at the tetrahedra around the set: check them all
  if (repair.run(bad) && repair.inverted(result.min_det_J).empty()) {
    for (std::size_t v = 0; v < positions.size(); ++v)
      result.moved_vertices += positions[v] != original[v];
    result.repaired = true;
  } else {
    positions = original;
    result.min_det_J = min_det_before;
  }
  return result;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
