// SPDX-License-Identifier: GPL-3.0-or-later
// The quantities a user reads off a converged state: field, current
// densities, quasi-Fermi potentials, band edges, rates, mobilities and
// space charge at every node. Edge quantities come from the same
// Scharfetter–Gummel fluxes and mobilities the equations use, so the
// current densities integrate to the terminal currents.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "physics/detail/edge_mobility.hpp"
#include "physics/detail/sg_flux.hpp"

namespace tessera {

namespace {

constexpr double kUm = 1e-4;  // cm per µm
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// -Δψ/L along every edge piece; `semiconductor_only` keeps the pieces of
/// semiconductor parts. Weight: the piece's Voronoi face area × length.
std::vector<EdgeSample> field_samples(const DeviceModel& m, const std::vector<double>& x,
                                      bool semiconductor_only) {
  std::vector<EdgeSample> out;
  if (semiconductor_only) {
    for (const DeviceModel::Edge& e : m.semi_edges)
      out.push_back({e.a, e.b, -(x[e.b] - x[e.a]) / e.length, e.coupling * e.length * e.length});
    return out;
  }
  for (const RegionPart& part : m.mesh.parts)
    for (std::size_t k = 0; k < part.edges.size(); ++k) {
      const auto& [a, b] = m.mesh.edges[part.edges[k]];
      const double L = m.mesh.edge_length[part.edges[k]] * kUm;
      out.push_back({a, b, -(x[b] - x[a]) / L, part.edge_coupling[k] * kUm * L * L});
    }
  return out;
}

struct EdgeCurrents {
  std::vector<EdgeSample> electrons, holes;
  std::vector<double> mu_sum_n, mu_sum_p, weight_sum;  ///< per node
};

/// J·t on each semiconductor edge piece: the SG particle flux of a unit
/// coupling (1 cm) divided by the length, i.e. the current over the face
/// area κL, for any κ, with the mobilities of this state.
EdgeCurrents edge_currents(const DeviceModel& m, const std::vector<double>& x) {
  const int N = m.mesh.n_nodes;
  detail::MobilityEvaluator mobility(m);
  mobility.prepare(x);
  detail::CarrierMobility mn, mp;
  EdgeCurrents out;
  out.mu_sum_n.assign(N, 0.0);
  out.mu_sum_p.assign(N, 0.0);
  out.weight_sum.assign(N, 0.0);
  for (std::size_t k = 0; k < m.semi_edges.size(); ++k) {
    DeviceModel::Edge unit = m.semi_edges[k];
    mobility.edge(x, k, true, mn);
    mobility.edge(x, k, false, mp);
    const double weight = unit.coupling * unit.length * unit.length;
    unit.coupling = 1.0;
    const detail::EdgeFlux f = detail::state_flux(m, x, unit, mn.mu, mp.mu);
    // Electrons flowing a -> b carry current b -> a.
    out.electrons.push_back({unit.a, unit.b, -constants::q * f.phi_n / unit.length, weight});
    out.holes.push_back({unit.a, unit.b, constants::q * f.phi_p / unit.length, weight});
    // A zero-coupling edge still says something about the mobility where
    // nothing else does; the tiny floor keeps it from counting otherwise.
    const double w = std::max(weight, 0.0) + 1e-300;
    for (int v : {unit.a, unit.b}) {
      out.mu_sum_n[v] += w * mn.mu;
      out.mu_sum_p[v] += w * mp.mu;
      out.weight_sum[v] += w;
    }
  }
  return out;
}

void fill_node_values(const DeviceModel& m, const std::vector<double>& x, DeviceQuantities& q) {
  const int N = m.mesh.n_nodes, S = static_cast<int>(m.semi_nodes.size());
  q.phi_n.assign(N, kNaN);
  q.phi_p.assign(N, kNaN);
  q.conduction_band.assign(N, kNaN);
  q.valence_band.assign(N, kNaN);
  q.recombination.assign(N, 0.0);
  q.space_charge.assign(N, 0.0);
  for (int s = 0; s < S; ++s) {
    const int v = m.semi_nodes[s];
    const double psi = x[v], n = x[N + s], p = x[N + S + s];
    q.phi_n[v] = psi - m.Vt * std::log(n / m.ni[v]);
    q.phi_p[v] = psi + m.Vt * std::log(p / m.ni[v]);
    q.conduction_band[v] = m.semi_conduction_offset[s] - psi;
    q.valence_band[v] = m.semi_valence_offset[s] - psi;
    q.recombination[v] = detail::net_recombination(m, s, n, p).r;
    q.space_charge[v] = constants::q * (p - n + m.net_doping[v]);
  }
}

}  // namespace

DeviceQuantities device_quantities(const DeviceModel& m, const std::vector<double>& x) {
  const std::size_t N = static_cast<std::size_t>(m.mesh.n_nodes);
  const std::size_t expected = N + 2 * m.semi_nodes.size();
  if (x.size() != expected)
    throw std::invalid_argument("device_quantities: state has " + std::to_string(x.size()) +
                                " values, a drift-diffusion state has " + std::to_string(expected));
  DeviceQuantities q;
  q.electric_field = reconstruct_node_vectors(m.mesh, field_samples(m, x, false));
  const std::vector<Vec3> semi_field = reconstruct_node_vectors(m.mesh, field_samples(m, x, true));
  for (int v : m.semi_nodes) q.electric_field[v] = semi_field[v];
  const EdgeCurrents currents = edge_currents(m, x);
  q.electron_current = reconstruct_node_vectors(m.mesh, currents.electrons);
  q.hole_current = reconstruct_node_vectors(m.mesh, currents.holes);
  q.mu_n.assign(N, kNaN);
  q.mu_p.assign(N, kNaN);
  for (std::size_t v = 0; v < N; ++v)
    if (currents.weight_sum[v] > 0) {
      q.mu_n[v] = currents.mu_sum_n[v] / currents.weight_sum[v];
      q.mu_p[v] = currents.mu_sum_p[v] / currents.weight_sum[v];
    }
  fill_node_values(m, x, q);
  return q;
}

}  // namespace tessera
