// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// --set KEY=VALUE: replaces or adds a value in the parsed deck before it is
// validated, so an overridden value is checked like any other, and its
// problems are reported as "--set KEY: ...".
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/detail/deck_problems.hpp"

namespace tessera::io_detail {

/// Applies each override in turn (a later one wins). KEY is a dotted path
/// ("mesh.x.max_spacing"; an array element by its `name` or its 0-based
/// index: "sweep.forward.stop", "region.0.material"), or a bare name for
/// parameters.NAME. VALUE is read as TOML, else taken as a plain string.
void apply_overrides(toml::table& deck, const std::vector<std::string>& overrides,
                     DeckProblems& problems);

}  // namespace tessera::io_detail
