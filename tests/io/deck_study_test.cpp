// SPDX-License-Identifier: GPL-3.0-or-later
// The [study] section: its parameters expand into named variants (grid or
// zipped), its quantity is checked against the deck's sweeps and contacts,
// and every mistake is reported at its place, including a value that would
// make a folder name leading out of the study's folder.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "tests/common/deck_testing.hpp"

namespace tessera {
namespace {

using test::expect_problem;
using test::load;
using test::problems_of;
using test::with;

const std::string kDeck = R"([parameters]
Na = 1e16
tau = 1e-5

[[region]]
name = "si"
material = "Si"
box = { x = [0, 2], y = [0, 1], z = [0, 1] }

[[doping]]
species = "acceptor"
peak = "Na"

[[contact]]
name = "anode"
box = { x = [0, 0], y = [0, 1], z = [0, 1] }

[[contact]]
name = "cathode"
box = { x = [2, 2], y = [0, 1], z = [0, 1] }

[mesh.x]
max_spacing = 0.5
[mesh.y]
max_spacing = 1
[mesh.z]
max_spacing = 1

[[sweep]]
name = "forward"
contact = "anode"
start = 0
stop = 0.4
step = 0.2

[study]
combine = "grid"

[[study.parameter]]
name = "Na"
values = [1e15, 1e16]

[[study.parameter]]
name = "tau"
label = "t"
start = 1e-6
stop = 3e-6
step = 1e-6

[study.quantity]
sweep = "forward"
contact = "anode"
at = { anode = 0.3 }
)";

std::vector<std::string> names(const StudySpec& study) {
  std::vector<std::string> out;
  for (const StudyVariant& v : study.variants) out.push_back(v.name);
  return out;
}

TEST(StudyDeck, GridVariesTheLastParameterFastest) {
  const Deck deck = load(kDeck);
  ASSERT_TRUE(deck.study);
  EXPECT_EQ(names(*deck.study),
            (std::vector<std::string>{"Na-1e+15_t-1e-06", "Na-1e+15_t-2e-06", "Na-1e+15_t-3e-06",
                                      "Na-1e+16_t-1e-06", "Na-1e+16_t-2e-06", "Na-1e+16_t-3e-06"}));
  const StudyVariant& v = deck.study->variants[4];
  EXPECT_EQ(v.sets, (std::vector<std::string>{"Na=1e+16", "tau=2e-06"}));
  EXPECT_EQ(v.values, (std::vector<std::string>{"1e+16", "2e-06"}));
  ASSERT_TRUE(deck.study->quantity);
  EXPECT_EQ(deck.study->quantity->name, "I(anode)@V(anode)=0.3");
  EXPECT_EQ(deck.study->quantity->swept_contact, "anode");
}

TEST(StudyDeck, ZipTakesTheValuesTogether) {
  const Deck deck = load(with(with(kDeck, "combine = \"grid\"", "combine = \"zip\""),
                              "values = [1e15, 1e16]", "values = [1e15, 1e16, 1e17]"));
  ASSERT_TRUE(deck.study);
  EXPECT_EQ(names(*deck.study),
            (std::vector<std::string>{"Na-1e+15_t-1e-06", "Na-1e+16_t-2e-06", "Na-1e+17_t-3e-06"}));
}

TEST(StudyDeck, StringsAndDottedKeysPassAsTomlStrings) {
  const Deck deck = load(
      with(kDeck, "name = \"tau\"\nlabel = \"t\"\nstart = 1e-6\nstop = 3e-6\nstep = 1e-6",
           "name = \"physics.mobility\"\nlabel = \"mu\"\nvalues = [\"constant\", \"masetti\"]"));
  ASSERT_TRUE(deck.study);
  EXPECT_EQ(deck.study->variants[1].name, "Na-1e+15_mu-masetti");
  EXPECT_EQ(deck.study->variants[1].sets[1], "physics.mobility=\"masetti\"");
}

TEST(StudyDeck, ADeckWithoutAStudyHasNone) {
  const Deck deck = load(kDeck.substr(0, kDeck.find("[study]")));
  EXPECT_FALSE(deck.study);
}

TEST(StudyDeck, UnknownKeysAreLocatedWithASuggestion) {
  expect_problem(with(kDeck, "values = [1e15, 1e16]", "valeus = [1e15, 1e16]"),
                 "41:1: unknown key 'valeus' in [[study.parameter]] 'Na'; did you mean 'values'?");
  expect_problem(with(kDeck, "combine = \"grid\"", "combine = \"gird\""),
                 "37:11: 'combine' in [study]: 'gird' is not allowed; did you mean 'grid'? "
                 "(allowed: 'grid', 'zip')");
}

TEST(StudyDeck, AnUnknownParameterIsNamedWithTheDecksOnes) {
  expect_problem(with(kDeck, "name = \"Na\"", "name = \"Nd\""),
                 "40:8: 'name' in [[study.parameter]] 'Nd': the deck has no parameter 'Nd'; did "
                 "you mean 'Na'? (parameters: 'Na', 'tau'); a study varies a parameter of "
                 "[parameters] or a dotted deck path");
}

TEST(StudyDeck, ZippedListsMustBeAsLong) {
  const auto problems = problems_of(with(kDeck, "combine = \"grid\"", "combine = \"zip\""));
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_NE(problems[0].find("'Na' has 2 values and 'tau' 3"), std::string::npos) << problems[0];
}

TEST(StudyDeck, AValueThatWouldLeaveTheFolderIsRefusedAtTheValue) {
  const auto problems =
      problems_of(with(kDeck, "values = [1e15, 1e16]", "values = [1e15, \"../../escape\"]"));
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0].substr(0, 6), "41:17:") << problems[0];
  EXPECT_NE(problems[0].find("\"../../escape\" must be made of the characters"), std::string::npos)
      << problems[0];
  const auto label = problems_of(with(kDeck, "label = \"t\"", "label = \"../t\""));
  ASSERT_EQ(label.size(), 1u) << ::testing::PrintToString(label);
  EXPECT_NE(label[0].find("'label' in [[study.parameter]] 'tau': '../t' stands for the parameter"),
            std::string::npos)
      << label[0];
}

