// SPDX-License-Identifier: GPL-3.0-or-later
// The structure families of tests/common/structures.hpp: every case is a
// valid device whose regions tile it, and the families the mesher already
// gets right stay right on a few seeds each (the stress run, scripts/stress,
// covers hundreds).
#include <gtest/gtest.h>

#include <initializer_list>

#include "tests/common/structures.hpp"
#include "tests/common/time_limit.hpp"

namespace tessera {
namespace {

TEST(Structures, EveryFamilyDrawsValidDevicesWithPositiveVolumes) {
  for (const std::string& family : test::structure_families())
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const test::Structure s = test::make_structure(family, seed);
      EXPECT_NO_THROW(s.device.validate()) << family << " " << s.what;
      ASSERT_EQ(s.expected_volume.size(), s.device.regions.size());
      for (double v : s.expected_volume) EXPECT_GT(v, 0) << family << " " << s.what;
      EXPECT_EQ(s.what, test::make_structure(family, seed).what) << "a case is its seed";
    }
}

TEST(Structures, UnknownFamilyIsRefused) {
  EXPECT_THROW(test::make_structure("no_such_family", 1), std::invalid_argument);
}

void expect_well_fitted(const std::string& family, unsigned seeds) {
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const test::Structure s = test::make_structure(family, seed);
    const test::StructureResult r = test::mesh_structure(s);
    EXPECT_TRUE(r.well_fitted()) << family << " seed " << seed << ": " << s.what << ": "
                                 << r.quality.violations() << " violations, volume error "
                                 << r.worst_volume_error;
  }
}

TEST(Structures, BirdsBeaksAloneAreWellFitted) {
  expect_well_fitted("locos_beak", 3);
}
/// A gate oxide ending on the beak's upper face (silicon, field oxide and
/// gate oxide at one edge, the oxide's end a sliver of 1-42 degrees): odd
/// seeds without layers, even seeds with layers into the silicon, whose
/// stacks are given up only at the sliver's foot. Each case takes about a
/// second (there were timeouts at 120 s before the sliver's end became a
/// right prism).
TEST(Structures, GateOxidesEndingOnBirdsBeaksAreWellFitted) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const test::Structure s = test::make_structure("locos_gate_oxide", seed);
    const test::StructureResult r = test::mesh_structure(s);
    EXPECT_TRUE(r.well_fitted()) << "seed " << seed << ": " << s.what << ": "
                                 << r.quality.violations() << " violations, volume error "
                                 << r.worst_volume_error;
    EXPECT_LT(r.seconds, test::time_limit(10)) << "seed " << seed << ": " << s.what;
    for (const LayerReport& l : r.layers) {
      EXPECT_EQ(l.achieved_max, l.requested) << "seed " << seed << ": " << s.what;
      EXPECT_GT(2 * l.triangles_stacked, l.triangles) << "seed " << seed << ": " << s.what;
    }
  }
}
TEST(Structures, FlushAndRaisedStiMesasAreWellFitted) {
  expect_well_fitted("sti_flush", 3);
  expect_well_fitted("sti_raised", 3);
}
// Recessed field oxide, the gate oxide wrapping the bare sidewall on even
// seeds (2, 4, 6, 8: 31.8, 51.9, 53.2 and 29.2 degrees; the film bends over
// the mesa's top corner and ends on the field oxide's sharp top corner),
// layers into the silicon. Each case well under a second. With the bend
// extruded as one film (film_bends) but no rows at the field oxide's
// corner, seeds 4 and 6 had 4 and 1522 violations after 28-38 s; with
// neither, timeouts at 60 s and up to 4400 violations.
TEST(Structures, RecessedStiMesasAreWellFitted) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const test::Structure s = test::make_structure("sti_recessed", seed);
    const test::StructureResult r = test::mesh_structure(s);
    EXPECT_TRUE(r.well_fitted()) << "seed " << seed << ": " << s.what << ": "
                                 << r.quality.violations() << " violations, volume error "
                                 << r.worst_volume_error;
    EXPECT_LT(r.seconds, test::time_limit(5)) << "seed " << seed << ": " << s.what;
  }
}
TEST(Structures, TiltedFilmsWithoutLayersAreWellFitted) {
  expect_well_fitted("tilted_film", 3);
}
// Layered films on silicon tilted 2-77 degrees (seeds 3, 7, 18, 2, 10, 20:
// 2.0, 22.7, 42.3, 56.0, 67.3 and 76.7 degrees, each about a second): the
// stacks that the silicon's end faces would slide over the film's face are
// given up, the rest kept (over half the interface's triangles stacked).
TEST(Structures, TiltedFilmsWithLayersAreWellFitted) {
  for (unsigned seed : {3u, 7u, 18u, 2u, 10u, 20u}) {
    const test::Structure s = test::make_structure("tilted_film_layers", seed);
    const test::StructureResult r = test::mesh_structure(s);
    EXPECT_TRUE(r.well_fitted()) << "seed " << seed << ": " << s.what << ": "
                                 << r.quality.violations() << " violations, volume error "
                                 << r.worst_volume_error;
    EXPECT_LT(r.seconds, test::time_limit(10)) << "seed " << seed;
    ASSERT_EQ(r.layers.size(), 1u);
    EXPECT_GT(2 * r.layers[0].triangles_stacked, r.layers[0].triangles) << "seed " << seed;
  }
}

void expect_well_fitted(const std::string& family, std::initializer_list<unsigned> seeds) {
  for (unsigned seed : seeds) {
    const test::Structure s = test::make_structure(family, seed);
    const test::StructureResult r = test::mesh_structure(s);
    EXPECT_TRUE(r.well_fitted()) << family << " seed " << seed << ": " << s.what << ": "
                                 << r.quality.violations() << " violations, volume error "
                                 << r.worst_volume_error;
    EXPECT_LT(r.seconds, test::time_limit(10)) << family << " seed " << seed << ": " << s.what;
  }
}

