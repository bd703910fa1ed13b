// SPDX-License-Identifier: GPL-3.0-or-later
// Figure extraction from sampled transfer curves; the criteria are stated in
// extract.hpp. Everything here works on |Id| and on the sweep order, so the
// same code serves n- and p-channel curves and sweeps in either direction.
#include "solver/extract.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace tessera {
namespace {

/// Equal lengths, at least `min_points`, all finite, Vg strictly monotonic.
bool valid_curve(std::span<const double> vg, std::span<const double> id, std::size_t min_points) {
  if (vg.size() != id.size() || vg.size() < min_points) return false;
  for (std::size_t i = 0; i < vg.size(); ++i)
    if (!std::isfinite(vg[i]) || !std::isfinite(id[i])) return false;
  const bool increasing = vg.back() > vg.front();
  for (std::size_t i = 1; i < vg.size(); ++i) {
    const double step = vg[i] - vg[i - 1];
    if (increasing ? !(step > 0) : !(step < 0)) return false;
  }
  return true;
}

/// Sample indices from the off side (smaller end |Id|) to the on side.
std::vector<std::size_t> off_to_on_order(std::span<const double> id) {
  const std::size_t n = id.size();
  const bool off_first = std::abs(id.front()) <= std::abs(id.back());
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = off_first ? i : n - 1 - i;
  return order;
}

/// Derivative at x1 of the parabola through (x0,f0), (x1,f1), (x2,f2): the
/// second-order central difference on non-uniform spacing.
double parabola_slope(double x0, double x1, double x2, double f0, double f1, double f2) {
  const double h0 = x1 - x0, h1 = x2 - x1;
  return (-h1 / (h0 * (h0 + h1))) * f0 + ((h1 - h0) / (h0 * h1)) * f1 +
         (h0 / (h1 * (h0 + h1))) * f2;
}

/// Vg where |Id| reaches `target` between samples (xa, ia) and (xb, ib),
/// interpolating log|Id| linearly, or |Id| linearly when an end is zero.
double interpolate_current_crossing(double xa, double ia, double xb, double ib, double target) {
  if (ia <= 0 || ib <= 0) return xa + (xb - xa) * (target - ia) / (ib - ia);
  const double t = std::log(target / ia) / std::log(ib / ia);
  return xa + (xb - xa) * t;
}

/// |Id| at Vg = x between samples (xa, ia) and (xb, ib), log-interpolated.
double interpolate_current_at(double xa, double ia, double xb, double ib, double x) {
  const double t = (x - xa) / (xb - xa);
  if (ia <= 0 || ib <= 0) return ia + (ib - ia) * t;
  return ia * std::pow(ib / ia, t);
}

/// Minimum swing (mV/dec) over consecutive off-to-on pairs accepted by `use`.
template <class Accept>
std::optional<double> minimum_swing(std::span<const double> vg, std::span<const double> id,
                                    Accept use) {
  const std::vector<std::size_t> order = off_to_on_order(id);
  std::optional<double> best;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::size_t a = order[k], b = order[k + 1];
    if (!use(a) || !use(b)) continue;
    const double ia = std::abs(id[a]), ib = std::abs(id[b]);
    if (!(ia > 0) || !(ib > ia)) continue;  // log undefined, or |Id| not rising
    const double swing = std::abs(vg[b] - vg[a]) / std::log10(ib / ia) * 1000.0;
    if (!best || swing < *best) best = swing;
  }
  return best;
}

}  // namespace

namespace {

/// The tangent at the sample of steepest f(|Id|) (first on ties), as the
/// sample and the Vg where it meets f = 0; nullopt if the slope is 0.
struct Tangent {
  std::size_t k = 0;
  double vg0 = 0;
};

template <class F>
std::optional<Tangent> steepest_tangent(std::span<const double> vg, std::span<const double> id,
                                        F f) {
  std::size_t k_best = 0;
  double slope_best = 0;
  for (std::size_t k = 1; k + 1 < vg.size(); ++k) {
    const double slope = parabola_slope(vg[k - 1], vg[k], vg[k + 1], f(std::abs(id[k - 1])),
                                        f(std::abs(id[k])), f(std::abs(id[k + 1])));
    if (std::abs(slope) > std::abs(slope_best)) {
      slope_best = slope;
      k_best = k;
    }
  }
  if (slope_best == 0) return std::nullopt;
  return Tangent{k_best, vg[k_best] - f(std::abs(id[k_best])) / slope_best};
}

double identity(double x) {
  return x;
}
double square_root(double x) {
  return std::sqrt(x);
}

}  // namespace

