// SPDX-License-Identifier: GPL-3.0-or-later
// [[region]] prisms and priorities: values land in the DeviceSpec, with the
// region's box set to the prism's bounding box; mistakes are located.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "tests/common/deck_testing.hpp"

namespace tessera {
namespace {

using test::expect_problem;
using test::with;

const std::string kPrismDeck = R"(# line 1
[parameters]
L = 2.0
t = 0.4

[[region]]
name = "si"
material = "Si"
box = { x = [0, "L"], y = [0, 1], z = [0, 1] }

[[region]]
name = "trench"
material = "SiO2"
priority = 2
prism = { axis = "y", polygon = [["L/2 - t", 1], ["L/2 + t", 1], ["L/2 + t/2", 0.5], ["L/2 - t/2", 0.5]], range = [0, 1] }

[[doping]]
species = "donor"
peak = 1e16

[[contact]]
name = "left"
box = { x = [0, 0], y = [0, 1], z = [0, 1] }

[[contact]]
name = "right"
box = { x = ["L", "L"], y = [0, 1], z = [0, 1] }

[mesh.x]
max_spacing = 0.5
[mesh.y]
max_spacing = 1
[mesh.z]
max_spacing = 1

[[sweep]]
name = "iv"
contact = "left"
start = 0
stop = 0.5
step = 0.1
)";

TEST(DeckPrism, PrismAndPriorityAreRead) {
  const Deck deck = test::load(kPrismDeck);
  ASSERT_EQ(deck.device.regions.size(), 2u);
  const Region& si = deck.device.regions[0];
  EXPECT_FALSE(si.prism.has_value());
  EXPECT_EQ(si.priority, 0);
  const Region& trench = deck.device.regions[1];
  EXPECT_EQ(trench.priority, 2);
  ASSERT_TRUE(trench.prism.has_value());
  EXPECT_EQ(trench.prism->axis, 1);
  ASSERT_EQ(trench.prism->polygon.size(), 4u);
  EXPECT_DOUBLE_EQ(trench.prism->polygon[0][0], 0.6);
  EXPECT_DOUBLE_EQ(trench.prism->polygon[2][0], 1.2);
  EXPECT_DOUBLE_EQ(trench.prism->polygon[2][1], 0.5);
  EXPECT_EQ(trench.prism->from, 0);
  EXPECT_EQ(trench.prism->to, 1);
  // The box is the prism's bounding box: x from the polygon's u, z from its v.
  const Vec3 lo{0.6, 0, 0.5}, hi{1.4, 1, 1};
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(trench.box.lo[k], lo[k]);
    EXPECT_DOUBLE_EQ(trench.box.hi[k], hi[k]);
  }
  deck.device.validate();
  EXPECT_EQ(deck.device.region_at({1.0, 0.5, 0.9}), 1);
  EXPECT_EQ(deck.device.region_at({0.3, 0.5, 0.9}), 0);
}

TEST(DeckPrism, MistakesAreLocated) {
  expect_problem(with(kPrismDeck, "priority = 2", "priority = 1.5"),
                 "14:12: 'priority' in [[region]] 'trench': expected an integer, got 1.5");
  expect_problem(with(kPrismDeck, "[\"L/2 - t/2\", 0.5]]", "[\"L/2 - t/2\"]]"),
                 "15:86: 'polygon' in 'prism' in [[region]] 'trench' (vertex 4): expected an "
                 "array of two numbers [u, v], got an array of 1 values");
  expect_problem(with(kPrismDeck, "[\"L/2 - t\", 1]", "[\"L/2 - s\", 1]"),
                 "15:35: 'polygon' in 'prism' in [[region]] 'trench' (vertex 1) (u): unknown "
                 "parameter 's' in \"L/2 - s\" (parameters: 'L', 't')");
  expect_problem(with(kPrismDeck, ", range = [0, 1] }", " }"),
                 "15:9: missing required key 'range' in 'prism' in [[region]] 'trench'");
  expect_problem(with(kPrismDeck, "axis = \"y\", ", "axes = \"y\", "),
                 "15:11: unknown key 'axes' in 'prism' in [[region]] 'trench'; did you mean "
                 "'axis'?");
  expect_problem(with(kPrismDeck, "prism = {", "prsm = {"),
                 "15:1: unknown key 'prsm' in [[region]] 'trench'; did you mean 'prism'?");
}

TEST(DeckPrism, MixedExtrusionAxesAreReported) {
  const std::string second = R"(
[[region]]
name = "cap"
material = "SiO2"
prism = { axis = "z", polygon = [[0, 0], [1, 0], [0, 1]], range = [1, 2] }
)";
  expect_problem(with(kPrismDeck, "\n[[doping]]", second + "\n[[doping]]"),
                 "20:9: 'prism' in [[region]] 'cap': extruded along z, but region 'trench' is "
                 "extruded along y; mixed extrusion axes are not supported, all prisms must "
                 "share one");
}

}  // namespace
}  // namespace tessera
