// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Scharfetter–Gummel particle fluxes along one edge, from node a to node b.
#include "physics/physics.hpp"

namespace tessera::detail {

/// Φn = κ μn Vt [n_a B(-Δ) - n_b B(Δ)], Φp = κ μp Vt [p_a B(Δ) - p_b B(-Δ)],
/// Δ = (ψ_b - ψ_a)/Vt: particles per second leaving a toward b.
struct EdgeFlux {
  double phi_n, dn_na, dn_nb, dn_psia, dn_psib;
  double phi_p, dp_pa, dp_pb, dp_psia, dp_psib;
  double magnitude;  ///< Σ |terms|, for the rounding floor
};

inline EdgeFlux sg_flux(const DeviceModel::Edge& e, double mu_n, double mu_p, double Vt,
                        double psi_a, double psi_b, double n_a, double n_b, double p_a,
                        double p_b) {
  const double d = (psi_b - psi_a) / Vt;
  const double bp = bernoulli(d), bm = bernoulli(-d);
  const double dbp = bernoulli_derivative(d), dbm = bernoulli_derivative(-d);
  const double gn = e.coupling * mu_n * Vt, gp = e.coupling * mu_p * Vt;
  EdgeFlux f;
  f.phi_n = gn * (n_a * bm - n_b * bp);
  f.dn_na = gn * bm;
  f.dn_nb = -gn * bp;
  // dΦ/dΔ, and dΔ/dψ_b = 1/Vt = -dΔ/dψ_a.
  const double dn_dd = gn * (-n_a * dbm - n_b * dbp);
  f.dn_psib = dn_dd / Vt;
  f.dn_psia = -f.dn_psib;
  f.phi_p = gp * (p_a * bp - p_b * bm);
  f.dp_pa = gp * bp;
  f.dp_pb = -gp * bm;
  const double dp_dd = gp * (p_a * dbp + p_b * dbm);
  f.dp_psib = dp_dd / Vt;
  f.dp_psia = -f.dp_psib;
  f.magnitude = gn * (n_a * bm + n_b * bp) + gp * (p_a * bp + p_b * bm);
  return f;
}

/// Net recombination rate and its derivatives (cm^-3 s^-1).
struct RecombinationRate {
  double r = 0, dr_dn = 0, dr_dp = 0;
};

/// Shockley–Read–Hall: (np - ni²) / (τp (n + n1) + τn (p + p1)).
inline RecombinationRate srh_rate(double n, double p, double ni, double tau_n, double tau_p,
                                  double n1, double p1) {
  const double num = n * p - ni * ni;
  const double den = tau_p * (n + n1) + tau_n * (p + p1);
  return {num / den, (p * den - num * tau_p) / (den * den), (n * den - num * tau_n) / (den * den)};
}

/// Auger: (Cn n + Cp p)(np - ni²).
inline RecombinationRate auger_rate(double n, double p, double ni, double cn, double cp) {
  const double excess = n * p - ni * ni, c = cn * n + cp * p;
  return {c * excess, cn * excess + c * p, cp * excess + c * n};
}

/// The net recombination of the models in use at semiconductor slot s.
inline RecombinationRate net_recombination(const DeviceModel& m, int s, double n, double p) {
  RecombinationRate total;
  const int v = m.semi_nodes[s];
  auto add = [&](const RecombinationRate& r) {
    total.r += r.r;
    total.dr_dn += r.dr_dn;
    total.dr_dp += r.dr_dp;
  };
  if (m.options.srh)
    add(srh_rate(n, p, m.ni[v], m.semi_tau_n[s], m.semi_tau_p[s], m.semi_n1[s], m.semi_p1[s]));
  if (m.options.auger) add(auger_rate(n, p, m.ni[v], m.semi_auger_n[s], m.semi_auger_p[s]));
  return total;
}

/// sg_flux of edge `e` at the drift-diffusion state x (ψ of every node,
/// then n and p per semiconductor slot: docs/design.md, "physics/").
inline EdgeFlux state_flux(const DeviceModel& m, const std::vector<double>& x,
                           const DeviceModel::Edge& e, double mu_n, double mu_p) {
  const std::size_t N = m.mesh.n_nodes, S = m.semi_nodes.size();
  const std::size_t sa = m.semi_index[e.a], sb = m.semi_index[e.b];
  return sg_flux(e, mu_n, mu_p, m.Vt, x[e.a], x[e.b], x[N + sa], x[N + sb], x[N + S + sa],
                 x[N + S + sb]);
}

}  // namespace tessera::detail
