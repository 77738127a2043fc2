// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Resizes the model given on the command line 1.5x along x through the
// installed headers and library, and checks the result fills the target.
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/version.h>

#include <cstdlib>
#include <iostream>

namespace CAR = CGAL::Content_aware_resizing_3;

int main(int argc, char* argv[]) {
  if (argc != 2) return EXIT_FAILURE;
  const CAR::Polygon_soup model = CAR::read_model(argv[1]);
  const auto triangles = CAR::triangulate_polygons(model).triangles;
  const CAR::Vec3 scale{1.5, 1, 1};
  const auto importance = CAR::compute_model_importance(model.points, triangles, scale, {});
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 3000;
  CAR::Model_resizer resizer(model.points, triangles, importance.importance, options);
  const CAR::Resizing_result result = resizer.resize(scale);
  const CAR::Vec3 error = CAR::extent_error(result.points, resizer.model_box().scaled(scale));
  std::cout << "Content_aware_resizing_3 " << CGAL_CONTENT_AWARE_RESIZING_3_VERSION
            << ": extent error " << error[0] << " " << error[1] << " " << error[2] << "\n";
  return error[0] < 0.01 && error[1] < 0.01 && error[2] < 0.01 ? EXIT_SUCCESS : EXIT_FAILURE;
}
