// SPDX-License-Identifier: GPL-3.0-or-later
// Coupled Poisson + electron + hole continuity on the box mesh.
// Unknown layout: ψ_v at v (all nodes), then n_s at N + s and p_s at
// N + S + s for semiconductor slot s.
#include <algorithm>
#include <cmath>

#include "physics/detail/edge_mobility.hpp"
#include "physics/detail/poisson_terms.hpp"
#include "physics/detail/sg_flux.hpp"

namespace tessera {

namespace {

class DriftDiffusion final : public NonlinearSystem {
 public:
  DriftDiffusion(const DeviceModel& model, Tolerances tol)
      : m_(model),
        tol_(tol),
        N_(model.mesh.n_nodes),
        S_(static_cast<int>(model.semi_nodes.size())) {}

  int n_unknowns() const override { return N_ + 2 * S_; }

  void assemble(const std::vector<double>& x, Assembly& out) const override {
    out.reset(n_unknowns());
    detail::add_poisson_fluxes(m_, x, out);
    detail::add_fixed_charge(m_, out);
    add_space_charge(x, out);
    add_continuity_fluxes(x, out);
    add_recombination(x, out);
    detail::add_contact_potential_rows(m_, x, out);
    add_contact_density_rows(x, out);
  }

  std::vector<double> apply_update(const std::vector<double>& x,
                                   const std::vector<double>& dx) const override {
    // One factor for the whole step bounds the potential change; densities
    // then take the step in their logarithm — Newton in (ψ, ln n, ln p),
    // since dx/x is d(ln n) — with that change clamped per iteration. A
    // linear density step overshoots by orders of magnitude where a
    // junction depletes, and a density stays positive by construction.
    const double big = detail::max_abs(dx, 0, N_);
    const double lambda = std::min(1.0, kMaxPsiStepVt * m_.Vt / std::max(big, 1e-300));
    std::vector<double> y(x);
    for (int i = 0; i < N_; ++i) y[i] += lambda * dx[i];
    for (int i = N_; i < N_ + 2 * S_; ++i) {
      const double log_ratio = std::clamp(lambda * dx[i] / x[i], -kMaxLogStep, kMaxLogStep);
      y[i] = std::max(x[i] * std::exp(log_ratio), kMinDensity);
    }
    return y;
  }

  double update_measure(const std::vector<double>& x,
                        const std::vector<double>& dx) const override {
    double m = detail::max_abs(dx, 0, N_) / tol_.psi;
    // Densities far below n_i do not matter to the potential, and the
    // linear solve resolves them only to about eps times the largest
    // density: measure their updates against n_i. Currents have their own
    // convergence test in the solver.
    for (int s = 0; s < S_; ++s) {
      const double floor = m_.ni[m_.semi_nodes[s]];
      for (int i : {n_of(s), p_of(s)})
        m = std::max(m, std::abs(dx[i]) / (x[i] + floor) / tol_.density_relative);
    }
    return m;
  }

  /// By current integration over the carriers' basins, so that a small
  /// current is not lost in the cancelling majority fluxes at a contact.
  TerminalCurrents terminal_currents(const std::vector<double>& x) const override {
    return basin_currents(m_, x, majority_basins(m_, x));
  }

  int node_of(int unknown) const override {
    return unknown < N_ ? unknown : m_.semi_nodes[(unknown - N_) % S_];
  }
  const NodePartition* partition() const override { return &m_.partition; }

 private:
  static constexpr double kMaxPsiStepVt = 10.0;
  static constexpr double kMaxLogStep = 5.0;     ///< ln-density change per iteration
  static constexpr double kMinDensity = 1e-250;  ///< cm^-3

  int n_of(int s) const { return N_ + s; }
  int p_of(int s) const { return N_ + S_ + s; }

  void add_space_charge(const std::vector<double>& x, Assembly& out) const {
    for (int s = 0; s < S_; ++s) {
      const int v = m_.semi_nodes[s];
      if (m_.node_contact[v] >= 0 || !m_.partition.owns(v)) continue;
      const double qV = constants::q * m_.semi_volume_cm3[s];
      out.residual[v] -= qV * (x[p_of(s)] - x[n_of(s)] + m_.net_doping[v]);
      out.add(v, p_of(s), -qV);
      out.add(v, n_of(s), qV);
    }
  }

  /// SG fluxes of edge k with the mobilities in `mu_n`, `mu_p`.
  detail::EdgeFlux flux(const std::vector<double>& x, const DeviceModel::Edge& e, double mu_n,
                        double mu_p) const {
    return detail::state_flux(m_, x, e, mu_n, mu_p);
  }

