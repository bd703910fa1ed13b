// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The "2.5D" view of a device that build_plc works on: every region is a
// cross-section polygon in the plane of the two axes other than one common
// extrusion axis, extruded over a range along it. Boxes are rectangles.
#include <array>
#include <vector>

#include "device/device.hpp"

namespace tessera::detail {

struct Section {
  std::vector<std::array<double, 2>> polygon;  ///< (u, v), µm
  double lo = 0, hi = 0;                       ///< µm along the axis
  int priority = 0;
};

struct Extrusion {
  int axis = 2;
  std::array<int, 2> uv{0, 1};    ///< the polygon axes, see polygon_axes()
  std::vector<Section> sections;  ///< one per region, in region order
};

/// The axis is that of the prisms, or z without any. Throws GeometryError
/// when prisms are extruded along different axes.
Extrusion extrusion_of(const DeviceSpec& device);

}  // namespace tessera::detail
