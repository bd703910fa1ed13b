// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera check DECK`: exit 0 for a good deck; exit 2 and the problem, with
// its file, line and column, in the output for each of tests/io/bad_decks/.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include "tests/common/bad_decks.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

std::string shell_quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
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
  const std::vector<std::filesystem::path> decks = test::bad_decks();
  ASSERT_GE(decks.size(), 15u);
  for (const std::filesystem::path& deck : decks) {
    SCOPED_TRACE(deck.filename().string());
    const std::string expected = test::expectation(deck);
    ASSERT_FALSE(expected.empty()) << "no '# expect: ' line";
    const test::CommandResult result = test::run_tessera("check " + shell_quoted(deck));
    EXPECT_EQ(result.status, 2) << result.output;
    EXPECT_NE(result.output.find(deck.string() + ":" + expected), std::string::npos)
        << result.output;
  }
}

TEST(CheckCommand, BadCommandLinesExitTwo) {
  // The user's mistake (exit 2), never an internal error (exit 1).
  const std::string deck = shell_quoted(test::deck_path("pn_diode.toml"));
  const std::pair<std::string, std::string> lines[] = {
      {"", "A subcommand is required"},
      {"frobnicate", "A subcommand is required"},
      {"run", "deck is required"},
      {"run " + deck, "--output is required"},
      {"run " + deck + " -o", "--output: 1 required TEXT missing"},
      {"check", "deck is required"},
      {"check /nonexistent/deck.toml", "/nonexistent/deck.toml: cannot open the deck file"},
      {"check " + deck + " --set", "--set: 1 required TEXT missing"},
      {"inspect", "mesh is required"},
      {"mesh " + deck + " -o /nonexistent/out --format vtk", "--format: vtk not in"},
      {"run " + deck + " -o /proc/no/such/folder", "cannot create the output directory"},
  };
  for (const auto& [line, message] : lines) {
    SCOPED_TRACE(line);
    const test::CommandResult r = test::run_tessera(line);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace tessera
