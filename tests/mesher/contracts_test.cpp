// SPDX-License-Identifier: GPL-3.0-or-later
// The mesher's contracts (mesher/contracts.hpp): what the driver asserts
// at its stage boundaries holds for real structures and fails for broken
// ones, each with its reason.
#include <gtest/gtest.h>

#include "mesher/contracts.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

TEST(Contracts, PlcOfAnNmosIsValid) {
  const Plc plc = build_plc(test::small_nmos());
  EXPECT_TRUE(plc_problems(plc).empty()) << describe_problems(plc_problems(plc));
}

TEST(Contracts, PlcWithAMissingPolygonIsOpen) {
  Plc plc = build_plc(test::silicon_bar(1, 0.5, 1e16, 1e16));
  plc.polygons.pop_back();
  const std::vector<std::string> problems = plc_problems(plc);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("open"), std::string::npos) << problems[0];
}

TEST(Contracts, PolygonsWithoutTwoSidesOrAreaAreNamed) {
  Plc plc = build_plc(test::silicon_bar(1, 0.5, 1e16, 1e16));
  plc.polygons[0].regions = {0, 0};
  plc.polygons[1].vertices.resize(2);
  const std::vector<std::string> problems = plc_problems(plc);
  ASSERT_EQ(problems.size(), 2u) << describe_problems(problems);
  EXPECT_NE(problems[0].find("both sides"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("fewer than three"), std::string::npos) << problems[1];
}

TEST(Contracts, CellTreeOfAnNmosIsValid) {
  const DeviceSpec device = test::small_nmos();
  CellOptions options;
  options.max_size = {0.1, 0.1, 0.1};
  const detail::CellTree cells(device, options, detail::structure_lines(device));
  EXPECT_TRUE(is_valid(cells)) << describe_problems(cell_tree_problems(cells));
}

TEST(Contracts, BrokenMeshIsNamed) {
  Mesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.tets = {{0, 1, 2, 3}};
  mesh.tet_region = {0};
  mesh.regions = {{"si", "Si"}};
  EXPECT_TRUE(is_valid(mesh)) << describe_problems(mesh_problems(mesh));
  mesh.tets[0][3] = 4;
  mesh.tet_region[0] = 1;
  EXPECT_EQ(mesh_problems(mesh).size(), 2u) << describe_problems(mesh_problems(mesh));
}

}  // namespace
}  // namespace tessera
