// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/cell_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace tessera::detail {

using namespace vec;

namespace {

/// The points where segment ab crosses faces of the cells it meets, as
/// (parameter, axis, plane coordinate, local cell size).
struct Crossing {
  double t;
  int axis;
  double coordinate;
  double size;
};

std::vector<Crossing> cell_crossings(const Vec3& a, const Vec3& b, const CellTree& cells) {
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(a[k], b[k]);
    hi[k] = std::max(a[k], b[k]);
  }
  std::vector<Crossing> out;
  for (int leaf : cells.leaves_touching(lo, hi)) {
    const Cell& c = cells.leaves()[leaf];
    const double size = c.smallest_side();
    for (int k = 0; k < 3; ++k) {
      if (a[k] == b[k]) continue;
      for (double plane : {c.lo[k], c.hi[k]}) {
        const double t = (plane - a[k]) / (b[k] - a[k]);
        if (!(t > 0 && t < 1)) continue;
        bool inside = true;
        for (int m = 0; m < 3 && inside; ++m) {
          if (m == k) continue;
          const double x = a[m] + t * (b[m] - a[m]);
          const double tol = 1e-12 * (1 + std::abs(x));
          inside = x >= c.lo[m] - tol && x <= c.hi[m] + tol;
        }
        if (inside) out.push_back({t, k, plane, size});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) { return x.t < y.t; });
  return out;
}

/// The leaves that meet the polygon's bounding box.
std::vector<int> leaves_under(const PlcPolygon& polygon, const CellTree& cells) {
  Vec3 lo = polygon.vertices.front(), hi = lo;
  for (const Vec3& v : polygon.vertices)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
  return cells.leaves_touching(lo, hi);
}

/// The grid coordinate within tol of x, if any, else x; `grid` sorted.
double snap_to_grid(double x, const std::vector<double>& grid, double tol) {
  const auto it = std::lower_bound(grid.begin(), grid.end(), x - tol);
  return it != grid.end() && *it <= x + tol ? *it : x;
}

constexpr std::array<std::array<int, 2>, 12> kCellEdges{{{0, 1},
                                                         {2, 3},
                                                         {4, 5},
                                                         {6, 7},
                                                         {0, 2},
                                                         {1, 3},
                                                         {4, 6},
                                                         {5, 7},
                                                         {0, 4},
                                                         {1, 5},
                                                         {2, 6},
                                                         {3, 7}}};

Vec3 corner(const Cell& c, int m) {
  return {m & 1 ? c.hi[0] : c.lo[0], m & 2 ? c.hi[1] : c.lo[1], m & 4 ? c.hi[2] : c.lo[2]};
}

/// Two rows of a wall closer than this fraction of the wall's smallest
/// cell side are one row (wall_points).
constexpr double kRowSnap = 0.1;

double smallest_side(const CellTree& cells, const std::vector<int>& leaves) {
  double side = std::numeric_limits<double>::max();
  for (int leaf : leaves) side = std::min(side, cells.leaves()[leaf].smallest_side());
  return side;
}

/// The wall's points with its rows (positions along pq) thinned so that
/// none is nearer than `gap` to the one before: where a cell corner lies
/// just off the wall, the grid lines through it cross the wall in two rows
/// a hair apart, and every triangle between them would be a sliver.
std::vector<Vec3> without_close_rows(const std::set<Vec3>& points, const Wall& w, double gap) {
  Vec3 along = w.q - w.p;
  along[w.axis] = 0;
  along = vec::normalized(along);
  std::map<double, std::vector<Vec3>> rows;
  for (const Vec3& x : points) {
    Vec3 d = x - w.p;
    d[w.axis] = 0;
    rows[vec::dot(d, along)].push_back(x);
  }
  std::vector<Vec3> kept;
  double last = -std::numeric_limits<double>::max();
  for (const auto& [s, row] : rows) {
    if (s - last < gap) continue;
    kept.insert(kept.end(), row.begin(), row.end());
    last = s;
  }
  return kept;
}

/// Where the cell edges not along the wall's axis cross the wall, each
/// crossing computed from the wall's own segment so that the points of a
/// row (one grid line across the wall) share their position exactly.
std::vector<Vec3> wall_points(const PlcPolygon& polygon, const PlaneFrame& f, const Wall& w,
                              const CellTree& cells, const GridCoordinates& grid, double clearance,
                              WallLines& lines, int line) {
  const auto loops = loops_in_plane(polygon, f);
  const std::vector<int> leaves = leaves_under(polygon, cells);
  std::set<Vec3> found;
  for (int leaf : leaves) {
    const Cell& c = cells.leaves()[leaf];
    const double size = c.smallest_side();
    for (int k = 0; k < 3; ++k) {
      const int m = 3 - w.axis - k;  // the edge runs along k at a fixed m
      if (k == w.axis || w.p[m] == w.q[m]) continue;
      for (double along_axis : {c.lo[w.axis], c.hi[w.axis]})
        for (double fixed : {c.lo[m], c.hi[m]}) {
          Vec3 a = w.p, b = w.q;
          a[w.axis] = b[w.axis] = along_axis;
          if (fixed < std::min(a[m], b[m]) || fixed > std::max(a[m], b[m])) continue;
          Vec3 x = lines.point(line, m, fixed, along_axis);
          const double tol = 1e-12 * (1 + std::abs(x[k]));
          if (x[k] < c.lo[k] - tol || x[k] > c.hi[k] + tol) continue;
          // On a grid plane (a corner of this cell or, mid-edge, of a smaller
          // neighbour): exactly on it, so that the corner is this point.
          x[k] = snap_to_grid(x[k], grid[k], tol);
          if (inside_with_clearance(f.to_plane(x), loops, clearance * size)) found.insert(x);
        }
    }
  }
  return without_close_rows(found, w, smallest_side(cells, leaves) * kRowSnap);
}

}  // namespace

