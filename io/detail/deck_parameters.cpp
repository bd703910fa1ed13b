// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_parameters.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "io/detail/deck_suggest.hpp"
#include "io/detail/deck_values.hpp"
#include "io/detail/expressions.hpp"

namespace tessera::io_detail {

std::vector<std::string> ParameterValues::defined_names() const {
  std::vector<std::string> names;
  for (const auto& [name, value] : values) names.push_back(name);
  names.insert(names.end(), failed.begin(), failed.end());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

bool is_identifier(std::string_view name) {
  if (name.empty()) return false;
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  if (!letter(name.front())) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) { return letter(c) || digit(c); });
}

/// One parameter as written, before its value is known.
struct RawParameter {
  const toml::node* node = nullptr;
  std::optional<double> number;      ///< a plain number
  std::string expression;            ///< else an expression of...
  std::vector<std::string> depends;  ///< ...these parameters
};

/// Resolves parameters depth first, so each is evaluated after the ones it
/// uses; a parameter met again while it is still being resolved closes a
/// cycle. The walk keeps its own stack, so a chain of any length (each
/// parameter defined by the next) cannot overflow the call stack.
class ParameterResolver {
 public:
  ParameterResolver(std::map<std::string, RawParameter> raw, ParameterValues& out,
                    DeckProblems& problems)
      : raw_(std::move(raw)), out_(out), problems_(problems) {}

  void resolve_all() {
    for (const auto& [name, parameter] : raw_) resolve(name);
  }

 private:
  enum class State { pending, in_progress, done };

  /// A parameter being resolved and the next of its dependencies to visit.
  struct Frame {
    const std::string* name;
    std::size_t next = 0;
  };

  void resolve(const std::string& root) {
    if (state_[root] != State::pending) return;
    std::vector<Frame> frames;
    enter(root, frames);
    while (!frames.empty()) {
      const std::string& name = *frames.back().name;
      const RawParameter& parameter = raw_.at(name);
      if (frames.back().next < parameter.depends.size()) {
        const std::string& dependency = parameter.depends[frames.back().next++];
        // Names without a raw entry were already reported as unknown or bad.
        if (raw_.count(dependency) == 0) continue;
        const State state = state_[dependency];
        if (state == State::in_progress) report_cycle(dependency);
        if (state == State::pending) enter(dependency, frames);
        continue;
      }
      frames.pop_back();
      stack_.pop_back();
      state_[name] = State::done;
      if (out_.failed.count(name) == 0) evaluate(name, parameter);
    }
  }

  void enter(const std::string& name, std::vector<Frame>& frames) {
    state_[name] = State::in_progress;
    stack_.push_back(name);
    frames.push_back({&raw_.find(name)->first});
  }

  void evaluate(const std::string& name, const RawParameter& parameter) {
    if (parameter.number) {
      store(name, parameter, *parameter.number, "");
      return;
    }
    for (const std::string& dependency : parameter.depends) {
      if (out_.failed.count(dependency) != 0) {
        out_.failed.insert(name);
        return;
      }
    }
    try {
      store(name, parameter, evaluate_expression(parameter.expression, out_.values),
            parameter.expression);
    } catch (const ExpressionError& error) {
      problems_.add(*parameter.node, "parameter '" + name + "': " + error.what());
      out_.failed.insert(name);
    }
  }

  void store(const std::string& name, const RawParameter& parameter, double value,
             const std::string& expression) {
    if (!std::isfinite(value)) {
      problems_.add(*parameter.node,
                    "parameter '" + name + "' " + describe_non_finite(value, expression));
      out_.failed.insert(name);
      return;
    }
    out_.values[name] = value;
  }

  void report_cycle(const std::string& name) {
    auto first = std::find(stack_.begin(), stack_.end(), name);
    std::string chain;
    for (auto it = first; it != stack_.end(); ++it) {
      chain += *it + " -> ";
      out_.failed.insert(*it);
    }
    chain += name;
    problems_.add(*raw_.at(name).node, "parameters depend on each other in a cycle: " + chain);
  }

  std::map<std::string, RawParameter> raw_;
  ParameterValues& out_;
  DeckProblems& problems_;
  std::map<std::string, State> state_;
  std::vector<std::string> stack_;
};

/// Reads one parameter's number or expression; nullopt after reporting why not.
std::optional<RawParameter> read_raw_parameter(const std::string& name, const toml::node& node,
                                               DeckProblems& problems) {
  RawParameter raw;
  raw.node = &node;
  if (node.is_number()) {
    raw.number = node.value<double>();
    return raw;
  }
  if (!node.is_string()) {
    problems.add(node, "parameter '" + name + "': expected a number or an expression string, got " +
                           describe_type(node));
    return std::nullopt;
  }
  raw.expression = node.as_string()->get();
  try {
    raw.depends = expression_names(raw.expression);
  } catch (const ExpressionError& error) {
    problems.add(node, "parameter '" + name + "': " + error.what());
    return std::nullopt;
  }
  return raw;
}

}  // namespace

ParameterValues resolve_parameters(const toml::node* node, DeckProblems& problems) {
  ParameterValues out;
  if (node == nullptr) return out;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    problems.add(*node, "'parameters' must be a table ([parameters]), got " + describe_type(*node));
    return out;
  }
  std::map<std::string, RawParameter> raw;
  for (auto&& [key, value] : *table) {
    const std::string name(key.str());
    if (!is_identifier(name)) {
      problems.add(problems.locate(key, value),
                   "parameter name '" + name +
                       "' is not an identifier (letters, digits and '_', not starting with a "
                       "digit)");
      continue;
    }
    if (is_builtin_function(name)) {
      problems.add(problems.locate(key, value),
                   "parameter name '" + name +
                       "' is a function of expressions (sqrt, exp, max, ...); choose another name");
      out.failed.insert(name);
      continue;
    }
    if (std::optional<RawParameter> parameter = read_raw_parameter(name, value, problems)) {
      raw.emplace(name, std::move(*parameter));
    } else {
      out.failed.insert(name);
    }
  }
  // Unknown names are checked once every name is known, so that the order
  // of the table does not matter.
  std::vector<std::string> names;
  for (const auto& [known, unused] : raw) names.push_back(known);
  for (auto& [name, parameter] : raw) {
    for (const std::string& dependency : parameter.depends) {
      if (raw.count(dependency) != 0 || out.failed.count(dependency) != 0) continue;
      problems.add(*parameter.node,
                   "parameter '" + name +
                       "': " + unknown_parameter_message(dependency, parameter.expression, names));
      out.failed.insert(name);
    }
  }
  ParameterResolver(std::move(raw), out, problems).resolve_all();
  return out;
}

}  // namespace tessera::io_detail
