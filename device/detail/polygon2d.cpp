// SPDX-License-Identifier: GPL-3.0-or-later
#include "device/detail/polygon2d.hpp"

#include "device/device.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tessera::detail {

namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

int sign(double x) {
  return (x > 0) - (x < 0);
}

}  // namespace

double twice_signed_area(const std::vector<Point2>& polygon) {
  double sum = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    sum += a[0] * b[1] - a[1] * b[0];
  }
  return sum;
}

bool segments_touch(const Point2& a, const Point2& b, const Point2& c, const Point2& d,
                    double tol) {
  // A proper crossing has each segment's ends strictly on both sides of the other.
  if (sign(cross(a, b, c)) * sign(cross(a, b, d)) < 0 &&
      sign(cross(c, d, a)) * sign(cross(c, d, b)) < 0)
    return true;
  // Otherwise the closest approach is at one of the four ends.
  return std::min({distance_to_segment(a, c, d), distance_to_segment(b, c, d),
                   distance_to_segment(c, a, b), distance_to_segment(d, a, b)}) <= tol;
}

bool inside_polygon(const std::vector<Point2>& polygon, const Point2& p) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const double x = b[0] + (p[1] - b[1]) * (a[0] - b[0]) / (a[1] - b[1]);
      if (p[0] < x) inside = !inside;
    }
  }
  return inside;
}

double polygon_scale(const std::vector<Point2>& polygon) {
  double scale = 0.0;
  for (int k = 0; k < 2; ++k) {
    const auto [lo, hi] =
        std::minmax_element(polygon.begin(), polygon.end(),
                            [k](const Point2& a, const Point2& b) { return a[k] < b[k]; });
    if (lo == polygon.end()) continue;
    scale = std::max({scale, (*hi)[k] - (*lo)[k], std::fabs((*lo)[k]), std::fabs((*hi)[k])});
  }
  return scale > 0 ? scale : 1.0;
}

std::string format_coordinate(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

}  // namespace tessera::detail

namespace tessera {

double distance_to_segment(const detail::Point2& p, const detail::Point2& a,
                           const detail::Point2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p[0] - (a[0] + t * dx), ey = p[1] - (a[1] + t * dy);
  return std::sqrt(ex * ex + ey * ey);  // not hypot: µm-scale values cannot overflow, and it is hot
}

}  // namespace tessera
