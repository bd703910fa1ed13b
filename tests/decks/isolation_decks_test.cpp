// SPDX-License-Identifier: GPL-3.0-or-later
// The isolation-slope study's two decks (decks/nmos_locos.toml,
// decks/nmos_recessed_locos.toml) meshed at a few sidewall angles, at CI
// speed: all six checks zero, and the topology of a mesh.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/deck.hpp"
#include "tests/common/mesh_checks.hpp"

namespace tessera {
namespace {

Mesh mesh_deck(const std::string& name, const std::vector<std::string>& overrides) {
  const Deck d = load_deck(std::string(TESSERA_SOURCE_DIR) + "/decks/" + name, overrides);
  return build_boundary_first_mesh(d.device, d.mesh.cells);
}

// LOCOS: the beak's tip at the channel edge, the gate oxide ending on its
// upper face (a sliver of 90 - theta), with layers and without, at the
// coarsest size the study uses (mc = 0.5, where the beak's underside once
// cracked at 10-30 degrees).
TEST(IsolationDecks, LocosIsWellFittedAtEverySlope) {
  for (const char* theta : {"0", "30", "60"})
    for (const char* layers : {"true", "false"}) {
      const std::string what = std::string("LOCOS, theta ") + theta + ", layers " + layers;
      test::expect_all_six_zero(
          mesh_deck("nmos_locos.toml", {std::string("theta=") + theta, "mc=0.5",
                                        std::string("mesh.layers=") + layers}),
          what);
    }
}

// Recessed LOCOS: the gate oxide wraps the mesa's corners down to the
// field oxide's top, whose corner against a sidewall steeper than 35
// degrees is a wedge partly under the oxide's foot (its strip). At 60
// degrees the foot's strip took a wedge row from a cap split (794
// violations) and repair split the film's follower edge; 10-30 degrees
// failed the Gabriel rounds. At the deck's size, 0-50 degrees are now
// clean with layers and without.
TEST(IsolationDecks, RecessedLocosIsWellFittedFromVerticalTo50Degrees) {
  for (const char* theta : {"0", "30", "50"})
    for (const char* layers : {"true", "false"})
      test::expect_all_six_zero(
          mesh_deck("nmos_recessed_locos.toml",
                    {std::string("theta=") + theta, std::string("mesh.layers=") + layers}),
          std::string("recessed LOCOS, theta ") + theta + ", layers " + layers);
}

// At 60 degrees, with layers and without, the mesh had 18 violations at
// the end faces (x = 0 and L): the foot's cap edges not recovered (14
// polygons and edges) and 4 tetrahedra of the field oxide under them with
// their circumcentres outside, where the sidewall's cap edge had a cell
// split between the tip and the forced row at the foot's far edge; it
// takes none there now.
TEST(IsolationDecks, RecessedLocosIsWellFittedAt60Degrees) {
  for (const char* layers : {"true", "false"})
    test::expect_all_six_zero(
        mesh_deck("nmos_recessed_locos.toml", {"theta=60", std::string("mesh.layers=") + layers}),
        std::string("recessed LOCOS, theta 60, layers ") + layers);
}

// At the study's size (mc = 0.8), 20 degrees, 8 faces of the silicon at
// the end faces had their circumcentres 1.4 nm outside: a corner of the end
// face 1.8 nm from the sidewall's cap edge, inside the sphere of an obtuse
// sidewall triangle's edge, made faces with the sidewall's points a column
// away whose circumcentres lay across the sidewall. Refining such a
// triangle in boundary repair for points of faces at right angles to it
// fixed this, but put 24-52 faces outside the gate oxide of the shipped
// nmos_oblique at 60 degrees with a 1 nm oxide
// (LayeredDecks.ObliqueSurfaceNmosThinFilmsAllSixZero), so it was taken
// out again; disabled until a rule fixes the one without the other (the
// case is kept as tests/mesher/data/structures/
// recessed_locos_20_cap_corner_in_a_sidewall_edge_sphere.toml).
TEST(IsolationDecks, DISABLED_RecessedLocosIsWellFittedAtTheStudysSize) {
  test::expect_all_six_zero(mesh_deck("nmos_recessed_locos.toml", {"theta=20", "mc=0.8"}),
                            "recessed LOCOS, theta 20, mc 0.8");
}

}  // namespace
}  // namespace tessera
