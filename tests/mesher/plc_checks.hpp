// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Checks that a PLC describes closed regions: per region, the polygons on
// its boundary (oriented outward from it) sum to a zero vector area, use
// every edge an even number of times, and enclose the expected volume by
// the divergence theorem. Plus: polygons are planar, separate different
// regions, and meet only at whole edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::test {

inline Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Every ring of a polygon: the outer boundary, then the holes.
inline std::vector<const std::vector<Vec3>*> rings(const PlcPolygon& p) {
  std::vector<const std::vector<Vec3>*> out{&p.vertices};
  for (const auto& h : p.holes) out.push_back(&h);
  return out;
}

/// Vector area of a polygon by the right-hand rule, holes included as given.
inline Vec3 vector_area(const PlcPolygon& p) {
  Vec3 n{0, 0, 0};
  for (const auto* ring : rings(p))
    for (size_t i = 0; i < ring->size(); ++i) {
      const Vec3 c = cross3((*ring)[i], (*ring)[(i + 1) % ring->size()]);
      for (int k = 0; k < 3; ++k) n[k] += 0.5 * c[k];
    }
  return n;
}

/// ∫ x n_x dA over the polygon, oriented by the right-hand rule (fans from
/// each ring's first vertex; signed triangles make it exact for any ring).
inline double x_flux(const PlcPolygon& p) {
  double flux = 0;
  for (const auto* ring : rings(p)) {
    const Vec3& a = ring->front();
    for (size_t i = 1; i + 1 < ring->size(); ++i) {
      const Vec3 &b = (*ring)[i], &c = (*ring)[i + 1];
      flux += 0.5 * cross3(sub(b, a), sub(c, a))[0] * (a[0] + b[0] + c[0]) / 3;
    }
  }
  return flux;
}

inline double plc_scale(const Plc& plc) {
  double s = 1;
  for (const PlcPolygon& p : plc.polygons)
    for (const Vec3& v : p.vertices)
      for (double c : v) s = std::max(s, std::abs(c));
  return s;
}

/// Whether p lies strictly inside segment ab (not at its ends).
inline bool strictly_inside_segment(const Vec3& a, const Vec3& b, const Vec3& p, double tol) {
  const Vec3 ab = sub(b, a), ap = sub(p, a);
  const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  const double t = (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2;
  if (t <= 0 || t >= 1 || p == a || p == b) return false;
  const Vec3 off = cross3(ab, ap);
  return std::sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]) / std::sqrt(len2) <= tol;
}

/// No polygon vertex lies inside an edge of another polygon.
inline void expect_conforming(const Plc& plc, double tol) {
  std::vector<Vec3> vertices;
  for (const PlcPolygon& p : plc.polygons)
    for (const auto* ring : rings(p)) vertices.insert(vertices.end(), ring->begin(), ring->end());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  long hanging = 0;
  for (const PlcPolygon& p : plc.polygons)
    for (const auto* ring : rings(p))
      for (size_t i = 0; i < ring->size(); ++i)
        for (const Vec3& v : vertices)
          if (strictly_inside_segment((*ring)[i], (*ring)[(i + 1) % ring->size()], v, tol)) {
            ++hanging;
            const Vec3 &a = (*ring)[i], &b = (*ring)[(i + 1) % ring->size()];
            ADD_FAILURE() << "vertex " << v[0] << " " << v[1] << " " << v[2] << " inside edge "
                          << a[0] << " " << a[1] << " " << a[2] << " -> " << b[0] << " " << b[1]
                          << " " << b[2];
          }
  EXPECT_EQ(hanging, 0) << "vertices inside PLC edges";
}

inline void expect_planar(const PlcPolygon& p, double tol) {
  const Vec3 n = vector_area(p);
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  ASSERT_GT(len, 0);
  for (const auto* ring : rings(p))
    for (const Vec3& v : *ring) {
      const Vec3 d = sub(v, p.vertices.front());
      EXPECT_NEAR((d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / len, 0, tol);
    }
}

/// The checks of the file comment for regions 0..n_regions-1 (-1 for the
/// outside); returns each region's volume by the divergence theorem.
inline std::vector<double> expect_closed(const Plc& plc, size_t n_regions) {
  const double scale = plc_scale(plc);
  std::vector<Vec3> area(n_regions, Vec3{0, 0, 0});
  std::vector<double> volume(n_regions, 0.0);
  std::vector<std::map<std::pair<Vec3, Vec3>, int>> edge_uses(n_regions);
  for (const PlcPolygon& p : plc.polygons) {
    EXPECT_NE(p.regions[0], p.regions[1]);
    expect_planar(p, 1e-12 * scale);
    const Vec3 n = vector_area(p);
    const double flux = x_flux(p);
    for (int side = 0; side < 2; ++side) {
      const int r = p.regions[side];
      if (r < 0) continue;
      EXPECT_LT(r, static_cast<int>(n_regions));
      if (r >= static_cast<int>(n_regions)) continue;
      // The normal points from regions[0] into regions[1]: outward of regions[0].
      const double sign = side == 0 ? 1.0 : -1.0;
      for (int k = 0; k < 3; ++k) area[r][k] += sign * n[k];
      volume[r] += sign * flux;
      for (const auto* ring : rings(p))
        for (size_t i = 0; i < ring->size(); ++i) {
          Vec3 a = (*ring)[i], b = (*ring)[(i + 1) % ring->size()];
          if (b < a) std::swap(a, b);
          ++edge_uses[r][{a, b}];
        }
    }
  }
  for (size_t r = 0; r < n_regions; ++r) {
    SCOPED_TRACE("region " + std::to_string(r));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(area[r][k], 0, 1e-12 * scale * scale);
    long odd = 0;
    for (const auto& [edge, uses] : edge_uses[r]) odd += uses % 2;
    EXPECT_EQ(odd, 0) << "edges used an odd number of times";
  }
  expect_conforming(plc, 1e-12 * scale);
  return volume;
}

/// expect_closed, and `volumes[r]` is region r's expected volume.
inline void expect_closed_regions(const Plc& plc, const std::vector<double>& volumes) {
  const std::vector<double> volume = expect_closed(plc, volumes.size());
  const double scale = plc_scale(plc);
  for (size_t r = 0; r < volumes.size(); ++r)
    EXPECT_NEAR(volume[r], volumes[r], 1e-12 * scale * scale * scale) << "region " << r;
}

/// The volume inside the device's outer boundary (the polygons facing -1).
inline double outer_volume(const Plc& plc) {
  double volume = 0;
  for (const PlcPolygon& p : plc.polygons) {
    if (p.regions[0] >= 0 && p.regions[1] < 0) volume += x_flux(p);
    if (p.regions[0] < 0 && p.regions[1] >= 0) volume -= x_flux(p);
  }
  return volume;
}

}  // namespace tessera::test
