// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading one table of a deck. The reader remembers every key it was asked
// about; that list is the table's schema, so whatever else the table holds
// is an unknown key, reported with the nearest schema key as a suggestion.
// Every reader ends with report_key_problems(), once all keys were asked for.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "io/detail/deck_values.hpp"

namespace tessera::io_detail {

/// The name of the deck's root table in messages ("unknown key 'x' in the top level").
inline constexpr std::string_view kTopLevelName = "the top level";

class TableReader {
 public:
  /// `name` says which table this is in messages: "[mesh.x]", "[[region]] 'si'".
  TableReader(const ValueReader& values, const toml::table& table, std::string name);

  const std::string& name() const { return name_; }
  const toml::table& table() const { return table_; }
  const ValueReader& values() const { return values_; }
  DeckProblems& problems() const { return values_.problems(); }
  /// "'key' in NAME", for messages about one value.
  std::string describe(std::string_view key) const;
  /// The name of the sub-table under `key`: "[mesh.x]" in "[mesh]", "[device]"
  /// at the top level, else "'key' in NAME".
  std::string child_name(std::string_view key) const;

  /// The node under `key`, or null; either way `key` is part of the schema.
  const toml::node* find(std::string_view key);
  /// As find(); a missing key is reported by report_key_problems().
  const toml::node* require(std::string_view key);
  /// Asks for both keys; report_key_problems() reports it if neither is
  /// present (whether both are is for the caller to judge).
  void require_one_of(std::string_view first, std::string_view second);

  std::optional<double> number(std::string_view key, Bound bound = Bound::any);
  std::optional<double> required_number(std::string_view key, Bound bound = Bound::any);
  /// Sets `target` if the key is present and valid; leaves the default otherwise.
  void number_into(std::string_view key, double& target, Bound bound = Bound::any);
  std::optional<long> integer(std::string_view key, Bound bound = Bound::any);
  /// An integer in [lo, hi]; anything outside is reported with the range,
  /// never truncated to fit an int.
  std::optional<int> integer_in(std::string_view key, int lo, int hi);
  std::optional<std::string> string(std::string_view key);
  std::optional<std::string> required_string(std::string_view key);
  std::optional<bool> boolean(std::string_view key);
  /// Index into `allowed` of the key's word; `fallback` when the key is absent
  /// (nullopt if it is invalid).
  std::optional<std::size_t> choice(std::string_view key, const std::vector<std::string>& allowed,
                                    std::size_t fallback);
  std::optional<std::size_t> required_choice(std::string_view key,
                                             const std::vector<std::string>& allowed);

  /// A sub-table, or null if absent or not a table (the latter reported).
  const toml::table* subtable(std::string_view key);
  const toml::table* required_subtable(std::string_view key);
  /// The tables of an array of tables (`[[key]]` or `key = [{...}, ...]`).
  std::vector<const toml::table*> table_array(std::string_view key);
  /// An array, or null if absent or not an array (the latter reported).
  const toml::array* array(std::string_view key);

  /// Reports the required keys that are missing and every key of the table
  /// that no one asked about. A missing key that an unknown key is a likely
  /// misspelling of is reported once, as the misspelling.
  void report_key_problems() const;

 private:
  struct MissingKey {
    std::string key;
    std::string message;
    std::string other_key{};  ///< for require_one_of: either key would do
  };

  const ValueReader& values_;
  const toml::table& table_;
  std::string name_;
  std::vector<std::string> schema_;
  std::vector<MissingKey> missing_;
};

}  // namespace tessera::io_detail
