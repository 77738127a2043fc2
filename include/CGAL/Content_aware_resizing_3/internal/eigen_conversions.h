// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The plain arrays of the stages as Eigen vectors and matrices, and a
// symmetry relation as the affine map x -> linear_part x + affine_part.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_EIGEN_CONVERSIONS_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_EIGEN_CONVERSIONS_H

#include <CGAL/Content_aware_resizing_3/symmetry.h>

#include <Eigen/Dense>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

inline Eigen::Vector3d vec(const Vec3& p) { return {p[0], p[1], p[2]}; }
inline Vec3 to_vec3(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

inline Eigen::Matrix3d mat(const Mat3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

inline Mat3 to_mat3(const Eigen::Matrix3d& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m(i, j);
  return r;
}

inline Eigen::Matrix3d linear_part(const Symmetry_relation& r) {
  if (r.type == Symmetry_type::rigid) return mat(r.rotation);
  const Eigen::Vector3d n = vec(r.normal);
  return Eigen::Matrix3d::Identity() - 2 * n * n.transpose();
}

inline Eigen::Vector3d affine_part(const Symmetry_relation& r) {
  if (r.type == Symmetry_type::rigid) return vec(r.translation);
  return 2 * r.offset * vec(r.normal);
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
