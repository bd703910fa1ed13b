// SPDX-License-Identifier: GPL-3.0-or-later
// decks/mos_cap.toml against the exact 1D Poisson–Boltzmann solution:
// surface potential versus gate voltage within 2 mV, flat-band and
// threshold (ψs = 2φF) voltages within 5 mV, with the same constants.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation/common.hpp"

namespace tessera {
namespace {

struct CurvePoint {
  double vg, psi_s;  ///< gate voltage, band bending at the interface (V)
};

/// Runs the gate sweep and records the band bending at the Si/SiO2 plane.
std::vector<CurvePoint> surface_potential_curve(validation::Prepared& run, double H) {
  int surface = -1, bulk = run.model.contact_nodes[run.model.contact_index("substrate")][0];
  for (int v : run.model.semi_nodes)
    if (std::abs(run.box.points[v][2] - H) < 1e-9) surface = v;
  std::vector<CurvePoint> curve;
  std::vector<double> state = run.equilibrium;
  const int gate = run.model.contact_index("gate");
  run_sweep(run.model, run.deck.sweeps.at(0), state, run.deck.solver,
            [&](const BiasPoint& p, const std::vector<double>& x) {
              curve.push_back({p.voltages[gate], x[surface] - x[bulk]});
            });
  return curve;
}

/// Gate voltage where the simulated ψs crosses `level` (linear interpolation).
double crossing(const std::vector<CurvePoint>& c, double level) {
  for (size_t k = 0; k + 1 < c.size(); ++k)
    if ((c[k].psi_s - level) * (c[k + 1].psi_s - level) <= 0)
      return c[k].vg +
             (level - c[k].psi_s) * (c[k + 1].vg - c[k].vg) / (c[k + 1].psi_s - c[k].psi_s);
  return NAN;
}

void check_mos_cap(double fixed_charge) {
  validation::Prepared run(validation::deck(
      "mos_cap.toml", {"sweep.cv.step=0.05", "Qf=" + std::to_string(fixed_charge)}));
  ASSERT_TRUE(run.converged);
  const auto& P = run.deck.device.parameters;
  const theory::MosParams mos =
      validation::mos_params(run, "silicon", P.at("tox"), P.at("Na"), fixed_charge);
  const auto curve = surface_potential_curve(run, P.at("H"));
  ASSERT_EQ(curve.size(), 71u);
  double worst = 0;
  for (const CurvePoint& c : curve) {
    const double exact = theory::surface_potential(mos, c.vg);
    worst = std::max(worst, std::abs(c.psi_s - exact));
    EXPECT_NEAR(c.psi_s, exact, 2e-3) << "Vg = " << c.vg;
  }
  const double vfb = crossing(curve, 0.0), vth = crossing(curve, 2 * theory::fermi_potential(mos));
  std::printf(
      "MOS cap, Qf = %g cm^-2: worst |psi_s - exact| = %.3f mV; Vfb %.4f V (theory %.4f), "
      "Vth %.4f V (theory %.4f)\n",
      fixed_charge, worst * 1e3, vfb, theory::flat_band_voltage(mos), vth,
      theory::threshold_voltage(mos));
  EXPECT_NEAR(vfb, theory::flat_band_voltage(mos), 5e-3);
  EXPECT_NEAR(vth, theory::threshold_voltage(mos), 5e-3);
}

TEST(MosCapacitor, SurfacePotentialFlatBandAndThresholdMatchPoissonBoltzmann) {
  check_mos_cap(0);
}

TEST(MosCapacitor, FixedOxideChargeShiftsFlatBand) {
  check_mos_cap(5e11);
}

}  // namespace
}  // namespace tessera
