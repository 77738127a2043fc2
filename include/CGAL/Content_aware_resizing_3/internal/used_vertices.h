// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertices a triangle soup uses, checked: the stages ignore the others.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_USED_VERTICES_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_USED_VERTICES_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

/// the sorted ids of the vertices `triangles` use; throws `Bad_index` if a
/// triangle refers to a missing vertex and `Input_error` if a used vertex is
/// not finite, each message starting with `stage`
template <typename Bad_index>
std::vector<std::size_t> used_vertices(const std::vector<Vec3>& points,
                                       const std::vector<std::array<std::size_t, 3>>& triangles,
                                       const std::string& stage) {
  std::vector<bool> is_used(points.size(), false);
  for (const auto& t : triangles)
    for (std::size_t v : t) {
      if (v >= points.size()) throw Bad_index(stage + ": a triangle refers to a missing vertex");
      is_used[v] = true;
    }
  std::vector<std::size_t> used;
  for (std::size_t v = 0; v < points.size(); ++v)
    if (is_used[v]) {
      for (double c : points[v])
        if (!std::isfinite(c)) throw Input_error(stage + ": a vertex is not finite");
      used.push_back(v);
    }
  return used;
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
