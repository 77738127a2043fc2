// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/quality.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {
using internal::vec;
using internal::mat;

// twice the area times the unit normal of `f` in `p`
Eigen::Vector3d face_normal(const std::vector<Vec3>& p, const std::array<std::size_t, 3>& f) {
  return (vec(p[f[1]]) - vec(p[f[0]])).cross(vec(p[f[2]]) - vec(p[f[0]]));
}
}  // namespace

std::vector<Vec3> naive_scaling(const std::vector<Vec3>& points, const Vec3& scale) {
  const Axis_box box = bounding_box(points);
  std::vector<Vec3> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < 3; ++a) out[i][a] = box.center(a) + scale[a] * (points[i][a] - box.center(a));
  return out;
}

std::vector<double> face_anisotropy(const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after,
                                    const std::vector<std::array<std::size_t, 3>>& triangles) {
  std::vector<double> out(triangles.size(), 0.0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    const Eigen::Vector3d e1 = vec(before[f[1]]) - vec(before[f[0]]);
    const Eigen::Vector3d e2 = vec(before[f[2]]) - vec(before[f[0]]);
    const Eigen::Vector3d n = e1.cross(e2);
    if (n.norm() <= 1e-14 * e1.squaredNorm() || e1.norm() == 0) continue;
    // the triangle in its own orthonormal 2D frame
    const Eigen::Vector3d u = e1.normalized(), v = n.normalized().cross(u);
    Eigen::Matrix2d E;
    E << e1.dot(u), e2.dot(u), e1.dot(v), e2.dot(v);
    Eigen::Matrix<double, 3, 2> F;
    F.col(0) = vec(after[f[1]]) - vec(after[f[0]]);
    F.col(1) = vec(after[f[2]]) - vec(after[f[0]]);
    const Eigen::Matrix<double, 3, 2> M = F * E.inverse();
    const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>>(M).singularValues();
    out[t] = s(1) > 0 ? s(0) / s(1) - 1 : std::numeric_limits<double>::infinity();
  }
  return out;
}

Anisotropy_summary summarize_anisotropy(const std::vector<Vec3>& before,
                                        const std::vector<std::array<std::size_t, 3>>& triangles,
                                        const std::vector<double>& anisotropy,
                                        const std::vector<bool>& selected) {
  Anisotropy_summary s;
  double area_sum = 0, weighted = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!selected[t]) continue;
    const auto& f = triangles[t];
    const double area =
        0.5 * (vec(before[f[1]]) - vec(before[f[0]])).cross(vec(before[f[2]]) - vec(before[f[0]])).norm();
    area_sum += area;
    weighted += area * anisotropy[t];
    s.max = std::max(s.max, anisotropy[t]);
    ++s.triangles;
  }
  s.mean = area_sum > 0 ? weighted / area_sum : 0;
  return s;
}

std::size_t flipped_faces(const std::vector<Vec3>& reference, const std::vector<Vec3>& after,
                          const std::vector<std::array<std::size_t, 3>>& triangles) {
  return Flipped_face_counter(reference, triangles).count(after);
}

// Sequential: in a re-solve the count took longer on both cores (bunny00
// Loop 1: 57 -> 64 ms a re-solve; armadillo Loop 1: 20.7 -> 21.7 ms;
// bench/RESULTS.md); a resizer makes the normals once per system
Flipped_face_counter::Flipped_face_counter(
    const std::vector<Vec3>& reference, const std::vector<std::array<std::size_t, 3>>& triangles)
    : m_triangles(&triangles), m_reference_normals(triangles.size()) {
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Eigen::Vector3d n = face_normal(reference, triangles[t]);
    m_reference_normals[t] = {n(0), n(1), n(2)};
  }
}

std::size_t Flipped_face_counter::count(const std::vector<Vec3>& after) const {
  return count(after, {1, 1, 1});  // a cofactor of ones changes no bit
}

std::size_t Flipped_face_counter::count(const std::vector<Vec3>& after, const Vec3& scale) const {
  const Eigen::Vector3d cofactor(scale[1] * scale[2], scale[0] * scale[2], scale[0] * scale[1]);
  // the reference's normals read in order, the points of `after` gathered:
  // half the scattered reads of comparing two deformations' normals
  std::size_t flipped = 0;
  for (std::size_t t = 0; t < m_reference_normals.size(); ++t) {
    const Eigen::Vector3d scaled = vec(m_reference_normals[t]).cwiseProduct(cofactor);
    if (scaled.dot(face_normal(after, (*m_triangles)[t])) < 0) ++flipped;
  }
  return flipped;
}

