// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/expressions.hpp"

#include <deque>

#include <muParser.h>

namespace tessera::io_detail {

namespace {

ExpressionError syntax_error(const std::string& text, const mu::ParserError& error) {
  return ExpressionError("invalid expression \"" + text + "\": " + error.GetMsg());
}

}  // namespace

bool is_builtin_function(const std::string& name) {
  const mu::Parser parser;
  return parser.GetFunDef().count(name) != 0;
}

std::vector<std::string> expression_names(const std::string& text) {
  mu::Parser parser;
  try {
    parser.SetExpr(text);
    // Collects undefined names too, so no name needs declaring beforehand;
    // it still parses the whole expression, so syntax errors surface here.
    const mu::varmap_type& used = parser.GetUsedVar();
    std::vector<std::string> names;
    names.reserve(used.size());
    for (const auto& [name, unused_address] : used) names.push_back(name);
    return names;
  } catch (const mu::ParserError& error) {
    throw syntax_error(text, error);
  }
}

double evaluate_expression(const std::string& text, const std::map<std::string, double>& values) {
  mu::Parser parser;
  // muParser reads variables through pointers, so they need stable storage.
  std::deque<double> storage;
  try {
    for (const std::string& name : expression_names(text)) {
      auto found = values.find(name);
      if (found == values.end()) {
        throw ExpressionError("expression \"" + text + "\" uses '" + name +
                              "', which has no value");
      }
      storage.push_back(found->second);
      parser.DefineVar(name, &storage.back());
    }
    parser.SetExpr(text);
    const double value = parser.Eval();
    if (parser.GetNumResults() != 1) {
      throw ExpressionError("expression \"" + text + "\" gives " +
                            std::to_string(parser.GetNumResults()) +
                            " comma-separated values; expected one");
    }
    return value;
  } catch (const mu::ParserError& error) {
    throw syntax_error(text, error);
  }
}

}  // namespace tessera::io_detail
