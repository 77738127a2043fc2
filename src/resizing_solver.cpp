// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Per coordinate c the energy is a quadratic in the c-th coordinates x of the
// mesh vertices:
//   sum_t a_t |grad_t x - S_t[c,:]|^2                         (content)
// + smoothness * sum_{t~t'} u_tt' |grad_t x - grad_t' x|^2    (paper's F_R)
// + sum_r w_r sum_i (B_i x - d_rc - M_r[c,:] (p_i - c_r))^2  (user regions)
// + sum_r w_r sum_pairs (L_r[c,c] B_p x - B_q x + a_rc - value_pc)^2   (symmetry)
// with x fixed on the box faces normal to c, free on the others (sliding).
// S_t, the closest similarity to the current gradient, comes from the local
// step, and so does the part of each symmetry's linear map L_r that mixes
// the coordinates (value_pc); L_r[c,c] is the rest map's, and the affine
// part a_rc an extra unknown. A user region's motion (d_r, M_r) is given at
// solve time, and M_r is the content target of its tetrahedra. So the
// matrix is fixed and every global step is back-substitution (or, with
// PCG, iterations from the previous iterate).
#include <CGAL/Content_aware_resizing_3/internal/bytes.h>
#include <CGAL/Content_aware_resizing_3/internal/deformation_energy.h>
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/mean_value_coordinates_3.h>
#include <CGAL/Content_aware_resizing_3/resizing_solver.h>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <Eigen/Dense>

#include "sparse_spd_solver.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>

namespace CGAL {
namespace Content_aware_resizing_3 {

namespace {

using Sparse = internal::Sparse_spd_solver::Matrix;
using Triplets = std::vector<Eigen::Triplet<double>>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using internal::affine_part;
using internal::linear_part;
using internal::Tet_gradients;
using internal::tet_gradients;
using internal::to_mat3;
using internal::to_vec3;
using internal::vec;

Eigen::Matrix3d deformation_gradient(const Tet_gradients& g, const std::array<std::size_t, 4>& t,
                                     const std::vector<Vec3>& x) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 4; ++k) J += vec(x[t[k]]) * g.grad[k].transpose();
  return J;
}

// Closest scale x rotation (or pure scale) to J in the Frobenius norm.
Eigen::Matrix3d closest_similarity(const Eigen::Matrix3d& J, bool rotations,
                                   double smallest_scale) {
  if (!rotations)
    return std::max(J.trace() / 3.0, smallest_scale) * Eigen::Matrix3d::Identity();
  // The polar decomposition J = R (J^T J)^(1/2) from the closed-form
  // eigen-decomposition of J^T J: 3x faster than a Jacobi SVD (within 2e-9
  // of it on 200k random near-similarities), which is
  // kept for folded or nearly flat tetrahedra.
  if (J.determinant() > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(J.transpose() * J);
    const Eigen::Vector3d sigma = eigen.eigenvalues().cwiseMax(0).cwiseSqrt();
    if (sigma.minCoeff() > 1e-4 * sigma.maxCoeff()) {
      const Eigen::Matrix3d& V = eigen.eigenvectors();
      const double s = std::max(sigma.sum() / 3.0, smallest_scale);
      return s * J * V * sigma.cwiseInverse().asDiagonal() * V.transpose();
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  Eigen::Vector3d sigma = svd.singularValues();
  if ((U * svd.matrixV().transpose()).determinant() < 0) {
    U.col(2) *= -1;
    sigma(2) *= -1;
  }
  const double s = std::max(sigma.sum() / 3.0, smallest_scale);
  return s * U * svd.matrixV().transpose();
}

// Adds the rows of (one quadratic form) w * |sum_k c_k x_{v_k}|^2.
void add_squared_row(Triplets& out, const std::vector<std::pair<std::size_t, double>>& row,
                     double w) {
  for (const auto& [i, a] : row)
    for (const auto& [j, b] : row) out.emplace_back(int(i), int(j), w * a * b);
}

// F_M: each interior vertex keeps its mean-value coordinates with respect to
// its one-ring (the boundary of the union of its tetrahedra).
void add_one_ring_mvc(Triplets& out, const Protective_mesh& mesh,
                      const std::vector<double>& vertex_weight) {
  std::vector<std::vector<std::size_t>> incident(mesh.points.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (std::size_t v : mesh.tets[t]) incident[v].push_back(t);
  std::vector<Vec3> ring_points;
  std::vector<std::array<std::size_t, 3>> ring_triangles;
  std::vector<double> lambda;
  std::vector<std::pair<std::size_t, double>> row;
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    if (mesh.box_faces[v]) continue;  // the paper sums over internal vertices only
    std::map<std::size_t, std::size_t> local;
    ring_points.clear();
    ring_triangles.clear();
    auto local_index = [&](std::size_t w) {
      auto [it, inserted] = local.emplace(w, ring_points.size());
      if (inserted) ring_points.push_back(mesh.points[w]);
      return it->second;
    };
    for (std::size_t t : incident[v]) {
      const auto& q = mesh.tets[t];
      const int k = int(std::find(q.begin(), q.end(), v) - q.begin());
      // the face opposite v, oriented outward from v
      std::array<std::size_t, 3> f{q[(k + 1) % 4], q[(k + 2) % 4], q[(k + 3) % 4]};
      if (k % 2 == 1) std::swap(f[1], f[2]);
      ring_triangles.push_back({local_index(f[0]), local_index(f[1]), local_index(f[2])});
    }
    mean_value_coordinates_3(ring_points, ring_triangles, mesh.points[v], lambda);
    row.assign(1, {v, 1.0});
    for (const auto& [w, i] : local) row.emplace_back(w, -lambda[i]);
    add_squared_row(out, row, vertex_weight[v]);
  }
}

Eigen::Vector3d embedded_position(const Embedded_point& e, const std::vector<Vec3>& x) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) p += e.weights[i] * vec(x[e.vertices[i]]);
  return p;
}

// One coordinate system's factorisation as `Resizing_solver::factorisations()`
// keeps it: the bytes of its back end, and a hash of the matrix they factorise.
struct Kept_factorisation {
  std::uint64_t matrix_hash = 0;
  std::string_view factor;  // into the bytes read
};

constexpr char factorisations_magic[] = "Content_aware_resizing_3 factorisations 1";

// the pattern of a compressed matrix, and its values too if `with_values`
std::uint64_t matrix_hash(const Sparse& A, bool with_values = true) {
  internal::Hash64 hash;
  const std::int64_t size[2] = {A.rows(), A.nonZeros()};
  hash.add(size, sizeof size);
  hash.add(A.outerIndexPtr(), sizeof(int) * std::size_t(A.outerSize() + 1));
  hash.add(A.innerIndexPtr(), sizeof(int) * std::size_t(A.nonZeros()));
  if (with_values) hash.add(A.valuePtr(), sizeof(double) * std::size_t(A.nonZeros()));
  return hash.value();
}

// what Resizing_solver::factorisations() wrote, viewed in `bytes`, or none
// for other bytes
std::array<Kept_factorisation, 3> read_factorisations(const std::string& bytes) {
  constexpr std::size_t checksum = sizeof(std::uint64_t);
  if (bytes.size() < checksum) return {};
  internal::Hash64 hash;
  hash.add(bytes.data(), bytes.size() - checksum);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - checksum, checksum);
  if (hash.value() != stored) return {};
  std::array<Kept_factorisation, 3> kept;
  internal::Reader in(bytes, 0, bytes.size() - checksum);
  std::string_view magic;
  if (!in.text(magic) || magic != factorisations_magic) return {};
  for (Kept_factorisation& k : kept)
    if (!in.value(k.matrix_hash) || !in.text(k.factor)) return {};
  if (!in.at_end()) return {};
  return kept;
}

}  // namespace

