// SPDX-License-Identifier: GPL-3.0-or-later
// estimate_nodes: the up-front count that refuses an absurd mesh before
// any time is spent on it.
#include <gtest/gtest.h>

#include <cmath>

#include "mesher/mesher.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

MesherOptions boundary_first(double h) {
  MesherOptions o;
  o.type = MeshType::boundary_first;
  o.cells.max_size = {h, h, h};
  return o;
}

TEST(SizeEstimate, CellSizesSetTheCount) {
  const DeviceSpec bar = test::silicon_bar(2, 1, 1e16, 1e18);
  const double coarse = estimate_nodes(bar, boundary_first(0.5));
  const double fine = estimate_nodes(bar, boundary_first(0.05));
  EXPECT_GE(coarse, 4 * 2 * 2);   // the cells of a 2 x 1 x 1 bar at 0.5
  EXPECT_GT(fine, 500 * coarse);  // a tenth of the size: about 1000 times the cells
}

// A prism's polygon of many vertices makes that many columns of boundary
// points however coarse the cells: the estimate must not say 16 for it.
TEST(SizeEstimate, APolygonOfManyVerticesCountsItsVertices) {
  constexpr int kVertices = 100000;
  DeviceSpec device = test::silicon_bar(2, 2, 1e16, 1e18);
  Prism pillar;
  pillar.axis = 2;
  pillar.from = 0;
  pillar.to = 2;
  for (int k = 0; k < kVertices; ++k)
    pillar.polygon.push_back({1 + 0.5 * std::cos(2 * M_PI * k / kVertices),
                              1 + 0.5 * std::sin(2 * M_PI * k / kVertices)});
  Region region{"pillar", "Si", pillar.bounds()};
  region.prism = pillar;
  region.priority = 1;
  device.regions.push_back(region);
  const double with_pillar = estimate_nodes(device, boundary_first(1));
  EXPECT_GE(with_pillar, 3.0 * kVertices);  // both ends and the column between, per vertex
  device.regions.pop_back();
  EXPECT_LT(estimate_nodes(device, boundary_first(1)), 100);
}

}  // namespace
}  // namespace tessera
