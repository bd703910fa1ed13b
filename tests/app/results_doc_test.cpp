// SPDX-License-Identifier: GPL-3.0-or-later
// docs/results.md followed on a fresh run (tests/app/results_walkthrough.py):
// its pandas, h5py and VTK snippets run as written against the CI-sized
// nmos_idvd, and its ParaView recipe for the current through a cross
// section (Threshold, Slice, Integrate Variables, with the VTK filters
// ParaView's are made of) gives the drain current within 1% at three
// planes across the channel.
#include <gtest/gtest.h>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

const std::string kWalkthrough =
    std::string(TESSERA_SOURCE_DIR) + "/tests/app/results_walkthrough.py";

TEST(ResultsDoc, WalkthroughOnAFreshNmosRunHoldsAndTheCrossSectionCarriesTheDrainCurrent) {
  const auto modules = test::run_command(test::python() + " -c 'import pandas, h5py, vtk'");
  if (modules.status != 0)
    GTEST_SKIP() << test::python() << " lacks pandas, h5py or vtk (scripts/setup installs "
                 << "python3-pandas, python3-h5py and python3-vtk9): " << modules.output;
  const auto dir = test::fresh_dir("results_doc_idvd");
  const auto run = test::run_tessera("run " + test::deck_path("nmos_idvd.toml") + " -o " +
                                     dir.string() + " --set sweep.idvd.step=0.75 --set mc=0.5");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto walk =
      test::run_command(test::python() + " " + kWalkthrough + " " + dir.string() + " idvd drain");
  EXPECT_EQ(walk.status, 0) << walk.output;
  EXPECT_NE(walk.output.find("walkthrough: ok"), std::string::npos) << walk.output;
}

}  // namespace
}  // namespace tessera