struct Resizing_solver::Impl {
  Protective_mesh mesh;
  Solver_options options;
  // whether the three coordinate systems are factorised and solved at once
  // (`Solver_options::concurrent_axes`, where the back end allows it)
  bool axes_at_once = false;
  /// f(c) for each coordinate c, at once on TBB's threads if `axes_at_once`
  template <class Per_axis>
  void for_each_axis(Per_axis&& f) const {
    if (axes_at_once) tbb::parallel_for(0, 3, [&](int c) { f(c); });
    else for (int c = 0; c < 3; ++c) f(c);
  }
  std::vector<Tet_gradients> gradients;
  std::vector<double> rest_volume;     // signed_volume() of each tetrahedron at rest
  std::vector<double> content_weight;  // a_t = weight x volume (zero in paper mode)
  double constraint_scale = 1;  // turns relative symmetry weights into absolute ones

  std::vector<Region_constraint> regions;
  std::vector<Eigen::Vector3d> region_centroid;  // of each region's points at rest
  std::vector<double> region_point_weight;       // absolute, per point
  std::vector<std::int64_t> tet_region;          // the region fixing a tet's target, or -1
  void prepare_regions();
  /// the motions at the fraction f of the way from rest: the destination
  /// linearly, the rotation by its angle, the stretch linearly
  std::vector<Region_motion> ramped(const std::vector<Region_motion>& motions, double f) const;
  /// the regions' linear parts as the content targets of their tetrahedra
  void set_region_targets(const std::vector<Region_motion>& motions,
                          std::vector<Eigen::Matrix3d>& targets) const {
    for (std::size_t t = 0; t < tet_region.size(); ++t)
      if (tet_region[t] >= 0) targets[t] = internal::mat(motions[std::size_t(tet_region[t])].linear);
  }
  /// the right-hand side on axis c of region r's point rows
  void add_region_rhs(int c, std::size_t r, const Region_motion& motion,
                      Eigen::VectorXd& full) const {
    const Eigen::Vector3d M_c = internal::mat(motion.linear).row(c).transpose();
    for (const Embedded_point& e : regions[r].points) {
      const double target =
          motion.destination[c] + M_c.dot(embedded_position(e, mesh.points) - region_centroid[r]);
      for (int i = 0; i < 4; ++i)
        full(Eigen::Index(e.vertices[i])) += region_point_weight[r] * e.weights[i] * target;
    }
  }
  double factor_seconds = 0;
  int factorisations_taken = 0;
  // the mesh vertices' fill-reducing order (`Resizing_solver::vertex_order()`)
  Vertex_order vertex_order;
  std::size_t precompute_iterations = 0;

  // per relation and pair, a value for the row of each axis
  using Symmetry_values = std::vector<std::vector<Eigen::Vector3d>>;
  // the symmetry term: rest linear maps, and the tetrahedra of the pairs
  // (for the deformation gradients the rigid fit aligns)
  struct Symmetry_data {
    Symmetry_constraint constraint;
    Eigen::Matrix3d rest_linear;
    std::vector<std::array<Tet_gradients, 2>> pair_gradients;
    std::array<bool, 3> free_affine;  // is the affine part an unknown on this axis
  };
  std::vector<Symmetry_data> symmetries;
  /// `shared` with the symmetry pairs' couplings: the pattern of the
  /// systems at the mesh vertices, which one order serves
  Sparse with_symmetry_couplings(const Sparse& shared) const {
    Triplets couplings;
    for (const Symmetry_data& d : symmetries)
      for (const auto& [p, q] : d.constraint.pairs)
        for (const auto* a : {&p.vertices, &q.vertices})
          for (const auto* b : {&p.vertices, &q.vertices})
            for (std::size_t i : *a)
              for (std::size_t j : *b) couplings.emplace_back(int(i), int(j), 1.0);
    Sparse pattern(shared.rows(), shared.cols());
    pattern.setFromTriplets(couplings.begin(), couplings.end());
    pattern += shared.cwiseAbs();  // of one sign: no entry sums to 0
    return pattern;
  }
  // T(p) - q at rest: the term keeps a pair's asymmetry as it was (scaled
  // with the box), so that an approximate symmetry is preserved, not forced.
  // For T the rest map (the first step) and for the T the local step fits
  // to the rest positions (the later steps), so that both leave a unit
  // target in place.
  Symmetry_values rest_asymmetry, fitted_rest_asymmetry;
  /// the rows' values that keep the rest maps and asymmetry at box `scale`
  Symmetry_values scaled_rest_asymmetry(const Vec3& scale) const {
    Symmetry_values values = rest_asymmetry;
    for (auto& relation : values)
      for (Eigen::Vector3d& v : relation) v = v.cwiseProduct(vec(scale));
    return values;
  }

