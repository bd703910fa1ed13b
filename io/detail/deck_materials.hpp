// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// [materials.NAME]: the material names the deck may use (built-in and
// defined), and the readers of a material's model parameters.
#include <string>
#include <vector>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

/// The built-in materials of device/materials.cpp, for messages.
std::vector<std::string> builtin_material_names();

/// Built-in and [materials]-defined names, sorted, each once.
std::vector<std::string> known_material_names(const DeviceDraft& draft);

/// `[materials.NAME.electrons]` or `.holes` (`key`) of `material`, if present.
void read_carrier(TableReader& material, const std::string& key, CarrierParams& params);
/// `[materials.NAME.slotboom]`, if present.
void read_slotboom(TableReader& material, SlotboomParams& params);

}  // namespace tessera::io_detail
