// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers of the deck reader's tests: change one thing in a deck text, write
// it to a temporary file, load it, and collect the problems it reports.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "io/deck.hpp"
#include "io/errors.hpp"

namespace tessera::test {

/// `text` with its first `from` replaced by `to`.
inline std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test deck lacks: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Writes `text` to a new file in the test temp dir and returns its path. The
/// file is named after the running test ("deck_Suite.Name_N.toml"), so test
/// cases run as parallel processes do not write each other's decks.
inline std::string write_deck(const std::string& text) {
  static int counter = 0;
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name =
      test == nullptr ? "deck"
                      : std::string("deck_") + test->test_suite_name() + "." + test->name();
  const std::string path = ::testing::TempDir() + name + "_" + std::to_string(++counter) + ".toml";
  std::ofstream(path) << text;
  return path;
}

/// The deck of `text`, loaded from a temporary file.
inline Deck load(const std::string& text) {
  return load_deck(write_deck(text));
}

/// The problems load_deck reports for the deck file `path`, as they are
/// ("PATH:LINE:COL: message"); none if it loads.
inline std::vector<std::string> deck_problems(const std::string& path,
                                              const std::vector<std::string>& overrides = {}) {
  try {
    load_deck(path, overrides);
  } catch (const DeckError& error) {
    return error.problems;
  }
  return {};
}

/// The problems of a deck text, with the deck's path stripped ("LINE:COL: message").
inline std::vector<std::string> problems_of(const std::string& text,
                                            const std::vector<std::string>& overrides = {}) {
  const std::string path = write_deck(text);
  std::vector<std::string> problems;
  for (const std::string& problem : deck_problems(path, overrides)) {
    problems.push_back(problem.rfind(path + ":", 0) == 0 ? problem.substr(path.size() + 1)
                                                         : problem);
  }
  return problems;
}

/// Expects exactly one problem, equal to `expected`.
inline void expect_problem(const std::string& text, const std::string& expected) {
  const std::vector<std::string> problems = problems_of(text);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0], expected);
}

}  // namespace tessera::test
