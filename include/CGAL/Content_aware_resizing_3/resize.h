// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's entry points for CGAL meshes: the free function `resize()`
// and the class `Resizer`, which keeps the protective mesh, embedding and
// factorisation for repeated targets.

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_RESIZE_H
#define CGAL_CONTENT_AWARE_RESIZING_3_RESIZE_H

#include <CGAL/Content_aware_resizing_3/internal/named_parameters.h>
#include <CGAL/Content_aware_resizing_3/internal/space_beside_detection.h>
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <CGAL/property_map.h>

#include <memory>
#include <optional>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {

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
/// - `importance_map`: the user's vertex importance in [0,1] (marked regions)
/// - `importance_options`: an `Importance_options`; default: the user's
///   importance alone if `importance_map` is given, otherwise the automatic
///   importance (saliency and vulnerability, `compute_model_importance()`)
/// - `resizing_options`: a `Resizing_options` (default: its defaults)
/// - `symmetries`: a `std::vector<Symmetry_relation>`, the symmetries to keep
///   (default: `resizing_options`' if it has any, else those
///   `detect_symmetries()` finds, weighted by `weight_by_importance()`; an
///   empty vector here keeps none)
///
/// Vulnerability depends on the stretch: the constructor without
/// `analysis_scale` measures it for a stretch along any axis, so that one
/// resizer serves every target; `resize(mesh, scale, np)` analyses for its
/// own `scale`.
///
/// The vertices are taken in the order of `vertices(mesh)`; the mesh must not
/// gain or lose vertices between construction and `resize()`.
template <typename TriangleMesh>
class Resizer {
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

 public:
  /// builds a resizer of `mesh` with every named parameter at its default.
  /// Throws what `compute_model_importance()`, `detect_symmetries()` and the
  /// `Model_resizer` constructor throw for the mesh's points and triangles
  /// (`Input_error`, `Resizing_failure`).
  explicit Resizer(const TriangleMesh& mesh)
      : Resizer(mesh, std::nullopt, CGAL::parameters::default_values()) {}

  /// builds a resizer of `mesh` with the named parameters `np` (listed
  /// above); throws as the constructor without them does, also for options
  /// out of range
  template <typename T, typename Tag, typename Base>
  Resizer(const TriangleMesh& mesh, const Named_function_parameters<T, Tag, Base>& np)
      : Resizer(mesh, std::nullopt, np) {}

  /// the same, with the automatic importance computed for `analysis_scale`
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Resizer(const TriangleMesh& mesh, const std::optional<Vec3>& analysis_scale,
          const NamedParameters& np = CGAL::parameters::default_values()) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    constexpr bool user_given =
        !CGAL::parameters::is_default_parameter<NamedParameters,
                                                internal_np::importance_map_t>::value;
    const auto user_map = choose_parameter(get_parameter(np, internal_np::importance_map),
                                           Constant_property_map<vertex_descriptor, double>(0));
    Importance_options default_importance;
    if (user_given) default_importance.source = Importance_source::user;
    const Importance_options importance_options =
        choose_parameter(get_parameter(np, internal_np::importance_options), default_importance);
    Resizing_options options =
        choose_parameter(get_parameter(np, internal_np::resizing_options), Resizing_options());

    const auto arrays = internal::mesh_arrays(mesh, internal::vertex_point_map_of(mesh, np));
    std::vector<double> user;
    if (user_given)
      for (vertex_descriptor v : arrays.vertices) user.push_back(double(get(user_map, v)));
    bool detect = false;
    if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                          internal_np::symmetries_t>::value)
      options.symmetries = get_parameter(np, internal_np::symmetries);
    else
      detect = options.symmetries.empty();
    auto analyse = [&] {
      m_importance = compute_model_importance(arrays.points, arrays.triangles, analysis_scale,
                                              user, importance_options);
    };
    internal::Space_beside_detection beside;
    if (detect) {
      std::vector<Symmetry_relation> found;
      beside.run(
          arrays.points, arrays.triangles, m_importance.importance, options,
          internal::Space_beside_detection::worth_building(arrays.points, arrays.triangles, options),
          /*factorise_too=*/true, analyse,
          [&] { found = detect_symmetries(arrays.points, arrays.triangles); });
      weight_by_importance(found, m_importance.importance);
      options.symmetries = std::move(found);
    } else {
      analyse();
    }
    m_resizer = std::make_unique<Model_resizer>(
        beside.resizer(arrays.points, arrays.triangles, m_importance.importance, options));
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

  /// the `Model_resizer` doing the work, for its settings and diagnostics
  /// (protective mesh, timings, symmetries kept)
  const Model_resizer& model_resizer() const { return *m_resizer; }
  /// the importance the resizer uses, per vertex in the order of `vertices(mesh)`
  const Model_importance& importance() const { return m_importance; }

 private:
  Model_importance m_importance;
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
  return Resizer<TriangleMesh>(mesh, scale, np).resize(mesh, scale, np);
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
