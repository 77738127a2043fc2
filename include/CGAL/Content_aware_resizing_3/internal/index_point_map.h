// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A readable property map from an index to a point of a vector: what CGAL's
// kd-tree adapters need to search indices by their points.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_INDEX_POINT_MAP_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_INDEX_POINT_MAP_H

#include <boost/property_map/property_map.hpp>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

template <typename Point>
struct Index_point_map {
  using key_type = std::size_t;
  using value_type = Point;
  using reference = const Point&;
  using category = boost::readable_property_map_tag;
  const std::vector<Point>* points;
  friend reference get(const Index_point_map& map, std::size_t i) { return (*map.points)[i]; }
};

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
