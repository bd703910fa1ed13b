// SPDX-License-Identifier: GPL-3.0-or-later
// The MOSFET keys of a deck: gate contacts and their work functions,
// [[interface]] charges, surface / high-field / band-gap models and their
// material parameters, nested sweeps. Each lands in its struct; each
// mistake gives its message at its place.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "tests/common/deck_testing.hpp"

namespace tessera {
namespace {

using test::expect_problem;
using test::load;
using test::problems_of;
using test::with;
using test::write_deck;

// A small MOSFET: a p-type silicon block under a gate oxide, source and
// drain on the silicon top beside the oxide. Each test changes one thing.
const std::string kMosfet = R"(# line 1
[parameters]
L = 1.0

[[region]]
name = "si"
material = "Si"
box = { x = [0, "L"], y = [0, 1], z = [0, 1] }

[[region]]
name = "ox"
material = "SiO2"
box = { x = [0.25, 0.75], y = [0, 1], z = [1, 1.01] }

[[doping]]
species = "acceptor"
peak = 1e17

[[contact]]
name = "source"
box = { x = [0, 0.2], y = [0, 1], z = [1, 1] }

[[contact]]
name = "drain"
box = { x = [0.8, "L"], y = [0, 1], z = [1, 1] }

[[contact]]
name = "gate"
type = "gate"
gate_material = "n+poly"
box = { x = [0.25, 0.75], y = [0, 1], z = [1.01, 1.01] }

[mesh.x]
max_spacing = 0.1
[mesh.y]
max_spacing = 1
[mesh.z]
max_spacing = 0.1

[[sweep]]
name = "idvg"
contact = "gate"
start = 0
stop = 1
step = 0.25
)";

const std::string kGateKeys = "type = \"gate\"\ngate_material = \"n+poly\"\n";

// ---- contacts ---------------------------------------------------------------

TEST(DeckGates, PolyGateTakesTheFirstSemiconductorsBandEdges) {
  const Deck deck = load(kMosfet);
  ASSERT_EQ(deck.device.contacts.size(), 3u);
  EXPECT_EQ(deck.device.contacts[0].kind, ContactKind::ohmic);
  const Contact& gate = deck.device.contacts[2];
  EXPECT_EQ(gate.kind, ContactKind::gate);
  EXPECT_DOUBLE_EQ(gate.work_function, 4.05);  // n+: the affinity of Si
  EXPECT_EQ(gate.box.lo, (Vec3{0.25, 0, 1.01}));

  // After the deck's overrides of that material.
  const Deck p_poly = load(with(kMosfet, "\"n+poly\"", "\"p+poly\"") +
                           "[materials.Si]\naffinity = 4.0\nband_gap = 1.1\n");
  EXPECT_DOUBLE_EQ(p_poly.device.contacts[2].work_function, 5.1);
  EXPECT_DOUBLE_EQ(p_poly.device.materials.at("Si").affinity, 4.0);
}

TEST(DeckGates, WorkFunctionGivenOrAgreeingWithTheMaterial) {
  const std::string metal =
      with(kMosfet, "gate_material = \"n+poly\"", "gate_material = \"metal\"\nwork_function = 4.6");
  EXPECT_DOUBLE_EQ(load(metal).device.contacts[2].work_function, 4.6);
  const std::string bare = with(kMosfet, "gate_material = \"n+poly\"", "work_function = \"4.5\"");
  EXPECT_DOUBLE_EQ(load(bare).device.contacts[2].work_function, 4.5);
  // Within 1 meV of n+ poly: agrees, and the stated value is used.
  const std::string both = with(kMosfet, "gate_material = \"n+poly\"",
                                "gate_material = \"n+poly\"\nwork_function = 4.0505");
  EXPECT_DOUBLE_EQ(load(both).device.contacts[2].work_function, 4.0505);
}

TEST(DeckGates, WorkFunctionProblems) {
  expect_problem(with(kMosfet, "gate_material = \"n+poly\"\n", ""),
                 "27:1: [[contact]] 'gate' is a gate but has no work function: give "
                 "'work_function' (eV) or 'gate_material' ('n+poly', 'p+poly', 'metal')");
  expect_problem(with(kMosfet, "\"n+poly\"", "\"metal\""),
                 "30:17: 'gate_material' in [[contact]] 'gate': a 'metal' gate has no built-in "
                 "work function; add 'work_function' (eV)");
  expect_problem(with(kMosfet, "gate_material = \"n+poly\"",
                      "gate_material = \"p+poly\"\nwork_function = 4.05"),
                 "31:17: 'work_function' in [[contact]] 'gate' is 4.05 eV, but gate_material "
                 "'p+poly' gives 5.1741 eV (from material 'Si'); give only one of them");
  expect_problem(with(kMosfet, "\"n+poly\"", "\"npoly\""),
                 "30:17: 'gate_material' in [[contact]] 'gate': 'npoly' is not allowed; did you "
                 "mean 'n+poly'? (allowed: 'n+poly', 'p+poly', 'metal')");
  expect_problem(with(kMosfet, "gate_material = \"n+poly\"", "work_function = 0"),
                 "30:17: 'work_function' in [[contact]] 'gate' must be > 0, got 0");
  expect_problem(with(kMosfet, "name = \"drain\"", "name = \"drain\"\nwork_function = 4.1"),
                 "25:17: 'work_function' in [[contact]] 'drain': only a gate has a work "
                 "function; set type = \"gate\" or remove 'work_function'");
  expect_problem(with(kMosfet, "name = \"drain\"", "name = \"drain\"\ngate_material = \"metal\""),
                 "25:17: 'gate_material' in [[contact]] 'drain': only a gate has a work "
                 "function; set type = \"gate\" or remove 'gate_material'");
}

TEST(DeckGates, BothKeysWrongGiveBothProblems) {
  const std::vector<std::string> problems = problems_of(
      with(kMosfet, "gate_material = \"n+poly\"", "gate_material = \"poly\"\nwork_function = -4"));
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0].rfind("30:17: 'gate_material'", 0), 0u) << problems[0];
  EXPECT_EQ(problems[1].rfind("31:17: 'work_function'", 0), 0u) << problems[1];
}

