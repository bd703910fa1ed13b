// SPDX-License-Identifier: GPL-3.0-or-later
// [mesh.adapt] and `tessera run --accuracy` (docs/design.md,
// "Solution-adaptive refinement"): the rounds refine until the currents
// settle, every round's mesh is well fitted, the outputs are the final
// round's mesh's, and a node budget reached first stops the rounds with
// exit status 3 and the last round's results kept.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The boundary-first diode at CI size, started coarse: the junction's
/// refinement box of the deck made as coarse as the bar, and lifetimes
/// short enough (0.1 ns) that recombination in the depletion region,
/// which the coarse cells do not resolve, carries the current at 0.7 V.
const std::string kDiode = test::deck_path("pn_diode_bf.toml") +
                           " --set sweep.forward.step=0.35 --set tau=1e-10"
                           " --set 'mesh.refine.0.max_size=[0.25, 1, 1]'";

/// The Id–Vg deck's short nMOS on the boundary-first mesher (its tensor
/// lines as root cells, as docs/deck.md shows), coarse and narrow (40 nm
/// wide, 40 nm of isolation on each side), at the low drain bias and the
/// ends of the gate sweep, its drain current the quantity.
const std::string kNmos = test::deck_path("nmos_idvg.toml") +
                          " --set mesh.type=boundary_first --set mesh.doping_step=0"
                          " --set mesh.max_size=1 --set mc=0.5 --set W=0.04 --set Wiso=0.04"
                          " --set mcy=0.25 --set sweep.idvg.step=1.5"
                          " --set 'sweep.idvg.outer.values=[0.05]'"
                          " --set 'mesh.adapt.quantity=\"drain\"' --set mesh.adapt.fraction=0.5";

json read_json(const fs::path& p) {
  return json::parse(test::read_text(p));
}

/// The last data row of a curve CSV, as numbers.
std::vector<double> last_row(const fs::path& csv) {
  std::stringstream in(test::read_text(csv));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> out;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) out.push_back(std::stod(cell));
  return out;
}

/// What every finished adaptation must show: meshes well fitted and
/// growing, a change per round after the first, the outputs on the final
/// round's mesh.
void expect_consistent_history(const json& report) {
  const json& adapt = report.at("adapt");
  const json& rounds = adapt.at("rounds");
  ASSERT_GE(rounds.size(), 1u);
  for (std::size_t r = 0; r < rounds.size(); ++r) {
    EXPECT_EQ(rounds[r].at("round").get<int>(), static_cast<int>(r));
    EXPECT_EQ(rounds[r].at("violations").get<long>(), 0) << "round " << r;
    EXPECT_EQ(rounds[r].at("change").is_null(), r == 0) << "round " << r;
    if (r > 0) {
      EXPECT_GT(rounds[r].at("nodes").get<long>(), rounds[r - 1].at("nodes").get<long>());
    }
  }
  const int final_round = adapt.at("final_round").get<int>();
  EXPECT_EQ(final_round, static_cast<int>(rounds.size()) - 1);
  EXPECT_EQ(report.at("mesh").at("nodes").get<long>(), rounds[final_round].at("nodes").get<long>());
  for (const auto& [check, count] : report.at("mesh").at("quality").items())
    if (count.is_number_integer()) {
      EXPECT_EQ(count.get<long>(), 0) << check;
    }
}

/// The final run's current at the last point equals the last round's at
/// the same bias: the same mesh, solved to the Newton tolerance.
void expect_outputs_from_final_mesh(const json& report, const fs::path& csv,
                                    const std::string& contact) {
  const json& rounds = report.at("adapt").at("rounds");
  const json& point = rounds.back().at("points").back();
  const double adapted = point.at("currents_A").at(contact).get<double>();
  const std::vector<std::string> contacts = report.at("contacts");
  const std::vector<double> row = last_row(csv);
  const std::size_t c = std::find(contacts.begin(), contacts.end(), contact) - contacts.begin();
  ASSERT_LT(contacts.size() + c, row.size());
  EXPECT_NEAR(row[contacts.size() + c], adapted, 1e-4 * std::abs(adapted));
}

