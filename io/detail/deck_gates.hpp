// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The work function of a [[contact]]: given as a number, or taken from the
// gate's material (degenerate polysilicon of the device's semiconductor, or
// a metal whose work function the deck states).
#include <optional>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

/// Reads `work_function` and `gate_material` of `contact`, whose kind is
/// `kind` (nullopt: its type was invalid, already reported). Returns a
/// gate's work function in eV; nullopt after a report, or when it depends on
/// a material that came with a problem of its own. For an ohmic contact the
/// two keys are errors.
std::optional<double> read_work_function(TableReader& contact, std::optional<ContactKind> kind,
                                         const DeviceDraft& draft);

}  // namespace tessera::io_detail
