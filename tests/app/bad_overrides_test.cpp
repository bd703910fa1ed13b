// SPDX-License-Identifier: GPL-3.0-or-later
// The corpus of bad --set values (tests/app/data/bad_overrides.txt): each is
// refused by `tessera check` with exit 2 and its message, never accepted,
// ignored or crashed on.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

struct BadOverride {
  std::string deck, override_text, fragment;
};

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<BadOverride> corpus() {
  std::ifstream in(std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/bad_overrides.txt");
  std::vector<BadOverride> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('|'), b = line.find('|', a + 1);
    cases.push_back({trimmed(line.substr(0, a)), trimmed(line.substr(a + 1, b - a - 1)),
                     trimmed(line.substr(b + 1))});
  }
  return cases;
}

/// `text` in single quotes for the shell.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

TEST(BadOverrides, EachIsRefusedWithItsMessage) {
  const std::vector<BadOverride> cases = corpus();
  ASSERT_GE(cases.size(), 30u);
  for (const BadOverride& c : cases) {
    SCOPED_TRACE(c.deck + " --set " + c.override_text);
    const test::CommandResult r =
        test::run_tessera("check " + test::deck_path(c.deck) + " --set " + quoted(c.override_text));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace tessera