TEST(Adapt, DiodeConvergesOnWellFittedMeshes) {
  const fs::path dir = test::fresh_dir("adapt_diode");
  const auto run = test::run_tessera("run " + kDiode + " -o " + dir.string() + " --accuracy 0.005");
  ASSERT_EQ(run.status, 0) << run.output;
  const json report = read_json(dir / "run_report.json");
  expect_consistent_history(report);
  const json& adapt = report.at("adapt");
  EXPECT_EQ(adapt.at("stopped"), "converged");
  const json& rounds = adapt.at("rounds");
  ASSERT_GE(rounds.size(), 3u);
  EXPECT_LE(rounds.back().at("change").get<double>(), 0.005);
  // The coarse start was not good enough: the first refinement changed
  // the current by more than the target, and the changes fall from there.
  EXPECT_GT(rounds[1].at("change").get<double>(), 0.005);
  EXPECT_LT(rounds.back().at("change").get<double>(), rounds[1].at("change").get<double>());
  expect_outputs_from_final_mesh(report, dir / "forward.csv", "cathode");
  EXPECT_NE(run.output.find("adapt: converged"), std::string::npos) << run.output;
}

TEST(Adapt, NodeBudgetStopsWithExit3AndKeepsTheLastRound) {
  const fs::path mesh_dir = test::fresh_dir("adapt_budget_mesh");
  ASSERT_EQ(test::run_tessera("mesh " + kDiode + " -o " + mesh_dir.string()).status, 0);
  const long first_nodes = read_json(mesh_dir / "mesh_report.json").at("nodes").get<long>();
  const fs::path dir = test::fresh_dir("adapt_budget");
  const auto run =
      test::run_tessera("run " + kDiode + " -o " + dir.string() +
                        " --set mesh.adapt.node_budget=" + std::to_string(first_nodes + 1));
  ASSERT_EQ(run.status, 3) << run.output;
  EXPECT_NE(run.output.find("node budget reached"), std::string::npos) << run.output;
  const json report = read_json(dir / "run_report.json");
  expect_consistent_history(report);
  EXPECT_EQ(report.at("adapt").at("stopped"), "node_budget");
  EXPECT_EQ(report.at("adapt").at("rounds").size(), 1u);
  EXPECT_EQ(report.at("mesh").at("nodes").get<long>(), first_nodes);
  // The run's results are kept: every point of the sweep, its fields.
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  EXPECT_EQ(report.at("sweeps").at(0).at("points_done").get<int>(), 3);
  expect_outputs_from_final_mesh(report, dir / "forward.csv", "cathode");
}

/// Converging on the nMOS takes rounds of 9,000 and 28,000 nodes (3.7 min
/// on the development machine; docs/design.md, "Solution-adaptive
/// refinement"): at CI size the rounds run until a node budget, each mesh
/// well fitted, the drain current's change measured.
TEST(Adapt, SmallNmosRefinesOnWellFittedMeshesUntilTheBudget) {
  const fs::path dir = test::fresh_dir("adapt_nmos");
  const auto run = test::run_tessera("run " + kNmos + " -o " + dir.string() +
                                     " --set mesh.adapt.node_budget=6000 --accuracy 0.05");
  ASSERT_EQ(run.status, 3) << run.output;
  const json report = read_json(dir / "run_report.json");
  expect_consistent_history(report);
  EXPECT_EQ(report.at("adapt").at("stopped"), "node_budget");
  const json& rounds = report.at("adapt").at("rounds");
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_LE(rounds.back().at("nodes").get<long>(), 6000);
  // The coarse channel is far from converged: refining it moves Id.
  EXPECT_GT(rounds[1].at("change").get<double>(), 0.05);
  expect_outputs_from_final_mesh(report, dir / "idvg.csv", "drain");
}

}  // namespace
}  // namespace tessera
