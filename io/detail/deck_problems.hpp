// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The problems found in a deck, each tied to where the offending value came
// from: a line and column of the deck file, or the --set override that
// supplied it. They are collected rather than thrown one by one, so that a
// user sees every mistake in a single run.
#include <string>
#include <unordered_map>
#include <vector>

#include <toml++/toml.h>

namespace tessera::io_detail {

/// Where a value came from.
struct Location {
  std::string override_key;  ///< non-empty: from `--set override_key=...`
  int line = 0;              ///< in the deck file; 0 when unknown
  int column = 0;
};

class DeckProblems {
 public:
  explicit DeckProblems(std::string deck_path);

  /// Remembers that `node`, and everything inside it, came from `--set key`.
  void mark_from_override(const toml::node& node, const std::string& key);

  Location locate(const toml::node& node) const;
  /// A key's own position (its value may be far away, on a later line).
  Location locate(const toml::key& key, const toml::node& value) const;

  void add(const Location& where, std::string message);
  void add(const toml::node& where, std::string message) { add(locate(where), std::move(message)); }
  void add_for_override(const std::string& key, std::string message);
  /// Legal but suspicious input: reported, not refused (`--strict` refuses it).
  void warn(const toml::node& where, std::string message);

  const std::string& deck_path() const { return deck_path_; }
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }

  /// One line per problem, "DECK:LINE:COL: message" or "--set KEY: message":
  /// overrides first, in the order given, then in the order of the file.
  std::vector<std::string> formatted() const;
  /// The warnings, formatted alike with "warning: " before the message.
  std::vector<std::string> formatted_warnings() const;

 private:
  struct Problem {
    Location where;
    std::string message;
  };
  std::string format(const Problem& problem) const;

  std::string deck_path_;
  std::unordered_map<const toml::node*, std::string> override_keys_;
  std::vector<Problem> problems_;
  std::vector<Problem> warnings_;
};

}  // namespace tessera::io_detail
