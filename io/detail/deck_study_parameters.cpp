// SPDX-License-Identifier: GPL-3.0-or-later
// [[study.parameter]]: a --set key and its values, listed or as a ramp.
// Each value becomes part of a folder name and a --set argument, so it is
// checked here, at the value, before anything runs.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "io/detail/curve_columns.hpp"
#include "io/detail/deck_study.hpp"
#include "io/detail/deck_suggest.hpp"
#include "io/detail/deck_sweeps.hpp"
#include "io/paths.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kRampKeys{"start", "stop", "step"};

/// Characters that may appear in a folder name (the value may begin with
/// '-' or '.' since a label and '-' always precede it).
bool folder_name_characters(const std::string& text) {
  return !text.empty() && is_safe_file_name("v" + text.substr(0, kMaxFileNameLength - 1));
}

std::string folder_rule() {
  return "made of the characters A-Z a-z 0-9 _ - . + (it becomes part of the variant's folder "
         "name)";
}

/// A value's folder-name text and its TOML text for --set; nullopt after
/// a report.
std::optional<std::pair<std::string, std::string>> value_text(const toml::node& node,
                                                              TableReader& parameter,
                                                              const std::string& what) {
  std::string text, toml_text;
  if (const auto* i = node.as_integer()) {
    text = toml_text = std::to_string(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) {
      parameter.problems().add(node, what + " " + describe_non_finite(f->get(), ""));
      return std::nullopt;
    }
    text = toml_text = format_number(f->get());
  } else if (const auto* b = node.as_boolean()) {
    text = toml_text = b->get() ? "true" : "false";
  } else if (const auto* s = node.as_string()) {
    // Quoted, so that "1e16" stays a string (an expression) and "true" a word.
    text = s->get();
    toml_text = "\"" + text + "\"";
  } else {
    parameter.problems().add(
        node, what + ": expected a number, a string or true/false, got " + describe_type(node));
    return std::nullopt;
  }
  if (!folder_name_characters(text)) {
    parameter.problems().add(node, what + ": \"" + text + "\" must be " + folder_rule());
    return std::nullopt;
  }
  return std::make_pair(text, toml_text);
}

bool read_listed(TableReader& parameter, StudyParameter& out) {
  const toml::array* array = parameter.array("values");
  if (array == nullptr) return false;
  const std::string what = parameter.describe("values");
  if (array->empty()) {
    parameter.problems().add(*array, what + " is empty; list at least one value");
    return false;
  }
  bool ok = true;
  for (const toml::node& node : *array) {
    const auto text = value_text(node, parameter, what);
    if (!text) {
      ok = false;
      continue;
    }
    if (std::find(out.values.begin(), out.values.end(), text->first) != out.values.end()) {
      parameter.problems().add(node, what + ": " + text->first + " is listed twice");
      ok = false;
      continue;
    }
    out.values.push_back(text->first);
    out.set_values.push_back(text->second);
  }
  return ok;
}

/// start, stop, step by the rules of a sweep; each value rounded to the 12
/// digits the CSVs print, so that 0.1 + 2*0.1 is named 0.3.
bool read_ramp(TableReader& parameter, StudyParameter& out) {
  const std::optional<double> start = parameter.required_number("start");
  const std::optional<double> stop = parameter.required_number("stop");
  const std::optional<double> step = parameter.required_number("step");
  if (!start || !stop || !step || !check_step(parameter, *start, *stop, *step)) return false;
  SweepSpec ramp;
  ramp.start = *start;
  ramp.stop = *stop;
  ramp.step = *step;
  for (double v : sweep_values(ramp)) {
    const std::string text = format_number(std::stod(detail::format_number(v)));
    if (!out.values.empty() && out.values.back() == text) continue;
    out.values.push_back(text);
    out.set_values.push_back(text);
  }
  return true;
}

bool read_values(TableReader& parameter, StudyParameter& out) {
  const bool listed = parameter.table().contains("values");
  bool ramp = false;
  for (const std::string& key : kRampKeys) ramp = ramp || parameter.table().contains(key);
  if (listed && ramp) {
    for (const std::string& key : kRampKeys) parameter.find(key);  // known keys, misplaced
    parameter.find("values");
    parameter.problems().add(
        parameter.table(),
        parameter.name() + ": give either 'values' or 'start', 'stop' and 'step', not both");
    return false;
  }
  if (ramp) return read_ramp(parameter, out);
  if (listed) return read_listed(parameter, out);
  // Reported by report_key_problems, once with a misspelt 'values'.
  parameter.require_one_of("values", "start");
  return false;
}

/// A --set key: a parameter of the deck, or a dotted path ("sweep.iv.stop").
bool check_name(TableReader& parameter, const std::string& name, const toml::table& deck) {
  const toml::node& node = *parameter.find("name");
  const std::string what = parameter.describe("name");
  const bool well_formed =
      !name.empty() && name.front() != '.' && name.back() != '.' &&
      name.find("..") == std::string::npos && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
      });
  if (!well_formed) {
    parameter.problems().add(node, what + ": '" + name +
                                       "' is not a --set key; give a parameter's name (Na) or "
                                       "a dotted deck path (sweep.forward.stop)");
    return false;
  }
  // A dotted path is checked when each variant's deck is loaded.
  if (name.find('.') != std::string::npos) return true;
  std::vector<std::string> names;
  if (const toml::table* parameters = deck["parameters"].as_table()) {
    if (parameters->contains(name)) return true;
    for (auto&& [key, value] : *parameters) names.emplace_back(key.str());
  }
  parameter.problems().add(node, what + ": the deck has no parameter '" + name + "'" +
                                     did_you_mean(name, names) +
                                     " (parameters: " + quoted_list(names) +
                                     "); a study varies a parameter of [parameters] or a dotted "
                                     "deck path");
  return false;
}

}  // namespace

std::vector<StudyParameter> read_study_parameters(TableReader& study, const toml::table& deck) {
  std::vector<StudyParameter> parameters;
  for (const toml::table* table : study.table_array("parameter")) {
    TableReader parameter(study.values(), *table, element_label("study.parameter", *table));
    StudyParameter out;
    const std::optional<std::string> name = parameter.required_string("name");
    const std::optional<std::string> label = parameter.string("label");
    bool ok = read_values(parameter, out);
    parameter.report_key_problems();
    if (!name || !check_name(parameter, *name, deck)) continue;
    out.name = *name;
    out.label = label.value_or(*name);
    if (label && !is_safe_file_name(*label)) {
      parameter.problems().add(*parameter.find("label"),
                               parameter.describe("label") + ": '" + *label +
                                   "' stands for the parameter in folder names, so it must be " +
                                   safe_file_name_rule());
      ok = false;
    }
    for (const StudyParameter& earlier : parameters) {
      if (earlier.name == out.name || earlier.label == out.label) {
        parameter.problems().add(*parameter.find(earlier.name == out.name ? "name" : "label"),
                                 parameter.name() + ": '" + earlier.label +
                                     "' names an earlier parameter of the study too");
        ok = false;
      }
    }
    if (ok) parameters.push_back(std::move(out));
  }
  return parameters;
}

}  // namespace tessera::io_detail
