// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What check_topology shares with the rest of verification.
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

/// The tetrahedra on which the six guarantees are defined: all but the
/// flat ones and those beyond the second at a triangle shared by three or
/// more (in order). All of them when the topology has neither.
std::vector<int> checkable_tetrahedra(const Mesh& mesh, const MeshTopology& topology);

/// The mesh with only the tetrahedra `kept` (in that order), its points
/// and everything else as they are: tetrahedron i of it is kept[i] of
/// `mesh`.
Mesh restricted_to(const Mesh& mesh, const std::vector<int>& kept);

/// Triangles on the hull or between two regions (a triangle of three or
/// more tetrahedra counts once, as a boundary).
long count_region_boundary_triangles(const Mesh& mesh);

}  // namespace tessera::detail
