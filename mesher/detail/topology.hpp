// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Faces and edges of a tetrahedral mesh, with their incident tetrahedra.
#include <array>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Local face f of a tetrahedron is the one opposite vertex f.
inline constexpr std::array<std::array<int, 3>, 4> kTetFaces{
    {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};

struct FaceTable {
  std::vector<Tri> faces;                 ///< vertex ids, sorted ascending
  std::vector<std::array<int, 2>> tets;   ///< incident tets; second is -1 on the hull
  std::vector<std::array<int, 2>> local;  ///< local face index in each tet
};

FaceTable build_face_table(const std::vector<Tet>& tets);

struct EdgeTable {
  std::vector<std::array<int, 2>> edges;      ///< first < second
  std::vector<std::array<int, 6>> tet_edges;  ///< per tet, global edge of each local edge
};

EdgeTable build_edge_table(const std::vector<Tet>& tets);

/// Drops nodes that no tetrahedron uses and renumbers the rest in order.
void drop_unused_nodes(Mesh& mesh);

}  // namespace tessera::detail
