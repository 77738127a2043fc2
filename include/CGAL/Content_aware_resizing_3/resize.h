// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's entry points for CGAL meshes: the free function `resize()`
// and the class `Resizer`, which keeps the protective mesh, embedding and
// factorisation for repeated targets.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_RESIZE_H
#define CGAL_CONTENT_AWARE_RESIZING_3_RESIZE_H

#include <CGAL/Content_aware_resizing_3/model_resizer.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <map>
#include <memory>

#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

/// This package's own named-parameter tags. In CGAL 5.5.1 they cannot be
/// dot-chained after CGAL's: start a chain with them,
/// `parameters::importance_map(m).vertex_point_map(vpm)`, or append them with
/// their two-argument forms, `parameters::resizing_options(o, parameters::importance_map(m))`.
namespace internal_np {
enum importance_map_t { importance_map };
enum resizing_options_t { resizing_options };
}  // namespace internal_np

namespace parameters {
/// a readable vertex property map with values in [0,1] (default: 0 everywhere)
template <typename ImportanceMap>
Named_function_parameters<ImportanceMap, internal_np::importance_map_t> importance_map(
    const ImportanceMap& map) {
  return Named_function_parameters<ImportanceMap, internal_np::importance_map_t>(map);
}
/// a `Resizing_options` (default: `Resizing_options()`)
inline Named_function_parameters<Resizing_options, internal_np::resizing_options_t>
resizing_options(const Resizing_options& options) {
  return Named_function_parameters<Resizing_options, internal_np::resizing_options_t>(options);
}
/// the same two, appended to an existing chain `np`
template <typename ImportanceMap, typename T, typename Tag, typename Base>
Named_function_parameters<ImportanceMap, internal_np::importance_map_t,
                          Named_function_parameters<T, Tag, Base>>
importance_map(const ImportanceMap& map, const Named_function_parameters<T, Tag, Base>& np) {
  return {map, np};
}
template <typename T, typename Tag, typename Base>
Named_function_parameters<Resizing_options, internal_np::resizing_options_t,
                          Named_function_parameters<T, Tag, Base>>
resizing_options(const Resizing_options& options, const Named_function_parameters<T, Tag, Base>& np) {
  return {options, np};
}
}  // namespace parameters

/// \ingroup PkgContentAwareResizing3Ref
/// @brief resizes a triangle mesh (or any `FaceListGraph`) repeatedly: the
/// constructor builds the protective mesh, embeds the mesh and factorises;
/// each `resize()` then costs a few back-substitutions.
///
/// @tparam TriangleMesh a model of `FaceListGraph`; polygonal faces are
/// fanned into triangles for the analysis
///
/// Named parameters of the constructor:
/// - `vertex_point_map`: the points (default: `get(CGAL::vertex_point, mesh)`)
/// - `importance_map`: vertex importance in [0,1] (default: 0 everywhere)
/// - `resizing_options`: a `Resizing_options` (default: its defaults)
///
/// The vertices are taken in the order of `vertices(mesh)`; the mesh must not
/// gain or lose vertices between construction and `resize()`.
template <typename TriangleMesh>
class Resizer {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

 public:
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Resizer(const TriangleMesh& mesh,
                   const NamedParameters& np = CGAL::parameters::default_values()) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, mesh));
    const auto importance = choose_parameter(get_parameter(np, internal_np::importance_map),
                                             Constant_property_map<vertex_descriptor, double>(0));
    const Resizing_options options =
        choose_parameter(get_parameter(np, internal_np::resizing_options), Resizing_options());

    std::vector<Vec3> points;
    std::vector<double> weights;
    std::map<vertex_descriptor, std::size_t> index;  // position in vertices(mesh)
    for (vertex_descriptor v : vertices(mesh)) {
      const auto& p = get(vpm, v);
      index.emplace(v, points.size());
      points.push_back({double(p.x()), double(p.y()), double(p.z())});
      weights.push_back(double(get(importance, v)));
    }
    std::vector<std::array<std::size_t, 3>> triangles;
    std::vector<std::size_t> polygon;
    for (auto f : faces(mesh)) {
      polygon.clear();
      for (vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh))
        polygon.push_back(index.at(v));
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
        triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
    }
    m_resizer = std::make_unique<Model_resizer>(points, triangles, weights, options);
  }

  /// moves the vertices of `mesh` (the one given to the constructor, or a
  /// copy) to their resized positions; returns the diagnostics.
  /// Named parameter: `vertex_point_map` (default `get(CGAL::vertex_point, mesh)`).
  /// Throws `Resizing_failure` if no fold-free result could be made.
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Resizing_result resize(TriangleMesh& mesh, const Vec3& scale,
                         const NamedParameters& np = CGAL::parameters::default_values()) const {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_property_map(CGAL::vertex_point, mesh));
    using Point = typename boost::property_traits<decltype(vpm)>::value_type;
    Resizing_result result = m_resizer->resize(scale);
    std::size_t i = 0;
    for (vertex_descriptor v : vertices(mesh)) {
      const Vec3& q = result.points[i++];
      put(vpm, v, Point(q[0], q[1], q[2]));
    }
    return result;
  }

  const Model_resizer& model_resizer() const { return *m_resizer; }

 private:
  std::unique_ptr<Model_resizer> m_resizer;
};

/// \ingroup PkgContentAwareResizing3Ref
/// @brief resizes `mesh` in place by `scale` along x, y, z, content-aware:
/// builds a `Resizer` and calls it once. Named parameters as for
/// `Resizer`'s constructor. \cgalCite{content-aware-resizing-symmetry}
template <typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Resizing_result resize(TriangleMesh& mesh, const Vec3& scale,
                       const NamedParameters& np = CGAL::parameters::default_values()) {
  return Resizer<TriangleMesh>(mesh, np).resize(mesh, scale, np);
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
