// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Plane geometry in doubles for prism cross-sections: enough to check a
// polygon and to locate a point, not to build anything exact (the mesher
// does that with exact arithmetic).
#include <array>
#include <string>
#include <vector>

namespace tessera::detail {

using Point2 = std::array<double, 2>;

/// Twice the signed area (positive for counterclockwise vertices).
double twice_signed_area(const std::vector<Point2>& polygon);

/// Whether closed segments ab and cd come within `tol` of each other.
bool segments_touch(const Point2& a, const Point2& b, const Point2& c, const Point2& d, double tol);

/// Whether p is strictly inside (even-odd rule); points on an edge may go
/// either way, so callers test the boundary first.
bool inside_polygon(const std::vector<Point2>& polygon, const Point2& p);

/// The larger of the polygon's extent and its largest coordinate (1 if
/// both are 0): the scale of its rounding errors.
double polygon_scale(const std::vector<Point2>& polygon);

/// A coordinate for messages: "0.5", "2", "1e-06".
std::string format_coordinate(double x);

}  // namespace tessera::detail