  /// Adds ±Φ to the continuity rows of one end of an edge (sign +1: the
  /// flux leaves this end), with the derivatives of state-dependent
  /// mobilities: dΦ/du = (Φ/μ) dμ/du.
  void add_edge_end(int node, int sign, const DeviceModel::Edge& e, const detail::EdgeFlux& f,
                    const detail::CarrierMobility& mn, const detail::CarrierMobility& mp,
                    Assembly& out) const {
    if (m_.node_contact[node] >= 0 || !m_.partition.owns(node)) return;
    const int sa = m_.semi_index[e.a], sb = m_.semi_index[e.b];
    const int row_n = n_of(m_.semi_index[node]), row_p = p_of(m_.semi_index[node]);
    out.residual[row_n] += sign * f.phi_n;
    out.add(row_n, n_of(sa), sign * f.dn_na);
    out.add(row_n, n_of(sb), sign * f.dn_nb);
    out.add(row_n, e.a, sign * f.dn_psia);
    out.add(row_n, e.b, sign * f.dn_psib);
    for (const auto& t : mn.d) out.add(row_n, t.unknown, sign * f.phi_n / mn.mu * t.d);
    out.residual[row_p] += sign * f.phi_p;
    out.add(row_p, p_of(sa), sign * f.dp_pa);
    out.add(row_p, p_of(sb), sign * f.dp_pb);
    out.add(row_p, e.a, sign * f.dp_psia);
    out.add(row_p, e.b, sign * f.dp_psib);
    for (const auto& t : mp.d) out.add(row_p, t.unknown, sign * f.phi_p / mp.mu * t.d);
  }

  void add_continuity_fluxes(const std::vector<double>& x, Assembly& out) const {
    detail::MobilityEvaluator mobility(m_);
    mobility.prepare(x);
    detail::CarrierMobility mn, mp;
    for (size_t k = 0; k < m_.semi_edges.size(); ++k) {
      const auto& e = m_.semi_edges[k];
      // The expensive part of a parallel assembly is shared: an edge is
      // evaluated only by the processes owning one of its ends.
      if (!m_.partition.owns(e.a) && !m_.partition.owns(e.b)) continue;
      mobility.edge(x, k, true, mn);
      mobility.edge(x, k, false, mp);
      const detail::EdgeFlux f = flux(x, e, mn.mu, mp.mu);
      add_edge_end(e.a, +1, e, f, mn, mp, out);
      add_edge_end(e.b, -1, e, f, mn, mp, out);
    }
  }

  detail::RecombinationRate recombination(const std::vector<double>& x, int s) const {
    return detail::net_recombination(m_, s, x[n_of(s)], x[p_of(s)]);
  }

  void add_recombination(const std::vector<double>& x, Assembly& out) const {
    for (int s = 0; s < S_; ++s) {
      const int v = m_.semi_nodes[s];
      if (m_.node_contact[v] >= 0 || !m_.partition.owns(v)) continue;
      const detail::RecombinationRate r = recombination(x, s);
      const double V = m_.semi_volume_cm3[s];
      for (int row : {n_of(s), p_of(s)}) {
        out.residual[row] += V * r.r;
        out.add(row, n_of(s), V * r.dr_dn);
        out.add(row, p_of(s), V * r.dr_dp);
      }
    }
  }

  /// Ohmic contacts: charge neutrality and equilibrium densities. Gates
  /// sit on insulators and have no carrier rows.
  void add_contact_density_rows(const std::vector<double>& x, Assembly& out) const {
    for (size_t c = 0; c < m_.contact_nodes.size(); ++c) {
      if (m_.contact_kind[c] != ContactKind::ohmic) continue;
      for (int v : m_.contact_nodes[c]) {
        if (!m_.partition.owns(v)) continue;
        const int s = m_.semi_index[v];
        out.residual[n_of(s)] = x[n_of(s)] - m_.n_equilibrium(v);
        out.add(n_of(s), n_of(s), 1.0);
        out.residual[p_of(s)] = x[p_of(s)] - m_.p_equilibrium(v);
        out.add(p_of(s), p_of(s), 1.0);
      }
    }
  }

  const DeviceModel& m_;
  Tolerances tol_;
  int N_, S_;
};

}  // namespace

std::unique_ptr<NonlinearSystem> make_drift_diffusion(const DeviceModel& model, Tolerances tol) {
  return std::make_unique<DriftDiffusion>(model, tol);
}

}  // namespace tessera
