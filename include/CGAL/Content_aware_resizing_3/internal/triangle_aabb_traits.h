// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closest-point queries on an AABB tree of triangles, cheaper than CGAL's.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_TRIANGLE_AABB_TRAITS_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_TRIANGLE_AABB_TRAITS_H

#include <CGAL/AABB_traits.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Simple_cartesian.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

using Double_kernel = CGAL::Simple_cartesian<double>;

/// the point of triangle `t` closest to `p`, by the region of the
/// triangle's plane `p` projects into (Ericson, "Real-Time Collision
/// Detection", 5.1.5)
/// @pre `t` is not degenerate
inline Double_kernel::Point_3 closest_on_triangle(const Double_kernel::Point_3& p,
                                                  const Double_kernel::Triangle_3& t) {
  const Double_kernel::Point_3 &a = t[0], &b = t[1], &c = t[2];
  const Double_kernel::Vector_3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab * ap, d2 = ac * ap;
  if (d1 <= 0 && d2 <= 0) return a;
  const Double_kernel::Vector_3 bp = p - b;
  const double d3 = ab * bp, d4 = ac * bp;
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Double_kernel::Vector_3 cp = p - c;
  const double d5 = ab * cp, d6 = ac * cp;
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 >= d3 && d5 >= d6)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double scale = 1 / (va + vb + vc);
  return a + (vb * scale) * ab + (vc * scale) * ac;
}

/// CGAL's AABB traits for triangles in doubles, with a closest point that
/// costs a few dot products and a box test by the squared distance alone.
/// Construct_projected_point_3 and the sphere-box test took 73% of the
/// symmetry detection's time on bunny00 Loop 1 (perf; bench/RESULTS.md,
/// "Closest points in the detection").
/// For closest-point queries only; `Primitive` holds its triangle
/// (`datum()` without shared data).
template <class Primitive>
struct Triangle_aabb_traits : CGAL::AABB_traits<Double_kernel, Primitive> {
  static_assert(std::is_same_v<std::decay_t<decltype(std::declval<const Primitive&>().datum())>,
                               Double_kernel::Triangle_3>,
                "a primitive whose datum() is a triangle in doubles");
  struct Closest_point {
    Double_kernel::Point_3 operator()(const Double_kernel::Point_3& p, const Primitive& primitive,
                                      const Double_kernel::Point_3& bound) const {
      const Double_kernel::Point_3 closest = closest_on_triangle(p, primitive.datum());
      return CGAL::squared_distance(p, closest) <= CGAL::squared_distance(p, bound) ? closest
                                                                                     : bound;
    }
  };
  /// `SMALLER` if the box comes within the distance from `p` to `bound`
  struct Compare_distance {
    CGAL::Comparison_result operator()(const Double_kernel::Point_3& p, const CGAL::Bbox_3& box,
                                       const Double_kernel::Point_3& bound) const {
      double distance2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double below = box.min(a) - p[a], above = p[a] - box.max(a);
        const double gap = below > 0 ? below : above > 0 ? above : 0;
        distance2 += gap * gap;
      }
      return distance2 <= CGAL::squared_distance(p, bound) ? CGAL::SMALLER : CGAL::LARGER;
    }
  };
  Closest_point closest_point_object() const { return {}; }
  Compare_distance compare_distance_object() const { return {}; }
};

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
