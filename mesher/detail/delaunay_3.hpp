// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 6 of the boundary-first mesher: the 3D Delaunay tetrahedralization
// of a point set (CGAL, exact predicates). Adds no point.
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Finite cells of the Delaunay tetrahedralization, positively oriented,
/// as indices into `points`.
std::vector<Tet> delaunay_tetrahedra(const std::vector<Vec3>& points);

}  // namespace tessera::detail
