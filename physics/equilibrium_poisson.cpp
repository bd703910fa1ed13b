// SPDX-License-Identifier: GPL-3.0-or-later
// Nonlinear Poisson at equilibrium: n = ni exp(ψ/Vt), p = ni exp(-ψ/Vt),
// with every contact at zero bias (the Fermi level is the reference, 0 V).
#include <cmath>

#include "physics/detail/poisson_terms.hpp"

namespace tessera {

namespace {

class EquilibriumPoisson final : public NonlinearSystem {
 public:
  EquilibriumPoisson(const DeviceModel& model, Tolerances tol) : m_(model), tol_(tol) {}

  int n_unknowns() const override { return m_.mesh.n_nodes; }

  void assemble(const std::vector<double>& x, Assembly& out) const override {
    out.reset(n_unknowns());
    detail::add_poisson_fluxes(m_, x, out);
    detail::add_fixed_charge(m_, out);
    for (size_t s = 0; s < m_.semi_nodes.size(); ++s) {
      const int v = m_.semi_nodes[s];
      if (m_.node_contact[v] >= 0 || !m_.partition.owns(v)) continue;
      const double u = x[v] / m_.Vt;
      const double n = m_.ni[v] * std::exp(u), p = m_.ni[v] * std::exp(-u);
      const double qV = constants::q * m_.semi_volume_cm3[s];
      out.residual[v] -= qV * (p - n + m_.net_doping[v]);
      out.add(v, v, qV * (p + n) / m_.Vt);
    }
    detail::add_contact_potential_rows(m_, x, out);
  }

  std::vector<double> apply_update(const std::vector<double>& x,
                                   const std::vector<double>& dx) const override {
    // Logarithmic damping per node: steps beyond a thermal voltage are
    // compressed, which keeps exp(ψ/Vt) from overflowing on early iterates.
    std::vector<double> y(x);
    for (size_t i = 0; i < x.size(); ++i) {
      const double a = std::abs(dx[i]) / m_.Vt;
      y[i] += a > 1 ? std::copysign(m_.Vt * (1.0 + std::log(a)), dx[i]) : dx[i];
    }
    return y;
  }

  double update_measure(const std::vector<double>&, const std::vector<double>& dx) const override {
    return detail::max_abs(dx, 0, n_unknowns()) / tol_.psi;
  }

  TerminalCurrents terminal_currents(const std::vector<double>&) const override { return {}; }
  const NodePartition* partition() const override { return &m_.partition; }

 private:
  const DeviceModel& m_;
  Tolerances tol_;
};

}  // namespace

std::unique_ptr<NonlinearSystem> make_equilibrium_poisson(const DeviceModel& model,
                                                          Tolerances tol) {
  return std::make_unique<EquilibriumPoisson>(model, tol);
}

std::vector<double> drift_diffusion_state_from_potential(const DeviceModel& model,
                                                         const std::vector<double>& psi) {
  const int n = model.mesh.n_nodes;
  const int s = static_cast<int>(model.semi_nodes.size());
  std::vector<double> x(n + 2 * s);
  std::copy(psi.begin(), psi.end(), x.begin());
  for (int k = 0; k < s; ++k) {
    const int v = model.semi_nodes[k];
    x[n + k] = model.ni[v] * std::exp(psi[v] / model.Vt);
    x[n + s + k] = model.ni[v] * std::exp(-psi[v] / model.Vt);
  }
  return x;
}

}  // namespace tessera
