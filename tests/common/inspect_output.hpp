// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading the counts `tessera inspect` prints, shared by the tests of
// inspect and of broken meshes.
#include <regex>
#include <string>

namespace tessera::test {

/// The count a report line "  NAME   N" gives, or -1.
inline long reported(const std::string& output, const std::string& check) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex("\\n  " + check + " +(\\d+)\\n"))) return -1;
  return std::stol(m[1]);
}

/// The topology checks inspect prints (MeshTopology), in its order.
inline const char* const kTopologyChecks[] = {"coincident_nodes",    "flat_tetrahedra",
                                              "inverted_tetrahedra", "non_manifold_faces",
                                              "folded_faces",        "non_manifold_boundary_edges",
                                              "overlapping_edges",   "internal_boundary_faces",
                                              "volume_mismatch"};

}  // namespace tessera::test
