// SPDX-License-Identifier: GPL-3.0-or-later
// The structure families of tests/common/structures.hpp: every case is a
// valid device whose regions tile it, and the families the mesher already
// gets right stay right on a few seeds each (the stress run, scripts/stress,
// covers hundreds).
#include <gtest/gtest.h>

#include "tests/common/structures.hpp"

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
TEST(Structures, FlushAndRaisedStiMesasAreWellFitted) {
  expect_well_fitted("sti_flush", 3);
  expect_well_fitted("sti_raised", 3);
}
TEST(Structures, TiltedFilmsWithoutLayersAreWellFitted) {
  expect_well_fitted("tilted_film", 3);
}

}  // namespace
}  // namespace tessera