  // One system per coordinate. Its unknowns are the free mesh vertices and
  // the symmetries' affine parts, numbered after the mesh vertices.
  struct Axis_system {
    std::vector<std::int64_t> free_index;  // -2 - k for the k-th fixed vertex
    std::vector<std::size_t> free_unknowns, fixed_vertices;
    std::vector<std::int64_t> affine_unknown;  // per symmetry, -1 if fixed
    std::size_t unknowns = 0;                  // mesh vertices + affine parts
    Sparse free_fixed;                         // coupling of free to fixed unknowns
    std::unique_ptr<internal::Sparse_spd_solver> solver;
    std::uint64_t matrix_hash = 0;             // of the matrix `solver` factorised

    /// `vertex_order` (of the mesh vertices, or empty) as an order of the
    /// free unknowns, with the affine parts last
    std::vector<std::int32_t> free_order(const std::vector<std::int32_t>& vertex_order) const {
      if (vertex_order.empty()) return {};
      std::vector<std::int32_t> order;
      order.reserve(free_unknowns.size());
      for (std::int32_t v : vertex_order) {
        const std::int64_t i = free_index[std::size_t(v)];
        if (i >= 0) order.push_back(std::int32_t(i));
      }
      for (std::size_t u = vertex_order.size(); u < unknowns; ++u)
        order.push_back(std::int32_t(free_index[u]));
      return order;
    }
    /// the entries of `full` (one per unknown) at the free ones
    Eigen::VectorXd free_part(const Eigen::VectorXd& full) const {
      Eigen::VectorXd part(Eigen::Index(free_unknowns.size()));
      for (std::size_t i = 0; i < free_unknowns.size(); ++i)
        part(Eigen::Index(i)) = full(Eigen::Index(free_unknowns[i]));
      return part;
    }
  };
  std::array<Axis_system, 3> axis;

  /// coordinate c of the free mesh vertices in `x`, 0 for the symmetries'
  /// affine parts (the free unknowns that are no vertex)
  Eigen::VectorXd free_values(int c, const std::vector<Vec3>& x) const {
    const Axis_system& s = axis[c];
    Eigen::VectorXd values = Eigen::VectorXd::Zero(Eigen::Index(s.free_unknowns.size()));
    for (std::size_t i = 0; i < s.free_unknowns.size(); ++i)
      if (s.free_unknowns[i] < x.size()) values(Eigen::Index(i)) = x[s.free_unknowns[i]][c];
    return values;
  }
  /// sets coordinate c in `x`: the free vertices from `free` (one value per
  /// free unknown, the affine parts skipped), the fixed ones on `box`'s faces
  void set_coordinate(int c, const Eigen::VectorXd& free, const Axis_box& box,
                      std::vector<Vec3>& x) const {
    const Axis_system& s = axis[c];
    for (std::size_t i = 0; i < s.free_unknowns.size(); ++i)
      if (s.free_unknowns[i] < x.size()) x[s.free_unknowns[i]][c] = free(Eigen::Index(i));
    const Eigen::VectorXd fixed = face_values(c, box);
    for (std::size_t f = 0; f < s.fixed_vertices.size(); ++f)
      x[s.fixed_vertices[f]][c] = fixed(Eigen::Index(f));
  }

  /// `result`'s smallest det J (the one std::min_element picks among
  /// `deformation_determinants()`) and its count of inverted tetrahedra; a
  /// det that is not a number counts as inverted (a NaN solve was returned
  /// as fold-free with `d <= 0`). On the rest volumes kept, in one loop:
  /// every solve measures them (0.4 ms a solve on armadillo Loop 1's 48k
  /// tets with the volumes made again, bench/RESULTS.md)
  void measure_folds(Solve_result& result) const {
    result.min_det_J = 0;
    result.inverted_tets = 0;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      const double d = signed_volume(result.positions, mesh.tets[t]) / rest_volume[t];
      if (t == 0 || d < result.min_det_J) result.min_det_J = d;
      if (!(d > 0)) ++result.inverted_tets;
    }
  }

  double symmetry_row_weight(const Symmetry_data& d) const {
    return d.constraint.weight * constraint_scale / double(d.constraint.pairs.size());
  }
  // the rows of the symmetry term on axis c: L[c,c] p_c - q_c (+ a_c)
  template <class Row_function>
  void for_each_symmetry_row(int c, Row_function&& f) const {
    std::vector<std::pair<std::size_t, double>> row;
    for (std::size_t r = 0; r < symmetries.size(); ++r) {
      const Symmetry_data& d = symmetries[r];
      const double diagonal = d.rest_linear(c, c);
      for (std::size_t k = 0; k < d.constraint.pairs.size(); ++k) {
        const auto& [p, q] = d.constraint.pairs[k];
        row.clear();
        for (int i = 0; i < 4; ++i) row.emplace_back(p.vertices[i], diagonal * p.weights[i]);
        for (int i = 0; i < 4; ++i) row.emplace_back(q.vertices[i], -q.weights[i]);
        if (axis[c].affine_unknown[r] >= 0) row.emplace_back(std::size_t(axis[c].affine_unknown[r]), 1.0);
        f(r, k, row, symmetry_row_weight(d));
      }
    }
  }
  void prepare_symmetries(const std::vector<Symmetry_constraint>& input);
  /// whether no symmetry's rest map mixes the coordinates
  bool symmetries_are_diagonal() const {
    for (const Symmetry_data& d : symmetries)
      if (!d.rest_linear.isDiagonal(1e-12)) return false;
    return true;
  }
  Symmetry_values symmetry_values(const std::vector<Vec3>& x, const Vec3& scale) const;
  Symmetry_relation fitted_relation(const Symmetry_data& d, const std::vector<Vec3>& x,
                                    std::vector<std::array<Vec3, 2>>& positions) const;
  Symmetry_values asymmetry(const std::vector<Symmetry_relation>& relations) const;
  void add_symmetry_rhs(int c, const Symmetry_values& values, Eigen::VectorXd& full) const {
    for_each_symmetry_row(c, [&](std::size_t r, std::size_t k, const auto& row, double w) {
      for (const auto& [i, a] : row) full(Eigen::Index(i)) += w * a * values[r][k](c);
    });
  }

  /// coordinate c of every vertex fixed on a face of `box` normal to c
  Eigen::VectorXd face_values(int c, const Axis_box& box) const {
    const auto& fixed = axis[c].fixed_vertices;
    Eigen::VectorXd values(Eigen::Index(fixed.size()));
    for (std::size_t f = 0; f < fixed.size(); ++f)
      values(Eigen::Index(f)) = mesh.on_min_face(fixed[f], c) ? box.min[c] : box.max[c];
    return values;
  }
  // Every global step is linear in the box scale once its targets and
  // fitted symmetry values are set: the box faces and the rows' rest
  // asymmetry scale with it. by_box_scale[c] is the solution's change per
  // unit of scale[c], with the asymmetry the iterations use.
  std::array<Eigen::VectorXd, 3> by_box_scale;
  void precompute_box_scale_response();

  // The first global step has uniform targets s0 I (outside the regions),
  // so its solution is s0 * by_uniform_scale + by_box_centre + box_scale *
  // by_box_scale per coordinate (exact when no symmetry mixes the axes: the
  // only case where it is used), plus, per region, d_c * by_destination +
  // M[c,:] . by_linear: precomputed once, it makes that step a few axpys.
  struct Region_basis {
    Eigen::VectorXd by_destination;
    std::array<Eigen::VectorXd, 3> by_linear;
  };
  struct First_step_basis {
    Eigen::VectorXd by_uniform_scale, by_box_centre;
    std::vector<Region_basis> regions;
  };
  std::array<First_step_basis, 3> first_step;

  void precompute_first_step();
  void first_global_step(const Vec3& scale, double uniform_scale,
                         const std::vector<Region_motion>& motions, std::vector<Vec3>& x) const;

  void build(const std::vector<double>& importance, double contrast,
             const std::vector<Symmetry_constraint>& symmetry_input,
             const std::string& kept_factorisations);
  /// each coordinate's system from the shared matrix and the symmetry rows
  void assemble_axis_systems(const Sparse& shared, std::array<Sparse, 3>& matrices);
  Eigen::VectorXd content_rhs(int c, const std::vector<Eigen::Matrix3d>& targets) const;
  /// returns the conjugate-gradient iterations it took
  std::size_t global_step(const Vec3& scale, const std::vector<Region_motion>& motions,
                          const std::vector<Eigen::Matrix3d>& targets,
                          const Symmetry_values& symmetry, std::vector<Vec3>& x) const;
};

