// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The region of every (slab, face) cell of the 2.5D decomposition: slabs
// lie between consecutive region bounds along the extrusion axis, faces are
// those of the cross-section arrangement.
#include <vector>

#include "mesher/detail/extrusion.hpp"
#include "mesher/detail/planar_graph.hpp"

namespace tessera::detail {

struct SlabLabels {
  std::vector<double> levels;  ///< sorted, unique section bounds along the axis, µm
  int n_faces = 0;
  std::vector<int> labels;  ///< [slab * n_faces + face], -1 outside every region

  int n_slabs() const { return static_cast<int>(levels.size()) - 1; }
  /// -1 for a slab outside [0, n_slabs) (below or above the device).
  int at(int slab, int face) const {
    return slab < 0 || slab >= n_slabs() ? -1 : labels[slab * n_faces + face];
  }
};

/// Labels each cell with the highest-priority section that contains it (the
/// later one among equals), as DeviceSpec::region_at does for a point.
SlabLabels label_slabs(const Extrusion& extrusion, const PlanarGraph& graph);

}  // namespace tessera::detail
