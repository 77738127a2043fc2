// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How a result is judged (DESIGN.md): measures on the output against the
// input, same vertex order, always next to naive scaling.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_QUALITY_H
#define CGAL_CONTENT_AWARE_RESIZING_3_QUALITY_H

#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>
#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// the naive non-uniform scaling diag(scale) about the centre of `points`' bounding box
std::vector<Vec3> naive_scaling(const std::vector<Vec3>& points, const Vec3& scale);

/// \ingroup PkgContentAwareResizing3Ref
/// per triangle, s1/s2 - 1 of the linear map from the triangle's plane before
/// to its plane after (0 for a similarity, infinite for a map that collapses
/// the triangle onto a segment or a point); 0 for triangles of zero area
std::vector<double> face_anisotropy(const std::vector<Vec3>& before,
                                    const std::vector<Vec3>& after,
                                    const std::vector<std::array<std::size_t, 3>>& triangles);

/// \ingroup PkgContentAwareResizing3Ref
/// The anisotropy (`face_anisotropy()`) of a selection of triangles, as
/// `summarize_anisotropy()` gives it; all 0 for an empty selection.
struct Anisotropy_summary {
  double mean = 0;            ///< weighted by the triangles' areas before (0 if they have none)
  double max = 0;             ///< the largest anisotropy of the selected triangles
  std::size_t triangles = 0;  ///< the number of selected triangles
};

/// \ingroup PkgContentAwareResizing3Ref
/// area-weighted mean and max of `anisotropy` over the triangles with `selected[t]`
Anisotropy_summary summarize_anisotropy(const std::vector<Vec3>& before,
                                        const std::vector<std::array<std::size_t, 3>>& triangles,
                                        const std::vector<double>& anisotropy,
                                        const std::vector<bool>& selected);

/// \ingroup PkgContentAwareResizing3Ref
/// triangles whose normal after is opposite to their normal under `reference`
/// (the naive scaling), i.e. turned inside out
std::size_t flipped_faces(const std::vector<Vec3>& reference, const std::vector<Vec3>& after,
                          const std::vector<std::array<std::size_t, 3>>& triangles);

/// \ingroup PkgContentAwareResizing3Ref
/// `flipped_faces()` of many deformations against one reference, whose face
/// normals it computes once, or against that reference scaled along the
/// axes (a resizer checks every solve of every target against the naive
/// scaling of the model). It keeps a pointer to `triangles`, which must
/// outlive it unchanged; `reference` is not kept.
class Flipped_face_counter {
 public:
  /// computes the normals of `triangles` in `reference`
  Flipped_face_counter(const std::vector<Vec3>& reference,
                       const std::vector<std::array<std::size_t, 3>>& triangles);
  /// not from a temporary: the counter would keep a dangling pointer
  Flipped_face_counter(const std::vector<Vec3>& reference,
                       const std::vector<std::array<std::size_t, 3>>&& triangles) = delete;
  /// `flipped_faces(reference, after, triangles)`
  std::size_t count(const std::vector<Vec3>& after) const;
  /// `flipped_faces(naive_scaling(reference, scale), after, triangles)`,
  /// but for rounding: a face scaled by diag(s) has its normal times the
  /// cofactor diag(s1 s2, s0 s2, s0 s1), so no normal is computed again
  std::size_t count(const std::vector<Vec3>& after, const Vec3& scale) const;

 private:
  const std::vector<std::array<std::size_t, 3>>* m_triangles;
  std::vector<Vec3> m_reference_normals;  // by triangle
};

/// \ingroup PkgContentAwareResizing3Ref
/// per axis, |extent after - extent of target| / extent of target
Vec3 extent_error(const std::vector<Vec3>& after, const Axis_box& target);

/// \ingroup PkgContentAwareResizing3Ref
/// RMS residual of the best similarity (Umeyama) from the `vertices` before
/// to after, over the diagonal of their box before times the fitted scale
double part_shape_error(const std::vector<Vec3>& before, const std::vector<Vec3>& after,
                        const std::vector<std::size_t>& vertices);

/// \ingroup PkgContentAwareResizing3Ref
/// RMS distance between the parts `a` and `b` of `points` (vertex k of a
/// corresponding to vertex k of b) after the best rigid motion of a onto b,
/// over the diagonal of a's box: 0 for congruent copies
double congruence_residual(const std::vector<Vec3>& points, const std::vector<std::size_t>& a,
                           const std::vector<std::size_t>& b);

/// \ingroup PkgContentAwareResizing3Ref
/// How far a resized region is from its `Region_target`.
struct Region_target_error {
  double centroid = 0;   ///< from its destination, over the diagonal of the model's box before
  double angle_deg = 0;  ///< between its fitted rotation (Umeyama) and the requested one
  double scale = 0;      ///< |fitted scale / requested scale - 1|
  double shape = 0;      ///< `part_shape_error()` of the region
};

/// \ingroup PkgContentAwareResizing3Ref
/// the error of the model `after` against `target`, set on the model
/// `before` resized by `scale` (`region_motion()`)
Region_target_error region_target_error(const std::vector<Vec3>& before,
                                        const std::vector<Vec3>& after,
                                        const Region_target& target, const Vec3& scale);

/// \ingroup PkgContentAwareResizing3Ref
/// the reflection (or rigid) residual of DESIGN.md: RMS of `|T(a_v) - a_s|`
/// over the `pairs` (`symmetric_surface_pairs()`) of the model `after`
/// (vertex `v`, surface point `s` moved with its triangle), for the T of
/// `relation`'s type fitted to them, over the diagonal of `after`'s box.
/// DESIGN.md pairs each vertex with the vertex nearest its image; a surface
/// point instead leaves no floor of the vertex spacing on meshes whose two
/// sides are tessellated differently.
double symmetry_residual(const std::vector<Vec3>& after,
                         const std::vector<std::array<std::size_t, 3>>& triangles,
                         const Symmetry_relation& relation, const std::vector<Surface_pair>& pairs);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
