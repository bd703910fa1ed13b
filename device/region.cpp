// SPDX-License-Identifier: GPL-3.0-or-later
// Region shapes and the priority rule that decides who owns an overlap.
#include "device/device.hpp"

namespace tessera {

bool Region::shape_contains(const Vec3& p, double tol_um) const {
  // `box` bounds a prism too: most points fail that cheap test first.
  if (!box.contains(p, tol_um)) return false;
  return !prism || prism->contains(p, tol_um);
}

int DeviceSpec::region_at(const Vec3& p_um) const {
  int owner = -1;
  for (size_t i = 0; i < regions.size(); ++i) {
    if (!regions[i].shape_contains(p_um, 0.0)) continue;
    // ">=": among equal priorities the later region wins, as it always has.
    if (owner < 0 || regions[i].priority >= regions[owner].priority) owner = static_cast<int>(i);
  }
  return owner;
}

}  // namespace tessera
