// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_suggest.hpp"

#include <algorithm>
#include <cctype>

namespace tessera::io_detail {

namespace {

char lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

/// How many edits still look like a typo rather than a different word.
std::size_t plausible_typo_distance(std::size_t length) {
  // Any one-letter name is one edit from any other: only case can be a typo.
  if (length <= 1) return 0;
  if (length <= 3) return 1;
  if (length <= 7) return 2;
  return 3;
}

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  if (prefix.size() > text.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (lower(text[i]) != lower(prefix[i])) return false;
  }
  return true;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  // Three rows suffice: a transposition looks two rows back.
  std::vector<std::size_t> two_back(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        current[j] = std::min(current[j], two_back[j - 2] + 1);
      }
    }
    two_back.swap(previous);
    previous.swap(current);
  }
  return previous[m];
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = plausible_typo_distance(word.size()) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  if (best) return best;
  // A shortened key ("tau" for "tau_srh") is far in edits but plain to see.
  for (const std::string& candidate : candidates) {
    if (word.size() >= 3 && starts_with_ignoring_case(candidate, word)) return candidate;
  }
  return std::nullopt;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> match = closest_match(word, candidates);
  return match ? did_you_mean_name(*match) : std::string();
}

std::string did_you_mean_name(std::string_view name) {
  return "; did you mean '" + std::string(name) + "'?";
}

std::string quoted_list(const std::vector<std::string>& words) {
  if (words.empty()) return "none";
  // A message stays readable however many names a deck defines.
  constexpr std::size_t kShown = 24;
  std::string list;
  for (std::size_t i = 0; i < words.size() && i < kShown; ++i) {
    if (!list.empty()) list += ", ";
    list += "'" + words[i] + "'";
  }
  if (words.size() > kShown) list += " and " + std::to_string(words.size() - kShown) + " more";
  return list;
}

}  // namespace tessera::io_detail
