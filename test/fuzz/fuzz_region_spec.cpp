// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: a region SPEC (the input's first line) parsed and
// selected on a small model of two components. For `ids:` the rest of the
// input is the ids file. Only `Input_error` may come out.
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "cli_options.h"

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

struct Model {
  CAR::Polygon_soup soup;
  std::vector<std::size_t> component;
  std::size_t components = 0;
  Model() {
    soup = CAR::make_box({{{-1, -1, -1}}, {{1, 1, 1}}});
    CAR::append(soup, CAR::make_icosphere({3, 0, 0}, 0.5, 1));
    component = CAR::connected_components(soup, &components);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Model model;
  static const std::string ids_file = "/tmp/fuzz_region_spec-" + std::to_string(::getpid());
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = input.find('\n');
  try {
    CAR::cli::Region_spec spec = CAR::cli::parse_region_spec(input.substr(0, newline));
    if (spec.kind == CAR::cli::Region_spec::Kind::ids) {
      std::ofstream(ids_file, std::ios::binary)
          << (newline == std::string::npos ? "" : input.substr(newline + 1));
      spec.file = ids_file;
    }
    CAR::cli::select_region(spec, model.soup, model.component, model.components);
  } catch (const CAR::Input_error&) {
  }
  return 0;
}
