// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact placement on oblique walls: points that must share a row of a wall
// (the cell grid's crossings, layer points offset from them) are computed
// by one formula from the wall's own 2D segment, so that rounding cannot
// move one of them off the row.
#include <optional>

#include "mesher/detail/plane_frame.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// The point of segment ab where coordinate `axis` equals `coordinate`,
/// computed from the endpoints in lexicographic order: every polygon edge
/// and cell edge that meets the same crossing then gets the same bits, so
/// the points of an oblique wall in one row share their in-plane position
/// exactly and any four of them from two rows are exactly coplanar (which
/// keeps flat tetrahedra off the wall).
Vec3 crossing_point(Vec3 a, Vec3 b, int axis, double coordinate);

/// An oblique polygon that is a 2D segment pq extruded along `axis` (the
/// wall of a prism); p and q have coordinate `axis` zero.
struct Wall {
  int axis = -1;
  Vec3 p{}, q{};
};

std::optional<Wall> as_wall(const PlcPolygon& polygon, const PlaneFrame& f);

}  // namespace tessera::detail
