// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact placement on oblique walls: points that must share a row of a wall
// (the cell grid's crossings, layer points offset from them) are computed
// by one formula from the wall's own 2D segment, so that rounding cannot
// move one of them off the row.
#include <map>
#include <optional>
#include <utility>
#include <vector>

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

/// The polygon as a wall: an oblique polygon without holes whose vertices,
/// seen along some axis, all lie on one segment (a rectangle, or an L or T
/// shape on one plane); p and q are that segment's ends.
std::optional<Wall> as_wall(const PlcPolygon& polygon, const PlaneFrame& f);

/// The lines that walls lie on, seen along their axis. Walls on one line
/// (the end faces of several regions in one oblique plane) and the PLC
/// edges on it share one segment, and every point asked for is remembered
/// (its position across the axis, by the coordinate it was asked at), so a
/// row of points along the axis has one exact position wherever it is
/// computed: four points from two rows are then exactly coplanar. The
/// PLC's own vertices on a line seed what it remembers.
class WallLines {
 public:
  /// Points are rounded to multiples of `quantum`.
  WallLines(const Plc& plc, const std::vector<PlaneFrame>& frames, double quantum);
  /// The line of a wall polygon, or -1.
  int of_polygon(int polygon) const { return of_polygon_[polygon]; }
  /// The line that edge ab lies on (across the line's axis), or -1.
  int of_edge(const Vec3& a, const Vec3& b) const;
  const Wall& wall(int line) const { return lines_[line].wall; }
  /// The point of the line where coordinate `key` is `value`, at `along`
  /// on the line's axis.
  Vec3 point(int line, int key, double value, double along);

 private:
  struct Line {
    Wall wall;
    std::map<std::pair<int, double>, Vec3> known;
  };
  bool on_line(const Line& line, Vec3 x) const;
  double quantum_;
  std::vector<Line> lines_;
  std::vector<int> of_polygon_;
};

}  // namespace tessera::detail
