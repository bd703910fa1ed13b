// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Box values: `{ x = [lo, hi], y = [lo, hi], z = [lo, hi] }`, in µm.
#include <optional>
#include <string>

#include "device/device.hpp"
#include "io/detail/deck_table.hpp"

namespace tessera::io_detail {

enum class BoxShape {
  solid,        ///< hi > lo on every axis (regions)
  may_be_flat,  ///< hi >= lo (contacts, doping windows)
};

/// Reads the box under `key` of `owner`; nullopt (after a report) if it is
/// absent and `required`, or malformed.
std::optional<Box> read_box(TableReader& owner, const std::string& key, BoxShape shape,
                            bool required);

/// "x = [0, 1], y = [0, 1], z = [0, 1]", for messages.
std::string describe_box(const Box& box);

}  // namespace tessera::io_detail
