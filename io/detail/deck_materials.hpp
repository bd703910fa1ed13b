// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Material names the deck may use: the built-in ones and those it defines.
#include <string>
#include <vector>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

/// The built-in materials of device/materials.cpp, for messages.
std::vector<std::string> builtin_material_names();

/// Built-in and [materials]-defined names, sorted, each once.
std::vector<std::string> known_material_names(const DeviceDraft& draft);

}  // namespace tessera::io_detail