std::optional<double> threshold_max_gm(std::span<const double> vg, std::span<const double> id,
                                       double vd) {
  if (!valid_curve(vg, id, 3) || !std::isfinite(vd)) return std::nullopt;
  const auto t = steepest_tangent(vg, id, identity);
  if (!t) return std::nullopt;
  return t->vg0 - vd / 2;
}

std::optional<double> threshold_max_gm_saturation(std::span<const double> vg,
                                                  std::span<const double> id) {
  if (!valid_curve(vg, id, 3)) return std::nullopt;
  const auto t = steepest_tangent(vg, id, square_root);
  if (!t) return std::nullopt;
  return t->vg0;
}

std::optional<MaxGmThreshold> threshold_max_gm_for_bias(std::span<const double> vg,
                                                        std::span<const double> id, double vd) {
  if (!valid_curve(vg, id, 3) || !std::isfinite(vd)) return std::nullopt;
  const auto t = steepest_tangent(vg, id, identity);
  if (!t) return std::nullopt;
  const double linear = t->vg0 - vd / 2;
  if (std::abs(vd) < std::abs(vg[t->k] - linear)) return MaxGmThreshold{linear, false};
  const auto saturated = threshold_max_gm_saturation(vg, id);
  if (!saturated) return std::nullopt;
  return MaxGmThreshold{*saturated, true};
}

std::optional<double> threshold_constant_current(std::span<const double> vg,
                                                 std::span<const double> id, double i_crit) {
  if (!valid_curve(vg, id, 2) || !(i_crit > 0) || !std::isfinite(i_crit)) return std::nullopt;
  const std::vector<std::size_t> order = off_to_on_order(id);
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::size_t a = order[k], b = order[k + 1];
    const double ia = std::abs(id[a]), ib = std::abs(id[b]);
    if (ia < i_crit && i_crit <= ib)
      return interpolate_current_crossing(vg[a], ia, vg[b], ib, i_crit);
  }
  return std::nullopt;
}

std::optional<double> subthreshold_swing_window(std::span<const double> vg,
                                                std::span<const double> id, double i_low,
                                                double i_high) {
  if (!valid_curve(vg, id, 2) || !(i_low <= i_high)) return std::nullopt;
  return minimum_swing(vg, id, [&](std::size_t i) {
    const double a = std::abs(id[i]);
    return a >= i_low && a <= i_high;
  });
}

std::optional<double> subthreshold_swing_below(std::span<const double> vg,
                                               std::span<const double> id, double vth) {
  if (!valid_curve(vg, id, 2) || !std::isfinite(vth)) return std::nullopt;
  // The off side of vth is the side holding the off end of the curve.
  const double off_end_vg = vg[off_to_on_order(id).front()];
  const double off_sign = off_end_vg < vth ? -1.0 : 1.0;
  return minimum_swing(vg, id, [&](std::size_t i) { return (vg[i] - vth) * off_sign > 0; });
}

std::optional<double> dibl_mv_per_v(double vth_low, double vd_low, double vth_high,
                                    double vd_high) {
  for (double v : {vth_low, vd_low, vth_high, vd_high})
    if (!std::isfinite(v)) return std::nullopt;
  if (vd_high == vd_low) return std::nullopt;
  return (vth_low - vth_high) / (vd_high - vd_low) * 1000.0;
}

std::optional<double> on_current(std::span<const double> vg, std::span<const double> id) {
  if (!valid_curve(vg, id, 1)) return std::nullopt;
  // Vg is monotonic, so the largest |Vg| is at one of the two ends.
  const std::size_t last = vg.size() - 1;
  const std::size_t i = std::abs(vg[last]) > std::abs(vg[0]) ? last : 0;
  return std::abs(id[i]);
}

std::optional<double> off_current(std::span<const double> vg, std::span<const double> id,
                                  double v_off) {
  if (!valid_curve(vg, id, 1) || !std::isfinite(v_off)) return std::nullopt;
  for (std::size_t i = 0; i < vg.size(); ++i)
    if (vg[i] == v_off) return std::abs(id[i]);
  for (std::size_t i = 0; i + 1 < vg.size(); ++i) {
    const double lo = std::min(vg[i], vg[i + 1]), hi = std::max(vg[i], vg[i + 1]);
    if (v_off > lo && v_off < hi)
      return interpolate_current_at(vg[i], std::abs(id[i]), vg[i + 1], std::abs(id[i + 1]), v_off);
  }
  return std::nullopt;
}

int transfer_output_contact(std::span<const int> candidates,
                            const std::vector<std::vector<double>>& currents) {
  int best = -1;
  double largest = -1;
  for (const int c : candidates) {
    double peak = 0;
    for (const auto& point : currents) peak = std::max(peak, std::abs(point.at(c)));
    if (!currents.empty() && peak > largest) {
      largest = peak;
      best = c;
    }
  }
  return best;
}

}  // namespace tessera