void Resizing_solver::Impl::build(const std::vector<double>& importance, double contrast,
                                  const std::vector<Symmetry_constraint>& symmetry_input,
                                  const std::string& kept_factorisations) {
  const std::size_t n = mesh.points.size();
  gradients.reserve(mesh.tets.size());
  rest_volume.reserve(mesh.tets.size());
  for (const auto& t : mesh.tets) {
    gradients.push_back(tet_gradients(mesh, t));
    rest_volume.push_back(signed_volume(mesh.points, t));
  }
  std::vector<double> tet_weight(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    double mean = 0;
    for (std::size_t v : mesh.tets[t]) mean += 0.25 * importance[v];
    tet_weight[t] = 1 + (contrast - 1) * mean;
  }
  content_weight.resize(mesh.tets.size());
  double total = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    content_weight[t] = tet_weight[t] * gradients[t].volume;
    total += content_weight[t];
  }
  constraint_scale = total / (mesh.box.diagonal() * mesh.box.diagonal());

  // the part of the matrix shared by the three coordinates: the content
  // term and the smoothness, then what only some settings have (the
  // paper's one-ring term, the regions' rows) from triplets
  Triplets extra_entries;
  if (options.energy != Energy::similarity) {
    std::vector<double> vertex_weight(n);
    for (std::size_t v = 0; v < n; ++v)  // volume-free, like the paper's omega_i
      vertex_weight[v] = (1 + (contrast - 1) * importance[v]) * total /
                         (mesh.box.extent(0) * mesh.box.extent(1) * mesh.box.extent(2)) *
                         std::pow(mesh.box.diagonal(), 2) / double(n);
    add_one_ring_mvc(extra_entries, mesh, vertex_weight);
    std::fill(content_weight.begin(), content_weight.end(), 0.0);
  }
  Sparse shared = internal::content_and_smoothness_matrix(
      mesh, tet_neighbors(mesh.tets), gradients, content_weight, tet_weight, options.smoothness);
  prepare_regions();
  std::vector<std::pair<std::size_t, double>> row;
  for (std::size_t r = 0; r < regions.size(); ++r)
    for (const Embedded_point& e : regions[r].points) {
      row.clear();
      for (int i = 0; i < 4; ++i) row.emplace_back(e.vertices[i], e.weights[i]);
      add_squared_row(extra_entries, row, region_point_weight[r]);
    }
  if (!extra_entries.empty()) {
    Sparse extra(shared.rows(), shared.cols());
    extra.setFromTriplets(extra_entries.begin(), extra_entries.end());
    shared += extra;
  }

  // The three systems are the shared matrix (and the symmetries' rows) at
  // their free unknowns: one order of the mesh vertices serves them all, and
  // the other solvers of this mesh whose matrices have the same pattern.
  // METIS's order made bunny00 Loop 1's factors (47.5k tets) 54 MB against
  // AMD's 78 MB; it took 71-82 ms there, longer than the assembly beside
  // which it is made (unless factorisations are kept: then only for one not
  // taken).
  shared.makeCompressed();
  prepare_symmetries(symmetry_input);
  const bool ordered_by_cholmod = options.linear_solver == Linear_solver::cholmod;
  const Sparse coupled =
      ordered_by_cholmod && !symmetries.empty() ? with_symmetry_couplings(shared) : Sparse();
  const Sparse& pattern = coupled.rows() > 0 ? coupled : shared;
  if (!ordered_by_cholmod) {
    vertex_order = {};
  } else if (const std::uint64_t hash = matrix_hash(pattern, false); vertex_order.pattern != hash) {
    vertex_order = {{}, hash};
  }
  std::once_flag ordered;
  auto order_vertices = [&] {
    std::call_once(ordered, [&] {
      if (vertex_order.vertices.empty())
        vertex_order.vertices = internal::fill_reducing_order(pattern);
    });
  };
  std::array<Sparse, 3> matrices;
  if (ordered_by_cholmod && vertex_order.vertices.empty() && kept_factorisations.empty())
    tbb::parallel_invoke(order_vertices, [&] { assemble_axis_systems(shared, matrices); });
  else
    assemble_axis_systems(shared, matrices);
  const auto tf = std::chrono::steady_clock::now();
  const std::array<Kept_factorisation, 3> kept = read_factorisations(kept_factorisations);
  std::array<int, 3> taken{};
  for_each_axis([&](int c) {
    Axis_system& s = axis[c];
    s.matrix_hash = matrix_hash(matrices[c]);
    const bool adopted = !kept[c].factor.empty() && kept[c].matrix_hash == s.matrix_hash &&
                         s.solver->adopt(matrices[c], kept[c].factor);
    if (adopted) {
      ++taken[c];
      return;
    }
    if (ordered_by_cholmod) {
      order_vertices();
      s.solver->compute(matrices[c], s.free_order(vertex_order.vertices));
    } else {
      s.solver->compute(matrices[c], {});
    }
  });
  factor_seconds += seconds_since(tf);
  factorisations_taken = taken[0] + taken[1] + taken[2];
  precompute_box_scale_response();
  if (options.energy == Energy::similarity) precompute_first_step();
}