GridCoordinates grid_coordinates(const CellTree& cells) {
  GridCoordinates grid;
  for (const Cell& c : cells.leaves())
    for (int k = 0; k < 3; ++k) {
      grid[k].push_back(c.lo[k]);
      grid[k].push_back(c.hi[k]);
    }
  for (auto& g : grid) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }
  return grid;
}

std::vector<int> split_edge(int ia, int ib, const CellTree& cells, const GridCoordinates& grid,
                            double clearance, PointRegistry& registry, WallLines& lines,
                            double keep_out, double keep_out_end) {
  const int line = lines.of_edge(registry.at(ia), registry.at(ib));
  const Vec3 a = registry.at(ia), b = registry.at(ib);
  const double length = norm(b - a);
  std::vector<Crossing> crossings = cell_crossings(a, b, cells);
  std::vector<int> chain{ia};
  double last_t = std::min(1.0, keep_out / length), last_size = cells.local_size(a);
  const double end_size = cells.local_size(b);
  for (size_t i = 0; i < crossings.size(); ++i) {
    // Crossings at one parameter (a cell edge or corner, several faces):
    // one point, exact in every crossed plane.
    const Crossing& c = crossings[i];
    if (i + 1 < crossings.size() && crossings[i + 1].t - c.t < 1e-12) continue;
    // Where it also meets a grid plane (a cell corner or edge), exactly on
    // it, as the wall's own points are (wall_points).
    Vec3 p = line >= 0 ? lines.point(line, c.axis, c.coordinate, a[lines.wall(line).axis])
                       : crossing_point(a, b, c.axis, c.coordinate);
    for (int k = 0; k < 3; ++k)
      if (k != c.axis && a[k] != b[k])
        p[k] = snap_to_grid(p[k], grid[k], 1e-12 * (1 + std::abs(p[k])));
    for (size_t j = i; j > 0 && c.t - crossings[j - 1].t < 1e-12; --j)
      p[crossings[j - 1].axis] = crossings[j - 1].coordinate;
    if (c.t <= last_t && chain.size() == 1) continue;  // kept out
    if ((1 - c.t) * length <= keep_out_end) continue;
    const double gap = (c.t - last_t) * length;
    const double to_end = (1 - c.t) * length - keep_out_end;
    if (gap < clearance * std::min(c.size, last_size)) continue;
    if (to_end < clearance * std::min(c.size, end_size)) continue;
    chain.push_back(registry.add(p));
    last_t = c.t;
    last_size = c.size;
  }
  chain.push_back(ib);
  return chain;
}

