// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_values.hpp"

#include <charconv>
#include <cmath>

#include "io/detail/deck_suggest.hpp"
#include "io/detail/expressions.hpp"

namespace tessera::io_detail {

std::string describe_type(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), end);
}

std::string describe_non_finite(double value, const std::string& expression) {
  std::string text = "is not finite (";
  if (!expression.empty()) text += "\"" + expression + "\" gives ";
  return text + format_number(value) + ")";
}

std::string unknown_parameter_message(const std::string& name, const std::string& expression,
                                      const std::vector<std::string>& defined) {
  std::string message = "unknown parameter '" + name + "' in \"" + expression + "\"";
  const std::string suggestion = did_you_mean(name, defined);
  if (!suggestion.empty()) return message + suggestion;
  return message + " (parameters: " + quoted_list(defined) + ")";
}

ValueReader::ValueReader(DeckProblems& problems, const ParameterValues& parameters)
    : problems_(problems), parameters_(parameters) {}

std::optional<double> ValueReader::evaluate(const toml::node& node, const std::string& text,
                                            const std::string& what) const {
  std::vector<std::string> names;
  try {
    names = expression_names(text);
  } catch (const ExpressionError& error) {
    problems_.add(node, what + ": " + error.what());
    return std::nullopt;
  }
  bool usable = true;
  for (const std::string& name : names) {
    if (parameters_.is_defined(name)) {
      // A failed parameter was reported where it is defined; say nothing here.
      usable = usable && parameters_.failed.count(name) == 0;
      continue;
    }
    problems_.add(node,
                  what + ": " + unknown_parameter_message(name, text, parameters_.defined_names()));
    usable = false;
  }
  if (!usable) return std::nullopt;
  try {
    return evaluate_expression(text, parameters_.values);
  } catch (const ExpressionError& error) {
    problems_.add(node, what + ": " + error.what());
    return std::nullopt;
  }
}

bool ValueReader::check_bound(const toml::node& node, double value, const std::string& what,
                              Bound bound) const {
  const char* requirement = nullptr;
  switch (bound) {
    case Bound::any:
      break;
    case Bound::positive:
      requirement = value > 0 ? nullptr : "> 0";
      break;
    case Bound::non_negative:
      requirement = value >= 0 ? nullptr : ">= 0";
      break;
    case Bound::at_least_one:
      requirement = value >= 1 ? nullptr : ">= 1";
      break;
  }
  if (requirement == nullptr) return true;
  std::string message = what + " must be " + requirement + ", got " + format_number(value);
  if (const auto* text = node.as_string()) message += " (from \"" + text->get() + "\")";
  problems_.add(node, std::move(message));
  return false;
}

std::optional<double> ValueReader::number(const toml::node& node, const std::string& what,
                                          Bound bound) const {
  std::optional<double> value;
  std::string expression;
  if (node.is_number()) {
    value = node.value<double>();
  } else if (const auto* text = node.as_string()) {
    expression = text->get();
    value = evaluate(node, expression, what);
    if (!value) return std::nullopt;
  } else {
    problems_.add(node,
                  what + ": expected a number or an expression string, got " + describe_type(node));
    return std::nullopt;
  }
  if (!std::isfinite(*value)) {
    problems_.add(node, what + " " + describe_non_finite(*value, expression));
    return std::nullopt;
  }
  if (!check_bound(node, *value, what, bound)) return std::nullopt;
  return value;
}

std::optional<long> ValueReader::integer(const toml::node& node, const std::string& what,
                                         Bound bound) const {
  if (const auto* exact = node.as_integer()) {
    if (!check_bound(node, static_cast<double>(exact->get()), what, bound)) return std::nullopt;
    return static_cast<long>(exact->get());
  }
  std::optional<double> value = number(node, what, bound);
  if (!value) return std::nullopt;
  // 2^53 keeps every whole double exactly representable as a long.
  if (std::round(*value) != *value || std::fabs(*value) > 9007199254740992.0) {
    problems_.add(node, what + ": expected an integer, got " + format_number(*value));
    return std::nullopt;
  }
  return static_cast<long>(*value);
}

std::optional<std::string> ValueReader::string(const toml::node& node,
                                               const std::string& what) const {
  if (const auto* text = node.as_string()) return text->get();
  problems_.add(node, what + ": expected a string, got " + describe_type(node));
  return std::nullopt;
}

std::optional<bool> ValueReader::boolean(const toml::node& node, const std::string& what) const {
  if (const auto* flag = node.as_boolean()) return flag->get();
  problems_.add(node, what + ": expected a boolean (true or false), got " + describe_type(node));
  return std::nullopt;
}

std::optional<std::size_t> ValueReader::choice(const toml::node& node, const std::string& what,
                                               const std::vector<std::string>& allowed) const {
  std::optional<std::string> word = string(node, what);
  if (!word) return std::nullopt;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (allowed[i] == *word) return i;
  }
  problems_.add(node, what + ": '" + *word + "' is not allowed" + did_you_mean(*word, allowed) +
                          " (allowed: " + quoted_list(allowed) + ")");
  return std::nullopt;
}

std::optional<std::array<double, 2>> ValueReader::pair(const toml::node& node,
                                                       const std::string& what) const {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != 2) {
    const std::string got =
        array ? "an array of " + std::to_string(array->size()) + " values" : describe_type(node);
    problems_.add(node, what + ": expected an array of two numbers [lo, hi], got " + got);
    return std::nullopt;
  }
  std::optional<double> lo = number(*array->get(0), what + " (lo)");
  std::optional<double> hi = number(*array->get(1), what + " (hi)");
  if (!lo || !hi) return std::nullopt;
  return std::array<double, 2>{*lo, *hi};
}

}  // namespace tessera::io_detail
