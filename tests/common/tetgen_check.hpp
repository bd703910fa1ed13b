// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Meshing an exported .poly with the TetGen binary (Debian's `tetgen`), to
// check that TetGen accepts it and labels every tetrahedron with a region.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace tessera::test {

/// Whether the `tetgen` binary is on the PATH.
inline bool have_tetgen() {
  return std::system("command -v tetgen >/dev/null 2>&1") == 0;
}

struct TetgenResult {
  int status = -1;                 ///< tetgen's exit status
  std::string log;                 ///< what it printed
  long tetrahedra = 0;             ///< in NAME.1.ele
  std::map<long, long> attribute;  ///< region attribute -> tetrahedra carrying it
};

/// Runs `tetgen -pAQ` on DIR/NAME.poly (recover the PLC, no quality
/// bound, region attributes) and reads the region attribute of each
/// tetrahedron of DIR/NAME.1.ele.
inline TetgenResult run_tetgen(const std::filesystem::path& poly) {
  TetgenResult r;
  const std::filesystem::path log = poly.parent_path() / "tetgen.log";
  const std::string command = "cd '" + poly.parent_path().string() + "' && tetgen -pAQ '" +
                              poly.filename().string() + "' >'" + log.string() + "' 2>&1";
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    r.log = s.str();
  }
  std::filesystem::path ele = poly;
  ele.replace_extension(".1.ele");
  std::ifstream in(ele);
  std::string line;
  long n_attributes = 0, nodes_per_tet = 0;
  bool header = true;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    long first;
    if (!(fields >> first)) continue;
    if (header) {
      r.tetrahedra = first;
      fields >> nodes_per_tet >> n_attributes;
      header = false;
      continue;
    }
    long node;
    for (long k = 0; k < nodes_per_tet; ++k) fields >> node;
    double attribute = 0;
    if (n_attributes > 0) fields >> attribute;
    ++r.attribute[static_cast<long>(attribute)];
  }
  return r;
}

}  // namespace tessera::test
