// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Planar polygon geometry for the PLC checks.
#include "mesher/mesher.hpp"

namespace tessera::detail {

struct PolygonGeometry {
  Vec3 normal{};  ///< unit
  double offset = 0;
  double area = 0;    ///< outer area minus the holes' areas
  Vec3 lo{}, hi{};    ///< bounding box
  int drop_axis = 0;  ///< axis dropped to test containment in 2D
};

PolygonGeometry polygon_geometry(const PlcPolygon& polygon);

/// True if p lies on the polygon (its plane, inside or on its boundary or a
/// hole's boundary, not inside a hole).
bool on_polygon(const PlcPolygon& polygon, const PolygonGeometry& g, const Vec3& p, double tol);

/// Parameter t of p on segment ab if p lies on it within tol, else a negative number.
double on_segment(const Vec3& a, const Vec3& b, const Vec3& p, double tol);

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace tessera::detail
