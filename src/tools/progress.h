// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What car_resize tells on stderr while it works.

#ifndef CAR3_TOOLS_PROGRESS_H
#define CAR3_TOOLS_PROGRESS_H

#include <chrono>
#include <ostream>
#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

/// @brief a line per stage with the seconds since the start; for a stage that
/// reports its progress, on a terminal a bar with its percentage redrawn in
/// place, elsewhere a plain line at each quarter once it ran a second; nothing
/// at all if `quiet`.
class Progress_printer {
 public:
  Progress_printer(std::ostream& out, bool terminal, bool quiet);
  /// a stage starts: "car_resize: NAME (T s)"
  void stage(const std::string& name);
  /// `stage` is `fraction` done (a Progress); fractions of one stage rise
  void progress(const std::string& stage, double fraction);

 private:
  void end_bar();
  double seconds() const;

  std::ostream& m_out;
  bool m_terminal, m_quiet;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  std::string m_stage;       ///< the stage of the last progress, if any
  int m_shown = -1;          ///< its last percentage (terminal) or quarter (plain) shown
  double m_stage_start = 0;  ///< seconds() when its first progress came
  bool m_bar_open = false;
};

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
