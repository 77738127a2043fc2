// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mean value coordinates of a point with respect to a closed triangle mesh
// (Ju, Schaefer & Warren 2005). Written here because CGAL 5.5 has no
// Barycentric_coordinates_3. Used for the deformation energy on tetrahedral
// one-rings and to transfer importance from the model to the protective mesh.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_MEAN_VALUE_COORDINATES_3_H
#define CGAL_CONTENT_AWARE_RESIZING_3_MEAN_VALUE_COORDINATES_3_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// \ingroup PkgContentAwareResizing3Ref
/// @brief computes the mean value coordinates of `x` with respect to the
/// closed triangle mesh (`vertices`, `triangles`).
///
/// Follows the robust evaluation of Fig. 4 of Ju, Schaefer & Warren, "Mean
/// value coordinates for closed triangular meshes", SIGGRAPH 2005
/// (\cgalCite{cgal:jsw-mvcctm-05}): per triangle the angles `theta_i` at `x`
/// from the unit vectors `u_i`, `h = sum theta_i / 2`, the special case
/// "`x` on the triangle" (`pi - h < eps`, here together with a small triple
/// product `det[u0,u1,u2]`) returning its 2D barycentric coordinates, the
/// skipping of triangles in whose plane `x` lies outside them (Fig. 4's
/// `|s_i| <= eps`, here a solid angle negligible for the triangle's angular
/// size), and weight 1 for a vertex `x` coincides with. The per-triangle
/// weights `(theta_i - c_(i+1) theta_(i-1) - c_(i-1) theta_(i+1)) /
/// (d_i sin theta_(i+1) s_(i-1))` are evaluated in the equivalent mean-vector
/// form (`m = 1/2 sum theta_i n_i` expressed in the basis `u_i`), because the
/// half-angle formula for `c_i` loses up to 8 digits for triangles seen
/// edge-on or from afar, whereas this form keeps linear precision to
/// rounding error: the mean vectors of the two triangles on an edge cancel.
///
/// On return `weights.size() == vertices.size()`, the weights sum to 1 and
/// `sum_i weights[i] * vertices[i] == x`, both to about `1e-15` times the
/// mesh size. Vertices no triangle refers to get weight 0.
/// - `x` strictly inside: the weights are positive if the mesh is convex;
///   they may be negative in a non-convex mesh.
/// - `x` outside: still well-defined (linear functions are reproduced), with
///   some weights negative. Far away the weights lose digits (about `1e-9`
///   at 10 mesh sizes, `1e-6` at 100) while linear precision holds.
/// - `x` on the surface (within about `1e-12` times the size of the
///   triangle): the barycentric coordinates of `x` in the triangle it lies
///   on, 0 elsewhere; at a vertex (within `1e-14` times the distance to the
///   farthest vertex), that vertex gets weight 1.
/// - `x` within about `1e-8` times a triangle's size of the plane of that
///   triangle, outside it: the triangle is skipped, which moves the result
///   by about that distance (worst error about `5e-8`).
///
/// Orientation: either consistent orientation of the triangles may be used
/// and gives the same weights (Ju et al. weigh by `sign(det[u0,u1,u2])`, so
/// reversing every triangle reverses every unnormalised weight, and
/// normalising cancels it).
///
/// Cost: O(`triangles.size() + vertices.size()`) per call, about 0.12
/// microseconds per triangle; nothing is precomputed, and calls are thread-safe.
///
/// @pre every index in `triangles` is `< vertices.size()`; the triangles form
///      a closed (watertight), consistently oriented surface, possibly
///      non-convex or of several components; `triangles` is not empty.
void mean_value_coordinates_3(const std::vector<Vec3>& vertices,
                              const std::vector<std::array<std::size_t, 3>>& triangles,
                              const Vec3& x, std::vector<double>& weights);

/// \ingroup PkgContentAwareResizing3Ref
/// @brief computes the unnormalised mean value weights of `x` with respect to
/// the closed triangle mesh (`vertices`, `triangles`), writing only the
/// entries of the vertices that `triangles` refers to, and returns their sum.
///
/// The mean value coordinates are `weights[i] / returned sum`. This is the
/// variant for a small closed surface indexed into a large vertex array, for
/// example the link of a vertex of a tetrahedral mesh (the faces opposite it
/// in its incident tetrahedra): its cost is O(`triangles.size()`),
/// independent of `vertices.size()`, and `weights` can be a scratch array
/// of size `vertices.size()` reused from call to call. Entries of vertices
/// not referred to by `triangles` are left untouched.
///
/// The weights are those of the outward orientation (counterclockwise seen
/// from outside) whatever the input's orientation, found from the sign of
/// the enclosed volume: for `x` inside a convex mesh they are positive, and
/// for `x` outside a closed mesh their sum is negative. If `x` is on the
/// surface (see `mean_value_coordinates_3()`), the normalised coordinates are
/// written and 1 is returned.
///
/// @pre `weights.size() >= vertices.size()`; every index in `triangles` is
///      `< vertices.size()`; the triangles form a closed, consistently
///      oriented surface; `triangles` is not empty.
double mean_value_weights_3(const std::vector<Vec3>& vertices,
                            const std::vector<std::array<std::size_t, 3>>& triangles,
                            const Vec3& x, std::vector<double>& weights);

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
