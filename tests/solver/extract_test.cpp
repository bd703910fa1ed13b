// SPDX-License-Identifier: GPL-3.0-or-later
// Figure extraction on synthetic transfer curves whose figures are known in
// closed form.
#include "solver/extract.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace tessera {
namespace {

struct Curve {
  std::vector<double> vg, id;
};

/// Samples f at start, start + step, ... up to stop (inclusive, rounded).
Curve sample(double start, double stop, double step, const std::function<double(double)>& f) {
  Curve c;
  const int n = static_cast<int>(std::lround((stop - start) / step));
  for (int i = 0; i <= n; ++i) {
    const double v = start + i * step;
    c.vg.push_back(v);
    c.id.push_back(f(v));
  }
  return c;
}

/// The p-channel mirror image of an n-channel curve: Vg -> -Vg, Id -> -Id.
Curve mirror(const Curve& c) {
  Curve m;
  for (double v : c.vg) m.vg.push_back(-v);
  for (double i : c.id) m.id.push_back(-i);
  return m;
}

constexpr double kSwing = 0.075;  // V/decade of the ideal exponentials below
double ideal_exponential(double vg) {
  return 1e-15 * std::pow(10.0, vg / kSwing);
}

TEST(SubthresholdSwing, IdealExponentialGivesItsSwingExactly) {
  const Curve c = sample(0.0, 0.6, 0.02, ideal_exponential);
  const auto window = subthreshold_swing_window(c.vg, c.id, 1e-16, 1.0);
  ASSERT_TRUE(window);
  EXPECT_NEAR(*window, 75.0, 1e-9);
  const auto below = subthreshold_swing_below(c.vg, c.id, 1.0);
  ASSERT_TRUE(below);
  EXPECT_NEAR(*below, 75.0, 1e-9);
}

TEST(SubthresholdSwing, PChannelMirrorAndReversedSweepGiveTheSameSwing) {
  const Curve n = sample(0.0, 0.6, 0.02, ideal_exponential);
  const Curve p = mirror(n);
  EXPECT_NEAR(*subthreshold_swing_below(p.vg, p.id, -1.0), 75.0, 1e-9);
  Curve reversed = n;
  std::reverse(reversed.vg.begin(), reversed.vg.end());
  std::reverse(reversed.id.begin(), reversed.id.end());
  EXPECT_NEAR(*subthreshold_swing_window(reversed.vg, reversed.id, 0.0, 1.0), 75.0, 1e-9);
}

TEST(SubthresholdSwing, WindowExcludesANoisyCurrentFloor) {
  // A floor at 1e-14 A with rounding jitter would give a spurious tiny swing.
  Curve c = sample(0.0, 0.6, 0.02, [](double vg) {
    return 1e-14 * (1 + 1e-3 * std::sin(1e3 * vg)) + ideal_exponential(vg);
  });
  const auto swing = subthreshold_swing_window(c.vg, c.id, 1e-11, 1e-7);
  ASSERT_TRUE(swing);
  EXPECT_NEAR(*swing, 75.0, 0.1);
}

TEST(ThresholdMaxGm, LinearRegionLineGivesVt) {
  const double vt = 0.45, vd = 0.05, k = 2e-4;
  const Curve c =
      sample(0.0, 1.5, 0.05, [&](double vg) { return std::max(0.0, k * (vg - vt - vd / 2) * vd); });
  const auto v = threshold_max_gm(c.vg, c.id, vd);
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, vt, 1e-12);
}

TEST(ThresholdMaxGm, SmoothLinearRegionWithExponentialTailGivesVt) {
  // k Vd (nVt) ln(1 + e^{(Vg - Vt - Vd/2)/nVt}): exponential below, linear above.
  const double vt = 0.4, vd = 0.05, k = 1e-4, nvt = 0.03;
  const Curve c = sample(0.0, 1.6, 0.01, [&](double vg) {
    return k * vd * nvt * std::log1p(std::exp((vg - vt - vd / 2) / nvt));
  });
  const auto v = threshold_max_gm(c.vg, c.id, vd);
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, vt, 1e-9);
}

TEST(ThresholdMaxGm, PChannelLinearRegionGivesNegativeVt) {
  const double vt = 0.45, vd = 0.05, k = 2e-4;
  const Curve n =
      sample(0.0, 1.5, 0.05, [&](double vg) { return std::max(0.0, k * (vg - vt - vd / 2) * vd); });
  const Curve p = mirror(n);
  const auto v = threshold_max_gm(p.vg, p.id, -vd);
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, -vt, 1e-12);
}

