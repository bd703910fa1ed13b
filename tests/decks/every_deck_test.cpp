// SPDX-License-Identifier: GPL-3.0-or-later
// Every deck in decks/ is checked and run, at a CI size set with --set
// (never a copy of the deck), each as its own test; every sweep's terminal
// currents sum to zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "io/run_state.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

/// The decks in decks/, by name.
std::vector<std::string> deck_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(std::string(TESSERA_SOURCE_DIR) + "/decks"))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path deck_path(const std::string& name) {
  return fs::path(TESSERA_SOURCE_DIR) / "decks" / (name + ".toml");
}

/// A deck's CI-size overrides: its comment line `# CI size: --set ...`
/// (docs/deck.md, the paragraph "CI size"); empty if it has none.
std::optional<std::string> ci_overrides(const std::string& name) {
  std::ifstream in(deck_path(name));
  const std::string marker = "# CI size: ";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(marker, 0) == 0) return line.substr(marker.size());
  return std::nullopt;
}

// Every deck says how CI runs it, so that a new deck cannot skip the test.
TEST(EveryDeck, HasACiSizeOverride) {
  const std::vector<std::string> decks = deck_names();
  EXPECT_GE(decks.size(), 1u);
  for (const std::string& deck : decks)
    EXPECT_TRUE(ci_overrides(deck).has_value())
        << "give decks/" << deck << ".toml a comment line '# CI size: --set ...'";
}

/// Charge conservation in every sweep CSV of a run: the terminal currents
/// are summed over carrier basins that cover the semiconductor
/// (docs/design.md, "Terminal currents"), so they cancel to rounding at
/// every point whose largest current is not itself rounding (1e-12 of the
/// sweep's largest), off state included. Returns the points checked.
int expect_currents_sum_to_zero(const fs::path& dir) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    const CurveTable t = read_curve_csv(entry.path());
    std::vector<size_t> currents;
    for (size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c].rfind("I(", 0) == 0) currents.push_back(c);
    if (currents.empty()) continue;
    auto largest_of = [&](const std::vector<double>& row) {
      double m = 0;
      for (size_t c : currents) m = std::max(m, std::abs(row[c]));
      return m;
    };
    double sweep_largest = 0;
    for (const auto& row : t.rows) sweep_largest = std::max(sweep_largest, largest_of(row));
    for (size_t k = 0; k < t.rows.size(); ++k) {
      const double largest = largest_of(t.rows[k]);
      if (largest == 0 || largest < 1e-12 * sweep_largest) continue;
      double sum = 0;
      for (size_t c : currents) sum += t.rows[k][c];
      ++checked;
      EXPECT_LE(std::abs(sum), 1e-6 * largest)
          << entry.path().filename().string() << " row " << k + 1 << ": sum " << sum
          << " A against the largest current " << largest << " A";
    }
  }
  return checked;
}

/// One test per deck (EveryDeck/ChecksAndRuns.nmos_layers, ...), so that
/// ctest runs them side by side and names the deck that fails.
class EveryDeck : public testing::TestWithParam<std::string> {};

TEST_P(EveryDeck, ChecksAndRuns) {
  const std::string name = GetParam();
  const fs::path deck = deck_path(name);
  const std::optional<std::string> ci = ci_overrides(name);
  ASSERT_TRUE(ci.has_value()) << deck << " has no '# CI size:' line";
  const std::string& sets = *ci;
  const auto check = test::run_tessera("check " + deck.string() + " " + sets);
  EXPECT_EQ(check.status, 0) << check.output;
  const auto dir = test::fresh_dir("deck_" + name);
  const auto run = test::run_tessera("run " + deck.string() + " -o " + dir.string() + " " + sets);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "run_report.json"));
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  const int checked = expect_currents_sum_to_zero(dir);
  std::printf("%s: currents sum to zero at %d points\n", name.c_str(), checked);
}

INSTANTIATE_TEST_SUITE_P(Decks, EveryDeck, testing::ValuesIn(deck_names()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace tessera
