// SPDX-License-Identifier: GPL-3.0-or-later
// Every deck in tests/io/bad_decks/ holds one mistake and says, in a
// "# expect: LINE:COL: message" comment, the one problem load_deck must report.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/deck.hpp"
#include "tests/common/bad_decks.hpp"

namespace tessera {
namespace {

using test::bad_decks;
using test::expectation;

TEST(BadDecks, ThereAreAtLeastFifteen) {
  EXPECT_GE(bad_decks().size(), 15u);
}

TEST(BadDecks, EachReportsItsExpectedProblem) {
  for (const std::filesystem::path& deck : bad_decks()) {
    SCOPED_TRACE(deck.filename().string());
    const std::string expected = expectation(deck);
    ASSERT_FALSE(expected.empty()) << "no '# expect: ' line";
    try {
      load_deck(deck.string());
      ADD_FAILURE() << "loaded without a DeckError";
    } catch (const DeckError& error) {
      ASSERT_EQ(error.problems.size(), 1u) << error.what();
      EXPECT_EQ(error.problems[0], deck.string() + ":" + expected);
    }
  }
}

}  // namespace
}  // namespace tessera