void Resizing_solver::Impl::assemble_axis_systems(const Sparse& shared,
                                                  std::array<Sparse, 3>& matrices) {
  const std::size_t n = mesh.points.size();
  for_each_axis([&](int c) {
    Axis_system& s = axis[c];
    s.unknowns = n;
    for (const Symmetry_data& d : symmetries)
      s.affine_unknown.push_back(d.free_affine[c] ? std::int64_t(s.unknowns++) : -1);
    s.free_index.assign(s.unknowns, -1);
    for (std::size_t v = 0; v < s.unknowns; ++v) {
      if (v < n && (mesh.on_min_face(v, c) || mesh.on_max_face(v, c))) {
        s.free_index[v] = -std::int64_t(s.fixed_vertices.size()) - 2;
        s.fixed_vertices.push_back(v);
      } else {
        s.free_index[v] = std::int64_t(s.free_unknowns.size());
        s.free_unknowns.push_back(v);
      }
    }
    Triplets entries;
    for_each_symmetry_row(c, [&](std::size_t, std::size_t, const auto& row, double w) {
      add_squared_row(entries, row, w);
    });
    Triplets free_free, free_fixed;
    free_free.reserve(std::size_t(shared.nonZeros()) + entries.size());
    auto split = [&](Eigen::Index row, Eigen::Index col, double value) {
      const std::int64_t i = s.free_index[std::size_t(row)], j = s.free_index[std::size_t(col)];
      if (i < 0) return;
      if (j >= 0) free_free.emplace_back(int(i), int(j), value);
      else free_fixed.emplace_back(int(i), int(-j - 2), value);
    };
    for (Eigen::Index col = 0; col < shared.outerSize(); ++col)
      for (Sparse::InnerIterator it(shared, col); it; ++it) split(it.row(), col, it.value());
    for (const auto& e : entries) split(e.row(), e.col(), e.value());
    matrices[c].resize(int(s.free_unknowns.size()), int(s.free_unknowns.size()));
    matrices[c].setFromTriplets(free_free.begin(), free_free.end());
    s.free_fixed.resize(int(s.free_unknowns.size()), int(s.fixed_vertices.size()));
    s.free_fixed.setFromTriplets(free_fixed.begin(), free_fixed.end());
    s.solver = internal::make_sparse_spd_solver(options);
  });
}

void Resizing_solver::Impl::precompute_box_scale_response() {
  // the paper's step keeps every rest map; the iterations keep the diagonal
  // ones and refit the others (symmetry_values)
  Symmetry_values asymmetry = rest_asymmetry;
  if (options.energy == Energy::similarity)
    for (std::size_t r = 0; r < symmetries.size(); ++r)
      if (!symmetries[r].rest_linear.isDiagonal(1e-12)) asymmetry[r] = fitted_rest_asymmetry[r];
  std::array<std::size_t, 3> iterations{};
  for_each_axis([&](int c) {
    const Axis_system& s = axis[c];
    const Eigen::VectorXd centre =
        Eigen::VectorXd::Constant(Eigen::Index(s.fixed_vertices.size()), mesh.box.center(c));
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(s.unknowns));
    add_symmetry_rhs(c, asymmetry, rhs);
    by_box_scale[c] = s.solver->solve(s.free_part(rhs) - s.free_fixed * (face_values(c, mesh.box) - centre));
    iterations[c] = s.solver->iterations();
  });
  precompute_iterations += iterations[0] + iterations[1] + iterations[2];
}

void Resizing_solver::Impl::prepare_regions() {
  tet_region.assign(mesh.tets.size(), -1);
  const double box_volume = mesh.box.extent(0) * mesh.box.extent(1) * mesh.box.extent(2);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region_constraint& k = regions[r];
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Embedded_point& e : k.points) centroid += embedded_position(e, mesh.points);
    region_centroid.push_back(centroid / double(k.points.size()));
    region_point_weight.push_back(k.weight * box_volume /
                                  (std::pow(mesh.box.diagonal(), 2) * double(k.points.size())));
    for (std::size_t t : k.tets) tet_region[t] = std::int64_t(r);
  }
}

std::vector<Region_motion> Resizing_solver::Impl::ramped(const std::vector<Region_motion>& motions,
                                                         double f) const {
  std::vector<Region_motion> out = motions;
  for (std::size_t r = 0; r < motions.size(); ++r) {
    // M = R S, R a rotation and S symmetric (the polar decomposition)
    const Eigen::Matrix3d M = internal::mat(motions[r].linear);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    const Eigen::Matrix3d S = R.transpose() * M;
    const Eigen::AngleAxisd turn(R);
    const Eigen::Matrix3d R_f = Eigen::AngleAxisd(f * turn.angle(), turn.axis()).toRotationMatrix();
    out[r].linear = to_mat3(R_f * (Eigen::Matrix3d::Identity() + f * (S - Eigen::Matrix3d::Identity())));
    out[r].destination =
        to_vec3(region_centroid[r] + f * (vec(motions[r].destination) - region_centroid[r]));
  }
  return out;
}

void Resizing_solver::Impl::prepare_symmetries(const std::vector<Symmetry_constraint>& input) {
  for (const Symmetry_constraint& k : input) {
    if (k.pairs.empty() || k.weight == 0) continue;  // no term, and no affine unknown
    Symmetry_data d{k, linear_part(k.relation), {}, {}};
    for (const auto& [p, q] : k.pairs)
      d.pair_gradients.push_back({tet_gradients(mesh, p.vertices), tet_gradients(mesh, q.vertices)});
    // A reflection moves points along its normal only: one free affine
    // unknown, on the normal's largest axis (the others follow the fit, so
    // the solve cannot turn the relation into a glide reflection).
    const auto& n = k.relation.normal;
    const int main_axis = int(std::max_element(n.begin(), n.end(), [](double a, double b) {
                                return std::abs(a) < std::abs(b);
                              }) - n.begin());
    for (int c = 0; c < 3; ++c)
      d.free_affine[c] = k.relation.type == Symmetry_type::rigid || c == main_axis;
    symmetries.push_back(std::move(d));
  }
  std::vector<Symmetry_relation> rest, fitted;
  std::vector<std::array<Vec3, 2>> positions;
  for (const Symmetry_data& d : symmetries) {
    rest.push_back(d.constraint.relation);
    fitted.push_back(fitted_relation(d, mesh.points, positions));
  }
  rest_asymmetry = asymmetry(rest);
  fitted_rest_asymmetry = asymmetry(fitted);
}

