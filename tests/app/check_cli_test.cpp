// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera check DECK`: exit 0 for a good deck; exit 2 and the problem, with
// its file, line and column, in the output for each of tests/io/bad_decks/.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

const std::filesystem::path kSource(TESSERA_SOURCE_DIR);

std::string shell_quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

/// The "LINE:COL: message" of a bad deck's "# expect: " comment.
std::string expectation(const std::filesystem::path& deck) {
  std::ifstream in(deck);
  const std::string marker = "# expect: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(marker, 0) == 0) return line.substr(marker.size());
  }
  return "";
}

TEST(CheckCommand, GoodDeckExitsZero) {
  const test::CommandResult result =
      test::run_tessera("check " + shell_quoted(test::deck_path("pn_diode.toml")));
  EXPECT_EQ(result.status, 0) << result.output;
}

TEST(CheckCommand, OverridesAreApplied) {
  const std::string deck = shell_quoted(test::deck_path("pn_diode.toml"));
  const test::CommandResult good =
      test::run_tessera("check " + deck + " --set L=30 --set sweep.forward.stop=0.5");
  EXPECT_EQ(good.status, 0) << good.output;
  const test::CommandResult bad =
      test::run_tessera("check " + deck + " --set mesh.x.max_spacing=-1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--set mesh.x.max_spacing: 'max_spacing' in [mesh.x] must be > 0"),
            std::string::npos)
      << bad.output;
}

TEST(CheckCommand, EachBadDeckExitsTwoWithItsMessage) {
  std::vector<std::filesystem::path> decks;
  for (const auto& entry : std::filesystem::directory_iterator(kSource / "tests/io/bad_decks")) {
    if (entry.path().extension() == ".toml") decks.push_back(entry.path());
  }
  std::sort(decks.begin(), decks.end());
  ASSERT_GE(decks.size(), 15u);
  for (const std::filesystem::path& deck : decks) {
    SCOPED_TRACE(deck.filename().string());
    const std::string expected = expectation(deck);
    ASSERT_FALSE(expected.empty()) << "no '# expect: ' line";
    const test::CommandResult result = test::run_tessera("check " + shell_quoted(deck));
    EXPECT_EQ(result.status, 2) << result.output;
    EXPECT_NE(result.output.find(deck.string() + ":" + expected), std::string::npos)
        << result.output;
  }
}

}  // namespace
}  // namespace tessera
