// SPDX-License-Identifier: GPL-3.0-or-later
// device_quantities against what a state must give: the field is -∇ψ, the
// current densities are q μ n E for uniform carriers, and the node values
// follow their definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/physics.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/states.hpp"

namespace tessera {
namespace {

constexpr double kUm = 1e-4;  // cm per µm

using test::state_of;

double max_error(const std::vector<Vec3>& got, const Vec3& expected) {
  double e = 0;
  for (const Vec3& g : got)
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(g[c] - expected[c]));
  return e;
}

TEST(DeviceQuantities, FieldIsMinusTheGradientOfALinearPotentialOnEveryNode) {
  // Silicon and oxide, so that both reconstructions (semiconductor edges
  // only, and every edge off the semiconductor) are checked.
  const DeviceSpec device = test::small_nmos();
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.1, 0.125, 0.05));
  const BoxMesh box = build_box_mesh(mesh);
  const DeviceModel model(device, box, PhysicsOptions{});
  const Vec3 g{0.3, -0.2, 0.5};  // V/µm
  const auto x = state_of(
      model, [&](const Vec3& r) { return g[0] * r[0] + g[1] * r[1] + g[2] * r[2] - 0.1; },
      [](const Vec3&) { return 1e10; }, [](const Vec3&) { return 1e10; });
  const DeviceQuantities q = device_quantities(model, x);
  ASSERT_EQ(q.electric_field.size(), static_cast<std::size_t>(box.n_nodes));
  const Vec3 E{-g[0] / kUm, -g[1] / kUm, -g[2] / kUm};  // V/cm
  // Exact for a uniform field on any mesh: rounding only.
  EXPECT_LT(max_error(q.electric_field, E), 1e-9 * 5e3);
  std::printf("E of a linear psi (|E| = %.4g V/cm): worst error %.3g V/cm over %d nodes\n",
              std::sqrt(E[0] * E[0] + E[1] * E[1] + E[2] * E[2]), max_error(q.electric_field, E),
              box.n_nodes);
  // Oxide-only nodes exist and have no carriers, hence no current.
  int oxide_nodes = 0;
  for (int v = 0; v < box.n_nodes; ++v)
    if (model.semi_index[v] < 0) {
      ++oxide_nodes;
      EXPECT_EQ(q.electron_current[v], (Vec3{0, 0, 0}));
      EXPECT_TRUE(std::isnan(q.phi_n[v]));
      EXPECT_TRUE(std::isnan(q.mu_n[v]));
    }
  EXPECT_GT(oxide_nodes, 0);
}

TEST(DeviceQuantities, FieldOfACurvedPotentialIsWithinOneSpacing) {
  // ψ = c x²: E_x = -2 c x; a one-sided difference at the ends is off by
  // c h, central ones inside by nothing.
  const double L = 2, h = 0.1, c = 0.25;  // µm, µm, V/µm²
  const DeviceSpec device = test::silicon_bar(L, 0.5, 0, 1e16);
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(h, 0.25, 0.25));
  const BoxMesh box = build_box_mesh(mesh);
  const DeviceModel model(device, box, PhysicsOptions{});
  const auto x = state_of(
      model, [&](const Vec3& r) { return c * r[0] * r[0]; }, [](const Vec3&) { return 1e16; },
      [](const Vec3&) { return 1e4; });
  const DeviceQuantities q = device_quantities(model, x);
  double worst = 0, worst_inside = 0;
  for (int v = 0; v < box.n_nodes; ++v) {
    const double xv = box.points[v][0];
    const double error = std::abs(q.electric_field[v][0] - (-2 * c * xv / kUm));
    worst = std::max(worst, error);
    if (xv > h / 2 && xv < L - h / 2) worst_inside = std::max(worst_inside, error);
  }
  EXPECT_LE(worst, c * h / kUm * 1.01);
  EXPECT_LT(worst_inside, 0.05 * c * h / kUm);
  std::printf("E of psi = c x^2, h = %g um: worst %.3g V/cm (c h = %.3g), inside %.3g V/cm\n", h,
              worst, c * h / kUm, worst_inside);
}

TEST(DeviceQuantities, UniformCarriersCarryQMuNE) {
  const DeviceSpec device = test::silicon_bar(2, 0.5, 0, 1e16);
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.2, 0.25, 0.25));
  const BoxMesh box = build_box_mesh(mesh);
  PhysicsOptions options;
  options.mobility = MobilityModel::constant;
  const DeviceModel model(device, box, options);
  const double n0 = 1e16, p0 = 2e4, slope = 0.01;  // cm^-3, cm^-3, V/µm
  const auto x = state_of(
      model, [&](const Vec3& r) { return slope * r[0]; }, [&](const Vec3&) { return n0; },
      [&](const Vec3&) { return p0; });
  const DeviceQuantities q = device_quantities(model, x);
  const Material& si = device.materials.at("Si");
  const double E = -slope / kUm;
  const double Jn = constants::q * si.electrons.mu_constant * n0 * E;
  const double Jp = constants::q * si.holes.mu_constant * p0 * E;
  EXPECT_LT(max_error(q.electron_current, {Jn, 0, 0}), 1e-9 * std::abs(Jn));
  EXPECT_LT(max_error(q.hole_current, {Jp, 0, 0}), 1e-9 * std::abs(Jp));
  for (int s = 0; s < static_cast<int>(model.semi_nodes.size()); ++s) {
    const int v = model.semi_nodes[s];
    EXPECT_DOUBLE_EQ(q.mu_n[v], si.electrons.mu_constant);
    EXPECT_DOUBLE_EQ(q.mu_p[v], si.holes.mu_constant);
    EXPECT_NEAR(q.phi_n[v], x[v] - model.Vt * std::log(n0 / model.ni[v]), 1e-12);
    EXPECT_NEAR(q.phi_p[v], x[v] + model.Vt * std::log(p0 / model.ni[v]), 1e-12);
    // ni from Nc, Nv and Eg: the band edges are Eg apart, Ec - Ei = Vt ln(Nc/ni).
    EXPECT_NEAR(q.conduction_band[v] - q.valence_band[v], si.band_gap, 1e-9);
    EXPECT_NEAR(q.conduction_band[v], -x[v] + model.Vt * std::log(si.Nc / model.ni[v]), 1e-12);
    const double ni = model.ni[v];
    const double srh = (n0 * p0 - ni * ni) / (model.semi_tau_p[s] * (n0 + model.semi_n1[s]) +
                                              model.semi_tau_n[s] * (p0 + model.semi_p1[s]));
    EXPECT_NEAR(q.recombination[v], srh, 1e-12 * std::abs(srh));
    EXPECT_NEAR(q.space_charge[v], constants::q * (p0 - n0 + model.net_doping[v]), 1e-20);
  }
}

TEST(DeviceQuantities, APotentialOnlyStateIsRejected) {
  const DeviceSpec device = test::silicon_bar(1, 0.5, 0, 1e16);
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.25, 0.25, 0.25));
  const BoxMesh box = build_box_mesh(mesh);
  const DeviceModel model(device, box, PhysicsOptions{});
  EXPECT_THROW(device_quantities(model, std::vector<double>(box.n_nodes, 0.0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tessera
