// SPDX-License-Identifier: GPL-3.0-or-later
// --set KEY=VALUE overrides, applied to decks/pn_diode.toml.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "tests/common/deck_testing.hpp"

namespace tessera {
namespace {

const std::string kPnDiode = std::string(TESSERA_SOURCE_DIR) + "/decks/pn_diode.toml";

/// The problems load_deck reports for the pn diode with `overrides`.
std::vector<std::string> problems_with(const std::vector<std::string>& overrides) {
  return test::deck_problems(kPnDiode, overrides);
}

TEST(DeckOverrides, BareNameSetsAParameterAndExpressionsFollow) {
  const Deck deck = load_deck(kPnDiode, {"L=30"});
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("L"), 30.0);
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("xj"), 15.0);
  EXPECT_DOUBLE_EQ(deck.device.regions[0].box.hi[0], 30.0);
  EXPECT_DOUBLE_EQ(deck.device.contacts[1].box.lo[0], 30.0);
}

TEST(DeckOverrides, ValueThatIsNotTomlIsAnExpression) {
  const Deck deck = load_deck(kPnDiode, {"L=4*A + 2"});
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("L"), 6.0);
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("xj"), 3.0);
}

TEST(DeckOverrides, NewParameterCanBeUsedByAnotherOverride) {
  const Deck deck = load_deck(kPnDiode, {"parameters.W=3", "A=W/3"});
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("W"), 3.0);
  EXPECT_DOUBLE_EQ(deck.device.regions[0].box.hi[1], 1.0);
}

// A bare name must be a parameter of the deck: a misspelt one would define
// a new parameter that nothing uses and be silently ignored.
TEST(DeckOverrides, BareNameThatIsNoParameterIsRefusedWithASuggestion) {
  try {
    load_deck(kPnDiode, {"tua=2e-5"});
    FAIL() << "expected DeckError";
  } catch (const DeckError& e) {
    ASSERT_EQ(e.problems.size(), 1u);
    EXPECT_EQ(
        e.problems[0].rfind("--set tua: the deck has no parameter 'tua'; did you mean 'tau'?", 0),
        0u)
        << e.problems[0];
  }
}

TEST(DeckOverrides, DottedPath) {
  const Deck deck = load_deck(kPnDiode, {"mesh.x.max_spacing=0.5", "device.temperature=350",
                                         "physics.mobility=\"constant\"", "output.fields=false"});
  EXPECT_DOUBLE_EQ(deck.mesh.axes[0].max_spacing, 0.5);
  EXPECT_DOUBLE_EQ(deck.device.temperature, 350.0);
  EXPECT_EQ(deck.physics.mobility, MobilityModel::constant);
  EXPECT_FALSE(deck.output.fields);
}

TEST(DeckOverrides, OutputFieldsChoosesFieldsInTheDocumentedOrder) {
  const Deck all = load_deck(kPnDiode);
  EXPECT_TRUE(all.output.fields);
  EXPECT_EQ(all.output.field_names, node_field_names());
  EXPECT_EQ(load_deck(kPnDiode, {"output.fields=\"all\""}).output.field_names, node_field_names());
  const Deck some = load_deck(kPnDiode, {"output.fields=[\"J\", \"psi\", \"E\"]"});
  EXPECT_TRUE(some.output.fields);
  EXPECT_EQ(some.output.field_names, (std::vector<std::string>{"psi", "E", "J"}));
  const Deck none = load_deck(kPnDiode, {"output.fields=[]"});
  EXPECT_FALSE(none.output.fields);
  EXPECT_TRUE(none.output.field_names.empty());
  // false: no VTU files, but results.h5 keeps every field.
  EXPECT_EQ(load_deck(kPnDiode, {"output.fields=false"}).output.field_names, node_field_names());
}

TEST(DeckOverrides, UnknownFieldNamesAreRefusedWithASuggestion) {
  try {
    load_deck(kPnDiode, {"output.fields=[\"psi\", \"phi_nn\", \"psi\"]"});
    FAIL() << "expected DeckError";
  } catch (const DeckError& e) {
    ASSERT_EQ(e.problems.size(), 2u) << e.what();
    EXPECT_NE(e.problems[0].find("--set output.fields: 'fields' in [output]: 'phi_nn' is not "
                                 "allowed; did you mean 'phi_n'?"),
              std::string::npos)
        << e.problems[0];
    EXPECT_NE(e.problems[1].find("'psi' is listed twice"), std::string::npos) << e.problems[1];
  }
  try {
    load_deck(kPnDiode, {"output.fields=\"E\""});
    FAIL() << "expected DeckError";
  } catch (const DeckError& e) {
    ASSERT_EQ(e.problems.size(), 1u) << e.what();
    EXPECT_NE(e.problems[0].find("a list of fields is written [\"E\"]"), std::string::npos)
        << e.problems[0];
  }
}

