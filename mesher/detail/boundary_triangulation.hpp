// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 3 of the boundary-first mesher: the boundary is triangulated before
// anything else. Each PLC edge is split where it crosses cell faces, once
// for every polygon that shares it; each polygon gets the points where cell
// edges cross it (those too close to its edges dropped) and is triangulated
// by 2D Delaunay in its own plane, made conforming Gabriel: a boundary
// subsegment whose diametral circle holds an interior point loses that
// point, one encroached by another boundary point is split at its midpoint
// (in every polygon that shares it), until no subsegment is encroached. The
// triangles' circumcenters then lie inside their polygons.
#include <vector>

#include "mesher/detail/cells.hpp"
#include "mesher/detail/layers.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

struct BoundaryTriangulation {
  std::vector<Vec3> points;  ///< every boundary point, once
  std::vector<Tri> triangles;
  std::vector<int> triangle_polygon;  ///< the PLC polygon of each triangle
  /// Per PLC polygon, its plane: polygons on one wall line share one.
  std::vector<int> polygon_plane;
  long gabriel_splits = 0;           ///< midpoints added to encroached subsegments
  long interior_points_dropped = 0;  ///< polygon points removed as encroaching
  long repair_points = 0;            ///< points added because another polygon's point encroached
  long repair_unresolved = 0;        ///< encroached triangles left, too small to refine
  /// Layer stacks of the final triangulation, each cut at its first point
  /// that did not fit (outside its wall or region, or inside a boundary
  /// triangle's diametral sphere).
  std::vector<LayerStack> stacks;
  std::vector<Vec3> layer_points;  ///< the stacks' points inside regions (not on the boundary)
  long layer_points_on_boundary = 0;
  /// Thin oblique films, extruded as one-layer interfaces numbered after
  /// the user's (films.hpp); their stacks are in `stacks` too.
  std::vector<LayeredInterface> films;
};

/// A point the mesh's own verification asks for (boundary_first.cpp): it
/// joins its polygon's triangulation, or splits the polygon's subsegment
/// whose diametral circle holds it. A film's follower takes none.
struct PolygonPoint {
  int polygon = -1;
  Vec3 point{};
};

/// Thin oblique films are extruded from one face to the other
/// (films.hpp). With layers, the stacks of the layered interfaces' edge vertices run
/// down the neighbouring walls: those points join the walls' (or their
/// edges') triangulations, the walls' own points within the layered band
/// are dropped, and Gabriel splitting and repair run again until every
/// stack point that fits is in place.
BoundaryTriangulation triangulate_boundary(const Plc& plc, const CellTree& cells,
                                           const CellOptions& options,
                                           const std::vector<LayeredInterface>& layers,
                                           const std::vector<bool>& semiconductor_region,
                                           const std::vector<PolygonPoint>& requested = {});

}  // namespace tessera::detail
