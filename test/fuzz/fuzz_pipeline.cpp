// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: the whole pipeline, as car_resize runs it, on a small
// scene the input describes: one to three generated parts (spheres, boxes,
// cylinders), a few vertex moves, the importance (the parts marked, or from
// the geometry), detected symmetries, a region target, a protective mesh of
// 300 to 1000 tets, a scale per axis (sane or anything), solver options and
// a second step. It must end in a result of finite points or an
// `Input_error` / `Resizing_failure`.
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <fuzzer/FuzzedDataProvider.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

using Triangles = std::vector<std::array<std::size_t, 3>>;

CAR::Vec3 consume_vec3(FuzzedDataProvider& in, double low, double high) {
  CAR::Vec3 v;
  for (double& c : v) c = in.ConsumeFloatingPointInRange(low, high);
  return v;
}

// one generated part in the unit cube, small enough for a fast run
CAR::Polygon_soup consume_part(FuzzedDataProvider& in) {
  const CAR::Vec3 centre = consume_vec3(in, -1, 1);
  const double size = in.ConsumeFloatingPointInRange(0.05, 1.0);
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0:
      return CAR::make_icosphere(centre, size, in.ConsumeIntegralInRange(0, 2));
    case 1: {
      const CAR::Vec3 half = consume_vec3(in, 0.01, 1);
      const CAR::Axis_box box{{{centre[0] - half[0], centre[1] - half[1], centre[2] - half[2]}},
                              {{centre[0] + half[0], centre[1] + half[1], centre[2] + half[2]}}};
      return CAR::make_box(box, in.ConsumeBool() ? 0.0 : 0.25);
    }
    default:
      return CAR::make_cylinder(centre, in.ConsumeIntegralInRange(0, 2), size,
                                in.ConsumeFloatingPointInRange(0.05, 1.0),
                                in.ConsumeIntegralInRange(3, 16), in.ConsumeIntegralInRange(1, 4));
  }
}

// sane factors mostly, anything a double can hold sometimes
CAR::Vec3 consume_scale(FuzzedDataProvider& in) {
  CAR::Vec3 s;
  for (double& f : s)
    f = in.ConsumeBool() ? in.ConsumeFloatingPointInRange(0.2, 5.0)
                         : in.ConsumeFloatingPoint<double>();
  return s;
}

void check_finite(const CAR::Resizing_result& result, std::size_t points) {
  if (result.points.size() != points) std::abort();
  for (const CAR::Vec3& p : result.points)
    for (double c : p)
      if (!std::isfinite(c)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // one thread: reproducible runs, and the machine is shared
  static tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  FuzzedDataProvider in(data, size);
  CAR::Polygon_soup soup;
  std::vector<std::size_t> part_of_vertex;
  const int parts = in.ConsumeIntegralInRange(1, 3);
  for (int k = 0; k < parts; ++k) {
    CAR::append(soup, consume_part(in));
    part_of_vertex.resize(soup.points.size(), std::size_t(k));
  }
  for (int moves = in.ConsumeIntegralInRange(0, 4); moves > 0; --moves) {
    CAR::Vec3& p = soup.points[in.ConsumeIntegralInRange<std::size_t>(0, soup.points.size() - 1)];
    const CAR::Vec3 d = consume_vec3(in, -0.5, 0.5);
    for (int a = 0; a < 3; ++a) p[a] += d[a];
  }
  const unsigned important_parts = in.ConsumeIntegral<uint8_t>();
  std::vector<double> user(soup.points.size());
  for (std::size_t v = 0; v < user.size(); ++v) user[v] = (important_parts >> part_of_vertex[v]) & 1;

  CAR::Resizing_options options;
  options.protective_mesh.target_tets = in.ConsumeIntegralInRange<std::size_t>(300, 1000);
  options.protective_mesh.margin = in.ConsumeFloatingPointInRange(0.02, 0.5);
  options.solver.steps = in.ConsumeIntegralInRange(1, 3);
  options.solver.iterations = in.ConsumeIntegralInRange(1, 3);
  options.solver.rotations = in.ConsumeBool();
  options.solver.energy = in.ConsumeBool() ? CAR::Energy::similarity : CAR::Energy::paper;
  options.solver.linear_solver = in.PickValueInArray(
      {CAR::Linear_solver::cholmod, CAR::Linear_solver::simplicial_ldlt, CAR::Linear_solver::pcg});
  options.transfer = in.PickValueInArray({CAR::Importance_transfer::mean_value,
                                          CAR::Importance_transfer::paper,
                                          CAR::Importance_transfer::neighbourhood});
  options.contrast = in.ConsumeFloatingPointInRange(1.0, 1e6);
  const bool automatic = in.ConsumeBool(), symmetry = in.ConsumeBool(),
             target = in.ConsumeBool();
  CAR::Region_target region;
  if (target) {
    for (std::size_t v = 0; v < soup.points.size(); ++v)
      if (part_of_vertex[v] == 0) region.points.push_back(v);
    region.translation = consume_vec3(in, -0.5, 0.5);
    region.scale = in.ConsumeFloatingPointInRange(0.5, 2.0);
    region.rotation =
        CAR::axis_rotation(consume_vec3(in, 0.1, 1), in.ConsumeFloatingPointInRange(-90.0, 90.0));
  }
  const CAR::Vec3 scale = consume_scale(in), second = consume_scale(in);
  const bool again = in.ConsumeBool();

  try {
    // as car_resize's option parser does, before anything uses them
    CAR::validate_scale(scale);
    if (again) CAR::validate_scale(second);
    const Triangles triangles = CAR::triangulate_polygons(soup).triangles;
    CAR::Importance_options importance_options;
    importance_options.source =
        automatic ? CAR::Importance_source::automatic : CAR::Importance_source::user;
    const auto importance =
        CAR::compute_model_importance(soup.points, triangles, scale, user, importance_options);
    if (symmetry) {
      options.symmetries = CAR::detect_symmetries(soup.points, triangles);
      CAR::weight_by_importance(options.symmetries, importance.importance);
    }
    CAR::Model_resizer resizer(soup.points, triangles, importance.importance, options,
                               target ? std::vector<CAR::Region_target>{region}
                                      : std::vector<CAR::Region_target>{});
    const CAR::Resizing_result result = resizer.resize(scale);
    check_finite(result, soup.points.size());
    if (again) {
      const auto next = CAR::compute_model_importance(result.points, triangles, second, user,
                                                      importance_options);
      check_finite(resizer.continued(result, next.importance).resize(second), soup.points.size());
    }
  } catch (const CAR::Input_error&) {
  } catch (const CAR::Resizing_failure&) {
  }
  return 0;
}
