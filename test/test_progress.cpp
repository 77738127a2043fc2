// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// car_resize's progress lines: a bar redrawn in place on a terminal, plain
// lines elsewhere, nothing when quiet.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "progress.h"

using CGAL::Content_aware_resizing_3::cli::Progress_printer;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(Progress, ATerminalGetsOneBarRedrawnInPlace) {
  std::ostringstream out;
  Progress_printer printer(out, true, false);
  printer.stage("analysing importance");
  for (int i = 0; i <= 50; ++i) printer.progress("saliency: scales", i / 50.0);
  printer.stage("protective mesh");
  const std::string text = out.str();
  EXPECT_EQ(count(text, "car_resize: analysing importance ("), 1u);
  EXPECT_EQ(count(text, "\rcar_resize: saliency: scales ["), 51u);  // 0, 2, ..., 100 %
  EXPECT_EQ(count(text, "100% ("), 1u);
  EXPECT_NE(text.find("[##############################] 100%"), std::string::npos);
  // the bar's line ends before the next stage's, once
  EXPECT_NE(text.find(" s)\ncar_resize: protective mesh ("), std::string::npos);
  EXPECT_EQ(count(text, "\n"), 3u);
}

TEST(Progress, ElsewherePlainLinesAtQuartersOfLongStagesOnly) {
  std::ostringstream out;
  Progress_printer printer(out, false, false);
  for (int i = 0; i <= 100; ++i) printer.progress("short", i / 100.0);
  EXPECT_EQ(out.str(), "");  // done within a second: its stage line says enough
  printer.progress("long", 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  for (int i = 1; i <= 100; ++i) printer.progress("long", i / 100.0);
  const std::string text = out.str();
  EXPECT_EQ(count(text, "\r"), 0u);
  EXPECT_EQ(count(text, "car_resize: long "), 4u);
  for (const char* q : {"long 25% (", "long 50% (", "long 75% (", "long 100% ("})
    EXPECT_NE(text.find(q), std::string::npos) << q;
}

TEST(Progress, QuietSaysNothing) {
  std::ostringstream out;
  Progress_printer printer(out, true, true);
  printer.stage("reading");
  printer.progress("saliency: scales", 0.5);
  printer.progress("saliency: scales", 1);
  EXPECT_EQ(out.str(), "");
}
