// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/deck.hpp"
#include "io/writers.hpp"
#include "tests/common/cube_mesh.hpp"

namespace tessera {
namespace {

using nlohmann::json;

// A 1 µm silicon cube in six tetrahedra, contacts on its x = 0 and x = 1 faces.
Mesh cube_mesh() {
  Mesh mesh = test::six_tet_cube();
  mesh.tet_region.assign(6, 0);
  mesh.regions = {{"bulk", "Si"}};
  mesh.contacts = {{"anode", {0, 2, 4, 6}}, {"cathode", {1, 3, 5, 7}}};
  return mesh;
}

Deck cube_deck() {
  Deck deck;
  deck.path = "decks/cube.toml";
  DeviceSpec& device = deck.device;
  device.name = "cube";
  device.temperature = 300;
  device.regions = {{"bulk", "Si", {{0, 0, 0}, {1, 1, 1}}}};
  // SiO2 is defined but unused here: the report still lists it, as the deck did.
  device.materials = {{"Si", material_defaults("Si")}, {"SiO2", material_defaults("SiO2")}};
  device.contacts = {{"anode", ContactKind::ohmic, {{0, 0, 0}, {0, 1, 1}}},
                     {"cathode", ContactKind::ohmic, {{1, 0, 0}, {1, 1, 1}}}};
  device.parameters = {{"L", 1.0}, {"Nd", 1e16}};
  deck.physics.mobility = MobilityModel::caughey_thomas;
  SweepSpec iv;
  iv.name = "iv";
  iv.contact = "anode";
  iv.stop = 0.5;
  iv.step = 0.1;
  deck.sweeps = {iv};
  return deck;
}

SweepSummary iv_summary() {
  SweepSummary s;
  s.result.name = "iv";
  s.result.points_requested = 6;
  s.result.points_failed = 1;
  s.result.newton_iterations_total = 30;
  s.result.seconds = 1.5;
  s.result.completed = false;
  BiasPoint p;
  p.voltages = {0, 0};
  p.currents = {0, 0};
  p.continuation_steps = 2;
  s.result.points = {p, p, p, p, p};
  s.figures = {{"series_resistance_ohm", 12.5}};
  return s;
}

class RunReport : public ::testing::Test {
 protected:
  void SetUp() override {
    MeshReport mesh_report;
    mesh_report.nodes = 8;
    mesh_report.tetrahedra = 6;
    mesh_report.regions = {{"bulk", 8, 6, 1.0}};
    report_ = json::parse(run_report_json(deck_, mesh_report, model_, {iv_summary()}));
  }
  Deck deck_ = cube_deck();
  Mesh mesh_ = cube_mesh();
  BoxMesh box_ = build_box_mesh(mesh_);
  DeviceModel model_{deck_.device, box_, deck_.physics};
  json report_;
};

TEST_F(RunReport, TopLevelKeys) {
  EXPECT_EQ(report_.at("format_version"), 1);
  EXPECT_TRUE(report_.at("format_version").is_number_integer());
  EXPECT_EQ(report_.at("deck"), "decks/cube.toml");
  EXPECT_EQ(report_.at("device").at("name"), "cube");
  EXPECT_DOUBLE_EQ(report_.at("device").at("temperature_K"), 300.0);
  EXPECT_EQ(report_.at("contacts"), (json{"anode", "cathode"}));
  EXPECT_EQ(report_.at("physics").at("mobility"), "caughey_thomas");
  EXPECT_EQ(report_.at("physics").at("srh"), true);
}

TEST_F(RunReport, EmbedsTheMeshReport) {
  const json& mesh = report_.at("mesh");
  EXPECT_EQ(mesh.at("nodes"), 8);
  EXPECT_EQ(mesh.at("tetrahedra"), 6);
  EXPECT_TRUE(mesh.at("quality").is_object());
  EXPECT_DOUBLE_EQ(mesh.at("regions").at("bulk").at("volume_um3"), 1.0);
}

TEST_F(RunReport, ParametersAndConstantsUsed) {
  const json& parameters = report_.at("parameters");
  EXPECT_DOUBLE_EQ(parameters.at("L"), 1.0);
  EXPECT_DOUBLE_EQ(parameters.at("Nd"), 1e16);
  const json& constants = parameters.at("constants_used");
  EXPECT_NEAR(constants.at("thermal_voltage_V").get<double>(), 0.025852, 1e-6);
  const json& si = constants.at("materials").at("Si");
  const Material silicon = material_defaults("Si");
  EXPECT_EQ(si.at("kind"), "semiconductor");
  EXPECT_DOUBLE_EQ(si.at("permittivity"), silicon.permittivity);
  EXPECT_DOUBLE_EQ(si.at("band_gap_eV"), silicon.band_gap);
  EXPECT_DOUBLE_EQ(si.at("Nc_cm3"), silicon.Nc);
  EXPECT_DOUBLE_EQ(si.at("Nv_cm3"), silicon.Nv);
  EXPECT_DOUBLE_EQ(si.at("ni_cm3"), intrinsic_density(silicon, 300));
  EXPECT_TRUE(si.at("ni_source").is_string());
  EXPECT_EQ(si.at("mobility").at("model"), "caughey_thomas");
  EXPECT_DOUBLE_EQ(si.at("mobility").at("electrons").at("mu_max"),
                   silicon.electrons.caughey_thomas.mu_max);
  EXPECT_DOUBLE_EQ(si.at("mobility").at("holes").at("Nref"), silicon.holes.caughey_thomas.Nref);
  EXPECT_DOUBLE_EQ(si.at("srh").at("tau_n_s"), silicon.electrons.tau_srh);
  EXPECT_DOUBLE_EQ(si.at("srh").at("tau_p_s"), silicon.holes.tau_srh);
  const json& oxide = constants.at("materials").at("SiO2");
  EXPECT_EQ(oxide.at("kind"), "insulator");
  EXPECT_DOUBLE_EQ(oxide.at("permittivity"), material_defaults("SiO2").permittivity);
  EXPECT_FALSE(oxide.contains("ni_cm3"));
}

TEST_F(RunReport, SweepEntries) {
  ASSERT_TRUE(report_.at("sweeps").is_array());
  ASSERT_EQ(report_.at("sweeps").size(), 1u);
  const json& iv = report_.at("sweeps")[0];
  EXPECT_EQ(iv.at("name"), "iv");
  EXPECT_EQ(iv.at("contact"), "anode");
  EXPECT_EQ(iv.at("points_requested"), 6);
  EXPECT_EQ(iv.at("points_done"), 5);
  EXPECT_EQ(iv.at("points_failed"), 1);
  EXPECT_EQ(iv.at("completed"), false);
  EXPECT_EQ(iv.at("newton_iterations_total"), 30);
  EXPECT_DOUBLE_EQ(iv.at("newton_iterations_per_point"), 5.0);  // 30 over 5 done + 1 failed
  EXPECT_EQ(iv.at("continuation_steps_total"), 10);
  EXPECT_DOUBLE_EQ(iv.at("seconds"), 1.5);
  EXPECT_DOUBLE_EQ(iv.at("figures").at("series_resistance_ohm"), 12.5);
}

}  // namespace
}  // namespace tessera
