// SPDX-License-Identifier: GPL-3.0-or-later
// Each class of deck mistake gives its message, at the right place, and
// every mistake of a deck is reported at once.
#include <gtest/gtest.h>

#include <cmath>

#include "io/deck.hpp"
#include "tests/common/deck_testing.hpp"

namespace tessera {
namespace {

using test::expect_problem;
using test::problems_of;
using test::with;
using test::write_deck;

// A small valid deck; each test changes one thing in it.
const std::string kValidDeck = R"(# line 1
[parameters]
L = 2.0
W = "L/2"

[[region]]
name = "si"
material = "Si"
box = { x = [0, "L"], y = [0, "W"], z = [0, 1] }

[[region]]
name = "ox"
material = "SiO2"
box = { x = [0, "L"], y = [0, "W"], z = [1, 1.5] }

[[doping]]
species = "donor"
peak = 1e16

[[contact]]
name = "left"
box = { x = [0, 0], y = [0, "W"], z = [0, 1] }

[[contact]]
name = "right"
box = { x = ["L", "L"], y = [0, "W"], z = [0, 1] }

[mesh.x]
max_spacing = 0.5
[mesh.y]
max_spacing = 1
[mesh.z]
max_spacing = 0.25

[[sweep]]
name = "iv"
contact = "left"
start = 0
stop = 0.5
step = 0.1
)";

TEST(DeckErrors, ValidDeckLoads) {
  const Deck deck = load_deck(write_deck(kValidDeck));
  EXPECT_EQ(deck.device.regions.size(), 2u);
  EXPECT_EQ(deck.device.materials.count("SiO2"), 1u);
  // A doping profile without region or box covers every region's bounds.
  EXPECT_EQ(deck.device.doping[0].window.hi, (Vec3{2, 1, 1.5}));
}

TEST(DeckErrors, MessageFormatIsDeckLineColumn) {
  const std::string path = write_deck(with(kValidDeck, "max_spacing = 0.5", "max_spacing = 0"));
  try {
    load_deck(path);
    FAIL() << "no DeckError";
  } catch (const DeckError& error) {
    ASSERT_EQ(error.problems.size(), 1u);
    EXPECT_EQ(error.problems[0], path + ":29:15: 'max_spacing' in [mesh.x] must be > 0, got 0");
    EXPECT_EQ(std::string(error.what()), error.problems[0]);
  }
}

TEST(DeckErrors, AllProblemsAtOnceInFileOrder) {
  std::string text = with(kValidDeck, "max_spacing = 0.5", "max_spacing = -1");
  text = with(text, "peak = 1e16", "peak = -1");
  text = with(text, "step = 0.1", "step = 0");
  const std::vector<std::string> problems = problems_of(text);
  ASSERT_EQ(problems.size(), 3u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0], "18:8: 'peak' in [[doping]] must be >= 0, got -1");
  EXPECT_EQ(problems[1], "29:15: 'max_spacing' in [mesh.x] must be > 0, got -1");
  EXPECT_EQ(problems[2], "40:8: 'step' in [[sweep]] 'iv' must not be 0");
}

