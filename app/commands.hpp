// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The subcommands of `tessera`. Each returns the process exit status
// (DESIGN.md, "Exit status").
#include <string>
#include <vector>

namespace tessera::app {

enum ExitStatus { kDone = 0, kInternal = 1, kBadInput = 2, kNotConverged = 3, kViolations = 4 };

struct CommonArgs {
  std::string deck;
  std::vector<std::string> sets;
};

int check_command(const CommonArgs& args);
int mesh_command(const CommonArgs& args, const std::string& out_dir);
int run_command(const CommonArgs& args, const std::string& out_dir, bool overwrite, bool resume,
                int argc, char** argv);

}  // namespace tessera::app
