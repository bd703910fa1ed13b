// SPDX-License-Identifier: GPL-3.0-or-later
// Prisms (polygons extruded along an axis): containment, bounds, and the
// checks that make a polygon simple.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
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

bool adjacent_edges(size_t i, size_t j, size_t n) {
  return (i + 1) % n == j || (j + 1) % n == i;
}

std::string touch_problem(const std::vector<Point2>& polygon, size_t a, size_t b, double tol) {
  const size_t n = polygon.size();
  if (a == b || adjacent_edges(a, b, n)) return "";
  if (!detail::segments_touch(polygon[a], polygon[(a + 1) % n], polygon[b], polygon[(b + 1) % n],
                              tol))
    return "";
  return "intersects itself: " + edge_name(std::min(a, b), n) + " and " +
         edge_name(std::max(a, b), n) + " touch or cross";
}

/// Shamos and Hoey's sweep: the edges that the sweep line crosses, kept in
/// their order along it; an edge is tested against its neighbours there
/// when the line reaches it, and the two it separated against each other
/// when the line leaves it. Before the line reaches the first touch or
/// crossing, that pair is side by side, so n log n for any polygon. The
/// line sweeps the polygon turned by 0.5 rad (edges of rectangles are not
/// parallel to it); the touches are tested on the polygon itself.
std::string crossing_of_neighbours(const std::vector<Point2>& polygon, double tol) {
  const size_t n = polygon.size();
  const double c = std::cos(0.5), s = std::sin(0.5);
  std::vector<Point2> turned(n);
  for (size_t i = 0; i < n; ++i)
    turned[i] = {c * polygon[i][0] + s * polygon[i][1], -s * polygon[i][0] + c * polygon[i][1]};
  auto left = [&](size_t e) { return std::min(turned[e], turned[(e + 1) % n]); };
  auto right = [&](size_t e) { return std::max(turned[e], turned[(e + 1) % n]); };
  double x = 0;  // where the sweep line is
  auto slope = [&](size_t e) {
    const Point2 l = left(e), r = right(e);
    return r[0] > l[0] ? (r[1] - l[1]) / (r[0] - l[0]) : HUGE_VAL;
  };
  auto height = [&](size_t e) {
    const Point2 l = left(e), r = right(e);
    return r[0] > l[0] ? l[1] + (r[1] - l[1]) * ((x - l[0]) / (r[0] - l[0])) : l[1];
  };
  // Only an edge entering is compared (std::set compares the new key with
  // the others), at the line's place: by height, then by which rises faster.
  auto below = [&](size_t a, size_t b) {
    const double ha = height(a), hb = height(b);
    if (ha != hb) return ha < hb;
    const double sa = slope(a), sb = slope(b);
    return sa != sb ? sa < sb : a < b;
  };
  std::set<size_t, decltype(below)> on_line(below);
  std::vector<std::set<size_t, decltype(below)>::iterator> place(n);
  struct Event {
    Point2 at;
    bool enters;  // leaving first at a point: its successor enters where it left
    size_t edge;
  };
  std::vector<Event> events;
  events.reserve(2 * n);
  for (size_t e = 0; e < n; ++e) {
    events.push_back({left(e), true, e});
    events.push_back({right(e), false, e});
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.at != b.at) return a.at < b.at;
    if (a.enters != b.enters) return !a.enters;
    return a.edge < b.edge;
  });
  for (const Event& event : events) {
    x = event.at[0];
    if (!event.enters) {
      const auto it = place[event.edge];
      const auto after = std::next(it);
      if (it != on_line.begin() && after != on_line.end())
        if (std::string p = touch_problem(polygon, *std::prev(it), *after, tol); !p.empty())
          return p;
      on_line.erase(it);
      continue;
    }
    const auto it = on_line.insert(event.edge).first;
    place[event.edge] = it;
    // Two on each side: an edge within tol may lie beyond one that is not.
    auto up = it, down = it;
    for (int k = 0; k < 2; ++k) {
      if (up != on_line.end() && ++up != on_line.end())
        if (std::string p = touch_problem(polygon, *it, *up, tol); !p.empty()) return p;
      if (down != on_line.begin())
        if (std::string p = touch_problem(polygon, *it, *--down, tol); !p.empty()) return p;
    }
  }
  return "";
}

/// A sweep along u: edges sorted by their smallest u, each tested only
/// against the edges whose u-range it overlaps (within tol): about n log n
/// when few edges overlap in u. Many long edges side by side (a comb's
/// teeth) would make it n^2; past 32 tests an edge, the neighbours' sweep
/// decides instead.
std::string crossing(const std::vector<Point2>& polygon, double tol) {
  const size_t n = polygon.size();
  const size_t budget = 32 * n + 1024;
  size_t tests = 0;
  auto lo = [&](size_t e) { return std::min(polygon[e][0], polygon[(e + 1) % n][0]); };
  auto hi = [&](size_t e) { return std::max(polygon[e][0], polygon[(e + 1) % n][0]); };
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return lo(a) != lo(b) ? lo(a) < lo(b) : a < b; });
  std::vector<size_t> active;
  for (size_t e : order) {
    const double start = lo(e) - tol;
    active.erase(
        std::remove_if(active.begin(), active.end(), [&](size_t a) { return hi(a) < start; }),
        active.end());
    if ((tests += active.size()) > budget) return crossing_of_neighbours(polygon, tol);
    for (size_t a : active)
      if (std::string problem = touch_problem(polygon, a, e, tol); !problem.empty()) return problem;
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