TEST(DeckGates, PolyGateNeedsASemiconductor) {
  const std::string oxide_only = R"(
[[region]]
name = "ox"
material = "SiO2"
box = { x = [0, 1], y = [0, 1], z = [0, 1] }

[[contact]]
name = "gate"
type = "gate"
gate_material = "p+poly"
box = { x = [0, 1], y = [0, 1], z = [1, 1] }

[mesh.x]
max_spacing = 1
[mesh.y]
max_spacing = 1
[mesh.z]
max_spacing = 1
)";
  expect_problem(oxide_only,
                 "10:17: 'gate_material' in [[contact]] 'gate': 'p+poly' takes its band edges "
                 "from the first semiconductor region, but the deck has none; give "
                 "'work_function' (eV) instead");
}

TEST(DeckGates, AGateLiesOnAnInsulator) {
  // On the silicon's bottom face: no insulator there.
  expect_problem(with(kMosfet, "box = { x = [0.25, 0.75], y = [0, 1], z = [1.01, 1.01] }",
                      "box = { x = [0, 1], y = [0, 1], z = [0, 0] }"),
                 "31:7: contact 'gate': its box (x = [0, 1], y = [0, 1], z = [0, 0]) touches no "
                 "insulator region (insulator regions: 'ox' at x = [0.25, 0.75], y = [0, 1], z = "
                 "[1, 1.01]); a gate lies on an insulator: for a contact on the semiconductor, set "
                 "type = \"ohmic\"");
  // An ohmic contact on the oxide top only is pointed to type = "gate".
  expect_problem(with(kMosfet, kGateKeys, ""),
                 "29:7: contact 'gate': its box (x = [0.25, 0.75], y = [0, 1], z = [1.01, 1.01]) "
                 "touches no semiconductor region (semiconductor regions: 'si' at x = [0, 1], y = "
                 "[0, 1], z = [0, 1]); for a gate on the insulator, set type = \"gate\"");
}

