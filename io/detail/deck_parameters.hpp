// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The [parameters] table: named numbers that may be expressions of one
// another, written in any order, resolved here in dependency order.
#include <map>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/detail/deck_problems.hpp"

namespace tessera::io_detail {

struct ParameterValues {
  std::map<std::string, double> values;  ///< every parameter that has a value
  /// Defined, but without a value because of a problem already reported;
  /// expressions using one are silently skipped, so one mistake is one message.
  std::set<std::string> failed;

  bool is_defined(const std::string& name) const {
    return values.count(name) != 0 || failed.count(name) != 0;
  }
  std::vector<std::string> defined_names() const;
};

/// Resolves the [parameters] table (`node` may be null: no parameters),
/// reporting bad names, wrong types, unknown references, malformed or
/// non-finite expressions and cycles.
ParameterValues resolve_parameters(const toml::node* node, DeckProblems& problems);

}  // namespace tessera::io_detail
