// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Inputs the fuzzers of test/fuzz found (scripts/fuzz.sh), one test each:
// what they did wrong shows under the sanitizers of the fuzz build; here
// each checks the documented outcome.
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace CAR = CGAL::Content_aware_resizing_3;

// fuzz_model_reader: a `property` line before any `element` made CGAL's
// PLY reader take the back() of its empty element list
TEST(FuzzRegressions, PlyPropertyBeforeAnyElementIsAnInputError) {
  std::filesystem::create_directories(CAR3_TEST_TMP_DIR);
  const std::string path = std::string(CAR3_TEST_TMP_DIR) + "/property_first.ply";
  std::ofstream(path) << "ply\nformat ascii 1.0\nproperty float x\nelement vertex 3\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_THROW(CAR::read_model(path), CAR::Input_error);
}

// fuzz_pipeline: a model without an important vertex built CGAL's k-d tree
// of the important points with none (Kd_tree::build() reads the first)
TEST(FuzzRegressions, ProtectiveMeshWithoutImportantVertices) {
  const CAR::Axis_box box{{{-1, -1, -1}}, {{1, 1, 1}}};
  const std::vector<CAR::Vec3> samples{{{0, 0, 0}}, {{0.5, 0, 0}}, {{0, 0.5, 0}}};
  CAR::Protective_mesh_options options;
  options.target_tets = 300;
  const CAR::Protective_mesh mesh =
      CAR::make_protective_mesh(box, box.diagonal(), samples, {0, 0, 0}, options);
  EXPECT_GT(mesh.tets.size(), 0u);
}
