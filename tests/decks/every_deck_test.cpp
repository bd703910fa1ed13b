// SPDX-License-Identifier: GPL-3.0-or-later
// Every deck in decks/ is checked and run, at a CI size set with --set
// (never a copy of the deck), each as its own test.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

/// CI-size overrides per deck; a deck missing here fails the test, so a new
/// deck cannot skip it.
const std::map<std::string, std::string> kCiOverrides{
    {"pn_diode", "--set sweep.forward.step=0.1"},
    {"pn_diode_study", "--set sweep.forward.step=0.1"},
    {"mos_cap", "--set sweep.cv.step=0.5"},
    {"nmos_idvg", "--set sweep.idvg.step=0.5 --set mc=0.5"},
    {"nmos_sloped", "--set sweep.idvg.step=0.75"},
    {"pn_diode_bf", "--set sweep.forward.step=0.35"},
    {"pn_diode_layers", "--set sweep.forward.step=0.35"},
    {"nmos_idvd", "--set sweep.idvd.step=0.75 --set mc=0.5"},
    {"nmos_long", "--set sweep.idvg.step=1.1 --set h_x=1.0 --set sweep.idvg.outer.values=[0,-1]"},
    {"nmos_layers", "--set sweep.idvg.step=0.75 --set mc=0.5"},
    {"nmos_oblique", "--set sweep.idvg.step=1.5 --set sweep.idvg.outer.values=[0.05]"},
    {"nmos_locos", "--set sweep.idvg.step=1.5 --set mc=0.7"},
    {"nmos_recessed_locos", "--set sweep.idvg.step=1.5 --set mc=0.7"},
};

std::vector<fs::path> decks_in_repository() {
  std::vector<fs::path> decks;
  for (const auto& entry : fs::directory_iterator(std::string(TESSERA_SOURCE_DIR) + "/decks"))
    if (entry.path().extension() == ".toml") decks.push_back(entry.path());
  return decks;
}

TEST(EveryDeck, HasACiSizeOverride) {
  const std::vector<fs::path> decks = decks_in_repository();
  EXPECT_GE(decks.size(), 1u);
  for (const fs::path& deck : decks)
    EXPECT_EQ(kCiOverrides.count(deck.stem().string()), 1u)
        << "give decks/" << deck.filename().string() << " a CI-size override in kCiOverrides";
}

/// One test per deck (EveryDeck/ChecksAndRuns.nmos_layers, ...), so that
/// ctest runs them side by side and names the deck that fails.
class EveryDeck : public testing::TestWithParam<std::string> {};

TEST_P(EveryDeck, ChecksAndRuns) {
  const std::string name = GetParam();
  const fs::path deck = fs::path(TESSERA_SOURCE_DIR) / "decks" / (name + ".toml");
  ASSERT_TRUE(fs::exists(deck)) << deck << " is in kCiOverrides but not in decks/";
  const std::string& sets = kCiOverrides.at(name);
  const auto check = test::run_tessera("check " + deck.string() + " " + sets);
  EXPECT_EQ(check.status, 0) << check.output;
  const auto dir = test::fresh_dir("deck_" + name);
  const auto run = test::run_tessera("run " + deck.string() + " -o " + dir.string() + " " + sets);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "run_report.json"));
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
}

std::vector<std::string> deck_names() {
  std::vector<std::string> names;
  for (const auto& [name, sets] : kCiOverrides) names.push_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Decks, EveryDeck, testing::ValuesIn(deck_names()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace tessera
