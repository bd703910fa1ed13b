// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The [study] section (docs/deck.md): the parameters a study varies, their
// combination into variants and the quantity it tabulates.
#include <optional>
#include <vector>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

/// The [study] section, expanded into variants, or nullopt without one.
std::optional<StudySpec> read_study(TableReader& root, const DeviceSpec& device,
                                    const std::vector<SweepSpec>& sweeps);

/// The `[[study.parameter]]` tables, each with its values; a parameter
/// whose values came with a problem is left out. `deck` is the deck's
/// tree, whose [parameters] a bare name must be one of.
std::vector<StudyParameter> read_study_parameters(TableReader& study, const toml::table& deck);

/// Every variant of `parameters`, zipped or as the grid (the first varying
/// slowest). Reports, at the [study] table, too many variants, zipped
/// lists of different lengths and folder names that are too long or repeat.
std::vector<StudyVariant> expand_study(TableReader& study,
                                       const std::vector<StudyParameter>& parameters, bool zip);

/// `quantity = {sweep, contact, at, name}`; nullopt when absent or wrong.
std::optional<StudyQuantity> read_study_quantity(TableReader& study, const DeviceSpec& device,
                                                 const std::vector<SweepSpec>& sweeps);

/// `[study.mesh_error]`: the refinement parameter, a name of the deck's
/// [parameters] whose value (evaluated) it must hold, the factor and the
/// order; nullopt when absent or wrong.
std::optional<StudyMeshError> read_study_mesh_error(TableReader& study, const toml::table& deck);

}  // namespace tessera::io_detail
