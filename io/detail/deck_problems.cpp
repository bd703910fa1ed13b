// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_problems.hpp"

#include <algorithm>
#include <tuple>

namespace tessera::io_detail {

DeckProblems::DeckProblems(std::string deck_path) : deck_path_(std::move(deck_path)) {}

void DeckProblems::mark_from_override(const toml::node& node, const std::string& key) {
  override_keys_[&node] = key;
  if (const toml::table* table = node.as_table()) {
    for (auto&& [child_key, child] : *table) mark_from_override(child, key);
  } else if (const toml::array* array = node.as_array()) {
    for (const toml::node& child : *array) mark_from_override(child, key);
  }
}

Location DeckProblems::locate(const toml::node& node) const {
  if (auto found = override_keys_.find(&node); found != override_keys_.end()) {
    return Location{found->second, 0, 0};
  }
  const toml::source_position& begin = node.source().begin;
  return Location{{}, static_cast<int>(begin.line), static_cast<int>(begin.column)};
}

Location DeckProblems::locate(const toml::key& key, const toml::node& value) const {
  // A key created by --set has no position of its own; its value knows.
  if (override_keys_.count(&value) != 0 || !key.source().begin) return locate(value);
  const toml::source_position& begin = key.source().begin;
  return Location{{}, static_cast<int>(begin.line), static_cast<int>(begin.column)};
}

void DeckProblems::add(const Location& where, std::string message) {
  // The same mistake reached along two paths is reported once.
  for (const Problem& problem : problems_) {
    if (problem.message == message && problem.where.override_key == where.override_key &&
        problem.where.line == where.line && problem.where.column == where.column) {
      return;
    }
  }
  problems_.push_back(Problem{where, std::move(message)});
}

void DeckProblems::add_for_override(const std::string& key, std::string message) {
  add(Location{key, 0, 0}, std::move(message));
}

std::string DeckProblems::format(const Problem& problem) const {
  const Location& where = problem.where;
  if (!where.override_key.empty()) return "--set " + where.override_key + ": " + problem.message;
  if (where.line <= 0) return deck_path_ + ": " + problem.message;
  return deck_path_ + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " +
         problem.message;
}

void DeckProblems::warn(const toml::node& where, std::string message) {
  warnings_.push_back({locate(where), "warning: " + std::move(message)});
}

std::vector<std::string> DeckProblems::formatted_warnings() const {
  std::vector<std::string> lines;
  for (const Problem& warning : warnings_) lines.push_back(format(warning));
  return lines;
}

std::vector<std::string> DeckProblems::formatted() const {
  std::vector<const Problem*> order;
  for (const Problem& problem : problems_) order.push_back(&problem);
  auto rank = [](const Problem* p) {
    return std::make_tuple(p->where.override_key.empty(), p->where.line, p->where.column);
  };
  // Overrides keep the order they were found in (rank ties), the file
  // problems follow it line by line.
  std::stable_sort(order.begin(), order.end(), [&](const Problem* a, const Problem* b) {
    if (!a->where.override_key.empty() && !b->where.override_key.empty()) return false;
    return rank(a) < rank(b);
  });
  std::vector<std::string> lines;
  for (const Problem* problem : order) lines.push_back(format(*problem));
  return lines;
}

}  // namespace tessera::io_detail
