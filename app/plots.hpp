// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `tessera run|study ... --plots`: once the results are complete,
// tools/plots/tessera_plots.py draws the folder into DIR/plots/ (PNG and
// SVG) and DIR/report.html (docs/results.md, "Plots and report"). The
// plots only read the results: a failing plot step is reported and never
// changes them or the command's exit status.
#include <string>

namespace tessera::app {

enum class PlotsMode { run, study };

/// The plot script: $TESSERA_PLOTS_SCRIPT when set, else the source
/// tree's tools/plots/tessera_plots.py (fixed when tessera was built).
std::string plots_script();

/// The interpreter: $TESSERA_PYTHON when set, else /usr/bin/python3 when
/// it exists (the Python scripts/setup installs matplotlib and h5py for),
/// else `python3` on the PATH.
std::string plots_python();

/// Runs `PYTHON SCRIPT run|study DIR` and waits for it; prints where
/// report.html is, or why the plots failed. True when they were made.
/// Never throws.
bool make_plots(PlotsMode mode, const std::string& dir);

/// `status` unchanged, after make_plots when `wanted` and the command was
/// not interrupted (130: the user asked it to stop).
int with_plots(bool wanted, PlotsMode mode, const std::string& dir, int status);

}  // namespace tessera::app
