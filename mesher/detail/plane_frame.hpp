// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Coordinates in the plane of a PLC polygon. An axis-aligned polygon keeps
// its two in-plane coordinates exactly, so points shared with the cell grid
// project without rounding.
#include <array>
#include <cmath>

#include "mesher/detail/vec.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

struct PlaneFrame {
  Vec3 origin{}, e1{}, e2{}, normal{};
  int axis = -1;  ///< the plane's normal axis if axis-aligned, else -1

  explicit PlaneFrame(const PlcPolygon& polygon) {
    using namespace vec;
    // Newell's normal of the outer loop.
    Vec3 n{0, 0, 0};
    const auto& v = polygon.vertices;
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec3 &a = v[i], &b = v[(i + 1) % v.size()];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    normal = normalized(n);
    origin = v.front();
    for (int a = 0; a < 3; ++a)
      if (std::abs(normal[a]) > 1 - 1e-12) axis = a;
    if (axis >= 0) return;
    int least = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(normal[a]) < std::abs(normal[least])) least = a;
    Vec3 unit{0, 0, 0};
    unit[least] = 1;
    e1 = normalized(cross(normal, unit));
    e2 = cross(normal, e1);
  }

  std::array<double, 2> to_plane(const Vec3& p) const {
    if (axis >= 0) return {p[(axis + 1) % 3], p[(axis + 2) % 3]};
    const Vec3 d = vec::operator-(p, origin);
    return {vec::dot(d, e1), vec::dot(d, e2)};
  }
  /// The point of the plane at 2D coordinates x (to_plane's inverse).
  Vec3 from_plane(const std::array<double, 2>& x) const {
    if (axis >= 0) {
      Vec3 p = origin;
      p[(axis + 1) % 3] = x[0];
      p[(axis + 2) % 3] = x[1];
      return p;
    }
    return vec::operator+(origin,
                          vec::operator+(vec::operator*(x[0], e1), vec::operator*(x[1], e2)));
  }
  /// Signed distance from the plane.
  double height(const Vec3& p) const { return vec::dot(vec::operator-(p, origin), normal); }
};

}  // namespace tessera::detail
