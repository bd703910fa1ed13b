// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The caps of the 2.5D PLC: at a slab boundary, the cross-section faces
// whose region below differs from the region above.
#include <vector>

#include "mesher/detail/planar_graph.hpp"
#include "mesher/detail/slab_labels.hpp"

namespace tessera::detail {

/// One cap as vertex indices of the planar graph: the outer boundary runs
/// counterclockwise in (u, v), the holes clockwise.
struct CapRings {
  std::vector<int> outer;
  std::vector<std::vector<int>> holes;
  int below = -1, above = -1;  ///< regions on either side along the axis
};

/// The caps at levels[level]. Adjacent faces with the same (below, above)
/// pair are merged into one cap, so a cap is a union of faces with holes.
std::vector<CapRings> caps_at_level(const PlanarGraph& graph, const SlabLabels& labels, int level);

}  // namespace tessera::detail
