// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The decks of tests/io/bad_decks/: each holds one mistake and says, in a
// "# expect: LINE:COL: message" comment, the one problem it must give.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tessera::test {

/// The bad decks (tests/io/bad_decks/*.toml), sorted.
inline std::vector<std::filesystem::path> bad_decks() {
  std::vector<std::filesystem::path> decks;
  const std::filesystem::path folder =
      std::filesystem::path(TESSERA_SOURCE_DIR) / "tests/io/bad_decks";
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".toml") decks.push_back(entry.path());
  }
  std::sort(decks.begin(), decks.end());
  return decks;
}

/// The "LINE:COL: message" of a bad deck's "# expect: " comment, or "".
inline std::string expectation(const std::filesystem::path& deck) {
  std::ifstream in(deck);
  const std::string marker = "# expect: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(marker, 0) == 0) return line.substr(marker.size());
  }
  return "";
}

}  // namespace tessera::test
