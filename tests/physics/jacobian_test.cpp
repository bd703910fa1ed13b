// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/physics.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

/// Dense Jacobian from an Assembly's triplets.
std::vector<std::vector<double>> dense(const Assembly& a, int n) {
  std::vector<std::vector<double>> J(n, std::vector<double>(n, 0.0));
  for (size_t k = 0; k < a.rows.size(); ++k) J[a.rows[k]][a.cols[k]] += a.values[k];
  return J;
}

/// Compares the analytic Jacobian with central differences, column by
/// column, each entry relative to its row's largest entry.
void expect_jacobian_matches(const NonlinearSystem& system, const std::vector<double>& x) {
  const int n = system.n_unknowns();
  Assembly a;
  system.assemble(x, a);
  const auto J = dense(a, n);
  std::vector<double> row_scale(n, 0.0);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) row_scale[r] = std::max(row_scale[r], std::abs(J[r][c]));
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6 * std::max(std::abs(x[c]), 1e-3);
    std::vector<double> xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    Assembly ap, am;
    system.assemble(xp, ap);
    system.assemble(xm, am);
    for (int r = 0; r < n; ++r) {
      const double fd = (ap.residual[r] - am.residual[r]) / (2 * h);
      EXPECT_NEAR(J[r][c], fd, 1e-6 * row_scale[r]) << "row " << r << " col " << c;
    }
  }
}

struct Fixture {
  DeviceSpec device = test::silicon_bar(2.0, 0.5, 1e17, 5e16);
  Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.25, 0.5, 0.5));
  BoxMesh box = build_box_mesh(mesh);
};

// An off-equilibrium state: built-in potential plus a ramp, densities
// scattered around their neutral values, a forward bias on the anode.
std::vector<double> test_state(const DeviceModel& model) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<double> psi(model.mesh.n_nodes);
  for (int v = 0; v < model.mesh.n_nodes; ++v)
    psi[v] = model.psi_builtin(v) + 0.1 * model.mesh.points[v][0] + 0.01 * u(rng);
  std::vector<double> x = drift_diffusion_state_from_potential(model, psi);
  for (size_t i = psi.size(); i < x.size(); ++i) x[i] *= std::exp(u(rng));
  return x;
}

TEST(Jacobian, DriftDiffusionMatchesFiniteDifferences) {
  for (MobilityModel mobility : {MobilityModel::constant, MobilityModel::masetti}) {
    Fixture f;
    PhysicsOptions options;
    options.mobility = mobility;
    DeviceModel model(f.device, f.box, options);
    model.contact_voltage = {0.3, 0.0};
    expect_jacobian_matches(*make_drift_diffusion(model), test_state(model));
  }
}

// Every state-dependent model at once on a MOS structure: Lombardi surface
// mobility (both surface fields), Canali saturation (both driving forces), Auger, doping-
// dependent SRH, band-gap narrowing, a gate and a fixed oxide charge.
TEST(Jacobian, MosWithAllModelsMatchesFiniteDifferences) {
  for (SurfaceField field : {SurfaceField::interface_normal, SurfaceField::transverse})
    for (DrivingForce force : {DrivingForce::field, DrivingForce::quasi_fermi}) {
      const DeviceSpec device = test::small_nmos();
      const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.125, 0.25, 0.1));
      const BoxMesh box = build_box_mesh(mesh);
      PhysicsOptions options;
      options.surface_mobility = SurfaceMobility::lombardi;
      options.surface_field = field;
      options.high_field = HighFieldMobility::canali;
      options.driving_force = force;
      options.auger = true;
      options.srh_doping_dependent = true;
      options.bandgap_narrowing = true;
      DeviceModel model(device, box, options);
      model.contact_voltage = {0.0, 0.5, -0.2, 1.0};
      ASSERT_FALSE(model.gradient_start.empty());
      expect_jacobian_matches(*make_drift_diffusion(model), test_state(model));
    }
}

TEST(Jacobian, EquilibriumPoissonMatchesFiniteDifferences) {
  Fixture f;
  DeviceModel model(f.device, f.box, PhysicsOptions{});
  const std::vector<double> x = test_state(model);
  expect_jacobian_matches(*make_equilibrium_poisson(model),
                          std::vector<double>(x.begin(), x.begin() + model.mesh.n_nodes));
}

TEST(Models, BernoulliAndItsDerivative) {
  for (double x : {-50.0, -3.0, -1e-3, -1e-6, 0.0, 1e-6, 1e-3, 2.0, 40.0, 800.0}) {
    const double exact = x == 0 ? 1.0 : x / std::expm1(x);
    EXPECT_NEAR(bernoulli(x), exact, 1e-12 * std::max(1.0, exact)) << x;
    const double h = 1e-5 * std::max(1.0, std::abs(x));
    const double fd = (bernoulli(x + h) - bernoulli(x - h)) / (2 * h);
    EXPECT_NEAR(bernoulli_derivative(x), fd, 1e-6) << x;
  }
}

TEST(Models, MobilityModelsAtKnownPoints) {
  const Material si = material_defaults("Si");
  // Low doping tends to the lattice mobility.
  EXPECT_NEAR(mobility(MobilityModel::masetti, si.electrons, 1e10), 1417.0, 1.0);
  EXPECT_NEAR(mobility(MobilityModel::caughey_thomas, si.holes, 1e10), 479.37, 0.5);
  // Masetti at 1e17 cm^-3 electrons: 52.2 + 1364.8/(1+(1e17/9.68e16)^0.68)
  // - 43.4/(1+(3.43e20/1e17)^2)
  const double expected = 52.2 + 1364.8 / (1 + std::pow(1e17 / 9.68e16, 0.68)) -
                          43.4 / (1 + std::pow(3.43e20 / 1e17, 2.0));
  EXPECT_NEAR(mobility(MobilityModel::masetti, si.electrons, 1e17), expected, 1e-9);
  EXPECT_GT(mobility(MobilityModel::masetti, si.electrons, 1e16),
            mobility(MobilityModel::masetti, si.electrons, 1e18));
  EXPECT_DOUBLE_EQ(mobility(MobilityModel::constant, si.holes, 1e19), 470.5);
}

TEST(Models, IntrinsicDensityFromBandParameters) {
  Material si = material_defaults("Si");
  EXPECT_NEAR(intrinsic_density(si, 300.0) / 1.0e10, 1.07, 0.02);
  si.ni = 1.5e10;
  EXPECT_DOUBLE_EQ(intrinsic_density(si, 300.0), 1.5e10);
  EXPECT_NEAR(constants::thermal_voltage(300.0), 0.025852, 1e-6);
}

}  // namespace
}  // namespace tessera