// ---- interfaces -------------------------------------------------------------

TEST(DeckInterfaces, FixedChargesInEitherOrder) {
  EXPECT_TRUE(load(kMosfet).device.interface_charges.empty());
  const Deck deck = load(kMosfet +
                         "[[interface]]\nregions = [\"si\", \"ox\"]\nfixed_charge = \"3e10*L\"\n"
                         "[[interface]]\nregions = [\"ox\", \"si2\"]\nfixed_charge = -1e11\n"
                         "[[interface]]\nregions = [\"si2\", \"si\"]\n"
                         "[[region]]\nname = \"si2\"\nmaterial = \"Si\"\n"
                         "box = { x = [0.75, 1], y = [0, 1], z = [1, 1.01] }\n");
  const std::vector<InterfaceCharge>& charges = deck.device.interface_charges;
  ASSERT_EQ(charges.size(), 3u);
  EXPECT_EQ(charges[0].region_a, "si");
  EXPECT_EQ(charges[0].region_b, "ox");
  EXPECT_DOUBLE_EQ(charges[0].density, 3e10);
  EXPECT_EQ(charges[1].region_a, "ox");
  EXPECT_EQ(charges[1].region_b, "si2");
  EXPECT_DOUBLE_EQ(charges[1].density, -1e11);
  EXPECT_DOUBLE_EQ(charges[2].density, 0.0);  // the default
}

TEST(DeckInterfaces, Problems) {
  const std::string interface = kMosfet + "[[interface]]\n";  // on line 46
  expect_problem(interface + "regions = [\"si\", \"oxx\"]\n",
                 "47:18: 'regions' in [[interface]]: unknown region 'oxx'; did you mean 'ox'? "
                 "(regions: 'si', 'ox')");
  expect_problem(interface + "regions = [\"si\", \"si\"]\n",
                 "47:11: 'regions' in [[interface]]: both are 'si'; an interface lies between "
                 "two different regions");
  expect_problem(interface + "regions = [\"si\"]\n",
                 "47:11: 'regions' in [[interface]]: expected the names of two regions [\"a\", "
                 "\"b\"], got an array of 1 values");
  expect_problem(interface + "regions = \"si\"\n",
                 "47:11: 'regions' in [[interface]]: expected the names of two regions [\"a\", "
                 "\"b\"], got a string");
  expect_problem(interface + "fixed_charge = 1e10\n",
                 "46:1: missing required key 'regions' in [[interface]]");
  expect_problem(interface + "regions = [\"si\", \"ox\"]\nfixed_charge = true\n",
                 "48:16: 'fixed_charge' in [[interface]]: expected a number or an expression "
                 "string, got a boolean");
  expect_problem(interface + "regions = [\"si\", \"ox\"]\ncharge = 1\n",
                 "48:1: unknown key 'charge' in [[interface]] (known keys: 'regions', "
                 "'fixed_charge')");
  expect_problem(
      interface + "regions = [\"si\", \"ox\"]\n[[interface]]\nregions = [\"ox\", \"si\"]\n",
      "49:11: 'regions' in [[interface]]: the interface between 'ox' and 'si' is "
      "already set at line 47; give each pair of regions one [[interface]]");
  // The oxide lifted off the silicon, its gate with it.
  expect_problem(with(with(interface, "z = [1, 1.01]", "z = [1.5, 1.51]"), "z = [1.01, 1.01]",
                      "z = [1.51, 1.51]") +
                     "regions = [\"si\", \"ox\"]\n",
                 "47:11: 'regions' in [[interface]]: regions 'si' (x = [0, 1], y = [0, 1], z = "
                 "[0, 1]) and 'ox' (x = [0.25, 0.75], y = [0, 1], z = [1.5, 1.51]) do not touch, "
                 "so they have no interface");
}

// ---- materials --------------------------------------------------------------

