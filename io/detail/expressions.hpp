// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Arithmetic expressions of named values ("L/2 + 0.1", "sqrt(2*xj)"),
// evaluated with muParser. This file knows nothing of decks: it only parses
// and evaluates, and says what went wrong in a sentence a user can act on.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::io_detail {

struct ExpressionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Whether `name` is one of the functions expressions may call ("sqrt",
/// "max", ...), and so cannot also name a value.
bool is_builtin_function(const std::string& name);

/// The names an expression refers to, each once, sorted.
/// Throws ExpressionError if the expression is not well formed.
std::vector<std::string> expression_names(const std::string& text);

/// The value of `text`, where every name it uses has a value in `values`.
/// Throws ExpressionError for a malformed expression, a name without a
/// value, or an expression giving several values ("1, 2").
double evaluate_expression(const std::string& text, const std::map<std::string, double>& values);

}  // namespace tessera::io_detail
