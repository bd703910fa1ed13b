// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The end of `tessera run` on the terminal: per sweep its points, time and
// extracted figures (threshold voltages, swing, DIBL, ...), then the run's
// total time, so that the numbers an engineer ran for are on the screen
// without opening run_report.json.
#include <string>
#include <vector>

#include "io/writers.hpp"

namespace tessera::app {

/// The summary table, one line per sweep and one per figure, and the total;
/// ends with a newline.
std::string run_summary(const std::vector<SweepSummary>& sweeps, double total_seconds);

}  // namespace tessera::app