TEST(DeckErrors, TomlSyntaxError) {
  const std::vector<std::string> problems = problems_of(with(kValidDeck, "L = 2.0", "L = = 2"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("3:", 0), 0u) << problems[0];
  EXPECT_NE(problems[0].find("TOML syntax error"), std::string::npos);
}

TEST(DeckErrors, MissingFile) {
  try {
    load_deck("/nonexistent/deck.toml");
    FAIL() << "no DeckError";
  } catch (const DeckError& error) {
    ASSERT_EQ(error.problems.size(), 1u);
    EXPECT_EQ(error.problems[0], "/nonexistent/deck.toml: cannot open the deck file for reading");
  }
}

TEST(DeckErrors, UnknownKeysWithSuggestions) {
  expect_problem(with(kValidDeck, "max_spacing = 0.5", "max_spaceing = 0.5\nmax_spacing = 0.5"),
                 "29:1: unknown key 'max_spaceing' in [mesh.x]; did you mean 'max_spacing'?");
  expect_problem(with(kValidDeck, "[[region]]", "[[regions]]\nname = 'x'\n[[region]]"),
                 "6:3: unknown key 'regions' in the top level; did you mean 'region'?");
  expect_problem(with(kValidDeck, "name = \"si\"", "name = \"si\"\nmaterail = 'Si'"),
                 "8:1: unknown key 'materail' in [[region]] 'si'; did you mean 'material'?");
  expect_problem(with(kValidDeck, "z = [0, 1] }", "z = [0, 1], w = [0, 1] }"),
                 "9:49: unknown key 'w' in 'box' in [[region]] 'si' (known keys: 'x', 'y', 'z')");
  expect_problem(with(kValidDeck, "[mesh.x]", "[mesh.X]\nmax_spacing = 1\n[mesh.x]"),
                 "28:7: unknown key 'X' in [mesh]; did you mean 'x'?");
}

TEST(DeckErrors, WrongTypes) {
  expect_problem(with(kValidDeck, "max_spacing = 0.5", "max_spacing = true"),
                 "29:15: 'max_spacing' in [mesh.x]: expected a number or an expression string, "
                 "got a boolean");
  expect_problem(with(kValidDeck, "name = \"si\"", "name = 3"),
                 "7:8: 'name' in [[region]]: expected a string, got an integer");
  expect_problem(with(kValidDeck, "y = [0, \"W\"], z = [0, 1] }", "y = [0], z = [0, 1] }"),
                 "9:27: 'y' in 'box' in [[region]] 'si': expected an array of two numbers "
                 "[lo, hi], got an array of 1 values");
  expect_problem(with(kValidDeck, "[mesh.z]\nmax_spacing = 0.25", "[mesh]\nz = 1"),
                 "33:5: 'z' in [mesh]: expected a table, got an integer");
  expect_problem(kValidDeck + "[output]\nfields = 1\n",
                 "42:10: 'fields' in [output]: expected a boolean, \"all\" or a list of field "
                 "names, got an integer");
  expect_problem(kValidDeck + "[solver]\nmax_newton_iterations = 2.5\n",
                 "42:25: 'max_newton_iterations' in [solver]: expected an integer, got 2.5");
}

TEST(DeckErrors, ArrayOfTablesWrittenAsTable) {
  const std::vector<std::string> problems = problems_of(with(kValidDeck, "[[doping]]", "[doping]"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "16:1: 'doping' in the top level: expected an array of tables, got a table (write "
            "[[doping]], with double brackets, for each element)");
}

TEST(DeckErrors, MissingRequiredKeys) {
  expect_problem(with(kValidDeck, "material = \"Si\"\n", ""),
                 "6:1: missing required key 'material' in [[region]] 'si'");
  expect_problem(with(kValidDeck, "species = \"donor\"\n", ""),
                 "16:1: missing required key 'species' in [[doping]]");
  expect_problem(with(kValidDeck, ", z = [0, 1] }", " }"),
                 "9:7: missing required key 'z' in 'box' in [[region]] 'si'");
  expect_problem(with(kValidDeck, "[mesh.z]\nmax_spacing = 0.25\n", ""),
                 "28:1: missing required table 'z' in [mesh]");
  expect_problem(with(kValidDeck, "stop = 0.5\n", ""),
                 "35:1: missing required key 'stop' in [[sweep]] 'iv'");
}

TEST(DeckErrors, DuplicateNames) {
  expect_problem(with(kValidDeck, "name = \"ox\"", "name = \"si\""),
                 "12:8: duplicate region name 'si' (first defined at line 7); names must be "
                 "unique");
  expect_problem(with(kValidDeck, "name = \"right\"", "name = \"left\""),
                 "25:8: duplicate contact name 'left' (first defined at line 21); names must be "
                 "unique");
  expect_problem(kValidDeck +
                     "[[sweep]]\nname = \"iv\"\ncontact = \"right\"\nstart = 0\nstop = "
                     "1\nstep = 0.5\n",
                 "42:8: duplicate sweep name 'iv' (first defined at line 36); names must be "
                 "unique");
}

TEST(DeckErrors, UndefinedReferences) {
  expect_problem(with(kValidDeck, "material = \"Si\"", "material = \"Sil\""),
                 "8:12: 'material' in [[region]] 'si': unknown material 'Sil'; did you mean "
                 "'Si'? (known materials: 'Si', 'SiO2'; define others in [materials.NAME])");
  expect_problem(with(kValidDeck, "species = \"donor\"", "region = \"sj\"\nspecies = \"donor\""),
                 "17:10: 'region' in [[doping]]: unknown region 'sj'; did you mean 'si'? "
                 "(regions: 'si', 'ox')");
  expect_problem(with(kValidDeck, "species = \"donor\"", "region = \"ox\"\nspecies = \"donor\""),
                 "17:10: 'region' in [[doping]]: region 'ox' is SiO2, not a semiconductor; only "
                 "semiconductors are doped");
}

TEST(DeckErrors, Materials) {
  const Deck deck = load_deck(
      write_deck(with(kValidDeck, "material = \"SiO2\"", "material = \"oxide\"") +
                 "[materials.oxide]\nbase = \"SiO2\"\npermittivity = \"2*L\"\n"
                 "[materials.Si.electrons.masetti]\nmu_max = 1000\n[materials.Si]\nni = 1e10\n"));
  const Material& oxide = deck.device.materials.at("oxide");
  EXPECT_EQ(oxide.name, "oxide");
  EXPECT_EQ(oxide.kind, MaterialKind::insulator);
  EXPECT_DOUBLE_EQ(oxide.permittivity, 4.0);
  EXPECT_DOUBLE_EQ(deck.device.materials.at("Si").electrons.masetti.mu_max, 1000);
  EXPECT_EQ(deck.device.materials.at("Si").ni, std::optional<double>(1e10));

  expect_problem(kValidDeck + "[materials.Ge]\npermittivity = 16\n",
                 "41:1: material 'Ge' is not built in, so [materials.Ge] needs a `base` to start "
                 "from (built-in: 'Si', 'SiO2')");
  expect_problem(kValidDeck + "[materials.Ge]\nbase = \"si\"\n",
                 "42:8: 'base' in [materials.Ge]: 'si' is not a built-in material; did you mean "
                 "'Si'? (built-in: 'Si', 'SiO2')");
  expect_problem(kValidDeck + "[materials.Si.holes]\ntau_srh = 0\n",
                 "42:11: 'tau_srh' in [materials.Si.holes] must be > 0, got 0");
  expect_problem(kValidDeck + "[materials.Si.holes.masetti]\nmu_maxx = 1\n",
                 "42:1: unknown key 'mu_maxx' in [materials.Si.holes.masetti]; did you mean "
                 "'mu_max'?");
}

TEST(DeckErrors, ContactMustTouchASemiconductor) {
  // The oxide sits on z in [1, 1.5]; a contact on top of it misses the silicon.
  expect_problem(with(kValidDeck, "box = { x = [0, 0], y = [0, \"W\"], z = [0, 1] }",
                      "box = { x = [0, \"L\"], y = [0, \"W\"], z = [1.5, 1.5] }"),
                 "22:7: contact 'left': its box (x = [0, 2], y = [0, 1], z = [1.5, 1.5]) touches "
                 "no semiconductor region (semiconductor regions: 'si' at x = [0, 2], y = [0, 1], "
                 "z = [0, 1]); for a gate on the insulator, set type = \"gate\"");
  // Touching the silicon only at its top face still counts.
  EXPECT_TRUE(problems_of(with(kValidDeck, "box = { x = [0, 0], y = [0, \"W\"], z = [0, 1] }",
                               "box = { x = [0, \"L\"], y = [0, \"W\"], z = [1, 1] }"))
                  .empty());
}

TEST(DeckErrors, InvertedBoxes) {
  expect_problem(with(kValidDeck, "z = [1, 1.5]", "z = [1.5, 1]"),
                 "14:41: 'z' in 'box' in [[region]] 'ox' must have hi > lo, got [1.5, 1]");
  expect_problem(with(kValidDeck, "z = [1, 1.5]", "z = [1, 1]"),
                 "14:41: 'z' in 'box' in [[region]] 'ox' must have hi > lo, got [1, 1]");
  expect_problem(with(kValidDeck, "x = [0, 0], y = [0, \"W\"]", "x = [0, 0], y = [\"W\", 0]"),
                 "22:25: 'y' in 'box' in [[contact]] 'left' must have hi >= lo, got [1, 0]");
}

TEST(DeckErrors, NegativeAndNonFiniteSizes) {
  expect_problem(kValidDeck + "[device]\ntemperature = 0\n",
                 "42:15: 'temperature' in [device] must be > 0, got 0");
  expect_problem(with(kValidDeck, "max_spacing = 1", "max_spacing = \"W - 1\""),
                 "31:15: 'max_spacing' in [mesh.y] must be > 0, got 0 (from \"W - 1\")");
  expect_problem(with(kValidDeck, "max_spacing = 0.5",
                      "max_spacing = 0.5\ngrading = [{ at = 1, h = 0, ratio = 1.2 }]"),
                 "30:26: 'h' in 'grading' in [mesh.x] must be > 0, got 0");
  expect_problem(with(kValidDeck, "max_spacing = 0.5",
                      "max_spacing = 0.5\ngrading = [{ at = 1, h = 0.1, ratio = 0.9 }]"),
                 "30:39: 'ratio' in 'grading' in [mesh.x] must be >= 1, got 0.9");
  expect_problem(with(kValidDeck, "peak = 1e16", "peak = 1e16\ndepth = -0.1"),
                 "19:9: 'depth' in [[doping]] must be >= 0, got -0.1");
  expect_problem(with(kValidDeck, "peak = 1e16", "peak = 1e16\nlateral = -0.1"),
                 "19:11: 'lateral' in [[doping]] must be >= 0, got -0.1");
  expect_problem(with(kValidDeck, "max_spacing = 0.5", "max_spacing = \"1/(L-2)\""),
                 "29:15: 'max_spacing' in [mesh.x] is not finite (\"1/(L-2)\" gives inf)");
  expect_problem(with(kValidDeck, "max_spacing = 0.5", "max_spacing = nan"),
                 "29:15: 'max_spacing' in [mesh.x] is not finite (nan)");
}

TEST(DeckErrors, Expressions) {
  expect_problem(with(kValidDeck, "max_spacing = 0.5", "max_spacing = \"L/\""),
                 "29:15: 'max_spacing' in [mesh.x]: invalid expression \"L/\": Unexpected end of "
                 "expression at position 3");
  expect_problem(with(kValidDeck, "max_spacing = 0.5", "max_spacing = \"Lx/4\""),
                 "29:15: 'max_spacing' in [mesh.x]: unknown parameter 'Lx' in \"Lx/4\"; did you "
                 "mean 'L'?");
  const Deck deck = load_deck(write_deck(
      with(kValidDeck, "max_spacing = 0.5", "max_spacing = \"sqrt(L)*max(W, 0.1) / 4\"") +
      "[device]\ntemperature = \"_pi * 100\"\n"));
  EXPECT_DOUBLE_EQ(deck.mesh.axes[0].max_spacing, std::sqrt(2.0) / 4);
  EXPECT_NEAR(deck.device.temperature, 100 * M_PI, 1e-8);  // muParser's _pi has 13 digits
}

TEST(DeckErrors, ParameterProblems) {
  expect_problem(with(kValidDeck, "W = \"L/2\"", "W = \"L/2\"\nA = \"B + 1\"\nB = \"2*A\""),
                 "5:5: parameters depend on each other in a cycle: A -> B -> A");
  expect_problem(with(kValidDeck, "W = \"L/2\"", "W = \"L/2\"\nC = \"C\""),
                 "5:5: parameters depend on each other in a cycle: C -> C");
  expect_problem(with(kValidDeck, "W = \"L/2\"", "W = \"L/2 + Q\""),
                 "4:5: parameter 'W': unknown parameter 'Q' in \"L/2 + Q\" (parameters: 'L', 'W')");
  expect_problem(with(kValidDeck, "W = \"L/2\"", "W = true"),
                 "4:5: parameter 'W': expected a number or an expression string, got a boolean");
  expect_problem(with(kValidDeck, "W = \"L/2\"", "W = \"L/2\"\n\"my-width\" = 1"),
                 "5:1: parameter name 'my-width' is not an identifier (letters, digits and '_', "
                 "not starting with a digit)");
  expect_problem(with(kValidDeck, "W = \"L/2\"", "W = \"L/2\"\nexp = 1"),
                 "5:1: parameter name 'exp' is a function of expressions (sqrt, exp, max, ...); "
                 "choose another name");
  // Parameters may be written in any order.
  const Deck deck = load_deck(write_deck(with(kValidDeck, "L = 2.0", "L = \"2*H\"\nH = 1")));
  EXPECT_DOUBLE_EQ(deck.device.parameters.at("W"), 1.0);
}

TEST(DeckErrors, Sweeps) {
  expect_problem(with(kValidDeck, "contact = \"left\"", "contact = \"lft\""),
                 "37:11: 'contact' in [[sweep]] 'iv': unknown contact 'lft'; did you mean "
                 "'left'? (contacts: 'left', 'right')");
  expect_problem(with(kValidDeck, "step = 0.1", "step = -0.1"),
                 "40:8: 'step' in [[sweep]] 'iv' is -0.1, which leads away from stop: from start "
                 "0 to stop 0.5 the step must be positive");
  expect_problem(with(kValidDeck, "step = 0.1", "step = 0.1\nmin_step = 0"),
                 "41:12: 'min_step' in [[sweep]] 'iv' must be > 0, got 0");
  expect_problem(with(kValidDeck, "step = 0.1", "step = 0.1\nhold = { rigth = 1 }"),
                 "41:10: 'hold' in [[sweep]] 'iv': unknown contact 'rigth'; did you mean "
                 "'right'? (contacts: 'left', 'right')");
  expect_problem(with(kValidDeck, "step = 0.1", "step = 0.1\nhold = { left = 1 }"),
                 "41:10: 'hold' in [[sweep]] 'iv': 'left' is the swept contact; it cannot also "
                 "be held");
  const Deck deck = load_deck(write_deck(
      with(kValidDeck, "step = 0.1", "step = -0.1\nstop = -0.5\nhold = { right = \"W/4\" }")
          .replace(kValidDeck.find("stop = 0.5\n"), 11, "")));
  EXPECT_DOUBLE_EQ(deck.sweeps[0].stop, -0.5);
  EXPECT_DOUBLE_EQ(deck.sweeps[0].hold.at("right"), 0.25);
}

TEST(DeckErrors, EnumValues) {
  expect_problem(kValidDeck + "[physics]\nmobility = \"masseti\"\n",
                 "42:12: 'mobility' in [physics]: 'masseti' is not allowed; did you mean "
                 "'masetti'? (allowed: 'constant', 'masetti', 'caughey_thomas')");
  expect_problem(kValidDeck + "[physics]\nrecombination = [\"augr\"]\n",
                 "42:18: 'recombination' in [physics]: 'augr' is not allowed; did you mean "
                 "'auger'? (allowed: 'srh', 'auger')");
  expect_problem(with(kValidDeck, "species = \"donor\"", "species = \"donors\""),
                 "17:11: 'species' in [[doping]]: 'donors' is not allowed; did you mean "
                 "'donor'? (allowed: 'donor', 'acceptor')");
  expect_problem(with(kValidDeck, "name = \"left\"", "name = \"left\"\ntype = \"schottky\""),
                 "22:8: 'type' in [[contact]] 'left': 'schottky' is not allowed (allowed: "
                 "'ohmic', 'gate')");
  const Deck deck = load_deck(write_deck(kValidDeck + "[physics]\nrecombination = []\n"));
  EXPECT_FALSE(deck.physics.srh);
}

TEST(DeckErrors, NoRegionOrNoContact) {
  std::string no_contacts = kValidDeck;
  no_contacts = no_contacts.substr(0, no_contacts.find("[[contact]]")) +
                no_contacts.substr(no_contacts.find("[mesh.x]"));
  const std::vector<std::string> problems = problems_of(no_contacts);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0], "1:1: the deck defines no contact: add a [[contact]] with name and box");
  EXPECT_NE(problems[1].find("unknown contact 'left'"), std::string::npos);

  const std::string no_regions =
      "[mesh.x]\nmax_spacing = 1\n[mesh.y]\nmax_spacing = 1\n"
      "[mesh.z]\nmax_spacing = 1\n";
  const std::vector<std::string> empty = problems_of(no_regions);
  ASSERT_EQ(empty.size(), 2u) << ::testing::PrintToString(empty);
  EXPECT_EQ(empty[0],
            "1:1: the deck defines no region: add a [[region]] with name, material and box (or "
            "prism)");
  EXPECT_EQ(empty[1], "1:1: the deck defines no contact: add a [[contact]] with name and box");
}

}  // namespace
}  // namespace tessera