/// Square law above vt joined to an exponential tail below it.
struct SquareLawWithTail {
  double vt = 0.5, i_t = 1e-8, k = 1e-4, swing = 0.08;
  double operator()(double vg) const {
    if (vg < vt) return i_t * std::pow(10.0, (vg - vt) / swing);
    return i_t + k * (vg - vt) * (vg - vt);
  }
};

TEST(SquareLawWithTail, SwingAndConstantCurrentComeFromTheTail) {
  const SquareLawWithTail f;
  const Curve c = sample(0.0, 1.5, 0.025, f);
  EXPECT_NEAR(*subthreshold_swing_below(c.vg, c.id, f.vt), 80.0, 1e-9);
  // Two decades below i_t the log interpolation is exact on the exponential.
  const auto v = threshold_constant_current(c.vg, c.id, f.i_t * 1e-2);
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, f.vt - 2 * f.swing, 1e-12);
}

TEST(SquareLawWithTail, MaxGmTangentIsTakenAtTheLastInteriorSample) {
  // gm = 2k(Vg - vt) grows with Vg, so its maximum is at the last interior
  // sample, where the parabola's 3-point derivative is exact.
  const SquareLawWithTail f;
  const double vd = 0.1;
  const Curve c = sample(0.0, 1.5, 0.025, f);
  const double vg_k = c.vg[c.vg.size() - 2], d = vg_k - f.vt;
  const double expected = vg_k - (f.i_t + f.k * d * d) / (2 * f.k * d) - vd / 2;
  const auto v = threshold_max_gm(c.vg, c.id, vd);
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, expected, 1e-10);
}

TEST(ThresholdConstantCurrent, ExponentialCrossingIsExact) {
  const Curve c = sample(0.0, 0.8, 0.05, ideal_exponential);
  const auto v = threshold_constant_current(c.vg, c.id, 1e-7);
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, kSwing * 8.0, 1e-12);  // 1e-15 * 10^(v/S) = 1e-7
  const Curve p = mirror(c);
  EXPECT_NEAR(*threshold_constant_current(p.vg, p.id, 1e-7), -kSwing * 8.0, 1e-12);
}

TEST(Dibl, Arithmetic) {
  const auto d = dibl_mv_per_v(0.45, 0.05, 0.40, 1.0);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 0.05 / 0.95 * 1000, 1e-9);
  // p-channel: thresholds and drain biases negative, DIBL still positive.
  EXPECT_NEAR(*dibl_mv_per_v(-0.45, -0.05, -0.40, -1.0), 0.05 / 0.95 * 1000, 1e-9);
  EXPECT_FALSE(dibl_mv_per_v(0.45, 0.5, 0.40, 0.5));
}

TEST(OnOffCurrent, EndsAndLogInterpolation) {
  const Curve c = sample(0.0, 0.6, 0.1, ideal_exponential);
  EXPECT_NEAR(*on_current(c.vg, c.id), ideal_exponential(0.6), 1e-12 * ideal_exponential(0.6));
  const double i_off = *off_current(c.vg, c.id, 0.05);  // between samples
  EXPECT_NEAR(i_off, ideal_exponential(0.05), 1e-12 * ideal_exponential(0.05));
  EXPECT_DOUBLE_EQ(*off_current(c.vg, c.id, 0.0), ideal_exponential(0.0));
  const Curve p = mirror(c);
  EXPECT_NEAR(*on_current(p.vg, p.id), ideal_exponential(0.6), 1e-12 * ideal_exponential(0.6));
  EXPECT_NEAR(*off_current(p.vg, p.id, -0.05), i_off, 1e-12 * i_off);
}

