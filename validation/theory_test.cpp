// SPDX-License-Identifier: GPL-3.0-or-later
// The theory references themselves, checked against closed forms they must
// reduce to (flat band, depletion approximation, body effect, Gauss's law,
// subthreshold slope, charge-sheet model) and against plain composite
// Simpson integration of the same integrands. Tolerances are stated at each
// check, with the reason where it is not rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>

#include "physics/physics.hpp"
#include "validation/theory/mos_theory.hpp"
#include "validation/theory/pao_sah.hpp"

namespace tessera::theory {
namespace {

/// Silicon, 10 nm oxide, NA = 1e17 cm^-3, an n+-poly-like gate.
MosParams silicon_mos() {
  MosParams p;
  p.T = 300;
  p.Vt = constants::thermal_voltage(p.T);
  p.ni = 1e10;
  p.eps_si = 11.7 * constants::eps0;
  p.eps_ox = 3.9 * constants::eps0;
  p.tox = 10e-7;
  p.NA = 1e17;
  p.phi_ms = -0.9;
  p.q = constants::q;
  return p;
}

const MosfetGeometry kSquare{400, 1e-4, 1e-4};  // μ = 400 cm^2/Vs, W = L = 1 µm

/// Composite Simpson's rule with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(a + i * h);
  return sum * h / 3;
}

/// Depletion-approximation bulk charge sqrt(2 q eps NA (ψs - Vt)), C/cm^2.
double depletion_charge(const MosParams& p, double psi_s) {
  return std::sqrt(2 * p.q * p.eps_si * p.NA * (psi_s - p.Vt));
}

TEST(MosCapacitor, SurfacePotentialRoundTripsThroughGateVoltage) {
  const MosParams p = silicon_mos();
  for (double psi : {-0.3, -0.05, 0.0, 1e-6, 0.2, 0.5, 2 * fermi_potential(p), 1.0})
    EXPECT_NEAR(surface_potential(p, gate_voltage(p, psi)), psi, 1e-12) << psi;
  for (double vg = -3.0; vg <= 3.0; vg += 0.25)
    EXPECT_NEAR(gate_voltage(p, surface_potential(p, vg)), vg, 1e-10) << vg;
  // With a channel voltage (the MOSFET case) as well.
  for (double psi : {0.3, 1.2, 1.6})
    EXPECT_NEAR(surface_potential(p, gate_voltage(p, psi, 0.7), 0.7), psi, 1e-12) << psi;
}

TEST(MosCapacitor, FlatBandIsZeroBandBending) {
  MosParams p = silicon_mos();
  EXPECT_DOUBLE_EQ(surface_field(p, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(gate_voltage(p, 0.0), flat_band_voltage(p));
  EXPECT_NEAR(surface_potential(p, flat_band_voltage(p)), 0.0, 1e-13);
  p.Qf = 5e-8;  // C/cm^2, ~3e11 q/cm^2
  EXPECT_NEAR(flat_band_voltage(p), p.phi_ms - p.Qf / oxide_capacitance(p), 1e-15);
  EXPECT_NEAR(surface_potential(p, flat_band_voltage(p)), 0.0, 1e-13);
}

TEST(MosCapacitor, BulkPotentialAndDensities) {
  const MosParams p = silicon_mos();
  EXPECT_NEAR(p.ni * std::exp(-bulk_potential(p) / p.Vt), bulk_hole_density(p), 1e-12 * p.NA);
  EXPECT_NEAR(bulk_hole_density(p) - bulk_electron_density(p), p.NA, 1e-12 * p.NA);
  EXPECT_NEAR(-bulk_potential(p), fermi_potential(p), 1e-12);  // differ by (ni/NA)^2
  // A gate whose face is at the bulk's potential when Vg = 0 has phi_ms = 0.
  EXPECT_DOUBLE_EQ(work_function_difference(p, -bulk_potential(p)), 0.0);
}

TEST(MosCapacitor, DepletionMatchesTheDepletionApproximation) {
  // In depletion the bracket is p0 (u - 1) up to p0 e^{-u} and n0 e^{u}, both
  // below 1e-5 of it for 0.3 <= ψs <= 0.6 V: the approximation holds to
  // ~1 µV there (at 0.7 V the electrons already add ~50 µV).
  const MosParams p = silicon_mos();
  const double cox = oxide_capacitance(p);
  for (double psi : {0.3, 0.5, 0.6}) {
    const double approx = flat_band_voltage(p) + psi + depletion_charge(p, psi) / cox;
    EXPECT_NEAR(gate_voltage(p, psi), approx, 1e-5) << psi;
  }
}

TEST(MosCapacitor, CapacitanceIsTheDerivativeOfTheCharge) {
  const MosParams p = silicon_mos();
  const double h = 1e-6;
  for (double V : {0.0, 0.5}) {
    for (double psi : {-0.2, -1e-3, 0.0, 1e-3, 0.3, 0.9, 1.4}) {
      const double numeric =
          -(semiconductor_charge(p, psi + h, V) - semiconductor_charge(p, psi - h, V)) / (2 * h);
      const double cs = semiconductor_capacitance(p, psi, V);
      EXPECT_NEAR(cs, numeric, 1e-6 * cs) << psi << " " << V;
    }
  }
}

TEST(MosCapacitor, StrongInversionSurfacePotentialSaturates) {
  const MosParams p = silicon_mos();
  const double two_phi_f = 2 * fermi_potential(p), vth = threshold_voltage(p);
  EXPECT_NEAR(surface_potential(p, vth), two_phi_f, 1e-12);
  for (double overdrive : {1.0, 2.0}) {
    const double psi = surface_potential(p, vth + overdrive);
    EXPECT_GT(psi, two_phi_f);
    EXPECT_LT(psi - two_phi_f, 8 * p.Vt) << overdrive;
  }
  const double slope = (surface_potential(p, vth + 2.01) - surface_potential(p, vth + 1.99)) / 0.02;
  EXPECT_LT(slope, 0.05);  // the inversion layer screens the gate
}

TEST(MosCapacitor, ThresholdFollowsTheBodyEffectFormula) {
  // At ψs = 2 φF + Vsb the electron term is NA (1 - (ni/NA)^2) exactly, so
  // F^2 = 2 q NA ψs / eps and the classic body-effect formula holds to rounding.
  const MosParams p = silicon_mos();
  const double cox = oxide_capacitance(p), two_phi_f = 2 * fermi_potential(p);
  EXPECT_DOUBLE_EQ(threshold_voltage(p), gate_voltage(p, two_phi_f));
  for (double vbs : {0.0, -0.5, -1.0, -2.0}) {
    const double classic = flat_band_voltage(p) + two_phi_f +
                           std::sqrt(2 * p.q * p.eps_si * p.NA * (two_phi_f - vbs)) / cox;
    EXPECT_NEAR(threshold_voltage(p, vbs), classic, 1e-6) << vbs;
  }
}

TEST(MosCapacitor, InversionChargeAtThreshold) {
  // n_s = NA at ψs = 2 φF and the layer is ~Vt/F_s thick, so
  // N ≈ Vt sqrt(eps NA / (4 q φF)); the field's variation across the
  // layer adds ~Vt/(2 ψs) ~ 3%.
  const MosParams p = silicon_mos();
  const double phi_f = fermi_potential(p);
  const double n_sheet = inversion_sheet_density(p, 2 * phi_f);
  const double estimate = p.Vt * std::sqrt(p.eps_si * p.NA / (4 * p.q * phi_f));
  EXPECT_NEAR(n_sheet / estimate, 1.0, 0.05);
}

TEST(MosCapacitor, SheetDensitiesObeyGaussLaw) {
  // eps F(ψs) = q (electron excess + hole deficit), each ∫ (...) / F dψ; this
  // checks F against the densities and the adaptive quadrature against
  // Simpson (both integrands are finite at ψ -> 0; the first 1e-12 V is
  // skipped).
  const MosParams p = silicon_mos();
  const double p0 = bulk_hole_density(p), n0 = bulk_electron_density(p);
  for (double V : {0.0, 0.5}) {
    for (double psi_s : {0.3, 2 * fermi_potential(p), 1.0 + V}) {
      const auto electrons = [&](double psi) {
        return n0 * std::exp(-V / p.Vt) * std::expm1(psi / p.Vt) / surface_field(p, psi, V);
      };
      const auto holes = [&](double psi) {
        return -p0 * std::expm1(-psi / p.Vt) / surface_field(p, psi, V);
      };
      const double n_simpson = simpson(electrons, 1e-12, psi_s, 20000);
      const double n_adaptive = inversion_sheet_density(p, psi_s, V);
      EXPECT_NEAR(n_adaptive, n_simpson, 1e-7 * n_simpson) << psi_s << " " << V;
      const double gauss = p.q * (n_adaptive + simpson(holes, 1e-12, psi_s, 20000));
      const double field_charge = p.eps_si * surface_field(p, psi_s, V);
      EXPECT_NEAR(gauss, field_charge, 1e-7 * field_charge) << psi_s << " " << V;
    }
  }
}

TEST(PaoSah, ZeroDrainBiasGivesZeroCurrent) {
  const MosParams p = silicon_mos();
  for (double vgs : {-0.5, 0.3, 1.5}) EXPECT_EQ(pao_sah_drain_current(p, kSquare, vgs, 0.0), 0.0);
}

TEST(PaoSah, SwappingSourceAndDrainReversesTheCurrent) {
  // New source = old drain: vgs' = vgs - vds, vds' = -vds, vbs' = vbs - vds.
  const MosParams p = silicon_mos();
  for (double vbs : {0.0, -0.5}) {
    const double forward = pao_sah_drain_current(p, kSquare, 1.2, 0.7, vbs);
    const double reverse = pao_sah_drain_current(p, kSquare, 1.2 - 0.7, -0.7, vbs - 0.7);
    EXPECT_NEAR(reverse, -forward, 1e-7 * forward) << vbs;
  }
}

TEST(PaoSah, LinearInSmallDrainBias) {
  const MosParams p = silicon_mos();
  const double vth = threshold_voltage(p);
  // Strong inversion: Id ∝ Vd (1 - Vd / (2 (Vg - Vth)) ...) — 0.1% at 2 mV.
  const double on_1 = pao_sah_drain_current(p, kSquare, vth + 1, 1e-3);
  const double on_2 = pao_sah_drain_current(p, kSquare, vth + 1, 2e-3);
  EXPECT_NEAR(on_2 / (2 * on_1), 1.0, 2e-3);
  // Subthreshold: Id ∝ 1 - e^{-Vd/Vt}, so the ratio is (1 + e^{-x}) / 2.
  const double off_1 = pao_sah_drain_current(p, kSquare, vth - 0.3, 1e-3);
  const double off_2 = pao_sah_drain_current(p, kSquare, vth - 0.3, 2e-3);
  EXPECT_NEAR(off_2 / (2 * off_1), (1 + std::exp(-1e-3 / p.Vt)) / 2, 1e-4);
}

TEST(PaoSah, OuterIntegralMatchesSimpson) {
  const MosParams p = silicon_mos();
  const double vth = threshold_voltage(p);
  for (double vgs : {vth - 0.4, vth + 1.0}) {
    const auto sheet = [&](double V) {
      return inversion_sheet_density(p, surface_potential(p, vgs, V), V);
    };
    const double scale = kSquare.mu * kSquare.W / kSquare.L * p.q;
    const double simpson_id = scale * simpson(sheet, 0.0, 1.0, 400);
    const double id = pao_sah_drain_current(p, kSquare, vgs, 1.0);
    EXPECT_NEAR(id, simpson_id, 1e-6 * simpson_id) << vgs;
  }
}

TEST(PaoSah, MatchesTheChargeSheetModelInStrongInversion) {
  // The charge sheet puts the whole depletion charge under the full ψs, which
  // overstates it by ~Cd * (a few Vt): 1.5–2.7% here, so allow 3%.
  const MosParams p = silicon_mos();
  const double vth = threshold_voltage(p);
  for (double vbs : {0.0, -1.0}) {
    const double vth_b = threshold_voltage(p, vbs);
    for (double overdrive : {0.6, 1.0, 2.0}) {
      for (double vds : {0.05, 0.5, 2.0}) {
        const double vgs = vth_b + overdrive;
        const double ps = pao_sah_drain_current(p, kSquare, vgs, vds, vbs);
        const double cs = charge_sheet_drain_current(p, kSquare, vgs, vds, vbs);
        EXPECT_NEAR(cs / ps, 1.0, 0.03) << vgs << " " << vds << " " << vbs;
      }
    }
  }
  EXPECT_GT(pao_sah_drain_current(p, kSquare, vth + 1, 0.05), 1e-6);  // µA-level on current
}

TEST(PaoSah, SaturatesPastPinchOff) {
  const MosParams p = silicon_mos();
  const double vgs = threshold_voltage(p) + 0.5;
  const double i_1 = pao_sah_drain_current(p, kSquare, vgs, 1.0);
  const double i_2 = pao_sah_drain_current(p, kSquare, vgs, 2.0);
  const double i_3 = pao_sah_drain_current(p, kSquare, vgs, 3.0);
  EXPECT_GT(i_2, i_1);
  // Flat to quadrature accuracy: no channel-length modulation in 1D theory.
  EXPECT_NEAR(i_3, i_2, 1e-6 * i_2);
}

/// Swing (V/decade) of the Pao–Sah current at vgs, by a central difference.
double pao_sah_swing(const MosParams& p, double vgs, double vds) {
  const double h = 1e-3;
  const double lo = pao_sah_drain_current(p, kSquare, vgs - h, vds);
  const double hi = pao_sah_drain_current(p, kSquare, vgs + h, vds);
  return 2 * h / std::log10(hi / lo);
}

TEST(PaoSah, SubthresholdSwing) {
  // Classic: S = Vt ln10 (1 + Cd/Cox) with Cd = sqrt(q eps NA / (2 (ψs - Vt))).
  // The current also carries the 1/F(ψs) ∝ ψs^{-1/2} prefactor, which
  // raises S by 1 / (1 - Vt/(2 ψs)), 2–4% here; with it the agreement is
  // 0.6%. Exactly, Id ∝ N(ψs) once Vd >> Vt, and
  // S = ln10 (1 + Cs/Cox) N F(ψs) / (n(ψs) - n(0)).
  const MosParams p = silicon_mos();
  const double cox = oxide_capacitance(p), vth = threshold_voltage(p);
  for (double below : {0.6, 0.5, 0.4, 0.3, 0.2}) {
    const double vgs = vth - below;
    const double swing = pao_sah_swing(p, vgs, 0.5);
    const double psi = surface_potential(p, vgs);
    const double cd = std::sqrt(p.q * p.eps_si * p.NA / (2 * (psi - p.Vt)));
    const double classic = p.Vt * std::log(10.0) * (1 + cd / cox);
    EXPECT_NEAR(swing / classic, 1.0, 0.045) << below;
    EXPECT_NEAR(swing / (classic / (1 - p.Vt / (2 * psi))), 1.0, 0.01) << below;
    if (below >= 0.3) {  // deep enough that the inversion charge does not move ψs along the channel
      const double n_excess = bulk_electron_density(p) * std::expm1(psi / p.Vt);
      const double local = std::log(10.0) * (1 + semiconductor_capacitance(p, psi) / cox) *
                           inversion_sheet_density(p, psi) * surface_field(p, psi) / n_excess;
      EXPECT_NEAR(swing / local, 1.0, 1e-4) << below;
    }
  }
}

TEST(PaoSah, DeepSubthresholdMatchesTheClosedForm) {
  // Taur & Ning's subthreshold current μ (W/L) sqrt(q eps NA / (2 ψs)) Vt^2
  // (ni/NA)^2 e^{ψs/Vt} (1 - e^{-Vd/Vt}) approximates F and N; it is 4–8%
  // above the exact integral here. The point is that ~1e-15 A is resolved.
  const MosParams p = silicon_mos();
  const double vgs = threshold_voltage(p) - 0.6, vds = 0.5;
  const double id = pao_sah_drain_current(p, kSquare, vgs, vds);
  const double psi = surface_potential(p, vgs);
  const double closed =
      kSquare.mu * kSquare.W / kSquare.L * std::sqrt(p.q * p.eps_si * p.NA / (2 * psi)) * p.Vt *
      p.Vt * std::pow(p.ni / p.NA, 2) * std::exp(psi / p.Vt) * (1 - std::exp(-vds / p.Vt));
  EXPECT_GT(id, 1e-16);
  EXPECT_LT(id, 1e-14);
  EXPECT_NEAR(id / closed, 1.0, 0.1);
}

}  // namespace
}  // namespace tessera::theory
