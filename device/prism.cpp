// SPDX-License-Identifier: GPL-3.0-or-later
// Prisms (polygons extruded along an axis): containment, bounds, and the
// checks that make a polygon simple.
#include <algorithm>
#include <cmath>
#include <string>

#include "device/detail/polygon2d.hpp"
#include "device/device.hpp"

namespace tessera {

namespace {

using detail::Point2;

std::string describe_point(const Point2& p) {
  return "(" + detail::format_coordinate(p[0]) + ", " + detail::format_coordinate(p[1]) + ")";
}

std::string edge_name(size_t k, size_t n) {
  return "edge " + std::to_string(k + 1) + " (vertex " + std::to_string(k + 1) + " to " +
         std::to_string((k + 1) % n + 1) + ")";
}

/// Sorted, so that a polygon of 1e5 vertices is checked in n log n.
std::string repeated_vertex(const std::vector<Point2>& polygon) {
  std::vector<size_t> order(polygon.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return polygon[a] != polygon[b] ? polygon[a] < polygon[b] : a < b;
  });
  for (size_t k = 1; k < order.size(); ++k)
    if (polygon[order[k - 1]] == polygon[order[k]])
      return "vertices " + std::to_string(order[k - 1] + 1) + " and " +
             std::to_string(order[k] + 1) + " are the same point " +
             describe_point(polygon[order[k]]);
  return "";
}

/// Adjacent edges a-b and b-c overlap beyond b when one end lies on the
/// other edge: the boundary runs back over itself.
std::string fold(const std::vector<Point2>& polygon, double tol) {
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Point2& a = polygon[(k + n - 1) % n];
    const Point2& b = polygon[k];
    const Point2& c = polygon[(k + 1) % n];
    if (distance_to_segment(c, a, b) <= tol || distance_to_segment(a, b, c) <= tol)
      return "folds back on itself at vertex " + std::to_string(k + 1) + " " + describe_point(b);
  }
  return "";
}

bool adjacent_edges(size_t i, size_t j, size_t n) { return (i + 1) % n == j || (j + 1) % n == i; }

/// A sweep along u: edges sorted by their smallest u, each tested only
/// against the edges whose u-range it overlaps (within tol), so a polygon
/// of many short edges is checked in about n log n, not n^2.
std::string crossing(const std::vector<Point2>& polygon, double tol) {
  const size_t n = polygon.size();
  auto lo = [&](size_t e) { return std::min(polygon[e][0], polygon[(e + 1) % n][0]); };
  auto hi = [&](size_t e) { return std::max(polygon[e][0], polygon[(e + 1) % n][0]); };
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return lo(a) != lo(b) ? lo(a) < lo(b) : a < b;
  });
  std::vector<size_t> active;
  for (size_t e : order) {
    const double start = lo(e) - tol;
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](size_t a) { return hi(a) < start; }),
                 active.end());
    for (size_t a : active) {
      if (adjacent_edges(a, e, n)) continue;
      if (detail::segments_touch(polygon[a], polygon[(a + 1) % n], polygon[e], polygon[(e + 1) % n],
                                 tol))
        return "intersects itself: " + edge_name(std::min(a, e), n) + " and " +
               edge_name(std::max(a, e), n) + " touch or cross";
    }
    active.push_back(e);
  }
  return "";
}

}  // namespace

std::array<int, 2> polygon_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {0, 2};
  return {0, 1};
}

bool Prism::contains(const Vec3& p, double tol_um) const {
  if (p[axis] < from - tol_um || p[axis] > to + tol_um) return false;
  const auto [u, v] = polygon_axes(axis);
  const Point2 q{p[u], p[v]};
  for (size_t i = 0; i < polygon.size(); ++i)
    if (distance_to_segment(q, polygon[i], polygon[(i + 1) % polygon.size()]) <= tol_um)
      return true;
  return detail::inside_polygon(polygon, q);
}

Box Prism::bounds() const {
  Box box;
  const auto [u, v] = polygon_axes(axis);
  box.lo[axis] = from;
  box.hi[axis] = to;
  if (polygon.empty()) return box;
  box.lo[u] = box.hi[u] = polygon.front()[0];
  box.lo[v] = box.hi[v] = polygon.front()[1];
  for (const Point2& p : polygon) {
    box.lo[u] = std::min(box.lo[u], p[0]);
    box.hi[u] = std::max(box.hi[u], p[0]);
    box.lo[v] = std::min(box.lo[v], p[1]);
    box.hi[v] = std::max(box.hi[v], p[1]);
  }
  return box;
}

std::string simple_polygon_problem(const std::vector<std::array<double, 2>>& polygon) {
  if (polygon.size() < 3)
    return "has " + std::to_string(polygon.size()) + " vertices; a polygon needs at least 3";
  if (std::string problem = repeated_vertex(polygon); !problem.empty()) return problem;
  // Rounding of deck values is relative to the coordinates, hence the scale.
  const double scale = detail::polygon_scale(polygon);
  const double tol = 1e-9 * scale;
  const bool flat = std::fabs(detail::twice_signed_area(polygon)) <= 1e-12 * scale * scale;
  const std::string folded = fold(polygon, tol);
  const std::string crossed = folded.empty() ? crossing(polygon, tol) : "";
  // Collinear vertices fold; a figure eight has zero signed area but crosses.
  if (flat && crossed.empty()) return "has zero area";
  return folded.empty() ? crossed : folded;
}

}  // namespace tessera
