// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_table.hpp"

#include <algorithm>

#include "io/detail/deck_suggest.hpp"

namespace tessera::io_detail {

TableReader::TableReader(const ValueReader& values, const toml::table& table, std::string name)
    : values_(values), table_(table), name_(std::move(name)) {}

std::string TableReader::describe(std::string_view key) const {
  return "'" + std::string(key) + "' in " + name_;
}

std::string TableReader::child_name(std::string_view key) const {
  if (name_ == kTopLevelName) return "[" + std::string(key) + "]";
  const bool plain_table =
      name_.size() > 2 && name_.front() == '[' && name_[1] != '[' && name_.back() == ']';
  if (plain_table) return name_.substr(0, name_.size() - 1) + "." + std::string(key) + "]";
  return describe(key);
}

const toml::node* TableReader::find(std::string_view key) {
  if (std::find(schema_.begin(), schema_.end(), key) == schema_.end()) {
    schema_.emplace_back(key);
  }
  return table_.get(key);
}

const toml::node* TableReader::require(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) {
    missing_.push_back(
        {std::string(key), "missing required key '" + std::string(key) + "' in " + name_});
  }
  return node;
}

void TableReader::require_one_of(std::string_view first, std::string_view second) {
  const bool present = find(first) != nullptr;
  if (find(second) != nullptr || present) return;
  missing_.push_back({std::string(first),
                      "missing required key '" + std::string(first) + "' or '" +
                          std::string(second) + "' in " + name_,
                      std::string(second)});
}

std::optional<double> TableReader::number(std::string_view key, Bound bound) {
  const toml::node* node = find(key);
  return node ? values_.number(*node, describe(key), bound) : std::nullopt;
}

std::optional<double> TableReader::required_number(std::string_view key, Bound bound) {
  const toml::node* node = require(key);
  return node ? values_.number(*node, describe(key), bound) : std::nullopt;
}

void TableReader::number_into(std::string_view key, double& target, Bound bound) {
  if (std::optional<double> value = number(key, bound)) target = *value;
}

std::optional<long> TableReader::integer(std::string_view key, Bound bound) {
  const toml::node* node = find(key);
  return node ? values_.integer(*node, describe(key), bound) : std::nullopt;
}

std::optional<int> TableReader::integer_in(std::string_view key, int lo, int hi) {
  const std::optional<long> value = integer(key);
  if (!value) return std::nullopt;
  if (*value >= lo && *value <= hi) return static_cast<int>(*value);
  problems().add(*find(key), describe(key) + " must lie in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "], got " + std::to_string(*value));
  return std::nullopt;
}

std::optional<std::string> TableReader::string(std::string_view key) {
  const toml::node* node = find(key);
  return node ? values_.string(*node, describe(key)) : std::nullopt;
}

std::optional<std::string> TableReader::required_string(std::string_view key) {
  const toml::node* node = require(key);
  return node ? values_.string(*node, describe(key)) : std::nullopt;
}

std::optional<bool> TableReader::boolean(std::string_view key) {
  const toml::node* node = find(key);
  return node ? values_.boolean(*node, describe(key)) : std::nullopt;
}

std::optional<std::size_t> TableReader::choice(std::string_view key,
                                               const std::vector<std::string>& allowed,
                                               std::size_t fallback) {
  const toml::node* node = find(key);
  return node ? values_.choice(*node, describe(key), allowed) : fallback;
}

std::optional<std::size_t> TableReader::required_choice(std::string_view key,
                                                        const std::vector<std::string>& allowed) {
  const toml::node* node = require(key);
  return node ? values_.choice(*node, describe(key), allowed) : std::nullopt;
}

const toml::table* TableReader::subtable(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  if (node->is_table()) return node->as_table();
  problems().add(*node, describe(key) + ": expected a table, got " + describe_type(*node));
  return nullptr;
}

const toml::table* TableReader::required_subtable(std::string_view key) {
  if (table_.get(key) == nullptr) {
    find(key);
    missing_.push_back(
        {std::string(key), "missing required table '" + std::string(key) + "' in " + name_});
    return nullptr;
  }
  return subtable(key);
}

std::vector<const toml::table*> TableReader::table_array(std::string_view key) {
  std::vector<const toml::table*> tables;
  const toml::node* node = find(key);
  if (node == nullptr) return tables;
  const toml::array* array = node->as_array();
  if (array == nullptr) {
    const std::string hint = node->is_table() ? " (write [[" + std::string(key) +
                                                    "]], with "
                                                    "double brackets, for each element)"
                                              : "";
    problems().add(
        *node, describe(key) + ": expected an array of tables, got " + describe_type(*node) + hint);
    return tables;
  }
  for (const toml::node& element : *array) {
    if (const toml::table* table = element.as_table()) {
      tables.push_back(table);
    } else {
      problems().add(element, describe(key) + ": expected each element to be a table, got " +
                                  describe_type(element));
    }
  }
  return tables;
}

const toml::array* TableReader::array(std::string_view key) {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  if (const toml::array* array = node->as_array()) return array;
  problems().add(*node, describe(key) + ": expected an array, got " + describe_type(*node));
  return nullptr;
}

void TableReader::report_key_problems() const {
  std::vector<std::string> misspelt;  // schema keys that unknown keys resemble
  for (auto&& [key, value] : table_) {
    const std::string word(key.str());
    if (std::find(schema_.begin(), schema_.end(), word) != schema_.end()) continue;
    std::string message = "unknown key '" + word + "' in " + name_;
    if (std::optional<std::string> match = closest_match(word, schema_)) {
      message += did_you_mean_name(*match);
      misspelt.push_back(*match);
    } else {
      message += " (known keys: " + quoted_list(schema_) + ")";
    }
    problems().add(problems().locate(key, value), std::move(message));
  }
  for (const MissingKey& missing : missing_) {
    auto misspelt_key = [&misspelt](const std::string& key) {
      return !key.empty() && std::find(misspelt.begin(), misspelt.end(), key) != misspelt.end();
    };
    if (misspelt_key(missing.key) || misspelt_key(missing.other_key)) continue;
    problems().add(table_, missing.message);
  }
}

}  // namespace tessera::io_detail
