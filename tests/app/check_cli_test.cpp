// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera check DECK`: exit 0 for a good deck; exit 2 and the problem, with
// its file, line and column, on stderr for each of tests/io/bad_decks/.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

const std::filesystem::path kSource(TESSERA_SOURCE_DIR);

struct CommandResult {
  int exit_status = -1;
  std::string output;  ///< stdout and stderr together
};

CommandResult run(const std::string& arguments) {
  const std::string command = std::string("\"") + TESSERA_BINARY + "\" " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    result.output += buffer.data();
  }
  const int status = pclose(pipe);
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  return result;
}

std::string quoted(const std::filesystem::path& path) {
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
  const CommandResult result = run("check " + quoted(kSource / "decks/pn_diode.toml"));
  EXPECT_EQ(result.exit_status, 0) << result.output;
}

TEST(CheckCommand, OverridesAreApplied) {
  const std::filesystem::path deck = kSource / "decks/pn_diode.toml";
  EXPECT_EQ(run("check " + quoted(deck) + " --set L=30 --set sweep.forward.stop=0.5").exit_status,
            0);
  const CommandResult bad = run("check " + quoted(deck) + " --set mesh.x.max_spacing=-1");
  EXPECT_EQ(bad.exit_status, 2);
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
    const CommandResult result = run("check " + quoted(deck));
    EXPECT_EQ(result.exit_status, 2) << result.output;
    EXPECT_NE(result.output.find(deck.string() + ":" + expected), std::string::npos)
        << result.output;
  }
}

}  // namespace
