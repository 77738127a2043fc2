// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

Progress_printer::Progress_printer(std::ostream& out, bool terminal, bool quiet)
    : m_out(out), m_terminal(terminal), m_quiet(quiet) {}

double Progress_printer::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

void Progress_printer::end_bar() {
  if (m_bar_open) m_out << '\n';
  m_bar_open = false;
}

void Progress_printer::stage(const std::string& name) {
  if (m_quiet) return;
  end_bar();
  m_stage.clear();
  m_out << "car_resize: " << name << " (" << seconds() << " s)" << std::endl;
}

void Progress_printer::progress(const std::string& stage, double fraction) {
  if (m_quiet) return;
  if (stage != m_stage) {
    end_bar();
    m_stage = stage;
    m_shown = -1;
    m_stage_start = seconds();
  }
  const double done = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  if (m_terminal) {
    const int percent = int(100 * done);
    if (percent == m_shown) return;  // redraw only what changes
    m_shown = percent;
    const int width = 30, filled = int(width * done);
    m_out << "\rcar_resize: " << stage << " [" << std::string(std::size_t(filled), '#')
          << std::string(std::size_t(width - filled), ' ') << "] " << std::setw(3) << percent
          << "% (" << std::fixed << std::setprecision(1) << seconds() << " s)" << std::defaultfloat
          << std::setprecision(6) << std::flush;
    m_bar_open = true;
    if (percent == 100) end_bar();
  } else {
    // a line a quarter, for stages long enough to wait for (a second so far)
    const int quarter = int(4 * done);
    if (quarter == m_shown || quarter == 0 || seconds() - m_stage_start < 1) return;
    m_shown = quarter;
    m_out << "car_resize: " << stage << " " << 25 * quarter << "% (" << seconds() << " s)"
          << std::endl;
  }
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
