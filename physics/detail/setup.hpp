// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "physics/physics.hpp"

namespace tessera::detail {

/// Fills the model's surface normals (nearest semiconductor/insulator
/// interface, by distance along semiconductor edges) and least-squares
/// gradient stencils, for the field normal to the interface.
void setup_surface_field(const DeviceSpec& device, DeviceModel& model);

}  // namespace tessera::detail
