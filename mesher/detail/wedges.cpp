// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/wedges.hpp"

#include <cmath>

#include "mesher/detail/vec.hpp"

namespace tessera::detail {

using namespace vec;

namespace {

/// The unit normal of a face pointing into `region`, or nothing if the
/// face does not bound it. Normals point from regions[0] into regions[1].
std::optional<Vec3> normal_into(const PlcPolygon& p, const PlaneFrame& f, int region) {
  if (p.regions[1] == region) return f.normal;
  if (p.regions[0] == region) return -1.0 * f.normal;
  return std::nullopt;
}

}  // namespace

std::optional<WedgeAngle> sharp_wedge(const PlcPolygon& a, const PlaneFrame& fa, const Vec3& into_a,
                                      const PlcPolygon& b, const PlaneFrame& fb, const Vec3& into_b,
                                      double below_degrees) {
  const double limit = std::cos(below_degrees * M_PI / 180);
  for (int region : a.regions) {
    if (region < 0) continue;
    const auto na = normal_into(a, fa, region), nb = normal_into(b, fb, region);
    if (!na || !nb) continue;
    // The region lies between the faces if each face's inward normal
    // points towards the other face.
    if (dot(*na, into_b) <= 0 || dot(*nb, into_a) <= 0) continue;
    const double c = dot(into_a, into_b);
    if (c <= limit) continue;
    return WedgeAngle{region, std::acos(std::min(1.0, c))};
  }
  return std::nullopt;
}

std::vector<double> wedge_rows(double longest_subsegment, double radians, double cell_size,
                               double reach) {
  constexpr int kMaxRows = 64;  // a bound for angles near zero
  // A prism between rows r and r' keeps its circumcentre inside the wedge
  // while r' >= r / cos(angle).
  const double ratio = 1.02 / std::cos(radians);
  std::vector<double> rows;
  for (double r = std::exp2(std::ceil(std::log2(longest_subsegment)));
       r <= reach && rows.size() < kMaxRows;
       r = std::max(r * ratio, std::min(2 * r, r + cell_size))) {
    rows.push_back(r);
    if (r * std::sin(radians) >= cell_size) break;
  }
  return rows;
}

}  // namespace tessera::detail