TEST(DeckMosfetMaterials, NewParametersOverrideTheDefaults) {
  const Deck deck = load(kMosfet + R"([materials.Si]
affinity = 4.17
[materials.Si.slotboom]
E0 = 9e-3
Nref = 1e17
C = 0.4
[materials.Si.electrons]
srh_nref = 1e16
auger = 3e-31
lombardi = { B = 5e7, C = 2e5, lambda = 0.1, delta = 6e14 }
canali = { vsat = 1e7, beta = 2 }
[materials.Si.holes]
auger = 0
[materials.Si.holes.canali]
vsat = "8e6"
)");
  const Material& si = deck.device.materials.at("Si");
  const Material defaults = material_defaults("Si");
  EXPECT_DOUBLE_EQ(si.affinity, 4.17);
  EXPECT_DOUBLE_EQ(si.slotboom.E0, 9e-3);
  EXPECT_DOUBLE_EQ(si.slotboom.Nref, 1e17);
  EXPECT_DOUBLE_EQ(si.slotboom.C, 0.4);
  EXPECT_DOUBLE_EQ(si.electrons.srh_nref, 1e16);
  EXPECT_DOUBLE_EQ(si.electrons.auger, 3e-31);
  EXPECT_DOUBLE_EQ(si.electrons.lombardi.B, 5e7);
  EXPECT_DOUBLE_EQ(si.electrons.lombardi.C, 2e5);
  EXPECT_DOUBLE_EQ(si.electrons.lombardi.lambda, 0.1);
  EXPECT_DOUBLE_EQ(si.electrons.lombardi.delta, 6e14);
  EXPECT_DOUBLE_EQ(si.electrons.canali.vsat, 1e7);
  EXPECT_DOUBLE_EQ(si.electrons.canali.beta, 2);
  EXPECT_DOUBLE_EQ(si.holes.auger, 0);
  EXPECT_DOUBLE_EQ(si.holes.canali.vsat, 8e6);
  // What the deck leaves alone keeps the built-in value.
  EXPECT_DOUBLE_EQ(si.holes.canali.beta, defaults.holes.canali.beta);
  EXPECT_DOUBLE_EQ(si.holes.srh_nref, defaults.holes.srh_nref);
  EXPECT_DOUBLE_EQ(si.holes.lombardi.delta, defaults.holes.lombardi.delta);
  // The n+ poly gate follows the overridden affinity.
  EXPECT_DOUBLE_EQ(deck.device.contacts[2].work_function, 4.17);
}

TEST(DeckMosfetMaterials, BoundsOfTheNewParameters) {
  const std::string electrons = kMosfet + "[materials.Si.electrons]\n";  // line 46
  expect_problem(electrons + "srh_nref = 0\n",
                 "47:12: 'srh_nref' in [materials.Si.electrons] must be > 0, got 0");
  expect_problem(electrons + "auger = -1e-31\n",
                 "47:9: 'auger' in [materials.Si.electrons] must be >= 0, got -1e-31");
  expect_problem(electrons + "canali = { vsat = 0 }\n",
                 "47:19: 'vsat' in [materials.Si.electrons.canali] must be > 0, got 0");
  expect_problem(electrons + "canali = { beta = -1 }\n",
                 "47:19: 'beta' in [materials.Si.electrons.canali] must be > 0, got -1");
  expect_problem(electrons + "lombardi = { delta = 0 }\n",
                 "47:22: 'delta' in [materials.Si.electrons.lombardi] must be > 0, got 0");
  expect_problem(electrons + "lombardi = { lamda = 0.1 }\n",
                 "47:14: unknown key 'lamda' in [materials.Si.electrons.lombardi]; did you mean "
                 "'lambda'?");
  expect_problem(kMosfet + "[materials.Si.slotboom]\nNref = 0\n",
                 "47:8: 'Nref' in [materials.Si.slotboom] must be > 0, got 0");
  expect_problem(kMosfet + "[materials.Si]\naffinty = 4\n",
                 "47:1: unknown key 'affinty' in [materials.Si]; did you mean 'affinity'?");
}

