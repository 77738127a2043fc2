// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Symmetry relations as data (the paper's section 4.3): a reflection or a
// rigid motion with the point pairs on the model that it relates, and the
// closed-form fits the resizing's local step needs (after Mitra et al. 2007,
// "Symmetrization"): the best plane or motion for a set of pairs.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_SYMMETRY_H
#define CGAL_CONTENT_AWARE_RESIZING_3_SYMMETRY_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// A 3x3 matrix, row-major: `m[i][j]` is row `i`, column `j`.
using Mat3 = std::array<Vec3, 3>;

/// \ingroup PkgContentAwareResizing3Ref
/// The kind of transformation of a `Symmetry_relation`: `reflection`, a
/// reflection in a plane, or `rigid`, a rigid motion (a proper rotation
/// followed by a translation).
enum class Symmetry_type { reflection, rigid };

/// \ingroup PkgContentAwareResizing3Ref
/// A symmetry of (part of) a model, in the model's coordinates.
///
/// A reflection maps `x` to `x + 2 (offset - normal . x) normal` (the plane
/// `normal . x = offset`, `normal` of unit length); a rigid motion maps `x`
/// to `rotation x + translation`. Each pair `{p, q}` holds two points on the
/// model with `q` close to the image of `p`; resizing keeps every pair
/// related by one (fitted) transformation of the same type.
struct Symmetry_relation {
  Symmetry_type type = Symmetry_type::reflection;  ///< which of the two maps applies
  Vec3 normal{{1, 0, 0}};  ///< reflection: the plane's unit normal (default: +x)
  double offset = 0;       ///< reflection: the plane is `normal . x = offset`
  /// rigid motion: the rotation, a proper orthogonal matrix (default: the identity)
  Mat3 rotation{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
  Vec3 translation{{0, 0, 0}};  ///< rigid motion: the translation applied after `rotation`
  /// the related point pairs `{p, q}`, `q` near the image of `p`; without
  /// pairs only a mirrored protective mesh keeps the relation (`Symmetry_use`)
  std::vector<std::array<Vec3, 2>> pairs;
  /// model vertices on either side of the relation (sorted), for reports
  std::vector<std::size_t> support;
  /// relative weight of the relation in the symmetry term (the paper's w_i)
  double weight = 1;
};

/// \ingroup PkgContentAwareResizing3Ref
/// A vertex of a model and a point of its surface (a triangle and
/// barycentric weights) at the vertex's image under a relation: a pair that
/// moves with the model whatever its tessellation.
struct Surface_pair {
  std::size_t vertex;    ///< index of the vertex in the model's points
  std::size_t triangle;  ///< index, in the model's triangles, of the triangle holding the point
  /// barycentric weights of the point with respect to the triangle's three
  /// vertices, in the triangle's order
  std::array<double, 3> weights;
};

/// \ingroup PkgContentAwareResizing3Ref
/// the image of `x` under `relation`'s transformation
Vec3 image(const Symmetry_relation& relation, const Vec3& x);
/// \ingroup PkgContentAwareResizing3Ref
/// the preimage of `x` under `relation`'s transformation (a reflection is
/// its own inverse)
Vec3 preimage(const Symmetry_relation& relation, const Vec3& x);

/// \ingroup PkgContentAwareResizing3Ref
/// the rotation by `degrees` about `axis` (right-handed); throws
/// `std::invalid_argument` if `axis` is zero
Mat3 axis_rotation(const Vec3& axis, double degrees);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief fits `relation`'s transformation (keeping its type) to `pairs`,
/// minimising `sum |T(p) - q|^2` in closed form.
///
/// Reflection: with `u = q - p` and midpoints `m`, the energy is
/// `sum |u|^2 - n^T (U - 4 M) n` for `U = sum u u^T` and `M` the scatter of
/// the midpoints, so `n` is the top eigenvector of `U - 4 M` and `offset`
/// the mean of `n . m`. Rigid: Kabsch; when `frames` is not empty it holds
/// a 3x3 local frame `{C_p, C_q}` per pair (for example the deformation
/// gradients there) and `kappa sum |R C_p - C_q|_F^2` joins the energy, the
/// paper's frame alignment (its Eq. 3). Needs at least one pair (three not
/// on a line for a rigid motion to be determined; fewer leave it partly
/// arbitrary but still optimal). Throws `std::invalid_argument` for no pairs
/// or for `frames` neither empty nor of one entry per pair.
void fit_transformation(Symmetry_relation& relation, const std::vector<std::array<Vec3, 2>>& pairs,
                        const std::vector<std::array<Mat3, 2>>& frames = {}, double kappa = 0);

/// \ingroup PkgContentAwareResizing3Ref
/// sets the weight of every relation to the mean of `importance` (one value
/// per model vertex) over its support, the paper's w_i (its section 4.6):
/// relations between important parts count, those within space that is
/// meant to stretch give way. A relation without support keeps its weight.
/// @pre every support vertex indexes `importance` (throws `std::out_of_range`
///      otherwise)
void weight_by_importance(std::vector<Symmetry_relation>& relations,
                          const std::vector<double>& importance);

/// \ingroup PkgContentAwareResizing3Ref
/// RMS of `|T(p) - q|` over `pairs` after fitting T (of `relation`'s type)
/// to them: the reflection (or rigid) residual of DESIGN.md; 0 without pairs
double symmetry_residual(const Symmetry_relation& relation,
                         const std::vector<std::array<Vec3, 2>>& pairs);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
