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

/// extracts the archive's members matching `pattern` (tar wildcards, under
/// data/meshes/) into the test folder `into` and returns the folder
/// data/meshes/ they are in (a folder of its own for a test that extracts
/// many, so that it never rewrites a file another test is reading)
inline std::string extract_cgal_sample_meshes(const std::string& pattern,
                                              const std::string& into = "cgal_data") {
  const std::string folder = std::string(CAR3_TEST_TMP_DIR) + "/" + into;
  std::filesystem::create_directories(folder);
  const std::string members = "data/meshes/" + pattern;
  const std::string command = "tar -xzf '" + std::string(CAR3_CGAL_DATA_ARCHIVE) + "' -C '" +
                              folder + "' --wildcards '" + members + "'";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("needs libcgal-demo: cannot extract " + members + " from " +
                             CAR3_CGAL_DATA_ARCHIVE);
  return folder + "/data/meshes";
}

/// the model data/meshes/NAME of the archive, read after extracting it
inline CGAL::Content_aware_resizing_3::Polygon_soup cgal_sample_model(const std::string& name) {
  return CGAL::Content_aware_resizing_3::read_model(extract_cgal_sample_meshes(name) + "/" + name);
}

}  // namespace car3_test

#endif
