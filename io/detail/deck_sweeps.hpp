// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Checks shared by a [[sweep]] and its nested `outer` sweep.
#include <string>

#include "io/detail/deck_sections.hpp"
#include "io/paths.hpp"

namespace tessera::io_detail {

/// Whether `name` is a contact of the device; reported at `where` if not.
bool check_contact(TableReader& reader, const std::string& what, const std::string& name,
                   const Location& where, const DeviceSpec& device);

/// Whether `name`, the `name` key of `reader`, is a safe file name
/// (is_safe_file_name); reported at the key if not.
bool check_file_name(TableReader& reader, const std::string& name);

/// Whether the `step` of `reader` is non-zero and leads from start to stop;
/// reported at the step if not.
bool check_step(TableReader& reader, double start, double stop, double step);

/// The optional `outer = {contact, values | start, stop, step}` of `sweep`,
/// whose swept contact is `swept`, into spec.outer_contact/outer_values.
void read_outer(TableReader& sweep, const std::string& swept, const DeviceSpec& device,
                SweepSpec& spec);

}  // namespace tessera::io_detail
