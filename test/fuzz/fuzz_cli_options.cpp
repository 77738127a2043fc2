// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: the input split on NUL bytes into the arguments of
// car_resize, parsed as car_resize does. Only `Input_error` may come out.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli_options.h"

namespace CAR = CGAL::Content_aware_resizing_3;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"car_resize"};
  std::string arg;
  for (std::size_t i = 0; i < size; ++i)
    if (data[i] == 0) {
      args.push_back(arg);
      arg.clear();
    } else {
      arg.push_back(char(data[i]));
    }
  if (!arg.empty()) args.push_back(arg);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);  // as main's argv
  try {
    CAR::cli::parse_command_line(int(args.size()), argv.data());
  } catch (const CAR::Input_error&) {
  }
  return 0;
}
