// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// "Did you mean" suggestions for misspelt keys, names and enum values.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera::io_detail {

/// Optimal-string-alignment distance (insertions, deletions, substitutions
/// and adjacent transpositions), ignoring ASCII case.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, if it is close enough to be a plausible
/// typo of it, or else one that `word` abbreviates ("tau" for "tau_srh").
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" for the closest candidate, or "" when none is close.
/// Every message that suggests a name ends its clause this way.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'NAME'?": the suggestion itself, for a caller that has
/// chosen the name (or needs the match for more than the message).
std::string did_you_mean_name(std::string_view name);

/// "'a', 'b', 'c'" (or "none" when empty).
std::string quoted_list(const std::vector<std::string>& words);

}  // namespace tessera::io_detail
