// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Single deck values: a TOML node turned into a number (plain or an
// expression of parameters), an integer, a string, a bool or one of a set of
// allowed words, with a message for whatever is wrong with it.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/detail/deck_parameters.hpp"
#include "io/detail/deck_problems.hpp"

namespace tessera::io_detail {

/// "a string", "an integer", "a table", ... for messages.
std::string describe_type(const toml::node& node);
/// Shortest text that reads back as `value` ("0.25", "1e+16").
std::string format_number(double value);
/// "is not finite (inf)", naming the expression when there is one.
std::string describe_non_finite(double value, const std::string& expression);

/// "unknown parameter 'W' in \"2*W\"", with a suggestion or the list of
/// defined parameters.
std::string unknown_parameter_message(const std::string& name, const std::string& expression,
                                      const std::vector<std::string>& defined);

/// A range a number must lie in.
enum class Bound { any, positive, non_negative, at_least_one };

class ValueReader {
 public:
  ValueReader(DeckProblems& problems, const ParameterValues& parameters);

  DeckProblems& problems() const { return problems_; }

  // `what` names the value in messages, e.g. "'max_spacing' in [mesh.x]".
  // Each returns nullopt after reporting why there is no usable value.
  std::optional<double> number(const toml::node& node, const std::string& what,
                               Bound bound = Bound::any) const;
  std::optional<long> integer(const toml::node& node, const std::string& what,
                              Bound bound = Bound::any) const;
  std::optional<std::string> string(const toml::node& node, const std::string& what) const;
  std::optional<bool> boolean(const toml::node& node, const std::string& what) const;
  /// The position of the node's string in `allowed`.
  std::optional<std::size_t> choice(const toml::node& node, const std::string& what,
                                    const std::vector<std::string>& allowed) const;
  /// `[lo, hi]`: an array of two numbers.
  std::optional<std::array<double, 2>> pair(const toml::node& node, const std::string& what) const;

 private:
  std::optional<double> evaluate(const toml::node& node, const std::string& text,
                                 const std::string& what) const;
  bool check_bound(const toml::node& node, double value, const std::string& what,
                   Bound bound) const;

  DeckProblems& problems_;
  const ParameterValues& parameters_;
};

}  // namespace tessera::io_detail
