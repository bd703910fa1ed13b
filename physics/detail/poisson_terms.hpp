// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Terms shared by the equilibrium and the coupled systems.
#include <cmath>
#include <vector>

#include "physics/physics.hpp"

namespace tessera::detail {

/// Adds the displacement-flux part of Poisson's rows, Σ ε κ (ψ_i - ψ_j),
/// for every node that is not a contact (contact rows are Dirichlet) and
/// whose rows this process assembles.
inline void add_poisson_fluxes(const DeviceModel& m, const std::vector<double>& x, Assembly& out) {
  const NodePartition& part = m.partition;
  for (const auto& e : m.poisson_edges) {
    const double flux = e.eps_coupling * (x[e.a] - x[e.b]);
    if (m.node_contact[e.a] < 0 && part.owns(e.a)) {
      out.residual[e.a] += flux;
      out.add(e.a, e.a, e.eps_coupling);
      out.add(e.a, e.b, -e.eps_coupling);
    }
    if (m.node_contact[e.b] < 0 && part.owns(e.b)) {
      out.residual[e.b] -= flux;
      out.add(e.b, e.b, e.eps_coupling);
      out.add(e.b, e.a, -e.eps_coupling);
    }
  }
}

/// Dirichlet rows of the contacts: ψ = ψ_builtin + V (ohmic), V - (Φm - Φi) (gate).
inline void add_contact_potential_rows(const DeviceModel& m, const std::vector<double>& x,
                                       Assembly& out) {
  for (const auto& nodes : m.contact_nodes)
    for (int v : nodes) {
      if (!m.partition.owns(v)) continue;
      out.residual[v] = x[v] - m.contact_potential(v);
      out.add(v, v, 1.0);
    }
}

/// Fixed interface charge on the right-hand side of Poisson's rows.
inline void add_fixed_charge(const DeviceModel& m, Assembly& out) {
  for (size_t v = 0; v < m.node_fixed_charge.size(); ++v)
    if (m.node_contact[v] < 0 && m.partition.owns(static_cast<int>(v)))
      out.residual[v] -= m.node_fixed_charge[v];
}

/// Largest |dψ| over the first n entries.
inline double max_abs(const std::vector<double>& dx, int begin, int end) {
  double m = 0;
  for (int i = begin; i < end; ++i) m = std::max(m, std::abs(dx[i]));
  return m;
}

}  // namespace tessera::detail
