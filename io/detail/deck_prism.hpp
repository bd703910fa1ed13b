// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Prism values: `{ axis = "x", polygon = [[u, v], ...], range = [from, to] }`,
// a polygon in the plane of the two other axes (in increasing order: axis x
// -> (y, z), y -> (x, z), z -> (x, y)) extruded over [from, to], in µm.
#include <optional>
#include <string>

#include "device/device.hpp"
#include "io/detail/deck_table.hpp"

namespace tessera::io_detail {

/// Reads the prism under `key` of `owner` (which must be a table); nullopt
/// after a report if it is malformed: a bad axis, a polygon that is not
/// simple, a range with to <= from.
std::optional<Prism> read_prism(TableReader& owner, const std::string& key);

}  // namespace tessera::io_detail