TEST(StudyDeck, RepeatedValuesAndBothFormsAreRefused) {
  expect_problem(with(kDeck, "values = [1e15, 1e16]", "values = [1e15, 1.0e15]"),
                 "41:17: 'values' in [[study.parameter]] 'Na': 1e+15 is listed twice");
  const auto both = problems_of(with(kDeck, "values = [1e15, 1e16]", "values = [1e15]\nstart = 1"));
  ASSERT_EQ(both.size(), 1u) << ::testing::PrintToString(both);
  EXPECT_NE(both[0].find("give either 'values' or 'start', 'stop' and 'step', not both"),
            std::string::npos);
}

TEST(StudyDeck, TheQuantityNamesASweepAndItsBias) {
  expect_problem(with(kDeck, "sweep = \"forward\"", "sweep = \"froward\""),
                 "51:9: 'sweep' in [study.quantity]: the deck has no sweep 'froward'; did you "
                 "mean 'forward'? (sweeps: 'forward')");
  expect_problem(with(kDeck, "at = { anode = 0.3 }", "at = { cathode = 0 }"),
                 "53:6: 'at' in [study.quantity] must give the voltage of 'anode', which sweep "
                 "'forward' steps");
  expect_problem(with(kDeck, "at = { anode = 0.3 }", "at = { anode = 0.3, gate = 1 }"),
                 "53:21: 'at' in [study.quantity]: unknown contact 'gate' (contacts: 'anode', "
                 "'cathode')");
}

TEST(StudyDeck, AStudyWithoutParametersVariesNothing) {
  const std::string text = kDeck.substr(0, kDeck.find("[[study.parameter]]"));
  const auto problems = problems_of(text);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_NE(problems[0].find("[study] varies nothing"), std::string::npos) << problems[0];
}

/// kDeck with a refinement parameter `mc` dividing a spacing, and its
/// [study.mesh_error] at lines 56-59.
std::string mesh_error_deck() {
  return with(with(kDeck, "tau = 1e-5", "tau = 1e-5\nmc = 1"), "max_spacing = 0.5",
              "max_spacing = \"0.5/mc\"") +
         "\n[study.mesh_error]\nparameter = \"mc\"\nfactor = 2\norder = 1\n";
}

