// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Real models nobody here made: CGAL's sample data from Debian's
// libcgal-demo, extracted at test time (never committed).
#ifndef CAR3_TEST_CGAL_SAMPLE_DATA_H
#define CAR3_TEST_CGAL_SAMPLE_DATA_H

#include <CGAL/Content_aware_resizing_3/model_io.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace car3_test {

/// the model data/meshes/NAME of the archive, read after extracting it
inline CGAL::Content_aware_resizing_3::Polygon_soup cgal_sample_model(const std::string& name) {
  const std::string folder = std::string(CAR3_TEST_TMP_DIR) + "/cgal_data";
  std::filesystem::create_directories(folder);
  const std::string member = "data/meshes/" + name;
  const std::string command =
      "tar -xzf '" + std::string(CAR3_CGAL_DATA_ARCHIVE) + "' -C '" + folder + "' " + member;
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("needs libcgal-demo: cannot extract " + member + " from " +
                             CAR3_CGAL_DATA_ARCHIVE);
  return CGAL::Content_aware_resizing_3::read_model(folder + "/" + member);
}

}  // namespace car3_test

#endif