// ---- physics ----------------------------------------------------------------

TEST(DeckMosfetPhysics, EveryModelSelected) {
  const Deck deck = load(kMosfet + R"([physics]
mobility = "caughey_thomas"
surface_mobility = "lombardi"
high_field = "canali"
driving_force = "quasi_fermi"
recombination = ["auger", "srh"]
srh_doping_dependent = true
bandgap_narrowing = "slotboom"
)");
  EXPECT_EQ(deck.physics.mobility, MobilityModel::caughey_thomas);
  EXPECT_EQ(deck.physics.surface_mobility, SurfaceMobility::lombardi);
  EXPECT_EQ(deck.physics.high_field, HighFieldMobility::canali);
  EXPECT_EQ(deck.physics.driving_force, DrivingForce::quasi_fermi);
  EXPECT_TRUE(deck.physics.srh);
  EXPECT_TRUE(deck.physics.auger);
  EXPECT_TRUE(deck.physics.srh_doping_dependent);
  EXPECT_TRUE(deck.physics.bandgap_narrowing);

  const Deck auger_only = load(kMosfet + "[physics]\nrecombination = [\"auger\"]\n");
  EXPECT_FALSE(auger_only.physics.srh);
  EXPECT_TRUE(auger_only.physics.auger);
  const Deck defaults = load(kMosfet + "[physics]\nmobility = \"constant\"\n");
  EXPECT_EQ(defaults.physics.surface_mobility, SurfaceMobility::none);
  EXPECT_EQ(defaults.physics.high_field, HighFieldMobility::none);
  EXPECT_EQ(defaults.physics.driving_force, DrivingForce::field);
  EXPECT_TRUE(defaults.physics.srh);
  EXPECT_FALSE(defaults.physics.auger);
  EXPECT_FALSE(defaults.physics.srh_doping_dependent);
  EXPECT_FALSE(defaults.physics.bandgap_narrowing);
}

TEST(DeckMosfetPhysics, Problems) {
  const std::string physics = kMosfet + "[physics]\n";  // line 46
  expect_problem(physics + "surface_mobility = \"lombardy\"\n",
                 "47:20: 'surface_mobility' in [physics]: 'lombardy' is not allowed; did you "
                 "mean 'lombardi'? (allowed: 'none', 'lombardi')");
  expect_problem(physics + "high_field = \"caughey\"\n",
                 "47:14: 'high_field' in [physics]: 'caughey' is not allowed (allowed: 'none', "
                 "'canali')");
  expect_problem(physics + "driving_force = \"gradient\"\n",
                 "47:17: 'driving_force' in [physics]: 'gradient' is not allowed (allowed: "
                 "'field', 'quasi_fermi')");
  expect_problem(physics + "bandgap_narrowing = true\n",
                 "47:21: 'bandgap_narrowing' in [physics]: expected a string, got a boolean");
  expect_problem(physics + "srh_doping_dependent = \"yes\"\n",
                 "47:24: 'srh_doping_dependent' in [physics]: expected a boolean (true or "
                 "false), got a string");
  expect_problem(physics + "recombination = [\"srh\", \"auger\", \"srh\"]\n",
                 "47:34: 'recombination' in [physics]: 'srh' is listed twice; list each model "
                 "once");
}

// ---- sweeps -----------------------------------------------------------------

