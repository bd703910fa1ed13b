// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the boundary-first mesher's intermediate structures must be, as
// checks (CGAL's is_valid() is the model): each *_problems lists what is
// wrong in words, none when the structure is valid. The driver runs them
// at its stage boundaries in a build with contracts (device/contracts.hpp);
// they are slow beside the stage itself and run in no other build.
#include <string>
#include <vector>

#include "mesher/detail/cells.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

/// The PLC of step 1 (docs/design.md, "Step 1: structure to PLC"): every
/// polygon has at least three finite vertices (each hole too), is planar
/// with a positive area, and has two different sides, not both outside;
/// and each region's polygons, turned to face out of it, close: every
/// edge is walked once each way.
std::vector<std::string> plc_problems(const Plc& plc);

/// The cell tree of step 2 (docs/design.md, "Step 2: cells"): every leaf
/// has a positive extent on each axis, corners on the coordinate lattice,
/// and no overlap with another leaf; the leaves tile their bounding box.
std::vector<std::string> cell_tree_problems(const detail::CellTree& cells);

/// A mesh as the mesher hands it on: finite points, tetrahedra of four
/// different nodes in range, one region each, contact nodes in range.
std::vector<std::string> mesh_problems(const Mesh& mesh);

inline bool is_valid(const Plc& plc) {
  return plc_problems(plc).empty();
}
inline bool is_valid(const detail::CellTree& cells) {
  return cell_tree_problems(cells).empty();
}
inline bool is_valid(const Mesh& mesh) {
  return mesh_problems(mesh).empty();
}

/// The first few problems in one line, for a failed contract.
std::string describe_problems(const std::vector<std::string>& problems);

}  // namespace tessera
