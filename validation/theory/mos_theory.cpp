// SPDX-License-Identifier: GPL-3.0-or-later
// Exact 1D MOS electrostatics; the formulas are derived in mos_theory.hpp.
// The care here is numerical: near the bulk (ψ -> 0) the bracket of F^2 is
// a difference of nearly equal exponentials, and deep in inversion or
// accumulation the exponentials are huge, so each term is evaluated in the
// form that stays accurate in its range.
#include "validation/theory/mos_theory.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::theory {
namespace {

/// e^u - u - 1, accurate for every u (its Taylor series where the closed
/// form would cancel).
double exp_minus_linear(double u) {
  if (std::abs(u) >= 0.5) return std::expm1(u) - u;
  double term = u * u / 2, sum = term;
  for (int k = 3; k < 40 && std::abs(term) > 1e-18 * std::abs(sum); ++k) {
    term *= u / k;
    sum += term;
  }
  return sum;
}

/// n0 e^{-v} (e^u - u - 1): the electron part of the F^2 bracket. For large
/// u it is formed as e^{u - v} so that e^{-v} cannot underflow against e^u.
double electron_field_term(double n0, double u, double v) {
  if (u > 1) return n0 * (std::exp(u - v) - std::exp(-v) * (1 + u));
  return n0 * std::exp(-v) * exp_minus_linear(u);
}

/// ρ/q relative to the neutral bulk at the same V: p0 (e^{-u} - 1) -
/// n0 e^{-v} (e^u - 1), cm^-3.
double charge_density_over_q(double p0, double n0, double u, double v) {
  const double electrons =
      u > 1 ? n0 * (std::exp(u - v) - std::exp(-v)) : n0 * std::exp(-v) * std::expm1(u);
  return p0 * std::expm1(-u) - electrons;
}

}  // namespace

double oxide_capacitance(const MosParams& p) {
  return p.eps_ox / p.tox;
}

double bulk_hole_density(const MosParams& p) {
  const double half = p.NA / 2;
  return half + std::sqrt(half * half + p.ni * p.ni);
}

double bulk_electron_density(const MosParams& p) {
  return p.ni * p.ni / bulk_hole_density(p);
}

double bulk_potential(const MosParams& p) {
  return -p.Vt * std::asinh(p.NA / (2 * p.ni));
}

double work_function_difference(const MosParams& p, double gate_offset) {
  return gate_offset + bulk_potential(p);
}

double fermi_potential(const MosParams& p) {
  return p.Vt * std::log(p.NA / p.ni);
}

double flat_band_voltage(const MosParams& p) {
  return p.phi_ms - p.Qf / oxide_capacitance(p);
}

double surface_field(const MosParams& p, double psi, double V) {
  const double u = psi / p.Vt, v = V / p.Vt;
  const double bracket = bulk_hole_density(p) * exp_minus_linear(-u) +
                         electron_field_term(bulk_electron_density(p), u, v);
  const double magnitude = std::sqrt(2 * p.q * p.Vt / p.eps_si * bracket);
  return psi < 0 ? -magnitude : magnitude;
}

double semiconductor_charge(const MosParams& p, double psi_s, double V) {
  return -p.eps_si * surface_field(p, psi_s, V);
}

double semiconductor_capacitance(const MosParams& p, double psi_s, double V) {
  const double u = psi_s / p.Vt, v = V / p.Vt;
  const double p0 = bulk_hole_density(p), n0 = bulk_electron_density(p);
  // At the bulk both ρ and F vanish linearly; their ratio is eps / L_D.
  if (std::abs(u) < 1e-100) return std::sqrt(p.eps_si * p.q * (p0 + n0 * std::exp(-v)) / p.Vt);
  return -p.q * charge_density_over_q(p0, n0, u, v) / surface_field(p, psi_s, V);
}

double gate_voltage(const MosParams& p, double psi_s, double V) {
  return flat_band_voltage(p) + psi_s +
         p.eps_si * surface_field(p, psi_s, V) / oxide_capacitance(p);
}

double surface_potential(const MosParams& p, double vgb, double V) {
  // Vgb - Vfb = ψs + (a term of the sign of ψs), so ψs lies between 0 and it.
  const double span = vgb - flat_band_voltage(p);
  double lo = std::min(0.0, span), hi = std::max(0.0, span);
  constexpr double tolerance = 1e-13;  // V
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // the bracket is down to adjacent doubles
    // A huge ψ can overflow Vgb to +inf (or -inf): still the right side.
    if (gate_voltage(p, mid, V) < vgb)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double threshold_voltage(const MosParams& p, double vbs) {
  const double V = -vbs;  // the source's channel voltage relative to the body
  return gate_voltage(p, 2 * fermi_potential(p) + V, V) + vbs;
}

}  // namespace tessera::theory