Resizing_solver::Impl::Symmetry_values Resizing_solver::Impl::asymmetry(
    const std::vector<Symmetry_relation>& relations) const {
  Symmetry_values values(symmetries.size());
  for (std::size_t r = 0; r < symmetries.size(); ++r)
    for (const auto& [p, q] : symmetries[r].constraint.pairs)
      values[r].push_back(vec(image(relations[r], to_vec3(embedded_position(p, mesh.points)))) -
                          embedded_position(q, mesh.points));
  return values;
}

// The relation of `d`'s type fitted to its pairs at `x` (set in
// `positions`), with the rigid ones' frames, the deformation gradients at
// the pairs, aligned as the paper's Eq. 3 asks.
Symmetry_relation Resizing_solver::Impl::fitted_relation(
    const Symmetry_data& d, const std::vector<Vec3>& x,
    std::vector<std::array<Vec3, 2>>& positions) const {
  const auto& pairs = d.constraint.pairs;
  positions.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    positions[k] = {to_vec3(embedded_position(pairs[k][0], x)),
                    to_vec3(embedded_position(pairs[k][1], x))};
  Symmetry_relation fitted = d.constraint.relation;
  std::vector<std::array<Mat3, 2>> frames;
  double kappa = 0;
  if (fitted.type == Symmetry_type::rigid && options.frame_alignment > 0) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& [p, q] : positions) centroid += vec(p);
    centroid /= double(positions.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      kappa += (vec(positions[k][0]) - centroid).squaredNorm();
      // the frame at p is J_p, the one at q is J_q R_rest (q's rest frame is
      // p's rotated)
      frames.push_back(
          {to_mat3(deformation_gradient(d.pair_gradients[k][0], pairs[k][0].vertices, x)),
           to_mat3(deformation_gradient(d.pair_gradients[k][1], pairs[k][1].vertices, x) *
                   d.rest_linear)});
    }
    kappa *= options.frame_alignment / double(pairs.size());
  }
  fit_transformation(fitted, positions, frames, kappa);
  return fitted;
}

// The local step of the symmetry term: fit each relation to its pairs in
// `x`, then the values of its rows: what the fitted map adds to the rest
// map's diagonal, the affine part where it is fixed, and the rest asymmetry.
Resizing_solver::Impl::Symmetry_values Resizing_solver::Impl::symmetry_values(
    const std::vector<Vec3>& x, const Vec3& scale) const {
  Symmetry_values values(symmetries.size());
  std::vector<std::array<Vec3, 2>> positions;
  for (std::size_t r = 0; r < symmetries.size(); ++r) {
    const Symmetry_data& d = symmetries[r];
    const auto& pairs = d.constraint.pairs;
    if (d.rest_linear.isDiagonal(1e-12)) {
      // An axis-aligned resizing keeps a diagonal map diagonal: its rows are
      // exact as they stand and need no fit, which would only pick up the
      // local rotations of the iterate (a turned part tilted the car body's
      // partial symmetries and folded it; bench/RESULTS.md).
      values[r] = rest_asymmetry[r];
      for (Eigen::Vector3d& v : values[r]) v = v.cwiseProduct(vec(scale));
      continue;
    }
    const Symmetry_relation fitted = fitted_relation(d, x, positions);
    Eigen::Matrix3d mixing = linear_part(fitted);
    mixing -= Eigen::Matrix3d(d.rest_linear.diagonal().asDiagonal());
    const Eigen::Vector3d affine = affine_part(fitted);
    values[r].resize(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      Eigen::Vector3d v = -(mixing * vec(positions[k][0]));
      for (int c = 0; c < 3; ++c) {
        if (!d.free_affine[c]) v(c) -= affine(c);
        v(c) += scale[c] * fitted_rest_asymmetry[r][k](c);
      }
      values[r][k] = v;
    }
  }
  return values;
}

void Resizing_solver::Impl::precompute_first_step() {
  // uniform targets outside the regions, each region's linear part inside
  std::vector<Eigen::Matrix3d> identity(mesh.tets.size(), Eigen::Matrix3d::Identity());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (tet_region[t] >= 0) identity[t].setZero();
  std::array<std::size_t, 3> iterations{};
  for_each_axis([&](int c) {
    const Axis_system& s = axis[c];
    // fixed values are centre + box_scale * (face coordinate - centre)
    const Eigen::VectorXd centre =
        Eigen::VectorXd::Constant(Eigen::Index(s.fixed_vertices.size()), mesh.box.center(c));
    auto solve = [&](const Eigen::VectorXd& b) {
      Eigen::VectorXd x = s.solver->solve(b);
      iterations[c] += s.solver->iterations();
      return x;
    };
    first_step[c].by_uniform_scale = solve(s.free_part(content_rhs(c, identity)));
    first_step[c].by_box_centre = solve(-(s.free_fixed * centre));
    // a region's rows are linear in its destination and in row c of its
    // linear part: one solve for each of the four
    for (std::size_t r = 0; r < regions.size(); ++r) {
      Region_basis b;
      for (int j = -1; j < 3; ++j) {
        Region_motion unit{Mat3{}, {0, 0, 0}};
        if (j < 0) unit.destination[c] = 1;
        else unit.linear[c][j] = 1;
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(s.unknowns));
        add_region_rhs(c, r, unit, rhs);
        if (j >= 0)  // the content term of the region's tetrahedra, target row e_j
          for (std::size_t t = 0; t < mesh.tets.size(); ++t)
            if (tet_region[t] == std::int64_t(r))
              for (int k = 0; k < 4; ++k)
                rhs(Eigen::Index(mesh.tets[t][k])) += content_weight[t] * gradients[t].grad[k](j);
        Eigen::VectorXd solution = solve(s.free_part(rhs));
        if (j < 0) b.by_destination = std::move(solution);
        else b.by_linear[std::size_t(j)] = std::move(solution);
      }
      first_step[c].regions.push_back(std::move(b));
    }
  });
  precompute_iterations += iterations[0] + iterations[1] + iterations[2];
}