TEST(Extraction, NulloptWhereAFigureCannotBeExtracted) {
  const std::vector<double> two_vg{0.0, 1.0}, two_id{1e-9, 1e-6};
  EXPECT_FALSE(threshold_max_gm(two_vg, two_id, 0.05));  // too short for gm
  const std::vector<double> bumpy_vg{0.0, 0.2, 0.1, 0.3}, bumpy_id{1e-9, 1e-8, 1e-7, 1e-6};
  EXPECT_FALSE(threshold_max_gm(bumpy_vg, bumpy_id, 0.05));  // Vg not monotonic
  EXPECT_FALSE(subthreshold_swing_window(bumpy_vg, bumpy_id, 0, 1));
  const std::vector<double> vg{0.0, 0.5, 1.0}, flat{1e-9, 1e-9, 1e-9};
  EXPECT_FALSE(threshold_max_gm(vg, flat, 0.05));                 // gm = 0
  EXPECT_FALSE(threshold_constant_current(vg, flat, 1e-7));       // never reached
  EXPECT_FALSE(subthreshold_swing_window(vg, flat, 0, 1));        // never rising
  EXPECT_FALSE(subthreshold_swing_window(vg, flat, 1e-6, 1e-3));  // nothing in window
  EXPECT_FALSE(threshold_constant_current(vg, flat, 0.0));
  EXPECT_FALSE(off_current(vg, flat, 1.5));  // outside the sweep
  const std::vector<double> short_id{1e-9, 1e-8};
  EXPECT_FALSE(on_current(vg, short_id));  // length mismatch
  const std::vector<double> nan_id{1e-9, std::numeric_limits<double>::quiet_NaN(), 1e-6};
  EXPECT_FALSE(threshold_constant_current(vg, nan_id, 1e-7));
  const std::vector<double> empty;
  EXPECT_FALSE(on_current(empty, empty));
}

// Saturation: Id = (k/2)(Vg - Vt)^2 while Vd >= Vg - Vt. sqrt(Id) is then a
// straight line through Vt, so its tangent gives Vt exactly, where the
// linear construction minus Vd/2 would be far off.
TEST(ThresholdMaxGmSaturation, SquareLawGivesVtAndTheBiasPicksIt) {
  const double vt = 0.45, vd = 1.0, k = 2e-4;
  const Curve c = sample(
      0.0, 1.2, 0.05, [&](double vg) { return vg > vt ? 0.5 * k * (vg - vt) * (vg - vt) : 0.0; });
  const auto sat = threshold_max_gm_saturation(c.vg, c.id);
  ASSERT_TRUE(sat);
  EXPECT_NEAR(*sat, vt, 1e-12);
  const auto linear = threshold_max_gm(c.vg, c.id, vd);
  ASSERT_TRUE(linear);
  EXPECT_NEAR(*linear, 0.30, 1e-12) << "(Vg_k + Vt)/2 - Vd/2 at Vg_k = 1.15: 0.15 V low";
  const auto chosen = threshold_max_gm_for_bias(c.vg, c.id, vd);
  ASSERT_TRUE(chosen);
  EXPECT_TRUE(chosen->saturation);
  EXPECT_NEAR(chosen->vth, vt, 1e-12);
}

TEST(ThresholdMaxGmSaturation, LinearRegionCurveKeepsTheLinearConstruction) {
  const double vt = 0.45, vd = 0.05, k = 2e-4;
  const Curve c =
      sample(0.0, 1.5, 0.05, [&](double vg) { return std::max(0.0, k * (vg - vt - vd / 2) * vd); });
  const auto chosen = threshold_max_gm_for_bias(c.vg, c.id, vd);
  ASSERT_TRUE(chosen);
  EXPECT_FALSE(chosen->saturation);
  EXPECT_NEAR(chosen->vth, vt, 1e-12);
}

TEST(ThresholdMaxGmSaturation, TooShortOrFlatCurvesGiveNothing) {
  const std::vector<double> two_vg{0, 1}, two_id{0, 1}, flat_vg{0, 0.5, 1}, flat_id{0, 0, 0};
  EXPECT_FALSE(threshold_max_gm_saturation(two_vg, two_id));
  EXPECT_FALSE(threshold_max_gm_saturation(flat_vg, flat_id));
  EXPECT_FALSE(threshold_max_gm_for_bias(flat_vg, flat_id, 1.0));
}

// A transfer curve at Vd = 0.2 V with the substrate at -0.5 V: the figures
// describe the drain (contact 1, up to 1e-5 A), not the body (contact 3,
// the larger bias, 3e-15 A of junction leakage), whatever the order.
TEST(TransferOutputContact, IsTheBiasedContactWithTheLargestCurrentNotTheLargestBias) {
  const std::vector<std::vector<double>> currents{{-1e-13, 1e-13, 0, -3e-15},
                                                  {-1e-5, 1e-5, 0, -3e-15}};
  const std::vector<int> body_first{3, 1}, drain_first{1, 3};
  EXPECT_EQ(transfer_output_contact(body_first, currents), 1);
  EXPECT_EQ(transfer_output_contact(drain_first, currents), 1);
  EXPECT_EQ(transfer_output_contact(std::vector<int>{3}, currents), 3);
  EXPECT_EQ(transfer_output_contact(std::vector<int>{}, currents), -1);
  EXPECT_EQ(transfer_output_contact(body_first, {}), -1);
}

}  // namespace
}  // namespace tessera
