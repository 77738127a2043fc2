// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nearest-point distances to a fixed point set, for the protective mesh's
// sizing field.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_NEAREST_POINT_TREE_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_NEAREST_POINT_TREE_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

// A kd-tree for exact nearest-point distances: the points are reordered so
// that every node owns one contiguous range, split at its median along the
// widest extent of its bounding box, down to leaves of at most 8 points; a
// query descends to the nearer child first and visits the farther one only if
// its box is nearer than the best point so far, or than the caller's bound.
// Mesh_3 asks the sizing field about 180000 times on a 50k-tet mesh of
// bunny00 Loop 1 (150k samples), two nearest points each: with CGAL's
// Orthogonal_k_neighbor_search that took 0.96 s of Mesh_3's 1.81 s; with this
// tree and the sizing's bound the whole stage went 1.89 -> 1.13 s, the mesh
// unchanged (bench/RESULTS.md).
class Nearest_point_tree {
 public:
  /// the finite points of `points` (a coordinate that is not a number has no
  /// place in the order the tree splits by)
  /// @pre fewer than 2^32 points
  explicit Nearest_point_tree(const std::vector<Vec3>& points) {
    std::vector<std::uint32_t> order;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::isfinite(points[i][0]) && std::isfinite(points[i][1]) && std::isfinite(points[i][2]))
        order.push_back(std::uint32_t(i));
    if (order.empty()) return;
    m_nodes.reserve(4 * order.size() / leaf_size + 1);
    m_nodes.resize(1);
    build(points, order, 0, 0, order.size());
    for (std::uint32_t i : order) m_points.push_back(points[i]);
  }

  bool empty() const { return m_points.empty(); }

  /// the squared distance from `q` to the nearest point, or `bound` if
  /// that is smaller: points farther away are not looked for
  /// @pre `!empty()`
  double squared_distance(const Vec3& q,
                          double bound = std::numeric_limits<double>::infinity()) const {
    double best = bound;
    search(0, q, box_distance(m_nodes[0], q), best);
    return best;
  }

 private:
  static constexpr std::size_t leaf_size = 8;
  struct Node {
    std::uint32_t begin, end;  // the node's points
    std::uint32_t child = 0;   // the first of two consecutive children, 0 for a leaf
    Vec3 min, max;             // the points' bounding box
  };

  // fills node `slot` with the points order[begin, end) and builds its
  // subtree; a node's two children are consecutive
  void build(const std::vector<Vec3>& points, std::vector<std::uint32_t>& order, std::size_t slot,
             std::size_t begin, std::size_t end) {
    Node node{std::uint32_t(begin), std::uint32_t(end)};
    node.min = node.max = points[order[begin]];
    for (std::size_t i = begin; i < end; ++i)
      for (int a = 0; a < 3; ++a) {
        node.min[a] = std::min(node.min[a], points[order[i]][a]);
        node.max[a] = std::max(node.max[a], points[order[i]][a]);
      }
    const std::size_t middle = begin + (end - begin) / 2;
    if (end - begin > leaf_size) {
      int axis = 0;
      for (int a = 1; a < 3; ++a)
        if (node.max[a] - node.min[a] > node.max[axis] - node.min[axis]) axis = a;
      std::nth_element(
          order.begin() + std::ptrdiff_t(begin), order.begin() + std::ptrdiff_t(middle),
          order.begin() + std::ptrdiff_t(end),
          [&](std::uint32_t i, std::uint32_t j) { return points[i][axis] < points[j][axis]; });
      node.child = std::uint32_t(m_nodes.size());
      m_nodes.resize(m_nodes.size() + 2);
    }
    m_nodes[slot] = node;
    if (node.child == 0) return;
    build(points, order, node.child, begin, middle);
    build(points, order, node.child + 1, middle, end);
  }

  static double box_distance(const Node& node, const Vec3& q) {
    double d = 0;
    for (int a = 0; a < 3; ++a) {
      const double gap = std::max({node.min[a] - q[a], 0.0, q[a] - node.max[a]});
      d += gap * gap;
    }
    return d;
  }

  void search(std::uint32_t id, const Vec3& q, double node_distance, double& best) const {
    if (node_distance >= best) return;
    const Node& node = m_nodes[id];
    if (node.child == 0) {
      for (std::uint32_t i = node.begin; i < node.end; ++i) {
        const Vec3& p = m_points[i];
        const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
      return;
    }
    const double left = box_distance(m_nodes[node.child], q),
                 right = box_distance(m_nodes[node.child + 1], q);
    if (left <= right) {
      search(node.child, q, left, best);
      search(node.child + 1, q, right, best);
    } else {
      search(node.child + 1, q, right, best);
      search(node.child, q, left, best);
    }
  }

  std::vector<Node> m_nodes;
  std::vector<Vec3> m_points;  // in node order
};

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