void Resizing_solver::Impl::first_global_step(const Vec3& scale, double uniform_scale,
                                              const std::vector<Region_motion>& motions,
                                              std::vector<Vec3>& x) const {
  for (int c = 0; c < 3; ++c) {
    const First_step_basis& b = first_step[c];
    Eigen::VectorXd solution =
        uniform_scale * b.by_uniform_scale + b.by_box_centre + scale[c] * by_box_scale[c];
    for (std::size_t r = 0; r < regions.size(); ++r) {
      solution += motions[r].destination[c] * b.regions[r].by_destination;
      for (int j = 0; j < 3; ++j)
        solution += motions[r].linear[c][j] * b.regions[r].by_linear[std::size_t(j)];
    }
    set_coordinate(c, solution, mesh.box.scaled(scale), x);
  }
}

Eigen::VectorXd Resizing_solver::Impl::content_rhs(
    int c, const std::vector<Eigen::Matrix3d>& targets) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(Eigen::Index(axis[c].unknowns));
  if (targets.empty()) return r;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const Eigen::Vector3d target_row = targets[t].row(c).transpose();
    for (int k = 0; k < 4; ++k)
      r(Eigen::Index(mesh.tets[t][k])) += content_weight[t] * gradients[t].grad[k].dot(target_row);
  }
  return r;
}

std::size_t Resizing_solver::Impl::global_step(const Vec3& scale,
                                               const std::vector<Region_motion>& motions,
                                               const std::vector<Eigen::Matrix3d>& targets,
                                               const Symmetry_values& symmetry,
                                               std::vector<Vec3>& x) const {
  const Axis_box target_box = mesh.box.scaled(scale);
  std::array<std::size_t, 3> iterations{};
  for_each_axis([&](int c) {  // each sets its own coordinate of x
    const Axis_system& s = axis[c];
    Eigen::VectorXd full = content_rhs(c, targets);
    for (std::size_t r = 0; r < regions.size(); ++r) add_region_rhs(c, r, motions[r], full);
    if (!symmetry.empty()) add_symmetry_rhs(c, symmetry, full);
    const Eigen::VectorXd fixed = face_values(c, target_box);
    const Eigen::VectorXd rhs = s.free_part(full) - s.free_fixed * fixed;
    // PCG starts from the previous iterate; the symmetries' affine parts
    // (not kept between steps) from 0
    const Eigen::VectorXd guess =
        options.pcg_warm_start ? free_values(c, x) : Eigen::VectorXd::Zero(rhs.size());
    const Eigen::VectorXd solution = s.solver->solve(rhs, guess);
    iterations[c] = s.solver->iterations();
    set_coordinate(c, solution, target_box, x);
  });
  return iterations[0] + iterations[1] + iterations[2];
}

Resizing_solver::Resizing_solver(const Protective_mesh& mesh, const std::vector<double>& importance,
                                 double contrast, std::vector<Region_constraint> regions,
                                 const Solver_options& options,
                                 std::vector<Symmetry_constraint> symmetries,
                                 const std::string& kept_factorisations,
                                 Vertex_order vertex_order)
    : m_impl(std::make_unique<Impl>()) {
  if (importance.size() != mesh.points.size())
    throw std::invalid_argument("Resizing_solver: one importance value per mesh vertex expected");
  if (!vertex_order.vertices.empty()) {
    std::vector<bool> seen(mesh.points.size(), false);
    bool an_order = vertex_order.vertices.size() == seen.size();
    for (std::size_t k = 0; an_order && k < vertex_order.vertices.size(); ++k) {
      const std::int32_t v = vertex_order.vertices[k];
      an_order = v >= 0 && std::size_t(v) < seen.size() && !seen[std::size_t(v)];
      if (an_order) seen[std::size_t(v)] = true;
    }
    if (!an_order)
      throw std::invalid_argument("Resizing_solver: the vertex order is no order of the vertices");
  }
  m_impl->vertex_order = std::move(vertex_order);
  if (!(contrast >= 1)) throw Input_error("contrast must be at least 1");
  if (options.steps < 1 || options.iterations < 1)
    throw Input_error("steps and iterations must be at least 1");
  if (!(options.pcg_tolerance > 0 && options.pcg_tolerance < 1) || options.pcg_max_iterations < 1)
    throw Input_error("the PCG tolerance must lie in (0, 1), with at least one iteration");
  m_impl->mesh = mesh;
  m_impl->options = options;
  m_impl->axes_at_once = options.concurrent_axes && internal::may_solve_concurrently(options);
  for (const Region_constraint& k : regions) {
    if (k.points.empty()) throw Input_error("a region constraint has no points");
    if (!(k.weight > 0) || !std::isfinite(k.weight))
      throw Input_error("region weights must be finite and positive");
    for (std::size_t t : k.tets)
      if (t >= mesh.tets.size()) throw std::invalid_argument("Resizing_solver: no such tetrahedron");
  }
  m_impl->regions = std::move(regions);
  for (const Symmetry_constraint& k : symmetries)
    if (!(k.weight >= 0) || !std::isfinite(k.weight))
      throw Input_error("symmetry weights must be finite and non-negative");
  m_impl->build(importance, contrast, symmetries, kept_factorisations);
}

Resizing_solver::~Resizing_solver() = default;
Resizing_solver::Resizing_solver(Resizing_solver&&) noexcept = default;
Resizing_solver& Resizing_solver::operator=(Resizing_solver&&) noexcept = default;

void Resizing_solver::set_schedule(int steps, int iterations, bool rotations) {
  if (steps < 1 || iterations < 1) throw Input_error("steps and iterations must be at least 1");
  m_impl->options.steps = steps;
  m_impl->options.iterations = iterations;
  m_impl->options.rotations = rotations;
}

const Solver_options& Resizing_solver::options() const { return m_impl->options; }
double Resizing_solver::factor_seconds() const { return m_impl->factor_seconds; }

std::size_t Resizing_solver::precompute_iterations() const { return m_impl->precompute_iterations; }
bool Resizing_solver::solves_axes_at_once() const { return m_impl->axes_at_once; }
int Resizing_solver::factorisations_taken() const { return m_impl->factorisations_taken; }
const Vertex_order& Resizing_solver::vertex_order() const { return m_impl->vertex_order; }

