// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// This package's own named-parameter tags, and the conversion of a CGAL
// mesh to the plain arrays the stages work on.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_NAMED_PARAMETERS_H

#include <CGAL/Content_aware_resizing_3/types.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <map>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// In CGAL 5.5.1 a package's own tags cannot be dot-chained after CGAL's:
/// start a chain with them, `parameters::importance_map(m).vertex_point_map(vpm)`,
/// or append them with their two-argument forms,
/// `parameters::resizing_options(o, parameters::importance_map(m))`.
namespace internal_np {
enum importance_map_t { importance_map };
enum resizing_options_t { resizing_options };
enum importance_options_t { importance_options };
enum symmetries_t { symmetries };
}  // namespace internal_np

namespace parameters {

#define CAR3_NAMED_PARAMETER(NAME)                                                             \
  template <typename T>                                                                        \
  Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value) {                   \
    return Named_function_parameters<T, internal_np::NAME##_t>(value);                         \
  }                                                                                            \
  template <typename T, typename U, typename Tag, typename Base>                               \
  Named_function_parameters<T, internal_np::NAME##_t, Named_function_parameters<U, Tag, Base>> \
  NAME(const T& value, const Named_function_parameters<U, Tag, Base>& np) {                    \
    return {value, np};                                                                        \
  }

/// a readable vertex property map with values in [0,1]: the user's importance
CAR3_NAMED_PARAMETER(importance_map)
/// a `Resizing_options`
CAR3_NAMED_PARAMETER(resizing_options)
/// an `Importance_options`
CAR3_NAMED_PARAMETER(importance_options)
/// a `std::vector<Symmetry_relation>`: the symmetries to keep
CAR3_NAMED_PARAMETER(symmetries)

#undef CAR3_NAMED_PARAMETER

}  // namespace parameters

namespace internal {

/// a face graph as a triangle soup, vertices in the order of `vertices(mesh)`
template <typename TriangleMesh>
struct Mesh_arrays {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  std::vector<vertex_descriptor> vertices;
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;  ///< polygons fanned
};

template <typename TriangleMesh, typename VertexPointMap>
Mesh_arrays<TriangleMesh> mesh_arrays(const TriangleMesh& mesh, VertexPointMap vpm) {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  Mesh_arrays<TriangleMesh> a;
  std::map<vertex_descriptor, std::size_t> index;
  for (vertex_descriptor v : vertices(mesh)) {
    const auto& p = get(vpm, v);
    index.emplace(v, a.points.size());
    a.vertices.push_back(v);
    a.points.push_back({double(p.x()), double(p.y()), double(p.z())});
  }
  std::vector<std::size_t> polygon;
  for (auto f : faces(mesh)) {
    polygon.clear();
    for (vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh))
      polygon.push_back(index.at(v));
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      a.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }
  return a;
}

template <typename TriangleMesh, typename NamedParameters>
auto vertex_point_map_of(const TriangleMesh& mesh, const NamedParameters& np) {
  return CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
      get_const_property_map(CGAL::vertex_point, mesh));
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