TEST(StudyDeck, MeshErrorNamesTheRefinementParameterWithItsValue) {
  const Deck deck = load(mesh_error_deck());
  ASSERT_TRUE(deck.study && deck.study->mesh_error);
  const StudyMeshError& m = *deck.study->mesh_error;
  EXPECT_EQ(m.parameter, "mc");
  EXPECT_EQ(m.factor, 2);
  EXPECT_EQ(m.order, 1);
  EXPECT_EQ(m.value, 1);
  EXPECT_TRUE(deck.warnings.empty()) << ::testing::PrintToString(deck.warnings);
  // A variant's --set gives its own value; an expression is evaluated.
  EXPECT_EQ(load_deck(test::write_deck(mesh_error_deck()), {"mc=3"}).study->mesh_error->value, 3);
  const Deck expression = load(with(mesh_error_deck(), "mc = 1", "mc = \"Na/4e15\""));
  EXPECT_DOUBLE_EQ(expression.study->mesh_error->value, 2.5);
  // The defaults.
  const Deck defaults = load(with(mesh_error_deck(), "factor = 2\norder = 1\n", ""));
  EXPECT_EQ(defaults.study->mesh_error->factor, 2);
  EXPECT_EQ(defaults.study->mesh_error->order, 1);
  EXPECT_FALSE(load(kDeck).study->mesh_error);
}

TEST(StudyDeck, MeshErrorMistakesAreLocated) {
  expect_problem(with(mesh_error_deck(), "factor = 2", "facter = 2"),
                 "58:1: unknown key 'facter' in [study.mesh_error]; did you mean 'factor'?");
  expect_problem(with(mesh_error_deck(), "factor = 2", "factor = 1"),
                 "58:10: 'factor' in [study.mesh_error] must be greater than 1 (the refined "
                 "run's parameter is its value times factor), got 1");
  expect_problem(with(mesh_error_deck(), "factor = 2", "factor = 0.5"),
                 "58:10: 'factor' in [study.mesh_error] must be greater than 1 (the refined "
                 "run's parameter is its value times factor), got 0.5");
  expect_problem(with(mesh_error_deck(), "order = 1", "order = 0"),
                 "59:9: 'order' in [study.mesh_error] must be > 0, got 0");
  expect_problem(with(mesh_error_deck(), "order = 1", "order = -2"),
                 "59:9: 'order' in [study.mesh_error] must be > 0, got -2");
  const auto unknown =
      problems_of(with(mesh_error_deck(), "parameter = \"mc\"", "parameter = \"mx\""));
  ASSERT_EQ(unknown.size(), 1u) << ::testing::PrintToString(unknown);
  EXPECT_EQ(unknown[0].substr(0, 6), "57:13:") << unknown[0];
  EXPECT_NE(unknown[0].find("'parameter' in [study.mesh_error]: the deck has no parameter 'mx'; "
                            "did you mean 'mc'?"),
            std::string::npos)
      << unknown[0];
  const auto missing = problems_of(with(mesh_error_deck(), "parameter = \"mc\"\n", ""));
  ASSERT_EQ(missing.size(), 1u) << ::testing::PrintToString(missing);
  EXPECT_NE(missing[0].find("missing required key 'parameter' in [study.mesh_error]"),
            std::string::npos)
      << missing[0];
}

TEST(StudyDeck, MeshErrorRefusesAParameterThatIsNoNumber) {
  const auto word = problems_of(with(mesh_error_deck(), "mc = 1", "mc = true"));
  ASSERT_FALSE(word.empty());
  EXPECT_NE(word.back().find("57:13: 'parameter' in [study.mesh_error]: 'mc' is a boolean, not a "
                             "number"),
            std::string::npos)
      << ::testing::PrintToString(word);
  // An expression that gives no number is refused where it is written.
  const auto expression = problems_of(with(mesh_error_deck(), "mc = 1", "mc = \"2*(\""));
  ASSERT_FALSE(expression.empty());
  EXPECT_EQ(expression[0].substr(0, 2), "4:") << ::testing::PrintToString(expression);
}

TEST(StudyDeck, MeshErrorWarnsWhenTheMeshDoesNotUseTheParameter) {
  const Deck deck = load(with(mesh_error_deck(), "max_spacing = \"0.5/mc\"", "max_spacing = 0.5"));
  ASSERT_EQ(deck.warnings.size(), 1u) << ::testing::PrintToString(deck.warnings);
  EXPECT_NE(deck.warnings[0].find("no value in [mesh] uses 'mc'"), std::string::npos)
      << deck.warnings[0];
}

}  // namespace
}  // namespace tessera
