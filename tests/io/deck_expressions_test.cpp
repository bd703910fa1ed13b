// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces under the deck reader: expressions and "did you mean".
#include <gtest/gtest.h>

#include <cmath>

#include "io/detail/deck_suggest.hpp"
#include "io/detail/expressions.hpp"

namespace tessera::io_detail {
namespace {

TEST(Expressions, NamesAreCollectedWithoutDeclaringThem) {
  EXPECT_EQ(expression_names("L/2 + 0.1*xj - L"), (std::vector<std::string>{"L", "xj"}));
  EXPECT_TRUE(expression_names("sqrt(2) * 3").empty());
  EXPECT_THROW(expression_names("L/"), ExpressionError);
  EXPECT_THROW(expression_names(""), ExpressionError);
}

TEST(Expressions, BuiltinFunctions) {
  EXPECT_TRUE(is_builtin_function("sqrt"));
  EXPECT_TRUE(is_builtin_function("max"));
  EXPECT_TRUE(is_builtin_function("log10"));
  EXPECT_FALSE(is_builtin_function("L"));
  EXPECT_FALSE(is_builtin_function("_pi"));  // a constant, not a function
}

TEST(Expressions, Evaluate) {
  const std::map<std::string, double> values{{"L", 20}, {"xj", 10}};
  EXPECT_DOUBLE_EQ(evaluate_expression("L/2", values), 10);
  EXPECT_DOUBLE_EQ(evaluate_expression("sqrt(xj*10) + max(1, L) - min(1, 2)", values), 29);
  EXPECT_DOUBLE_EQ(evaluate_expression("log10(1e16) + exp(0)", values), 17);
  EXPECT_DOUBLE_EQ(evaluate_expression("2^3", values), 8);
  EXPECT_TRUE(std::isinf(evaluate_expression("1/0", values)));
}

TEST(Expressions, ErrorsSayWhat) {
  try {
    evaluate_expression("W*2", {});
    FAIL();
  } catch (const ExpressionError& error) {
    EXPECT_STREQ(error.what(), "expression \"W*2\" uses 'W', which has no value");
  }
  try {
    evaluate_expression("1, 2", {});
    FAIL();
  } catch (const ExpressionError& error) {
    EXPECT_STREQ(error.what(), "expression \"1, 2\" gives 2 comma-separated values; expected one");
  }
  try {
    evaluate_expression("2 +* 3", {});
    FAIL();
  } catch (const ExpressionError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("invalid expression \"2 +* 3\": ", 0), 0u);
  }
}

TEST(Suggest, EditDistance) {
  EXPECT_EQ(edit_distance("max_spacing", "max_spacing"), 0u);
  EXPECT_EQ(edit_distance("max_spaceing", "max_spacing"), 1u);
  EXPECT_EQ(edit_distance("masseti", "masetti"), 2u);
  EXPECT_EQ(edit_distance("contcat", "contact"), 1u);  // a transposition
  EXPECT_EQ(edit_distance("Region", "region"), 0u);    // case is ignored
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(Suggest, ClosestMatchOnlyWhenPlausible) {
  const std::vector<std::string> keys{"max_spacing", "lines", "grading"};
  EXPECT_EQ(closest_match("max_spaceing", keys), std::optional<std::string>("max_spacing"));
  EXPECT_EQ(closest_match("grding", keys), std::optional<std::string>("grading"));
  EXPECT_EQ(closest_match("temperature", keys), std::nullopt);
  // One-letter names are all one edit apart: only a case difference counts.
  EXPECT_EQ(closest_match("w", {"x", "y", "z"}), std::nullopt);
  EXPECT_EQ(closest_match("X", {"x", "y", "z"}), std::optional<std::string>("x"));
  EXPECT_EQ(closest_match("tau", {"mu_constant", "tau_srh"}),
            std::optional<std::string>("tau_srh"));
  EXPECT_EQ(did_you_mean("lnies", keys), "; did you mean 'lines'?");
  EXPECT_EQ(did_you_mean("zzz", keys), "");
  EXPECT_EQ(quoted_list({"a", "b"}), "'a', 'b'");
  EXPECT_EQ(quoted_list({}), "none");
}

}  // namespace
}  // namespace tessera::io_detail
