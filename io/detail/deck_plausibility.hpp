// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Physical plausibility of a deck that read without problems: values the
// models do not support are problems (with the valid range), values that
// are legal but do nothing or look mistyped are warnings.
#include <toml++/toml.h>

#include "io/deck.hpp"
#include "io/detail/deck_problems.hpp"

namespace tessera::io_detail {

void check_plausibility(const toml::table& root, const Deck& deck, DeckProblems& problems);

}  // namespace tessera::io_detail
