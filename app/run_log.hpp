// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// DIR/run.log: the run's own record of everything it printed.
#include <filesystem>
#include <string>

namespace tessera::app {

/// From now on, everything the process writes to its standard output and
/// error (by file descriptor, so PETSc's and MUMPS's lines too) still goes
/// where it went and is also appended to `log` (opened without following a
/// link; created if missing), after `header`. A child process forked here
/// copies the two pipes: fork before PETSc starts MPI. The child outlives
/// a killed parent long enough to drain the pipes, so the log keeps every
/// line printed before a SIGKILL; at a normal exit the parent closes its
/// ends and waits for the child. Call once. Throws IoError.
void start_run_log(const std::filesystem::path& log, const std::string& header);

/// "2026-12-21 16:04:05 UTC": the header's time stamp.
std::string utc_time_stamp();

}  // namespace tessera::app
