// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The arrangement of the edges of a set of plane polygons, computed exactly
// (CGAL, exact constructions) and handed out as plain half-edge data so that
// nothing beyond planar_graph.cpp needs CGAL. Vertices are rounded to
// doubles once, so every user of a vertex sees the same coordinates.
#include <array>
#include <cstddef>
#include <vector>

namespace tessera::detail {

struct PlanarGraph {
  struct Halfedge {
    int source = -1, target = -1;
    int next = -1;  ///< the next half-edge around `face`
    int face = -1;  ///< the face on the left (counterclockwise outer boundaries)
  };
  std::vector<std::array<double, 2>> vertices;
  /// Half-edges 2k and 2k+1 are the two sides of edge k (twins).
  std::vector<Halfedge> halfedges;
  /// Per edge, the input polygons whose boundary runs along it.
  std::vector<std::vector<int>> edge_polygons;
  int n_faces = 0;  ///< face 0 is the unbounded face

  static int twin(int h) { return h ^ 1; }
  int n_edges() const { return static_cast<int>(edge_polygons.size()); }
};

/// Arranges the boundaries of `polygons` (each a closed ring of (u, v) points).
PlanarGraph arrange_polygons(const std::vector<std::vector<std::array<double, 2>>>& polygons);

/// Per face, per polygon: 1 if the face lies inside the polygon. Found by
/// walking from the unbounded face and toggling the polygons of every edge
/// crossed, so it is as exact as the arrangement.
std::vector<std::vector<char>> face_membership(const PlanarGraph& graph, std::size_t n_polygons);

}  // namespace tessera::detail
