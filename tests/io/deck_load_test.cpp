// SPDX-License-Identifier: GPL-3.0-or-later
// decks/pn_diode.toml loads and every value lands in its stage's options.
#include <gtest/gtest.h>

#include "io/deck.hpp"

namespace tessera {
namespace {

const std::string kPnDiode = std::string(TESSERA_SOURCE_DIR) + "/decks/pn_diode.toml";

class PnDiodeDeck : public ::testing::Test {
 protected:
  Deck deck = load_deck(kPnDiode);
};

TEST_F(PnDiodeDeck, DeviceHeader) {
  EXPECT_EQ(deck.path, kPnDiode);
  EXPECT_EQ(deck.device.name, "pn_diode");
  EXPECT_DOUBLE_EQ(deck.device.temperature, 300.0);
}

TEST_F(PnDiodeDeck, ParametersAreEvaluated) {
  const std::map<std::string, double>& p = deck.device.parameters;
  ASSERT_EQ(p.size(), 6u);
  EXPECT_DOUBLE_EQ(p.at("L"), 20.0);
  EXPECT_DOUBLE_EQ(p.at("A"), 1.0);
  EXPECT_DOUBLE_EQ(p.at("xj"), 10.0);  // "L/2"
  EXPECT_DOUBLE_EQ(p.at("Na"), 1e16);
  EXPECT_DOUBLE_EQ(p.at("Nd"), 1e16);
  EXPECT_DOUBLE_EQ(p.at("tau"), 1e-5);
}

TEST_F(PnDiodeDeck, Region) {
  ASSERT_EQ(deck.device.regions.size(), 1u);
  const Region& region = deck.device.regions[0];
  EXPECT_EQ(region.name, "silicon");
  EXPECT_EQ(region.material, "Si");
  EXPECT_EQ(region.box.lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(region.box.hi, (Vec3{20, 1, 1}));
}

TEST_F(PnDiodeDeck, MaterialOverridesApplyOnTopOfDefaults) {
  ASSERT_EQ(deck.device.materials.count("Si"), 1u);
  const Material& si = deck.device.materials.at("Si");
  const Material defaults = material_defaults("Si");
  EXPECT_EQ(si.name, "Si");
  EXPECT_EQ(si.kind, MaterialKind::semiconductor);
  EXPECT_DOUBLE_EQ(si.electrons.tau_srh, 1e-5);
  EXPECT_DOUBLE_EQ(si.holes.tau_srh, 1e-5);
  EXPECT_DOUBLE_EQ(si.permittivity, defaults.permittivity);
  EXPECT_DOUBLE_EQ(si.electrons.masetti.mu_max, defaults.electrons.masetti.mu_max);
}

TEST_F(PnDiodeDeck, Doping) {
  ASSERT_EQ(deck.device.doping.size(), 2u);
  const DopingProfile& p_side = deck.device.doping[0];
  EXPECT_EQ(p_side.species, DopingSpecies::acceptor);
  EXPECT_EQ(p_side.shape, ProfileShape::uniform);
  EXPECT_EQ(p_side.region, "");
  EXPECT_DOUBLE_EQ(p_side.peak, 1e16);
  EXPECT_EQ(p_side.window.lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(p_side.window.hi, (Vec3{10, 1, 1}));
  EXPECT_EQ(p_side.depth_axis, 2);
  EXPECT_DOUBLE_EQ(p_side.depth, 0);
  EXPECT_DOUBLE_EQ(p_side.lateral, 0);
  const DopingProfile& n_side = deck.device.doping[1];
  EXPECT_EQ(n_side.species, DopingSpecies::donor);
  EXPECT_EQ(n_side.window.lo, (Vec3{10, 0, 0}));
  EXPECT_EQ(n_side.window.hi, (Vec3{20, 1, 1}));
}

TEST_F(PnDiodeDeck, Contacts) {
  ASSERT_EQ(deck.device.contacts.size(), 2u);
  EXPECT_EQ(deck.device.contacts[0].name, "anode");
  EXPECT_EQ(deck.device.contacts[0].kind, ContactKind::ohmic);
  EXPECT_DOUBLE_EQ(deck.device.contacts[0].work_function, 0.0);
  EXPECT_TRUE(deck.device.interface_charges.empty());
  EXPECT_EQ(deck.device.contacts[0].box.lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(deck.device.contacts[0].box.hi, (Vec3{0, 1, 1}));
  EXPECT_EQ(deck.device.contacts[1].name, "cathode");
  EXPECT_EQ(deck.device.contacts[1].box.lo, (Vec3{20, 0, 0}));
  EXPECT_EQ(deck.device.contacts[1].box.hi, (Vec3{20, 1, 1}));
}

TEST_F(PnDiodeDeck, Mesh) {
  const AxisOptions& x = deck.mesh.axes[0];
  EXPECT_DOUBLE_EQ(x.max_spacing, 0.25);
  EXPECT_TRUE(x.lines.empty());
  ASSERT_EQ(x.grading.size(), 1u);
  EXPECT_DOUBLE_EQ(x.grading[0].at, 10.0);
  EXPECT_DOUBLE_EQ(x.grading[0].h, 0.005);
  EXPECT_DOUBLE_EQ(x.grading[0].ratio, 1.15);
  EXPECT_DOUBLE_EQ(deck.mesh.axes[1].max_spacing, 1.0);
  EXPECT_DOUBLE_EQ(deck.mesh.axes[2].max_spacing, 1.0);
  EXPECT_TRUE(deck.mesh.axes[1].grading.empty());
}

TEST_F(PnDiodeDeck, PhysicsSolverOutputDefaults) {
  EXPECT_EQ(deck.physics.mobility, MobilityModel::masetti);
  EXPECT_TRUE(deck.physics.srh);
  EXPECT_FALSE(deck.physics.auger);
  EXPECT_EQ(deck.physics.surface_mobility, SurfaceMobility::none);
  EXPECT_EQ(deck.physics.high_field, HighFieldMobility::none);
  EXPECT_EQ(deck.physics.driving_force, DrivingForce::field);
  EXPECT_FALSE(deck.physics.srh_doping_dependent);
  EXPECT_FALSE(deck.physics.bandgap_narrowing);
  EXPECT_EQ(deck.solver.newton.max_iterations, NewtonOptions{}.max_iterations);
  EXPECT_DOUBLE_EQ(deck.solver.newton.current_relative, NewtonOptions{}.current_relative);
  EXPECT_EQ(deck.solver.petsc_options, "");
  EXPECT_TRUE(deck.output.fields);
}

TEST_F(PnDiodeDeck, Sweep) {
  ASSERT_EQ(deck.sweeps.size(), 1u);
  const SweepSpec& sweep = deck.sweeps[0];
  EXPECT_EQ(sweep.name, "forward");
  EXPECT_EQ(sweep.contact, "anode");
  EXPECT_DOUBLE_EQ(sweep.start, 0.0);
  EXPECT_DOUBLE_EQ(sweep.stop, 0.7);
  EXPECT_DOUBLE_EQ(sweep.step, 0.05);
  EXPECT_DOUBLE_EQ(sweep.min_step, 1e-4);
  ASSERT_EQ(sweep.hold.size(), 1u);
  EXPECT_DOUBLE_EQ(sweep.hold.at("cathode"), 0.0);
  EXPECT_TRUE(sweep.outer_contact.empty());
  EXPECT_TRUE(sweep.outer_values.empty());
  EXPECT_DOUBLE_EQ(sweep.threshold_current, 0.0);
}

}  // namespace
}  // namespace tessera
