// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace CGAL {
namespace Content_aware_resizing_3 {

namespace {

using internal::mat;
using internal::to_mat3;
using internal::to_vec3;
using internal::vec;

void fit_reflection(Symmetry_relation& relation, const std::vector<std::array<Vec3, 2>>& pairs) {
  Eigen::Vector3d mean_mid = Eigen::Vector3d::Zero();
  for (const auto& [p, q] : pairs) mean_mid += 0.5 * (vec(p) + vec(q));
  mean_mid /= double(pairs.size());
  Eigen::Matrix3d energy = Eigen::Matrix3d::Zero();  // U - 4 M
  for (const auto& [p, q] : pairs) {
    const Eigen::Vector3d u = vec(q) - vec(p);
    const Eigen::Vector3d m = 0.5 * (vec(p) + vec(q)) - mean_mid;
    energy += u * u.transpose() - 4 * m * m.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(energy);
  Eigen::Vector3d n = eigen.eigenvectors().col(2);
  // keep the orientation of the previous normal, so fits are continuous
  if (n.dot(vec(relation.normal)) < 0) n = -n;
  relation.normal = to_vec3(n);
  relation.offset = n.dot(mean_mid);
}

void fit_rigid(Symmetry_relation& relation, const std::vector<std::array<Vec3, 2>>& pairs,
               const std::vector<std::array<Mat3, 2>>& frames, double kappa) {
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero(), mean_q = Eigen::Vector3d::Zero();
  for (const auto& [p, q] : pairs) {
    mean_p += vec(p);
    mean_q += vec(q);
  }
  mean_p /= double(pairs.size());
  mean_q /= double(pairs.size());
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();  // maximise tr(R^T cross)
  for (const auto& [p, q] : pairs) cross += (vec(q) - mean_q) * (vec(p) - mean_p).transpose();
  for (const auto& [cp, cq] : frames) cross += kappa * mat(cq) * mat(cp).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) flip(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixU() * flip * svd.matrixV().transpose();
  relation.rotation = to_mat3(R);
  relation.translation = to_vec3(mean_q - R * mean_p);
}

}  // namespace

Vec3 image(const Symmetry_relation& relation, const Vec3& x) {
  if (relation.type == Symmetry_type::reflection) {
    const Eigen::Vector3d n = vec(relation.normal);
    return to_vec3(vec(x) + 2 * (relation.offset - n.dot(vec(x))) * n);
  }
  return to_vec3(mat(relation.rotation) * vec(x) + vec(relation.translation));
}

Vec3 preimage(const Symmetry_relation& relation, const Vec3& x) {
  if (relation.type == Symmetry_type::reflection) return image(relation, x);
  return to_vec3(mat(relation.rotation).transpose() * (vec(x) - vec(relation.translation)));
}

Mat3 axis_rotation(const Vec3& axis, double degrees) {
  if (!(std::hypot(axis[0], axis[1], axis[2]) > 0))
    throw std::invalid_argument("axis_rotation: zero axis");
  return to_mat3(
      Eigen::AngleAxisd(degrees * std::acos(-1.0) / 180, vec(axis).normalized()).toRotationMatrix());
}

void fit_transformation(Symmetry_relation& relation, const std::vector<std::array<Vec3, 2>>& pairs,
                        const std::vector<std::array<Mat3, 2>>& frames, double kappa) {
  if (pairs.empty()) throw std::invalid_argument("fit_transformation: no pairs");
  if (!frames.empty() && frames.size() != pairs.size())
    throw std::invalid_argument("fit_transformation: one frame pair per point pair expected");
  if (relation.type == Symmetry_type::reflection)
    fit_reflection(relation, pairs);
  else
    fit_rigid(relation, pairs, frames, kappa);
}

void weight_by_importance(std::vector<Symmetry_relation>& relations,
                          const std::vector<double>& importance) {
  for (Symmetry_relation& r : relations) {
    if (r.support.empty()) continue;
    double sum = 0;
    for (std::size_t v : r.support) sum += importance.at(v);
    r.weight = sum / double(r.support.size());
  }
}

double symmetry_residual(const Symmetry_relation& relation,
                         const std::vector<std::array<Vec3, 2>>& pairs) {
  if (pairs.empty()) return 0;
  Symmetry_relation fitted = relation;
  fit_transformation(fitted, pairs);
  double sum = 0;
  for (const auto& [p, q] : pairs) sum += (vec(image(fitted, p)) - vec(q)).squaredNorm();
  return std::sqrt(sum / double(pairs.size()));
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
