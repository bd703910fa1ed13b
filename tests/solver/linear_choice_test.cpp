// SPDX-License-Identifier: GPL-3.0-or-later
// linear_solver = "auto" takes the iterative path from
// iterative_from_unknowns up and says why; a path the deck names is kept
// whatever the size.
#include <gtest/gtest.h>

#include "solver/solver.hpp"

namespace tessera {
namespace {

TEST(LinearChoice, AutomaticTakesTheIterativePathFromTheThresholdUp) {
  NewtonOptions options;
  ASSERT_EQ(options.linear, LinearMethod::automatic);
  options.iterative_from_unknowns = 1000;
  EXPECT_EQ(choose_linear_method(options, 999).method, LinearMethod::direct);
  EXPECT_EQ(choose_linear_method(options, 1000).method, LinearMethod::iterative);
  const std::string why = choose_linear_method(options, 999).why;
  EXPECT_NE(why.find("999 unknowns"), std::string::npos) << why;
  EXPECT_NE(why.find("fewer than solver.iterative_from_unknowns = 1000"), std::string::npos) << why;
}

TEST(LinearChoice, ANamedPathIsKeptWhateverTheSize) {
  NewtonOptions options;
  options.iterative_from_unknowns = 10;
  options.linear = LinearMethod::direct;
  EXPECT_EQ(choose_linear_method(options, 1000000).method, LinearMethod::direct);
  options.linear = LinearMethod::iterative;
  EXPECT_EQ(choose_linear_method(options, 1).method, LinearMethod::iterative);
  EXPECT_EQ(choose_linear_method(options, 1).why, "solver.linear_solver = \"iterative\"");
}

TEST(LinearChoice, TheDescriptionNamesWhatIsReused) {
  NewtonOptions options;
  const std::string iterative = linear_method_description(LinearMethod::iterative, options);
  EXPECT_NE(iterative.find("ILU(1) reused"), std::string::npos) << iterative;
  options.blr_tolerance = 1e-8;
  const std::string direct = linear_method_description(LinearMethod::direct, options);
  EXPECT_NE(direct.find("block low-rank"), std::string::npos) << direct;
  options.reuse_factorization = false;
  EXPECT_EQ(linear_method_description(LinearMethod::direct, options),
            "direct: a MUMPS LU of every Jacobian");
}

}  // namespace
}  // namespace tessera