// A tilted film rising towards the silicon's end face: the silicon's
// sharp wedge there and the film's end band stand on one edge, and the
// leader has the film's other end band too, so the wedge's tip took no cap
// splits as rows; the cell splits of the cap edges within its band had no
// row beside them inside, and over the obtuse leader triangles there the
// film's faces had their circumcentres outside (seeds 4, 15, 19 with
// layers: 54.7, 71.5 and 77.2 degrees, 4, 4 and 189 faces, 11-15 s of
// repair rounds; 19 without: 67.0 degrees, 4 faces). The tip now takes
// the splits within its band nearer its edge than the other band's, and
// its band ends before the next split, whose points inside are kept
// (cleared as far as 1.5 times the last row, seeds 4 and 7 without layers
// broke: 2 faces, and 4 tetrahedra and 16 faces).
TEST(Structures, FilmsRisingTowardsASharpEndFaceAreWellFitted) {
  expect_well_fitted("tilted_film_layers", {4u, 15u, 19u});
  expect_well_fitted("tilted_film", {19u, 4u, 7u});
}

// An STI mesa's layered top ending on a sidewall that leans 53-59 degrees
// (sti_flush seeds 36, 39, 9): the stacks of the corner's edge slide down
// the sidewall and the field oxide's sharp top corner takes shells of
// them, but it took none at the cap's corners, where a stack runs in the
// sidewall and the cap; the top's cap edge then took Gabriel splits at
// power-of-two distances with no row beside them (8-24 faces outside the
// field oxide after 18-35 s of repair rounds). A corner's stack now has
// its shell along the cap edge.
TEST(Structures, StiTopCornersTakeShellsAtTheirCaps) {
  expect_well_fitted("sti_flush", {36u, 39u, 9u});
}

// A recessed field oxide's top corner against a sidewall 34.9 degrees
// from the vertical (sti_recessed seed 36): a wedge of 55.05 degrees, just
// over the old limit for rows, whose sidewall had a cell row 4.75 nm from
// the corner under the sparse top's obtuse triangles (4 faces 0.18 nm
// outside). Wedges below 58 degrees take rows now. A LOCOS beak of 58.5
// degrees (locos_gate_oxide seed 17) has none, and boundary repair must not
// refine its faces for each other's points (it cascaded: 21,000
// violations).
TEST(Structures, FieldOxideCornersJustOver55DegreesAreWellFitted) {
  expect_well_fitted("sti_recessed", {36u});
  expect_well_fitted("locos_gate_oxide", {17u});
}

// Films that bend: over a kink (seeds 5, 3, 1: slopes -14.8/1.5, -6.1/10.8
// and 36.7/12.2 degrees, no layers; 2: -27.0/20.9 with layers) and over a
// step (seeds 7, 5, 1: risers at 0.5, 2.8 and 50.9 degrees; 8: 22.9 with
// layers, whose first row at the convex corner is 3.9 nm, not the 4.56 nm of
// the cell plane through the mitre). All 0 of 16 before the bent film was
// extruded as one (each part's stacks missed the mitre), about 0.5 s each.
TEST(Structures, FilmsOverKinksAndStepsAreWellFitted) {
  expect_well_fitted("kinked_film", {5u, 3u, 1u, 2u});
  expect_well_fitted("step_film", {7u, 5u, 1u, 8u});
}
// Two films stacked on a tilted surface (seeds 5, 1, 3: 26.8, 7.8 and 46.1
// degrees, no layers; 8: 4.8 degrees with layers): the upper film leads from
// the lower's far face, and the lower's end rows serve both (at 46 degrees,
// a row where each film's stacks meet the end face at its top corner).
TEST(Structures, StackedFilmsAreWellFitted) {
  expect_well_fitted("stacked_films", {5u, 1u, 3u, 8u});
}

// Stacked films whose end face overhangs the lowest leader so far that the
// upper film's sheared prisms from its top corner could not be narrow
// enough (t1 tan > t2 / tan: seeds 9, 2 and 23 at 40.0, 57.4 and 55.9
// degrees, 2 with layers): the film below takes a row on its far face
// within that width of the corner, and its foot on the end face
// (add_overhang_rows). Before, 24 tetrahedra up to 1.7 nm outside the cap.
TEST(Structures, StackedFilmsOverhangingTheirEndAreWellFitted) {
  expect_well_fitted("stacked_films", {9u, 2u, 23u});
}

// Two films meeting on a vertical face, the thinner one's top corner on
// it: the thicker film's far face takes a row over that corner (seeds 1
// and 17: 3.65 beside 3.23 nm at 33.6 degrees, 3.92 beside 2.88 at 2.7),
// or the thicker one's leader a row under the thinner one's corner (seed
// 11: 0.60 beside 2.46 nm at 56.1 degrees; 19,567 nodes, 5,077 faces
// outside and 13.8 s before, now 3,655 nodes in 0.4 s).
TEST(Structures, FilmsMeetingOnAVerticalFaceAreWellFitted) {
  expect_well_fitted("films_side_by_side", {1u, 17u, 11u});
}

// A point centre repair asks for on a thin film's far face goes to its
// leader (the far face follows it): a face over an obtuse leader triangle
// at the film's cap edge had its circumcentre 0.29 nm above the film
// (tilted_film seed 32, 70.3 degrees, 0.57 nm).
TEST(Structures, RepairOnAFilmsFarFaceRefinesItsLeader) {
  expect_well_fitted("tilted_film", {32u});
}

}  // namespace
}  // namespace tessera
