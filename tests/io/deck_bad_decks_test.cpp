// SPDX-License-Identifier: GPL-3.0-or-later
// Every deck in tests/io/bad_decks/ holds one mistake and says, in a
// "# expect: LINE:COL: message" comment, the one problem load_deck must report.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/io.hpp"

namespace tessera {
namespace {

const std::filesystem::path kBadDecks =
    std::filesystem::path(TESSERA_SOURCE_DIR) / "tests/io/bad_decks";

std::vector<std::filesystem::path> bad_decks() {
  std::vector<std::filesystem::path> decks;
  for (const auto& entry : std::filesystem::directory_iterator(kBadDecks)) {
    if (entry.path().extension() == ".toml") decks.push_back(entry.path());
  }
  std::sort(decks.begin(), decks.end());
  return decks;
}

/// The "LINE:COL: message" of the deck's "# expect: " comment, or "".
std::string expectation(const std::filesystem::path& deck) {
  std::ifstream in(deck);
  const std::string marker = "# expect: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(marker, 0) == 0) return line.substr(marker.size());
  }
  return "";
}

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
