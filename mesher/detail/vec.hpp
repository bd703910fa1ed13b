// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small 3-vector arithmetic on tessera::Vec3.
#include <algorithm>
#include <cmath>

#include "device/device.hpp"

namespace tessera::vec {

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm2(const Vec3& a) {
  return dot(a, a);
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : a;
}
inline Vec3 midpoint(const Vec3& a, const Vec3& b) {
  return 0.5 * (a + b);
}

/// x rounded to a multiple of q (a power of two: exact).
inline double quantized(double x, double q) {
  return std::nearbyint(x / q) * q;
}
inline Vec3 quantized(const Vec3& a, double q) {
  return {quantized(a[0], q), quantized(a[1], q), quantized(a[2], q)};
}

/// The coordinate quantum of the boundary-first mesher: a power of two so
/// fine that every multiple of it within 8 times the device's largest
/// coordinate is a double. With every boundary point, cell plane and layer
/// offset on that lattice, a point plus an offset is exact, so a stack's
/// columns are exact translates and any two of them exactly coplanar.
inline double coordinate_quantum(const Box& bounds) {
  double m = 1e-300;
  for (int a = 0; a < 3; ++a) m = std::max({m, std::abs(bounds.lo[a]), std::abs(bounds.hi[a])});
  return std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(m))) - 50);
}

}  // namespace tessera::vec