TEST(DeckOverrides, UnquotedWordIsAString) {
  const Deck deck = load_deck(kPnDiode, {"physics.mobility=caughey_thomas"});
  EXPECT_EQ(deck.physics.mobility, MobilityModel::caughey_thomas);
}

TEST(DeckOverrides, ArrayElementByName) {
  const Deck deck = load_deck(kPnDiode, {"sweep.forward.stop=0.6", "contact.anode.box.y=[0, 0.5]"});
  EXPECT_DOUBLE_EQ(deck.sweeps[0].stop, 0.6);
  EXPECT_DOUBLE_EQ(deck.device.contacts[0].box.hi[1], 0.5);
}

TEST(DeckOverrides, ArrayElementByIndex) {
  const Deck deck = load_deck(kPnDiode, {"doping.1.peak=2e17", "region.0.name=\"bar\""});
  EXPECT_DOUBLE_EQ(deck.device.doping[1].peak, 2e17);
  EXPECT_EQ(deck.device.regions[0].name, "bar");
}

TEST(DeckOverrides, CreatesKeysTheSchemaHas) {
  const Deck deck =
      load_deck(kPnDiode, {"mesh.x.lines=[1, 2.5]", "solver.max_newton_iterations=7",
                           "materials.Si.permittivity=12", "sweep.forward.hold.cathode=0.1"});
  EXPECT_EQ(deck.mesh.axes[0].lines, (std::vector<double>{1, 2.5}));
  EXPECT_EQ(deck.solver.newton.max_iterations, 7);
  EXPECT_DOUBLE_EQ(deck.device.materials.at("Si").permittivity, 12.0);
  EXPECT_DOUBLE_EQ(deck.sweeps[0].hold.at("cathode"), 0.1);
}

TEST(DeckOverrides, InlineTableReplacesATable) {
  const Deck deck = load_deck(kPnDiode, {"mesh.y={ max_spacing = 0.5, lines = [0.25] }"});
  EXPECT_DOUBLE_EQ(deck.mesh.axes[1].max_spacing, 0.5);
  EXPECT_EQ(deck.mesh.axes[1].lines, (std::vector<double>{0.25}));
}

TEST(DeckOverrides, LaterOverrideWins) {
  const Deck deck = load_deck(kPnDiode, {"L=30", "L=40"});
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("L"), 40.0);
}

TEST(DeckOverrides, ProblemsOfAnOverriddenValueNameTheOverride) {
  const auto problems = problems_with({"mesh.x.max_spacing=-1"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "--set mesh.x.max_spacing: 'max_spacing' in [mesh.x] must be > 0, got -1");
}

TEST(DeckOverrides, UnknownParameterInAnOverriddenExpression) {
  const auto problems = problems_with({"L=2*W"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "--set L: parameter 'L': unknown parameter 'W' in \"2*W\" (parameters: 'A', 'L', 'Na', "
            "'Nd', 'tau', 'xj')");
}

TEST(DeckOverrides, UnknownKeyCreatedByAnOverride) {
  const auto problems = problems_with({"mesh.x.max_spaceing=0.1"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "--set mesh.x.max_spaceing: unknown key 'max_spaceing' in [mesh.x]; did you mean "
            "'max_spacing'?");
}

TEST(DeckOverrides, MissingEqualsSign) {
  const auto problems = problems_with({"L"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("--set L: expected KEY=VALUE", 0), 0u) << problems[0];
}

TEST(DeckOverrides, PathIntoAValueThatIsNotATable) {
  const auto problems = problems_with({"mesh.type.x=1"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "--set mesh.type.x: 'mesh.type' is a string, so it has no 'x'");
}

TEST(DeckOverrides, UnknownArrayElement) {
  const auto problems = problems_with({"sweep.reverse.stop=1", "region.3.material=Si"});
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("--set sweep.reverse.stop: 'sweep' has no element named 'reverse' "
                             "(names: 'forward'"),
            std::string::npos)
      << problems[0];
  EXPECT_NE(problems[1].find("--set region.3.material: 'region' has no element named '3'"),
            std::string::npos)
      << problems[1];
}

TEST(DeckOverrides, EmptyPathSegment) {
  const auto problems = problems_with({"mesh..x=1"});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("--set mesh..x: the key has an empty part"), std::string::npos);
}

TEST(DeckOverrides, ProblemsFromOverridesAndFileAreReportedTogether) {
  const auto problems = problems_with({"L=-1", "sweep.forward.contact=\"gate\""});
  // L < 0 gives an inverted region box (file lines); the sweep contact is an override.
  ASSERT_GE(problems.size(), 2u);
  EXPECT_NE(problems[0].find("--set sweep.forward.contact: 'contact' in [[sweep]] 'forward': "
                             "unknown contact 'gate'"),
            std::string::npos)
      << problems[0];
  bool found_box = false;
  for (const std::string& problem : problems) {
    found_box = found_box || problem.find("pn_diode.toml:20:") != std::string::npos;
  }
  EXPECT_TRUE(found_box);
}

}  // namespace
}  // namespace tessera
