// SPDX-License-Identifier: GPL-3.0-or-later
// Pao–Sah and charge-sheet drain currents; formulas in pao_sah.hpp. The
// quadrature is adaptive Gauss–Legendre: the inner integrand rises
// exponentially towards ψs and the outer one falls exponentially past
// pinch-off, so fixed rules would need far more points for the same error.
#include "validation/theory/pao_sah.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace tessera::theory {
namespace {

constexpr int kOrder = 10;  // Gauss–Legendre points per piece

struct GaussLegendreRule {
  std::array<double, kOrder> x{}, w{};  // on [-1, 1]
};

/// Nodes are the roots of P_n, by Newton's method from the Chebyshev-like
/// first guesses; weights 2 / ((1 - x^2) P_n'(x)^2).
GaussLegendreRule make_gauss_legendre() {
  GaussLegendreRule rule;
  for (int i = 0; i < kOrder; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (kOrder + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p_prev = 1, p = x;  // P_0, P_1, then the three-term recurrence
      for (int k = 2; k <= kOrder; ++k) {
        const double p_next = ((2 * k - 1) * x * p - (k - 1) * p_prev) / k;
        p_prev = p;
        p = p_next;
      }
      derivative = kOrder * (x * p - p_prev) / (x * x - 1);
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.x[i] = x;
    rule.w[i] = 2 / ((1 - x * x) * derivative * derivative);
  }
  return rule;
}

double gauss_legendre(const std::function<double(double)>& f, double a, double b) {
  static const GaussLegendreRule rule = make_gauss_legendre();
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0;
  for (int i = 0; i < kOrder; ++i) sum += rule.w[i] * f(mid + half * rule.x[i]);
  return half * sum;
}

/// A piece of the integration range: its two-halves estimate, and the
/// difference from the one-piece estimate as its error.
struct Piece {
  double a, b, value, error;
};

Piece make_piece(const std::function<double(double)>& f, double a, double b) {
  const double m = 0.5 * (a + b);
  const double whole = gauss_legendre(f, a, b);
  const double halves = gauss_legendre(f, a, m) + gauss_legendre(f, m, b);
  return {a, b, halves, std::abs(halves - whole)};
}

/// ∫_a^b f to relative tolerance rel_tol, by splitting the piece with the
/// largest error estimate until the summed error is small enough.
double integrate(const std::function<double(double)>& f, double a, double b, double rel_tol) {
  if (a == b) return 0;
  constexpr int n_start = 4, max_pieces = 4000;
  std::vector<Piece> pieces;
  for (int i = 0; i < n_start; ++i)
    pieces.push_back(make_piece(f, a + (b - a) * i / n_start, a + (b - a) * (i + 1) / n_start));
  while (true) {
    double total = 0, error = 0;
    for (const Piece& piece : pieces) {
      total += piece.value;
      error += piece.error;
    }
    if (error <= rel_tol * std::abs(total) || static_cast<int>(pieces.size()) >= max_pieces)
      return total;
    auto worst = std::max_element(pieces.begin(), pieces.end(),
                                  [](const Piece& x, const Piece& y) { return x.error < y.error; });
    const Piece split = *worst;
    const double m = 0.5 * (split.a + split.b);
    *worst = make_piece(f, split.a, m);
    pieces.push_back(make_piece(f, m, split.b));
  }
}

/// n(ψ, V) - n(0, V) = n0 e^{-v} (e^u - 1), formed without overflow of e^u
/// against underflow of e^{-v}.
double excess_electrons(double n0, double u, double v) {
  if (u > 1) return n0 * (std::exp(u - v) - std::exp(-v));
  return n0 * std::exp(-v) * std::expm1(u);
}

constexpr double kInnerTolerance = 1e-10;
constexpr double kOuterTolerance = 1e-8;

}  // namespace

double inversion_sheet_density(const MosParams& p, double psi_s, double V) {
  const double n0 = bulk_electron_density(p), v = V / p.Vt;
  // Gauss nodes never sit on ψ = 0, where the integrand is 0/0 (finite).
  const auto integrand = [&](double psi) {
    return excess_electrons(n0, psi / p.Vt, v) / surface_field(p, psi, V);
  };
  return integrate(integrand, 0, psi_s, kInnerTolerance);
}

double pao_sah_drain_current(const MosParams& p, const MosfetGeometry& g, double vgs, double vds,
                             double vbs) {
  const double vgb = vgs - vbs;
  const auto sheet_density = [&](double V) {
    return inversion_sheet_density(p, surface_potential(p, vgb, V), V);
  };
  const double integral = integrate(sheet_density, -vbs, vds - vbs, kOuterTolerance);
  return g.mu * (g.W / g.L) * p.q * integral;
}

double charge_sheet_drain_current(const MosParams& p, const MosfetGeometry& g, double vgs,
                                  double vds, double vbs) {
  const double vgb = vgs - vbs, cox = oxide_capacitance(p), vfb = flat_band_voltage(p);
  const double bulk_charge_scale = std::sqrt(2 * p.q * p.eps_si * p.NA);
  const double psi0 = surface_potential(p, vgb, -vbs);
  const double psiL = surface_potential(p, vgb, vds - vbs);
  const auto depletion_arg = [&](double psi) { return std::max(0.0, psi - p.Vt); };
  const auto sheet_charge = [&](double psi) {
    return cox * (vgb - vfb - psi) - bulk_charge_scale * std::sqrt(depletion_arg(psi));
  };
  const double drift =
      cox * ((vgb - vfb) * (psiL - psi0) - (psiL * psiL - psi0 * psi0) / 2) -
      (2.0 / 3.0) * bulk_charge_scale *
          (std::pow(depletion_arg(psiL), 1.5) - std::pow(depletion_arg(psi0), 1.5));
  const double diffusion = p.Vt * (sheet_charge(psi0) - sheet_charge(psiL));
  return g.mu * (g.W / g.L) * (drift + diffusion);
}

}  // namespace tessera::theory
