// SPDX-License-Identifier: GPL-3.0-or-later
// Decks meshed by the boundary-first mesher: the pn diode's I–V matches the
// tensor mesh's within 1% at the same node spacing along the bar, the
// planar short nMOS's Id–Vg matches within 2% with the cells seeded by the
// tensor mesh's lines, and the sloped-isolation nMOS mesh passes all six
// checks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/run_state.hpp"
#include "tests/common/drain_currents.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string deck(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/decks/" + name;
}

TEST(BoundaryFirstDecks, PnDiodeMatchesTheTensorMeshWithinOnePercent) {
  const fs::path bf = test::fresh_dir("pn_bf"), tensor = test::fresh_dir("pn_tensor");
  ASSERT_EQ(test::run_tessera("run " + deck("pn_diode_bf.toml") + " -o " + bf.string()).status, 0);
  // The tensor mesh with the cells' spacing along the bar: 20/128 µm, and
  // 20/1024 µm over [xj - 0.625, xj + 0.625].
  const auto t =
      test::run_tessera("run " + deck("pn_diode.toml") + " -o " + tensor.string() +
                        " --set mesh.x.grading=[] --set mesh.x.max_spacing=0.15625"
                        " --set 'mesh.x.zones=[{from=9.375,to=10.625,max_spacing=0.01953125}]'");
  ASSERT_EQ(t.status, 0) << t.output;
  const CurveTable a = read_curve_csv(bf / "forward.csv"),
                   b = read_curve_csv(tensor / "forward.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const size_t anode = 2;  // V(anode), V(cathode), I(anode), ...
  for (size_t k = 1; k < a.rows.size(); ++k)
    EXPECT_NEAR(a.rows[k][anode] / b.rows[k][anode], 1.0, 0.01) << "V " << a.rows[k][0];
}

void expect_all_six_zero(const fs::path& dir) {
  std::ifstream in(dir / "mesh_report.json");
  const auto report = nlohmann::json::parse(in);
  for (const char* check :
       {"missing_boundary_faces", "non_delaunay_faces", "circumcenters_outside_region",
        "face_circumcenters_outside_region", "negative_couplings", "isolated_boundary_nodes"})
    EXPECT_EQ(report["quality"][check].get<long>(), 0) << dir << " " << check;
}

// The same node spacing: the deck's [mesh.x/y/z] lines seed the cells,
// which split no further (no doping criterion, sizes above the lines').
TEST(BoundaryFirstDecks, PlanarNmosIdVgMatchesTheTensorMeshWithinTwoPercent) {
  const fs::path bf = test::fresh_dir("nmos_bf"), tensor = test::fresh_dir("nmos_tensor");
  // mc = 0.5: the CI size (the deck's own mc = 1, 28800 nodes, is the
  // mesh-convergence study's coarser mesh).
  const std::string common = " --set sweep.0.step=0.25 --set output.fields=false --set mc=0.5";
  const auto t =
      test::run_tessera("run " + deck("nmos_idvg.toml") + " -o " + tensor.string() + common);
  ASSERT_EQ(t.status, 0) << t.output;
  const auto b = test::run_tessera("run " + deck("nmos_idvg.toml") + " -o " + bf.string() + common +
                                   " --set mesh.type=boundary_first --set mesh.doping_step=0"
                                   " --set mesh.max_size=1");
  ASSERT_EQ(b.status, 0) << b.output;
  expect_all_six_zero(bf);
  // Vg 0..1.5 by 0.25 at two drain biases
  test::expect_same_drain_currents(tensor, bf, 0.02, 14);
}

TEST(BoundaryFirstDecks, SlopedIsolationNmosMeshPassesAllSixChecks) {
  const fs::path dir = test::fresh_dir("nmos_sloped_mesh");
  const auto r = test::run_tessera("mesh " + deck("nmos_sloped.toml") + " -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "mesh_report.json");
  const auto report = nlohmann::json::parse(in);
  for (const char* check :
       {"missing_boundary_faces", "non_delaunay_faces", "circumcenters_outside_region",
        "face_circumcenters_outside_region", "negative_couplings", "isolated_boundary_nodes"})
    EXPECT_EQ(report["quality"][check].get<long>(), 0) << check;
  EXPECT_GT(report["nodes"].get<long>(), 1000);
}

}  // namespace
}  // namespace tessera
