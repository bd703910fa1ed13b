// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/centre_repair.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "mesher/detail/checks.hpp"
#include "mesher/detail/vec.hpp"

namespace tessera::detail {

namespace {

using namespace vec;

/// Where, as a fraction of the way from a to b, the segment crosses the
/// triangle (Möller–Trumbore), if it does; a segment in the triangle's
/// plane does not cross it.
std::optional<double> crossing(const Vec3& a, const Vec3& b, const Vec3& p0, const Vec3& p1,
                               const Vec3& p2) {
  const Vec3 d = b - a, e1 = p1 - p0, e2 = p2 - p0;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  if (std::abs(det) <= 1e-12 * norm(d) * norm(e1) * norm(e2)) return std::nullopt;
  const Vec3 s = a - p0;
  const double u = dot(s, h) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = cross(s, e1);
  const double v = dot(d, q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = dot(e2, q) / det;
  if (t < 0 || t > 1) return std::nullopt;
  return t;
}

/// Axis-aligned boxes of the boundary triangles, to skip most of them.
struct TriangleBox {
  Vec3 lo, hi;
};

bool overlaps(const TriangleBox& box, const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (std::max(a[k], b[k]) < box.lo[k] || std::min(a[k], b[k]) > box.hi[k]) return false;
  return true;
}

}  // namespace

std::vector<PolygonPoint> centre_repair_points(const Mesh& mesh,
                                               const BoundaryTriangulation& boundary) {
  std::vector<TriangleBox> boxes;
  for (const Tri& t : boundary.triangles) {
    TriangleBox box{boundary.points[t[0]], boundary.points[t[0]]};
    for (int v : t)
      for (int k = 0; k < 3; ++k) {
        box.lo[k] = std::min(box.lo[k], boundary.points[v][k]);
        box.hi[k] = std::max(box.hi[k], boundary.points[v][k]);
      }
    boxes.push_back(box);
  }
  std::set<int> chosen;
  std::vector<PolygonPoint> out;
  for (const CentreOutside& c : centres_outside(mesh)) {
    int first = -1;
    double nearest = 2;
    for (size_t t = 0; t < boundary.triangles.size(); ++t) {
      if (!overlaps(boxes[t], c.from, c.centre)) continue;
      const Tri& tri = boundary.triangles[t];
      const auto s = crossing(c.from, c.centre, boundary.points[tri[0]], boundary.points[tri[1]],
                              boundary.points[tri[2]]);
      if (s && *s > 1e-9 && *s < nearest) {
        nearest = *s;
        first = static_cast<int>(t);
      }
    }
    if (first < 0 || !chosen.insert(first).second) continue;
    const Tri& tri = boundary.triangles[first];
    const Vec3 x =
        circumcenter(boundary.points[tri[0]], boundary.points[tri[1]], boundary.points[tri[2]]);
    out.push_back({boundary.triangle_polygon[first], x});
  }
  return out;
}

}  // namespace tessera::detail
