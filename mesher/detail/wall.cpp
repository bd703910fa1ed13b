// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/wall.hpp"

#include "mesher/detail/vec.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace tessera::detail {

Vec3 crossing_point(Vec3 a, Vec3 b, int axis, double coordinate) {
  if (b < a) std::swap(a, b);
  const double s = (coordinate - a[axis]) / (b[axis] - a[axis]);
  Vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = a[k] == b[k] ? a[k] : a[k] + s * (b[k] - a[k]);
  p[axis] = coordinate;
  return p;
}

namespace {

/// Whether c lies on the line through a and b (relative tolerance).
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 x{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  return x[0] * x[0] + x[1] * x[1] + x[2] * x[2] <= 1e-24 * uu * ww;
}

Vec3 across(Vec3 v, int axis) {
  v[axis] = 0;
  return v;
}

}  // namespace

std::optional<Wall> as_wall(const PlcPolygon& polygon, const PlaneFrame& f) {
  if (f.axis >= 0 || !polygon.holes.empty()) return std::nullopt;
  for (int a = 0; a < 3; ++a) {
    std::set<Vec3> ends;
    for (const Vec3& v : polygon.vertices) ends.insert(across(v, a));
    if (ends.size() < 2) continue;
    // Collinear points in lexicographic order: the first and last are the ends.
    const Vec3 p = *ends.begin(), q = *ends.rbegin();
    if (std::all_of(ends.begin(), ends.end(), [&](const Vec3& x) { return collinear(p, q, x); }))
      return Wall{a, p, q};
  }
  return std::nullopt;
}

WallLines::WallLines(const Plc& plc, const std::vector<PlaneFrame>& frames, double quantum)
    : quantum_(quantum), of_polygon_(plc.polygons.size(), -1) {
  for (size_t p = 0; p < plc.polygons.size(); ++p) {
    const auto w = as_wall(plc.polygons[p], frames[p]);
    if (!w) continue;
    int line = -1;
    for (size_t l = 0; l < lines_.size() && line < 0; ++l)
      if (lines_[l].wall.axis == w->axis && on_line(lines_[l], w->p) && on_line(lines_[l], w->q))
        line = static_cast<int>(l);
    if (line < 0) {
      line = static_cast<int>(lines_.size());
      lines_.push_back({*w, {}});
    }
    Wall& lw = lines_[line].wall;
    lw.p = std::min({lw.p, w->p, w->q});
    lw.q = std::max({lw.q, w->p, w->q});
    of_polygon_[p] = line;
  }
  for (size_t p = 0; p < plc.polygons.size(); ++p) {
    if (of_polygon_[p] < 0) continue;
    Line& line = lines_[of_polygon_[p]];
    for (const Vec3& v : plc.polygons[p].vertices)
      for (int k = 0; k < 3; ++k)
        if (k != line.wall.axis)
          line.known.emplace(std::make_pair(k, vec::quantized(v[k], quantum_)),
                             vec::quantized(across(v, line.wall.axis), quantum_));
  }
}

bool WallLines::on_line(const Line& line, Vec3 x) const {
  return collinear(line.wall.p, line.wall.q, across(x, line.wall.axis));
}

int WallLines::of_edge(const Vec3& a, const Vec3& b) const {
  for (size_t l = 0; l < lines_.size(); ++l) {
    const int axis = lines_[l].wall.axis;
    if (a[axis] != b[axis]) continue;
    if (on_line(lines_[l], a) && on_line(lines_[l], b)) return static_cast<int>(l);
  }
  return -1;
}

Vec3 WallLines::point(int line, int key, double value, double along) {
  Line& l = lines_[line];
  auto it = l.known.find({key, value});
  if (it == l.known.end())
    it = l.known
             .emplace(std::make_pair(key, value),
                      vec::quantized(crossing_point(l.wall.p, l.wall.q, key, value), quantum_))
             .first;
  Vec3 x = it->second;
  x[l.wall.axis] = along;
  return x;
}

}  // namespace tessera::detail
