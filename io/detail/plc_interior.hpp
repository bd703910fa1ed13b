// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Points strictly inside the polygons and regions of a PLC, for the files
// other meshers read (TetGen's hole and region points).
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::io_detail {

/// A point strictly inside the planar polygon bounded by `outer` and
/// outside every ring of `holes`, on its plane (to rounding): among the
/// middles of the inside spans of lines halfway between the rings' vertex
/// heights, the one farthest from every ring. Throws GeometryError for a
/// polygon of zero area.
Vec3 polygon_interior_point(const std::vector<Vec3>& outer,
                            const std::vector<std::vector<Vec3>>& holes);

}  // namespace tessera::io_detail
