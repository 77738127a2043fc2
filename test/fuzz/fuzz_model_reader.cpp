// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: the input's first byte picks a format (.off .obj .ply
// .stl), the rest is written to a file of that extension and read as
// car_resize reads its inputs, then prepared as it prepares them. Only
// `Input_error` may come out.
#include <CGAL/Content_aware_resizing_3/model_io.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace CAR = CGAL::Content_aware_resizing_3;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
  const std::string path = "/tmp/fuzz_model_reader-" + std::to_string(::getpid()) +
                           extensions[data[0] % 4];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1),
                                              std::streamsize(size - 1));
  try {
    const CAR::Polygon_soup soup = CAR::read_model(path);
    CAR::triangulate_polygons(soup);
    CAR::connected_components(soup);
    CAR::bounding_box(soup.points);
  } catch (const CAR::Input_error&) {
  }
  std::remove(path.c_str());
  return 0;
}
