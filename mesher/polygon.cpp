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

namespace {

/// Twice the vector area of a closed ring (Newell's method).
Vec3 newell(const std::vector<Vec3>& ring) {
  Vec3 sum{0, 0, 0};
  for (size_t i = 0; i < ring.size(); ++i) sum = sum + cross(ring[i], ring[(i + 1) % ring.size()]);
  return sum;
}

/// Crossing test in the plane of the two kept axes: flips `inside` once per
/// ring edge crossed by the ray from p along +u.
void cross_ring(const std::vector<Vec3>& v, const Vec3& p, int u, int w, bool& inside) {
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i][w] > p[w]) != (v[j][w] > p[w])) {
      const double x = v[j][u] + (p[w] - v[j][w]) * (v[i][u] - v[j][u]) / (v[i][w] - v[j][w]);
      if (p[u] < x) inside = !inside;
    }
  }
}

bool on_ring(const std::vector<Vec3>& v, const Vec3& p, double tol) {
  for (size_t i = 0; i < v.size(); ++i)
    if (on_segment(v[i], v[(i + 1) % v.size()], p, tol) >= 0) return true;
  return false;
}

}  // namespace

PolygonGeometry polygon_geometry(const PlcPolygon& polygon) {
  PolygonGeometry g;
  const auto& v = polygon.vertices;
  g.lo = g.hi = v.front();
  for (const Vec3& a : v)
    for (int k = 0; k < 3; ++k) {
      g.lo[k] = std::min(g.lo[k], a[k]);
      g.hi[k] = std::max(g.hi[k], a[k]);
    }
  const Vec3 outer = newell(v);
  // Holes may run either way round: subtract their areas, not their vectors.
  g.area = 0.5 * norm(outer);
  for (const auto& hole : polygon.holes) g.area -= 0.5 * norm(newell(hole));
  g.normal = normalized(outer);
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
  // Hole boundaries belong to the polygon, hole interiors do not.
  if (on_ring(polygon.vertices, p, tol)) return true;
  for (const auto& hole : polygon.holes)
    if (on_ring(hole, p, tol)) return true;
  const int u = (g.drop_axis + 1) % 3, w = (g.drop_axis + 2) % 3;
  bool inside = false;
  cross_ring(polygon.vertices, p, u, w, inside);
  for (const auto& hole : polygon.holes) cross_ring(hole, p, u, w, inside);
  return inside;
}

}  // namespace tessera::detail