Vec3 extent_error(const std::vector<Vec3>& after, const Axis_box& target) {
  const Axis_box box = bounding_box(after);
  Vec3 e;
  for (int a = 0; a < 3; ++a)
    e[a] = target.extent(a) > 0 ? std::abs(box.extent(a) - target.extent(a)) / target.extent(a)
                                : std::abs(box.extent(a));
  return e;
}

namespace {
// the `ids` of `points` as the columns of a matrix
Eigen::Matrix3Xd columns(const std::vector<Vec3>& points, const std::vector<std::size_t>& ids) {
  Eigen::Matrix3Xd m(3, Eigen::Index(ids.size()));
  for (std::size_t k = 0; k < ids.size(); ++k) m.col(Eigen::Index(k)) = vec(points[ids[k]]);
  return m;
}

// RMS of |T from - to| for the 4x4 affine T
double rms_residual(const Eigen::Matrix4d& T, const Eigen::Matrix3Xd& from,
                    const Eigen::Matrix3Xd& to) {
  const Eigen::Matrix3Xd moved = (T.topLeftCorner<3, 3>() * from).colwise() + T.topRightCorner<3, 1>();
  return std::sqrt((moved - to).colwise().squaredNorm().mean());
}

double diagonal_of(const std::vector<Vec3>& points, const std::vector<std::size_t>& ids) {
  std::vector<Vec3> part;
  for (std::size_t v : ids) part.push_back(points[v]);
  return bounding_box(part).diagonal();
}
}  // namespace

double part_shape_error(const std::vector<Vec3>& before, const std::vector<Vec3>& after,
                        const std::vector<std::size_t>& vertices) {
  if (vertices.size() < 3) return 0;
  const Eigen::Matrix3Xd src = columns(before, vertices), dst = columns(after, vertices);
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, true);
  const double scale = std::cbrt(T.topLeftCorner<3, 3>().determinant());
  return rms_residual(T, src, dst) / (diagonal_of(before, vertices) * scale);
}

double congruence_residual(const std::vector<Vec3>& points, const std::vector<std::size_t>& a,
                           const std::vector<std::size_t>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("congruence_residual: parts of one size expected");
  const Eigen::Matrix3Xd pa = columns(points, a), pb = columns(points, b);
  return rms_residual(Eigen::umeyama(pa, pb, false), pa, pb) / diagonal_of(points, a);
}

Region_target_error region_target_error(const std::vector<Vec3>& before,
                                        const std::vector<Vec3>& after,
                                        const Region_target& target, const Vec3& scale) {
  const Region_motion wanted = region_motion(target, before, bounding_box(before), scale);
  const Eigen::Matrix3Xd src = columns(before, target.points), dst = columns(after, target.points);
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, true);
  const double fitted_scale = std::cbrt(T.topLeftCorner<3, 3>().determinant());
  const Eigen::Matrix3d turn = T.topLeftCorner<3, 3>() / fitted_scale;
  Region_target_error e;
  e.centroid = (dst.rowwise().mean() - vec(wanted.destination)).norm() /
               bounding_box(before).diagonal();
  e.angle_deg = Eigen::AngleAxisd(turn * mat(target.rotation).transpose()).angle() * 180 /
                std::acos(-1.0);
  e.scale = std::abs(fitted_scale / target.scale - 1);
  e.shape = part_shape_error(before, after, target.points);
  return e;
}

double symmetry_residual(const std::vector<Vec3>& after,
                         const std::vector<std::array<std::size_t, 3>>& triangles,
                         const Symmetry_relation& relation, const std::vector<Surface_pair>& pairs) {
  std::vector<std::array<Vec3, 2>> positions;
  for (const Surface_pair& pair : pairs) {
    Vec3 s{0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) s[a] += pair.weights[k] * after[triangles[pair.triangle][k]][a];
    positions.push_back({after[pair.vertex], s});
  }
  return symmetry_residual(relation, positions) / bounding_box(after).diagonal();
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
