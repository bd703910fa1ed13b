// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where the cell grid meets the boundary (step 3 of the boundary-first
// mesher): PLC edges split where they cross cell faces, and the points
// where cell edges cross a polygon, on one coordinate lattice.
#include <array>
#include <map>
#include <vector>

#include "mesher/detail/cells.hpp"
#include "mesher/detail/plane_frame.hpp"
#include "mesher/detail/polygon_cdt.hpp"
#include "mesher/detail/vec.hpp"
#include "mesher/detail/wall.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Boundary points by exact coordinates: a point shared by polygons (a
/// vertex, an edge split) gets one index.
class PointRegistry {
 public:
  /// Points are rounded to multiples of `quantum` (vec::coordinate_quantum).
  explicit PointRegistry(double quantum) : quantum_(quantum) {}
  int add(const Vec3& point) {
    const Vec3 p = vec::quantized(point, quantum_);
    const auto [it, added] = index_.emplace(p, static_cast<int>(points_.size()));
    if (added) points_.push_back(p);
    return it->second;
  }
  /// Moves point i to `point` (within rounding of it, so that every chain
  /// holding i keeps its order), unless `point` is registered already.
  void move(int i, const Vec3& point) {
    const Vec3 p = vec::quantized(point, quantum_);
    if (index_.count(p)) return;
    index_.erase(points_[i]);
    points_[i] = p;
    index_.emplace(p, i);
  }
  /// By value: add() may move the points, and a reference held across it
  /// (a chain's ends while a point is inserted) would dangle.
  Vec3 at(int i) const { return points_[i]; }
  const std::vector<Vec3>& points() const { return points_; }
  std::vector<Vec3> take() { return std::move(points_); }

 private:
  double quantum_;
  std::map<Vec3, int> index_;
  std::vector<Vec3> points_;
};

/// Every cell bound along each axis, sorted.
using GridCoordinates = std::array<std::vector<double>, 3>;

GridCoordinates grid_coordinates(const CellTree& cells);

/// Splits of edge ab at cell-face crossings, keeping apart by a fraction
/// of the local cell size so that no subsegment is a sliver of a cell. An
/// edge on a wall line takes its points from the line (wall.hpp).
/// No split lies within `keep_out` of a (µm), nor within `keep_out_end`
/// of b; the nearest beyond keeps its clearance from that distance as
/// from a point there.
std::vector<int> split_edge(int ia, int ib, const CellTree& cells, const GridCoordinates& grid,
                            double clearance, PointRegistry& registry, WallLines& lines,
                            double keep_out = 0, double keep_out_end = 0);

/// The polygon's loops as 2D point lists (outer first).
std::vector<std::vector<Point2>> loops_in_plane(const PlcPolygon& polygon, const PlaneFrame& f);

/// Inside the polygon (even-odd over all loops) and farther than
/// `clearance` from every loop edge.
bool inside_with_clearance(const Point2& p, const std::vector<std::vector<Point2>>& loops,
                           double clearance);

/// Whether p is inside the closed loop or within `margin` of it.
bool near_loop(const Point2& p, const std::vector<Point2>& loop, double margin);

/// The even-odd test of p against one loop.
bool inside_loop(const Point2& p, const std::vector<Point2>& loop);

/// Points where cell edges cross the polygon (cell corners on it, for a
/// polygon lying in a cell face), away from its edges; on a wall (`line`
/// its WallLines line, else -1), one row per grid line across it.
std::vector<Vec3> interior_points(const PlcPolygon& polygon, const PlaneFrame& f,
                                  const CellTree& cells, const GridCoordinates& grid,
                                  double clearance, WallLines& lines, int line);

}  // namespace tessera::detail
