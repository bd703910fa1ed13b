// SPDX-License-Identifier: GPL-3.0-or-later
#include "device/device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "device/detail/polygon2d.hpp"

namespace tessera {

bool Box::contains(const Vec3& p, double tol_um) const {
  for (int k = 0; k < 3; ++k)
    if (p[k] < lo[k] - tol_um || p[k] > hi[k] + tol_um) return false;
  return true;
}

double Box::volume() const {
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

bool boxes_touch(const Box& a, const Box& b) {
  for (int axis = 0; axis < 3; ++axis) {
    const double scale = std::max({1.0, std::fabs(a.lo[axis]), std::fabs(a.hi[axis]),
                                   std::fabs(b.lo[axis]), std::fabs(b.hi[axis])});
    const double tolerance = 1e-9 * scale;
    if (a.hi[axis] < b.lo[axis] - tolerance || b.hi[axis] < a.lo[axis] - tolerance) return false;
  }
  return true;
}

namespace {

/// Distance from coordinate x to the interval [lo, hi] (0 inside).
double distance_outside(double x, double lo, double hi) {
  if (x < lo) return lo - x;
  if (x > hi) return x - hi;
  return 0.0;
}

double decay(ProfileShape shape, double d, double length) {
  if (d <= 0.0) return 1.0;
  if (shape == ProfileShape::uniform || length <= 0.0) return 0.0;
  const double s = d / length;
  return shape == ProfileShape::gaussian ? std::exp(-s * s) : std::erfc(s);
}

}  // namespace

double DopingProfile::evaluate(const Vec3& p) const {
  double value = peak;
  for (int k = 0; k < 3; ++k) {
    const double d = distance_outside(p[k], window.lo[k], window.hi[k]);
    value *= decay(shape, d, k == depth_axis ? depth : lateral);
    if (value == 0.0) break;
  }
  return value;
}

Doping DeviceSpec::doping_at(const Vec3& p, int region) const {
  Doping d;
  if (material_of(region).kind != MaterialKind::semiconductor) return d;
  for (const DopingProfile& profile : doping) {
    if (!profile.region.empty() && profile.region != regions[region].name) continue;
    const double c = profile.evaluate(p);
    (profile.species == DopingSpecies::donor ? d.donors : d.acceptors) += c;
  }
  return d;
}

const Material& DeviceSpec::material_of(int region) const {
  const auto it = materials.find(regions.at(region).material);
  if (it == materials.end())
    throw GeometryError("region '" + regions[region].name + "': material '" +
                        regions[region].material + "' is not defined");
  return it->second;
}

int DeviceSpec::region_index(const std::string& region_name) const {
  for (size_t i = 0; i < regions.size(); ++i)
    if (regions[i].name == region_name) return static_cast<int>(i);
  return -1;
}

Box DeviceSpec::bounds() const {
  Box b;
  const double inf = std::numeric_limits<double>::infinity();
  b.lo = {inf, inf, inf};
  b.hi = {-inf, -inf, -inf};
  for (const Region& r : regions)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], r.box.lo[k]);
      b.hi[k] = std::max(b.hi[k], r.box.hi[k]);
    }
  return b;
}

namespace {

/// Throws GeometryError if the region's prism is not a simple polygon over
/// a non-empty range, or if its box is not the prism's bounding box.
void validate_prism(const Region& r) {
  const Prism& prism = *r.prism;
  const std::string what = "region '" + r.name + "': prism ";
  if (prism.axis < 0 || prism.axis > 2)
    throw GeometryError(what + "axis must be 0, 1 or 2 (x, y or z), got " +
                        std::to_string(prism.axis));
  if (!(prism.from < prism.to))
    throw GeometryError(what + "range along " + std::string(1, char('x' + prism.axis)) +
                        " must have from < to, got [" + detail::format_coordinate(prism.from) +
                        ", " + detail::format_coordinate(prism.to) + "]");
  if (const std::string problem = simple_polygon_problem(prism.polygon); !problem.empty())
    throw GeometryError(what + "polygon " + problem);
  const Box b = prism.bounds();
  if (b.lo != r.box.lo || b.hi != r.box.hi)
    throw GeometryError("region '" + r.name + "': box is not the bounding box of its prism");
}

}  // namespace

void DeviceSpec::validate() const {
  if (regions.empty()) throw GeometryError("the device has no region");
  if (!(temperature > 0.0)) throw GeometryError("temperature must be > 0 K");
  for (size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    if (r.prism) validate_prism(r);
    for (int k = 0; k < 3; ++k)
      if (!(r.box.hi[k] > r.box.lo[k]))
        throw GeometryError("region '" + r.name + "': box is empty along " +
                            std::string(1, char('x' + k)));
    material_of(static_cast<int>(i));
  }
  for (const Contact& c : contacts) {
    const MaterialKind wanted =
        c.kind == ContactKind::gate ? MaterialKind::insulator : MaterialKind::semiconductor;
    bool touches = false;
    for (size_t i = 0; i < regions.size(); ++i)
      touches = touches || (material_of(static_cast<int>(i)).kind == wanted &&
                            boxes_touch(c.box, regions[i].box));
    if (!touches)
      throw GeometryError("contact '" + c.name + "' touches no " +
                          (c.kind == ContactKind::gate ? "insulator" : "semiconductor") +
                          " region");
  }
  for (const InterfaceCharge& q : interface_charges)
    for (const std::string& r : {q.region_a, q.region_b})
      if (region_index(r) < 0)
        throw GeometryError("interface charge names unknown region '" + r + "'");
}

}  // namespace tessera
