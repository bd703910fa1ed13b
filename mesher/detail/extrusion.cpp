// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/extrusion.hpp"

#include <string>

namespace tessera::detail {

namespace {

std::string axis_name(int axis) {
  return std::string(1, char('x' + axis));
}

/// The common axis of every prism (z if there is none).
int common_axis(const DeviceSpec& device) {
  int first = -1;
  for (size_t i = 0; i < device.regions.size(); ++i) {
    const Region& r = device.regions[i];
    if (!r.prism) continue;
    if (first < 0) {
      first = static_cast<int>(i);
    } else if (r.prism->axis != device.regions[first].prism->axis) {
      const Region& f = device.regions[first];
      throw GeometryError("regions '" + f.name + "' (along " + axis_name(f.prism->axis) +
                          ") and '" + r.name + "' (along " + axis_name(r.prism->axis) +
                          ") are prisms extruded along different axes; mixed extrusion axes "
                          "are not supported");
    }
  }
  return first < 0 ? 2 : device.regions[first].prism->axis;
}

Section box_section(const Box& box, int axis, std::array<int, 2> uv) {
  const auto [u, v] = uv;
  Section s;
  s.polygon = {{box.lo[u], box.lo[v]},
               {box.hi[u], box.lo[v]},
               {box.hi[u], box.hi[v]},
               {box.lo[u], box.hi[v]}};
  s.lo = box.lo[axis];
  s.hi = box.hi[axis];
  return s;
}

}  // namespace

Extrusion extrusion_of(const DeviceSpec& device) {
  Extrusion e;
  e.axis = common_axis(device);
  e.uv = polygon_axes(e.axis);
  for (const Region& r : device.regions) {
    Section s;
    if (r.prism) {
      s.polygon = r.prism->polygon;
      s.lo = r.prism->from;
      s.hi = r.prism->to;
    } else {
      s = box_section(r.box, e.axis, e.uv);
    }
    s.priority = r.priority;
    e.sections.push_back(std::move(s));
  }
  return e;
}

}  // namespace tessera::detail
