// SPDX-License-Identifier: GPL-3.0-or-later
// Every deck in decks/ is checked and run, at a CI size set with --set
// (never a copy of the deck).
#include <gtest/gtest.h>

#include <map>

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
};

TEST(EveryDeck, ChecksAndRuns) {
  int decks = 0;
  for (const auto& entry : fs::directory_iterator(std::string(TESSERA_SOURCE_DIR) + "/decks")) {
    if (entry.path().extension() != ".toml") continue;
    ++decks;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const auto it = kCiOverrides.find(name);
    ASSERT_NE(it, kCiOverrides.end()) << "give decks/" << name << ".toml a CI-size override here";
    const auto check = test::run_tessera("check " + entry.path().string() + " " + it->second);
    EXPECT_EQ(check.status, 0) << check.output;
    const auto dir = test::fresh_dir("deck_" + name);
    const auto run = test::run_tessera("run " + entry.path().string() + " -o " + dir.string() +
                                       " " + it->second);
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_TRUE(fs::exists(dir / "run_report.json"));
    EXPECT_TRUE(fs::exists(dir / "results.h5"));
  }
  EXPECT_GE(decks, 1);
}

}  // namespace
}  // namespace tessera
