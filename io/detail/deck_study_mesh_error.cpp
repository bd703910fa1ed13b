// SPDX-License-Identifier: GPL-3.0-or-later
// [study.mesh_error]: the deck's refinement parameter, by which every
// variant is also run on a finer mesh for a Richardson estimate of its
// discretization error (docs/deck.md).
#include <cctype>

#include "io/detail/deck_study.hpp"
#include "io/detail/deck_suggest.hpp"

namespace tessera::io_detail {

namespace {

bool identifier_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

/// Whether `text` (an expression) uses the parameter `name`.
bool mentions(const std::string& text, const std::string& name) {
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool starts = at == 0 || !identifier_character(text[at - 1]);
    const std::size_t end = at + name.size();
    const bool ends = end == text.size() || !identifier_character(text[end]);
    if (starts && ends) return true;
  }
  return false;
}

/// Whether any expression under `node` uses `name`.
bool used_in(const toml::node& node, const std::string& name) {
  if (const auto* s = node.as_string()) return mentions(s->get(), name);
  if (const auto* t = node.as_table()) {
    for (auto&& [key, child] : *t)
      if (used_in(child, name)) return true;
  }
  if (const auto* a = node.as_array()) {
    for (const toml::node& child : *a)
      if (used_in(child, name)) return true;
  }
  return false;
}

/// The parameter's value; nullopt after a report.
std::optional<double> parameter_value(TableReader& table, const std::string& name,
                                      const toml::table& deck) {
  const toml::node& where = *table.find("parameter");
  std::vector<std::string> names;
  const toml::table* parameters = deck["parameters"].as_table();
  if (parameters != nullptr)
    for (auto&& [key, value] : *parameters) names.emplace_back(key.str());
  const toml::node* node = parameters != nullptr ? parameters->get(name) : nullptr;
  if (node == nullptr) {
    table.problems().add(where, table.describe("parameter") + ": the deck has no parameter '" +
                                    name + "'" + did_you_mean(name, names) +
                                    " (parameters: " + quoted_list(names) +
                                    "); name the [parameters] entry that every mesh spacing "
                                    "is divided by");
    return std::nullopt;
  }
  if (!node->is_number() && !node->is_string()) {
    table.problems().add(where, table.describe("parameter") + ": '" + name + "' is " +
                                    describe_type(*node) +
                                    ", not a number; the refined run multiplies it by 'factor'");
    return std::nullopt;
  }
  // An expression is evaluated with the deck's parameters; one that does
  // not give a number is reported where it is written.
  const std::optional<double> value = table.values().number(
      *node, "parameter '" + name + "' (the refinement of " + table.name() + ")", Bound::positive);
  if (!value) return std::nullopt;
  if (const toml::node* mesh = deck.get("mesh"); mesh == nullptr || !used_in(*mesh, name))
    table.problems().warn(where, table.describe("parameter") + ": no value in [mesh] uses '" +
                                     name +
                                     "', so the refined run meshes alike and its mesh error "
                                     "is zero; divide the spacings by it (max_spacing = \"0.2/" +
                                     name + "\")");
  return value;
}

}  // namespace

std::optional<StudyMeshError> read_study_mesh_error(TableReader& study, const toml::table& deck) {
  const toml::table* table = study.subtable("mesh_error");
  if (table == nullptr) return std::nullopt;
  TableReader reader(study.values(), *table, study.child_name("mesh_error"));
  StudyMeshError out;
  const std::optional<std::string> parameter = reader.required_string("parameter");
  bool ok = true;
  if (const auto factor = reader.number("factor")) {
    if (*factor <= 1) {
      reader.problems().add(*reader.find("factor"), reader.describe("factor") +
                                                        " must be greater than 1 (the refined "
                                                        "run's parameter is its value times "
                                                        "factor), got " +
                                                        format_number(*factor));
      ok = false;
    }
    out.factor = *factor;
  } else if (reader.find("factor") != nullptr) {
    ok = false;
  }
  if (const auto order = reader.number("order", Bound::positive)) {
    out.order = *order;
  } else if (reader.find("order") != nullptr) {
    ok = false;
  }
  reader.report_key_problems();
  if (!parameter) return std::nullopt;
  const std::optional<double> value = parameter_value(reader, *parameter, deck);
  if (!value || !ok) return std::nullopt;
  out.parameter = *parameter;
  out.value = *value;
  return out;
}

}  // namespace tessera::io_detail
