// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 6 of the boundary-first mesher: the 3D Delaunay tetrahedralization
// of a point set (CGAL, exact predicates). Adds no point.
//
// Cell grids make cospherical clusters everywhere: the eight corners of a
// cell that an oblique wall cuts along its diagonal lie on the diametral
// sphere of the wall's triangles, and any triangulation of such a cluster
// is Delaunay, including ones whose tetrahedra cut through the wall. So the
// points may carry tiny weights (a regular triangulation): a weight far
// below every squared spacing changes no decision that is not an exact tie,
// and a tie goes to the heavier points. Boundary points weigh more than
// interior points, points on oblique walls more than those on axis-aligned
// faces, so each boundary triangle keeps an empty orthogonal sphere and
// stays a face.
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Finite cells of the Delaunay tetrahedralization, positively oriented,
/// as indices into `points`. `weights` (µm², one per point) break exact
/// cospherical ties; they must be far below the squared distance between
/// any two points, so that no point is hidden.
std::vector<Tet> delaunay_tetrahedra(const std::vector<Vec3>& points,
                                     const std::vector<double>& weights);

}  // namespace tessera::detail
