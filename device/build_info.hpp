// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Which tessera this is, for `tessera --version` and every file a run
// writes, so that a result can be traced to the code that made it.
#include <string>

namespace tessera {

struct BuildInfo {
  std::string version;     ///< the project's version, e.g. "0.1.0"
  std::string commit;      ///< git commit, "-modified" if the tree differed; "unknown" outside git
  std::string build_type;  ///< CMake's: Release, RelWithDebInfo, Debug
};

const BuildInfo& build_info();

}  // namespace tessera
