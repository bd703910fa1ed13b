// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One polygon's 2D constrained Delaunay triangulation (CGAL, exact
// predicates) and the encroachments that keep it from being Gabriel.
#include <array>
#include <vector>

namespace tessera::detail {

using Point2 = std::array<double, 2>;

struct PolygonCdtInput {
  std::vector<Point2> points;                ///< in the polygon's plane
  std::vector<std::array<int, 2>> segments;  ///< boundary subsegments (point indices)
};

struct Encroachment {
  int segment = -1;  ///< index into PolygonCdtInput::segments
  int point = -1;    ///< the point inside its diametral circle
};

struct PolygonCdt {
  std::vector<std::array<int, 3>> triangles;  ///< point indices, inside the polygon only
  std::vector<Encroachment> encroachments;
  /// Where two segments cross: the input is not a polygon, and nothing
  /// else is filled in.
  std::vector<Point2> crossings;
};

/// Triangulates the points with the segments as constraints; the polygon
/// (inside its outer loop, outside its holes) is found by crossing
/// constraints from the outside. A segment is encroached when the apex of
/// an adjacent triangle inside the polygon sees it at more than 90°.
PolygonCdt triangulate_polygon(const PolygonCdtInput& input);

}  // namespace tessera::detail
