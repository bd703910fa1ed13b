// SPDX-License-Identifier: GPL-3.0-or-later
// [mesh.adapt]: its defaults, its keys, `--set` creating it (as `tessera
// run --accuracy` does), and every mistake reported at its place.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "tests/common/deck_testing.hpp"

namespace tessera {
namespace {

using test::load;
using test::problems_of;
using test::with;

const std::string kDeck = R"([[region]]
name = "si"
material = "Si"
box = { x = [0, 2], y = [0, 1], z = [0, 1] }

[[doping]]
species = "acceptor"
peak = 1e16

[[contact]]
name = "anode"
box = { x = [0, 0], y = [0, 1], z = [0, 1] }

[[contact]]
name = "cathode"
box = { x = [2, 2], y = [0, 1], z = [0, 1] }

[mesh]
type = "boundary_first"
max_size = 0.5

[mesh.adapt]
accuracy = 0.02

[[sweep]]
name = "forward"
contact = "anode"
start = 0
stop = 0.4
step = 0.2
)";

TEST(DeckAdapt, DefaultsAndKeys) {
  const Deck plain = load(with(kDeck, "[mesh.adapt]\naccuracy = 0.02\n", ""));
  EXPECT_FALSE(plain.adapt.has_value());
  const Deck d = load(kDeck);
  ASSERT_TRUE(d.adapt.has_value());
  EXPECT_DOUBLE_EQ(d.adapt->accuracy, 0.02);
  EXPECT_FALSE(d.adapt->all_points);
  EXPECT_DOUBLE_EQ(d.adapt->node_budget, 1e5);
  EXPECT_EQ(d.adapt->quantity, "");
  EXPECT_EQ(d.adapt->max_rounds, 6);
  const Deck all = load(with(kDeck, "accuracy = 0.02",
                             "accuracy = 0.02\nquantity = \"cathode\"\npoints = \"all\"\n"
                             "node_budget = 5000\nmax_rounds = 3\nthreshold = 0.5"));
  ASSERT_TRUE(all.adapt.has_value());
  EXPECT_EQ(all.adapt->quantity, "cathode");
  EXPECT_TRUE(all.adapt->all_points);
  EXPECT_DOUBLE_EQ(all.adapt->node_budget, 5000);
  EXPECT_EQ(all.adapt->max_rounds, 3);
  EXPECT_DOUBLE_EQ(all.adapt->threshold, 0.5);
}

TEST(DeckAdapt, SetCreatesTheTable) {
  const std::string path = test::write_deck(with(kDeck, "[mesh.adapt]\naccuracy = 0.02\n", ""));
  const Deck d = load_deck(path, {"mesh.adapt.accuracy=0.005"});
  ASSERT_TRUE(d.adapt.has_value());
  EXPECT_DOUBLE_EQ(d.adapt->accuracy, 0.005);
}

TEST(DeckAdapt, MistakesAreReportedWhereTheyAre) {
  const auto unknown = problems_of(with(kDeck, "accuracy = 0.02", "quantity = \"anodee\""));
  ASSERT_EQ(unknown.size(), 1u) << ::testing::PrintToString(unknown);
  EXPECT_NE(unknown[0].find("unknown contact 'anodee'"), std::string::npos) << unknown[0];
  EXPECT_NE(unknown[0].find("did you mean 'anode'"), std::string::npos) << unknown[0];

  const auto negative = problems_of(with(kDeck, "accuracy = 0.02", "accuracy = -1"));
  ASSERT_EQ(negative.size(), 1u) << ::testing::PrintToString(negative);
  EXPECT_EQ(negative[0].rfind("23:", 0), 0u) << negative[0];

  const auto misspelt = problems_of(with(kDeck, "accuracy = 0.02", "acuracy = 0.02"));
  ASSERT_EQ(misspelt.size(), 1u) << ::testing::PrintToString(misspelt);
  EXPECT_NE(misspelt[0].find("accuracy"), std::string::npos) << misspelt[0];

  const auto points = problems_of(with(kDeck, "accuracy = 0.02", "points = \"first\""));
  ASSERT_EQ(points.size(), 1u) << ::testing::PrintToString(points);

  const auto tensor = problems_of(with(
      with(kDeck, "type = \"boundary_first\"\nmax_size = 0.5",
           "[mesh.x]\nmax_spacing = 0.5\n[mesh.y]\nmax_spacing = 1\n[mesh.z]\nmax_spacing = 1"),
      "[mesh]\n", ""));
  ASSERT_EQ(tensor.size(), 1u) << ::testing::PrintToString(tensor);
  EXPECT_NE(tensor[0].find("needs [mesh] type = \"boundary_first\""), std::string::npos)
      << tensor[0];
}

}  // namespace
}  // namespace tessera
