// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Figures of merit extracted from a sampled transfer curve Id(Vg) — the
// numbers a device engineer compares with other simulators and with
// measurements, so each criterion is stated exactly below.
//
// Units: voltages in V, currents in A, swing in mV/decade, DIBL in mV/V.
//
// Common rules for every function:
//  - `vg` and `id` are the samples of one sweep, in sweep order, of equal
//    length. `vg` must be strictly monotonic (increasing or decreasing) and
//    every value finite; otherwise the figure is std::nullopt.
//  - Only |Id| is used, so n- and p-channel curves are handled alike (a
//    p-channel curve has Vg and Vd negative; the formulas keep their signs).
//  - The "off side" of a curve is the end with the smaller |Id| (compared
//    between the first and last samples); "on side" is the other end.
//  - Nothing throws on physics: a figure that cannot be extracted (too few
//    points, criterion never met, zero transconductance) is std::nullopt.
#include <optional>
#include <span>
#include <vector>

namespace tessera {

/// Threshold voltage by maximum-transconductance linear extrapolation.
///
/// gm_i = d|Id|/dVg at every interior sample i, taken as the exact derivative
/// at Vg_i of the parabola through samples i-1, i, i+1 (the second-order
/// central difference, valid on non-uniform spacing). At the sample k of
/// largest |gm| (first one on ties), the tangent |Id|_k + gm_k (Vg - Vg_k)
/// meets |Id| = 0 at Vg0 = Vg_k - |Id|_k / gm_k; the result is
/// Vth = Vg0 - vd / 2, the linear-region correction for Id = k (Vg - Vth -
/// Vd/2) Vd. Needs >= 3 samples and gm_k != 0.
std::optional<double> threshold_max_gm(std::span<const double> vg, std::span<const double> id,
                                       double vd);

/// Threshold voltage in saturation by maximum-transconductance
/// extrapolation of sqrt|Id|: for Id = (k/2)(Vg - Vth)^2, sqrt|Id| is linear
/// in Vg and meets 0 at Vth. The same tangent construction as
/// threshold_max_gm (3-point parabola slopes, first maximum on ties) on
/// sqrt|Id| instead of |Id|, with no Vd correction. Needs >= 3 samples.
std::optional<double> threshold_max_gm_saturation(std::span<const double> vg,
                                                  std::span<const double> id);

/// Which max-gm construction a drain bias calls for, and what it gave.
struct MaxGmThreshold {
  double vth = 0;
  bool saturation = false;  ///< from threshold_max_gm_saturation
};

/// The max-gm threshold of a curve at drain bias vd, by the region the
/// device is in at its point of maximum transconductance: the linear
/// construction (threshold_max_gm) holds while |vd| is below the overdrive
/// |Vg_k - Vth| at that point (k: the sample of largest gm); otherwise the
/// device is saturated there (the linear one would give a threshold Vd/2
/// too low, 0.30 V instead of about 0.46 V on the short nMOS at Vd = 1 V)
/// and the saturation construction is used. Nullopt as either function.
std::optional<MaxGmThreshold> threshold_max_gm_for_bias(std::span<const double> vg,
                                                        std::span<const double> id, double vd);

/// Threshold voltage by the constant-current criterion: the gate voltage
/// where |Id| = i_crit (A; callers scale it, e.g. 1e-7 A * W/L). The curve
/// is walked from its off side to its on side and the first pair of
/// consecutive samples with |Id_a| < i_crit <= |Id_b| is used; inside that
/// pair log|Id| is interpolated linearly in Vg (linear in |Id| if |Id_a| is
/// exactly 0). Nullopt if i_crit <= 0 or is never reached.
std::optional<double> threshold_constant_current(std::span<const double> vg,
                                                 std::span<const double> id, double i_crit);

/// Subthreshold swing (mV/decade) in a current window: for each pair of
/// consecutive samples with both |Id| in [i_low, i_high], and with |Id|
/// rising towards the on side, S = |dVg| / dlog10|Id| * 1000; the result is
/// the minimum S. Nullopt if no pair qualifies. (Pairs where |Id| falls
/// towards the on side — noise at the current floor — are skipped.)
std::optional<double> subthreshold_swing_window(std::span<const double> vg,
                                                std::span<const double> id, double i_low,
                                                double i_high);

/// Subthreshold swing (mV/decade) below threshold: the same minimum over
/// consecutive pairs whose both samples lie strictly on the off side of
/// `vth` (Vg < vth for an n-channel curve, Vg > vth for a p-channel one)
/// and have |Id| > 0.
std::optional<double> subthreshold_swing_below(std::span<const double> vg,
                                               std::span<const double> id, double vth);

/// Drain-induced barrier lowering (mV/V):
/// (vth_low - vth_high) / (vd_high - vd_low) * 1000, where vth_low is the
/// threshold at drain bias vd_low and vth_high at vd_high. Nullopt if
/// vd_high == vd_low or an input is not finite.
std::optional<double> dibl_mv_per_v(double vth_low, double vd_low, double vth_high, double vd_high);

/// On current: |Id| at the sample with the largest |Vg|.
std::optional<double> on_current(std::span<const double> vg, std::span<const double> id);

/// Off current: |Id| at Vg = v_off, interpolated between the two bracketing
/// samples linearly in log|Id| (linearly in |Id| if either is 0). Nullopt if
/// v_off lies outside the sampled range.
std::optional<double> off_current(std::span<const double> vg, std::span<const double> id,
                                  double v_off);

/// Which contact a transfer curve's figures describe, when no outer sweep
/// names the drain: of the `candidates` (the biased ohmic contacts, by
/// index), the one whose |current| is largest at any point. The drain, not
/// a substrate held at a larger reverse bias, which carries only junction
/// leakage. `currents[k][c]` is point k's current of contact c. -1 when
/// there is no candidate or no point.
int transfer_output_contact(std::span<const int> candidates,
                            const std::vector<std::vector<double>>& currents);

}  // namespace tessera
