// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/polygon.hpp"

#include <algorithm>
#include <cmath>

#include "mesher/detail/vec.hpp"

namespace tessera::detail {

using namespace vec;

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * norm(cross(b - a, c - a));
}

PolygonGeometry polygon_geometry(const PlcPolygon& polygon) {
  PolygonGeometry g;
  Vec3 newell{0, 0, 0};
  const auto& v = polygon.vertices;
  g.lo = g.hi = v.front();
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec3& a = v[i];
    const Vec3& b = v[(i + 1) % v.size()];
    newell = newell + cross(a, b);
    for (int k = 0; k < 3; ++k) {
      g.lo[k] = std::min(g.lo[k], a[k]);
      g.hi[k] = std::max(g.hi[k], a[k]);
    }
  }
  g.area = 0.5 * norm(newell);
  g.normal = normalized(newell);
  g.offset = dot(g.normal, v.front());
  g.drop_axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(g.normal[k]) > std::abs(g.normal[g.drop_axis])) g.drop_axis = k;
  return g;
}

double on_segment(const Vec3& a, const Vec3& b, const Vec3& p, double tol) {
  const Vec3 ab = b - a;
  const double len2 = norm2(ab);
  if (len2 == 0) return -1;
  const double t = dot(p - a, ab) / len2;
  const double slack = tol / std::sqrt(len2);
  if (t < -slack || t > 1 + slack) return -1;
  return norm(p - (a + t * ab)) <= tol ? std::clamp(t, 0.0, 1.0) : -1;
}

bool on_polygon(const PlcPolygon& polygon, const PolygonGeometry& g, const Vec3& p, double tol) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < g.lo[k] - tol || p[k] > g.hi[k] + tol) return false;
  if (std::abs(dot(g.normal, p) - g.offset) > tol) return false;
  const auto& v = polygon.vertices;
  for (size_t i = 0; i < v.size(); ++i)
    if (on_segment(v[i], v[(i + 1) % v.size()], p, tol) >= 0) return true;
  // Crossing test in the plane of the two kept axes.
  const int u = (g.drop_axis + 1) % 3, w = (g.drop_axis + 2) % 3;
  bool inside = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i][w] > p[w]) != (v[j][w] > p[w])) {
      const double x = v[j][u] + (p[w] - v[j][w]) * (v[i][u] - v[j][u]) / (v[i][w] - v[j][w]);
      if (p[u] < x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace tessera::detail