std::vector<std::vector<Point2>> loops_in_plane(const PlcPolygon& polygon, const PlaneFrame& f) {
  std::vector<std::vector<Point2>> loops(1);
  for (const Vec3& v : polygon.vertices) loops[0].push_back(f.to_plane(v));
  for (const auto& hole : polygon.holes) {
    loops.emplace_back();
    for (const Vec3& v : hole) loops.back().push_back(f.to_plane(v));
  }
  return loops;
}

namespace {

/// One scan of a loop: the even-odd parity of p, and whether p lies within
/// `margin` of an edge (the scan stops there; parity is then unused).
struct LoopScan {
  bool inside = false;
  bool near = false;
};

LoopScan scan_loop(const Point2& p, const std::vector<Point2>& loop, double margin) {
  LoopScan s;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Point2 &a = loop[i], &b = loop[(i + 1) % loop.size()];
    if (distance_to_segment(p, a, b) <= margin) {
      s.near = true;
      return s;
    }
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const double x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
      if (x > p[0]) s.inside = !s.inside;
    }
  }
  return s;
}

}  // namespace

bool inside_with_clearance(const Point2& p, const std::vector<std::vector<Point2>>& loops,
                           double clearance) {
  bool inside = false;
  for (const auto& loop : loops) {
    const LoopScan s = scan_loop(p, loop, clearance);
    if (s.near) return false;
    inside ^= s.inside;
  }
  return inside;
}

std::vector<Vec3> interior_points(const PlcPolygon& polygon, const PlaneFrame& f,
                                  const CellTree& cells, const GridCoordinates& grid,
                                  double clearance, WallLines& lines, int line) {
  if (const auto wall = as_wall(polygon, f); wall && line >= 0)
    return wall_points(polygon, f, *wall, cells, grid, clearance, lines, line);
  const auto loops = loops_in_plane(polygon, f);
  std::set<Vec3> found;
  for (int leaf : leaves_under(polygon, cells)) {
    const Cell& c = cells.leaves()[leaf];
    const double size = c.smallest_side();
    const double tol = 1e-12 * (1 + norm(c.hi));
    std::array<double, 8> h;
    for (int m = 0; m < 8; ++m) {
      h[m] = f.axis >= 0 ? corner(c, m)[f.axis] - f.origin[f.axis] : f.height(corner(c, m));
      if (std::abs(h[m]) <= tol) h[m] = 0;
    }
    if (*std::min_element(h.begin(), h.end()) > 0 || *std::max_element(h.begin(), h.end()) < 0)
      continue;
    for (const auto& [i, j] : kCellEdges) {
      Vec3 p;
      if (h[i] == 0)
        p = corner(c, i);
      else if (h[j] == 0)
        p = corner(c, j);
      else if ((h[i] < 0) != (h[j] < 0)) {
        const Vec3 a = corner(c, i), b = corner(c, j);
        p = a + (h[i] / (h[i] - h[j])) * (b - a);
      } else
        continue;
      if (found.count(p)) continue;
      if (inside_with_clearance(f.to_plane(p), loops, clearance * size)) found.insert(p);
    }
  }
  return {found.begin(), found.end()};
}

bool near_loop(const Point2& p, const std::vector<Point2>& loop, double margin) {
  const LoopScan s = scan_loop(p, loop, margin);
  return s.near || s.inside;
}

bool inside_loop(const Point2& p, const std::vector<Point2>& loop) {
  return scan_loop(p, loop, -1).inside;
}

}  // namespace tessera::detail