// The magic, each axis's matrix hash and factor (as `Writer::text()`), and
// the hash of all that, so that a damaged factor is not taken. The factors
// are written in place, into bytes reserved once: through a string each
// they were copied twice (bench/RESULTS.md, "Factorisations in the cache").
std::string Resizing_solver::factorisations() const {
  std::size_t size = 2 * sizeof(std::uint64_t) + std::string_view(factorisations_magic).size();
  for (const auto& s : m_impl->axis) {
    const std::size_t factor = s.solver->factor_size();
    if (factor == 0) return {};
    size += 2 * sizeof(std::uint64_t) + factor;
  }
  internal::Writer w;
  w.reserve(size);
  w.text(factorisations_magic);
  for (const auto& s : m_impl->axis) {
    w.value(s.matrix_hash);
    if (!s.solver->write_factor(w)) return {};
  }
  internal::Hash64 hash;
  hash.add(w.bytes().data(), w.bytes().size());
  w.value(hash.value());
  return w.take();
}

const char* Resizing_solver::factorization_name() const {
  return linear_solver_name(m_impl->options.linear_solver);
}

Solve_result Resizing_solver::solve(const Vec3& scale, const std::vector<Region_motion>& motions,
                                    bool first_step_only) const {
  const Impl& m = *m_impl;
  if (motions.size() != m.regions.size())
    throw std::invalid_argument("Resizing_solver::solve: one motion per region expected");
  const auto t0 = std::chrono::steady_clock::now();
  Solve_result result;
  result.box_scale = scale;
  std::vector<Vec3>& x = result.positions;
  x = m.mesh.points;
  const double smallest_scale = 1e-2 * std::min({scale[0], scale[1], scale[2]});

  if (m.options.energy == Energy::paper) {
    result.linear_iterations +=
        m.global_step(scale, motions, {}, m.scaled_rest_asymmetry(scale), x);
  } else {
    std::vector<Eigen::Matrix3d> targets(m.mesh.tets.size());
    const int steps = first_step_only ? 1 : m.options.steps;
    const int iterations = first_step_only ? 1 : m.options.iterations;
    for (int step = 1; step <= steps; ++step) {
      const double f = double(step) / steps;
      const Vec3 s{1 + f * (scale[0] - 1), 1 + f * (scale[1] - 1), 1 + f * (scale[2] - 1)};
      const std::vector<Region_motion> step_motions = m.ramped(motions, f);
      for (int it = 0; it < iterations; ++it) {
        if (step == 1 && it == 0) {
          // First guess: every tetrahedron scaled uniformly by the smallest
          // factor, the largest similarity that fits the target in every axis
          // (exact for a uniform target), the regions' by their motions.
          const double s0 = std::min({s[0], s[1], s[2]});
          if (m.symmetries_are_diagonal()) {
            m.first_global_step(s, s0, step_motions, x);
            continue;
          }
          std::fill(targets.begin(), targets.end(), s0 * Eigen::Matrix3d::Identity());
          m.set_region_targets(step_motions, targets);
          // symmetries that mix coordinates are first fitted to the naive
          // scaling; the others keep their rest maps and asymmetry
          const Axis_box box = m.mesh.box.scaled(s);
          std::vector<Vec3> naive = x;
          for (Vec3& p : naive)
            for (int c = 0; c < 3; ++c) p[c] = box.center(c) + s[c] * (p[c] - m.mesh.box.center(c));
          result.linear_iterations +=
              m.global_step(s, step_motions, targets, m.symmetry_values(naive, s), x);
          continue;
        }
        tbb::parallel_for(std::size_t(0), m.mesh.tets.size(), [&](std::size_t t) {
          targets[t] = closest_similarity(deformation_gradient(m.gradients[t], m.mesh.tets[t], x),
                                          m.options.rotations, smallest_scale);
        });
        m.set_region_targets(step_motions, targets);
        result.linear_iterations +=
            m.global_step(s, step_motions, targets, m.symmetry_values(x, s), x);
      }
    }
  }
  result.solve_seconds = seconds_since(t0);
  m.measure_folds(result);
  return result;
}

Solve_result Resizing_solver::rescaled(const Solve_result& solved, const Vec3& scale) const {
  const Impl& m = *m_impl;
  if (solved.positions.size() != m.mesh.points.size())
    throw std::invalid_argument("Resizing_solver::rescaled: not a solve of this mesh");
  const auto t0 = std::chrono::steady_clock::now();
  Solve_result result;
  result.box_scale = scale;
  result.positions = solved.positions;
  for (int c = 0; c < 3; ++c) {
    const double change = scale[c] - solved.box_scale[c];
    m.set_coordinate(c, m.free_values(c, solved.positions) + change * m.by_box_scale[c],
                     m.mesh.box.scaled(scale), result.positions);
  }
  result.solve_seconds = seconds_since(t0);
  m.measure_folds(result);
  return result;
}

Resizing_solver::Box_scale_response Resizing_solver::box_scale_response() const {
  const Impl& m = *m_impl;
  // a box face moves by its offset from the centre per unit of scale
  Axis_box offsets;
  for (int c = 0; c < 3; ++c) {
    offsets.min[c] = m.mesh.box.min[c] - m.mesh.box.center(c);
    offsets.max[c] = m.mesh.box.max[c] - m.mesh.box.center(c);
  }
  Box_scale_response response;
  response.per_axis.assign(m.mesh.points.size(), Vec3{0, 0, 0});
  for (int c = 0; c < 3; ++c) m.set_coordinate(c, m.by_box_scale[c], offsets, response.per_axis);
  if (m.options.energy == Energy::similarity && m.symmetries_are_diagonal()) {
    response.per_smallest_scale.assign(m.mesh.points.size(), Vec3{0, 0, 0});
    for (int c = 0; c < 3; ++c)  // the box faces stay: theirs is the box's scale
      m.set_coordinate(c, m.first_step[c].by_uniform_scale, Axis_box{},
                       response.per_smallest_scale);
  }
  return response;
}

std::vector<double> deformation_determinants(const Protective_mesh& mesh,
                                             const std::vector<Vec3>& positions) {
  std::vector<double> dets(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    dets[t] = signed_volume(positions, mesh.tets[t]) / signed_volume(mesh.points, mesh.tets[t]);
  return dets;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
