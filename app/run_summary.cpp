// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/run_summary.hpp"

#include <cstdio>

#include "solver/solver.hpp"

namespace tessera::app {

namespace {

std::string sweep_line(const SweepSummary& s) {
  char line[256];
  std::snprintf(line, sizeof line, "  sweep '%s': %zu/%d points%s, %s\n", s.result.name.c_str(),
                s.result.points.size(), s.result.points_requested,
                s.result.points_failed > 0 ? " (the rest did not converge)" : "",
                format_duration(s.result.seconds).c_str());
  return line;
}

}  // namespace

std::string run_summary(const std::vector<SweepSummary>& sweeps, double total_seconds) {
  std::string out = "summary:\n";
  for (const SweepSummary& s : sweeps) {
    out += sweep_line(s);
    for (const auto& [name, value] : s.figures) {
      char line[256];
      std::snprintf(line, sizeof line, "    %-48s %.6g\n", name.c_str(), value);
      out += line;
    }
  }
  return out + "total " + format_duration(total_seconds) + "\n";
}

}  // namespace tessera::app
