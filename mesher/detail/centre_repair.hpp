// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Repair driven by the mesh's own verification (boundary_first.cpp): where
// a tetrahedron's or a face's circumcentre lies outside its region, the
// boundary triangle it lies across is refined, and the boundary is
// triangulated again. The forbidden-region conditions the triangulator
// checks are sufficient for tetrahedra but not for every face near edges
// where faces meet (an obtuse boundary triangle beside a finer wall); this
// catches what they miss.
#include <vector>

#include "mesher/detail/boundary_triangulation.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// For each circumcentre outside its region, the circumcentre of the
/// boundary triangle first crossed on the way from the tetrahedron (or
/// face) to it, on that triangle's polygon; each triangle once.
std::vector<PolygonPoint> centre_repair_points(const Mesh& mesh,
                                               const BoundaryTriangulation& boundary);

}  // namespace tessera::detail
