// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The child processes of `tessera study`: each variant is a `tessera run`
// of its own, so a study on one machine and one spread over a cluster
// (`tessera study --list`) run exactly the same commands.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tessera::app {

/// The running tessera executable, for the variants' commands.
std::string tessera_executable();

/// `argv` as one line a POSIX shell runs as the same command.
std::string shell_command(const std::vector<std::string>& argv);

/// Starts `argv` with stdout and stderr appended to `log`, in a process
/// group of its own: a Ctrl-C at the terminal reaches only the study, which
/// passes one stop signal on (a second would stop a run at once, unsaved).
/// Throws IoError.
pid_t start_child(const std::vector<std::string>& argv, const std::filesystem::path& log);

/// Ctrl-C, `kill` and a closed terminal set the study's stop flag.
void handle_study_stop_signals();
bool study_stop_requested();

struct ChildExit {
  pid_t pid = -1;
  int status = -1;  ///< the exit status, or 128 + the signal that ended it
};

/// Waits for one of the children to end. Polls, so that a stop requested
/// meanwhile is passed to every child in `running` (once) without delay.
ChildExit wait_for_child(const std::vector<pid_t>& running);

}  // namespace tessera::app
