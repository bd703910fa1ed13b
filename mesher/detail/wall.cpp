// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/wall.hpp"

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

std::optional<Wall> as_wall(const PlcPolygon& polygon, const PlaneFrame& f) {
  if (f.axis >= 0 || !polygon.holes.empty()) return std::nullopt;
  for (int a = 0; a < 3; ++a) {
    std::set<Vec3> ends;
    for (Vec3 v : polygon.vertices) {
      v[a] = 0;
      ends.insert(v);
    }
    if (ends.size() == 2) return Wall{a, *ends.begin(), *ends.rbegin()};
  }
  return std::nullopt;
}

}  // namespace tessera::detail
