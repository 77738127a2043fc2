// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Content_aware_resizing_3/internal/triangle_aabb_traits.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

namespace internal = CGAL::Content_aware_resizing_3::internal;
using K = internal::Double_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Fast_tree = CGAL::AABB_tree<internal::Triangle_aabb_traits<Primitive>>;
using Cgal_tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 random_point(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return {u(rng), u(rng), u(rng)};
}

// triangles of every shape (needles and obtuse ones included) and points in
// each of the seven regions of their planes: the closest point is CGAL's
TEST(ClosestOnTriangle, IsCgalsProjection) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20000; ++trial) {
    // every fourth a needle: its third corner within 1e-3 of the first
    const K::Point_3 a = random_point(rng, 1);
    const K::Triangle_3 t(a, random_point(rng, 1),
                          trial % 4 == 0 ? a + (random_point(rng, 1e-3) - CGAL::ORIGIN)
                                         : random_point(rng, 1));
    if (t.is_degenerate()) continue;
    const K::Point_3 p = random_point(rng, 3);
    const K::Point_3 expected = K().construct_projected_point_3_object()(t, p);
    const K::Point_3 got = internal::closest_on_triangle(p, t);
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(p, got)),
                std::sqrt(CGAL::squared_distance(p, expected)), 1e-12)
        << "trial " << trial;
    EXPECT_LT(std::sqrt(CGAL::squared_distance(got, expected)), 1e-6) << "trial " << trial;
  }
}

// a tree with the traits finds the closest point CGAL's finds, and a start
// that no triangle beats is returned as it is (a bounded search)
TEST(TriangleAabbTraits, TheTreeFindsCgalsClosestPoints) {
  std::mt19937 rng(11);
  Triangles triangles;
  for (int i = 0; i < 3000; ++i) {
    const K::Point_3 a = random_point(rng, 1);
    const K::Vector_3 u = random_point(rng, 0.05) - CGAL::ORIGIN,
                      v = random_point(rng, 0.05) - CGAL::ORIGIN;
    triangles.emplace_back(a, a + u, a + v);
  }
  Fast_tree fast(triangles.begin(), triangles.end());
  Cgal_tree cgal(triangles.begin(), triangles.end());
  fast.accelerate_distance_queries();
  cgal.accelerate_distance_queries();
  for (int q = 0; q < 2000; ++q) {
    const K::Point_3 p = random_point(rng, 1.5);
    const double expected = CGAL::squared_distance(p, cgal.closest_point(p));
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(p, fast.closest_point(p))), std::sqrt(expected),
                1e-12);
    // a start nearer than every triangle: nothing replaces it
    const K::Point_3 near_start(p.x() + 0.5 * std::sqrt(expected), p.y(), p.z());
    const auto kept = fast.closest_point_and_primitive(p, {near_start, triangles.begin()});
    EXPECT_EQ(kept.first, near_start);
    // a start beyond the closest triangle: the closest is found
    const K::Point_3 far_start(p.x() + 2 * std::sqrt(expected) + 1e-9, p.y(), p.z());
    const auto found = fast.closest_point_and_primitive(p, {far_start, triangles.begin()});
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(p, found.first)), std::sqrt(expected), 1e-12);
  }
}

}  // namespace