TEST(DeckNestedSweeps, OuterValuesListedOrRamped) {
  const Deck listed = load(kMosfet +
                           "outer = { contact = \"drain\", values = [0.05, \"L\"] }\n"
                           "threshold_current = 1e-7\nhold = { source = 0 }\n");
  const SweepSpec& sweep = listed.sweeps[0];
  EXPECT_EQ(sweep.outer_contact, "drain");
  EXPECT_EQ(sweep.outer_values, (std::vector<double>{0.05, 1.0}));
  EXPECT_DOUBLE_EQ(sweep.threshold_current, 1e-7);

  const Deck ramp =
      load(kMosfet + "outer = { contact = \"drain\", start = 1, stop = 0, step = -0.4 }\n");
  const std::vector<double>& values = ramp.sweeps[0].outer_values;
  ASSERT_EQ(values.size(), 4u);  // the stop is always a point, as in the inner sweep
  EXPECT_DOUBLE_EQ(values[0], 1.0);
  EXPECT_DOUBLE_EQ(values[1], 0.6);
  EXPECT_NEAR(values[2], 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(values[3], 0.0);
}

TEST(DeckNestedSweeps, Problems) {
  const std::string sweep = kMosfet;  // the [[sweep]] ends on line 45
  expect_problem(sweep + "outer = { contact = \"drian\", values = [0] }\n",
                 "46:21: 'contact' in 'outer' in [[sweep]] 'idvg': unknown contact 'drian'; did "
                 "you mean 'drain'? (contacts: 'source', 'drain', 'gate')");
  expect_problem(sweep + "outer = { contact = \"gate\", values = [0] }\n",
                 "46:21: 'contact' in 'outer' in [[sweep]] 'idvg': 'gate' is the swept contact; "
                 "the outer sweep must step another contact");
  expect_problem(sweep + "hold = { drain = 0.1 }\nouter = { contact = \"drain\", values = [0] }\n",
                 "47:21: 'contact' in 'outer' in [[sweep]] 'idvg': 'drain' is also held; remove "
                 "it from 'hold', the outer sweep sets its voltage");
  expect_problem(sweep + "outer = { contact = \"drain\", values = [] }\n",
                 "46:39: 'values' in 'outer' in [[sweep]] 'idvg' is empty; list at least one "
                 "voltage");
  expect_problem(sweep + "outer = { contact = \"drain\" }\n",
                 "46:9: 'outer' in [[sweep]] 'idvg' gives no voltages: add 'values = [...]' or "
                 "'start', 'stop' and 'step'");
  expect_problem(sweep + "outer = { contact = \"drain\", values = [0], step = 1 }\n",
                 "46:9: 'outer' in [[sweep]] 'idvg': give either 'values' or 'start', 'stop' "
                 "and 'step', not both");
  expect_problem(sweep + "outer = { contact = \"drain\", start = 0, step = 1 }\n",
                 "46:9: missing required key 'stop' in 'outer' in [[sweep]] 'idvg'");
  expect_problem(sweep + "outer = { contact = \"drain\", start = 0, stop = 1, step = -1 }\n",
                 "46:58: 'step' in 'outer' in [[sweep]] 'idvg' is -1, which leads away from "
                 "stop: from start 0 to stop 1 the step must be positive");
  expect_problem(sweep + "outer = { contact = \"drain\", start = 0, stop = 1, step = 0 }\n",
                 "46:58: 'step' in 'outer' in [[sweep]] 'idvg' must not be 0");
  expect_problem(sweep + "outer = { values = [0] }\n",
                 "46:9: missing required key 'contact' in 'outer' in [[sweep]] 'idvg'");
  expect_problem(sweep + "outer = \"drain\"\n",
                 "46:9: 'outer' in [[sweep]] 'idvg': expected a table, got a string");
  expect_problem(sweep + "threshold_current = 0\n",
                 "46:21: 'threshold_current' in [[sweep]] 'idvg' must be > 0, got 0");
}

TEST(DeckNestedSweeps, OverridesReachTheOuterSweep) {
  const std::string path =
      write_deck(kMosfet + "outer = { contact = \"drain\", values = [0.05, 1.0] }\n");
  const Deck deck =
      load_deck(path, {"sweep.idvg.outer.values=[0.1]", "sweep.idvg.threshold_current=1e-8"});
  EXPECT_EQ(deck.sweeps[0].outer_values, (std::vector<double>{0.1}));
  EXPECT_DOUBLE_EQ(deck.sweeps[0].threshold_current, 1e-8);
}

}  // namespace
}  // namespace tessera
