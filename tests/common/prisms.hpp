// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Regions for the geometry tests, described in the (u, v, a) frame of an
// extrusion axis a (u, v: the other two axes in increasing order), so that
// one scenario runs along each of x, y and z.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "device/device.hpp"

namespace tessera::test {

using Polygon2 = std::vector<std::array<double, 2>>;

/// The 3D point at (u, v) in the polygon plane and a along `axis`.
inline Vec3 uva(int axis, double u, double v, double a) {
  const auto uv = polygon_axes(axis);
  Vec3 p{};
  p[uv[0]] = u;
  p[uv[1]] = v;
  p[axis] = a;
  return p;
}

inline Region prism_region(const std::string& name, const std::string& material, int axis,
                           Polygon2 polygon, double from, double to, int priority = 0) {
  const Prism prism{axis, std::move(polygon), from, to};
  return Region{name, material, prism.bounds(), prism, priority};
}

/// A box given by its (u, v, a) ranges.
inline Region box_region(const std::string& name, const std::string& material, int axis,
                         std::array<double, 2> u, std::array<double, 2> v, std::array<double, 2> a,
                         int priority = 0) {
  return Region{name, material, Box{uva(axis, u[0], v[0], a[0]), uva(axis, u[1], v[1], a[1])},
                std::nullopt, priority};
}

inline DeviceSpec device_of(std::vector<Region> regions) {
  DeviceSpec d;
  d.materials["Si"] = material_defaults("Si");
  d.materials["SiO2"] = material_defaults("SiO2");
  d.regions = std::move(regions);
  return d;
}

inline double polygon_area(const Polygon2& p) {
  double twice = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * std::abs(twice);
}

inline const Polygon2 kPentagon{{0, 0}, {2, 0}, {3, 1}, {1.5, 2}, {0, 1}};
inline const Polygon2 kLShape{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}};  // area 4
inline const Polygon2 kTrapezoid{{0, 0}, {3, 0}, {2, 1}, {1, 1}};               // area 2

}  // namespace tessera::test
