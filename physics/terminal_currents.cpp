// SPDX-License-Identifier: GPL-3.0-or-later
// Terminal currents by current integration over carrier basins
// (docs/design.md, "Terminal currents").
#include <cmath>
#include <deque>

#include "physics/detail/edge_mobility.hpp"
#include "physics/detail/sg_flux.hpp"

namespace tessera {

namespace {

/// Semiconductor slots adjacent to each slot, through the semiconductor edges.
std::vector<std::vector<int>> slot_neighbours(const DeviceModel& m) {
  std::vector<std::vector<int>> out(m.semi_nodes.size());
  for (const auto& e : m.semi_edges) {
    const int a = m.semi_index[e.a], b = m.semi_index[e.b];
    out[a].push_back(b);
    out[b].push_back(a);
  }
  return out;
}

/// One carrier's basins: breadth first from every ohmic contact's nodes at
/// once, first only into slots where `majority` holds, then into the rest.
/// Contacts take turns in their order, so the result depends on the state
/// alone.
std::vector<int> grow_basins(const DeviceModel& m, const std::vector<std::vector<int>>& next,
                             const std::vector<bool>& majority) {
  std::vector<int> basin(m.semi_nodes.size(), -1);
  std::deque<int> frontier;
  for (size_t c = 0; c < m.contact_nodes.size(); ++c) {
    if (m.contact_kind[c] != ContactKind::ohmic) continue;
    for (int v : m.contact_nodes[c]) {
      const int s = m.semi_index[v];
      if (s < 0 || basin[s] >= 0) continue;
      basin[s] = static_cast<int>(c);
      frontier.push_back(s);
    }
  }
  const std::deque<int> sources = frontier;
  auto spread = [&](bool majority_only) {
    while (!frontier.empty()) {
      const int s = frontier.front();
      frontier.pop_front();
      for (int t : next[s]) {
        if (basin[t] >= 0 || (majority_only && !majority[t])) continue;
        basin[t] = basin[s];
        frontier.push_back(t);
      }
    }
  };
  spread(true);
  // Every assigned slot seeds the second pass, so minority slots join the
  // basin nearest to them.
  for (size_t s = 0; s < basin.size(); ++s)
    if (basin[s] >= 0) frontier.push_back(static_cast<int>(s));
  spread(false);
  return basin;
}

/// Adds to a contact's current; -1 is no contact.
void add_to(std::vector<double>& current, int contact, double amperes) {
  if (contact >= 0) current[contact] += amperes;
}

}  // namespace

CurrentBasins majority_basins(const DeviceModel& m, const std::vector<double>& x) {
  const int N = m.mesh.n_nodes, S = static_cast<int>(m.semi_nodes.size());
  const auto next = slot_neighbours(m);
  std::vector<bool> more_n(S), more_p(S);
  for (int s = 0; s < S; ++s) {
    more_n[s] = x[N + s] > x[N + S + s];
    more_p[s] = x[N + S + s] > x[N + s];
  }
  return {grow_basins(m, next, more_n), grow_basins(m, next, more_p)};
}

CurrentBasins contact_node_basins(const DeviceModel& m) {
  std::vector<int> basin(m.semi_nodes.size(), -1);
  for (size_t c = 0; c < m.contact_nodes.size(); ++c)
    for (int v : m.contact_nodes[c])
      if (m.semi_index[v] >= 0) basin[m.semi_index[v]] = static_cast<int>(c);
  return {basin, basin};
}

TerminalCurrents basin_currents(const DeviceModel& m, const std::vector<double>& x,
                                const CurrentBasins& basins) {
  const int N = m.mesh.n_nodes, S = static_cast<int>(m.semi_nodes.size());
  TerminalCurrents out{std::vector<double>(m.contact_names.size(), 0.0), 0};
  std::vector<double>& I = out.amperes;
  const auto& bn = basins.electrons;
  const auto& bp = basins.holes;
  double magnitude = 0;
  detail::MobilityEvaluator mobility(m);
  mobility.prepare(x);
  detail::CarrierMobility mn, mp;
  // Fluxes across basin borders: Φ leaves a toward b, so a's basin must
  // supply it (electrons carry -q) and b's receives it.
  for (size_t k = 0; k < m.semi_edges.size(); ++k) {
    const auto& e = m.semi_edges[k];
    const int sa = m.semi_index[e.a], sb = m.semi_index[e.b];
    const bool cross_n = bn[sa] != bn[sb], cross_p = bp[sa] != bp[sb];
    if (!cross_n && !cross_p) continue;
    mobility.edge(x, k, true, mn);
    mobility.edge(x, k, false, mp);
    const detail::EdgeFlux f = detail::state_flux(m, x, e, mn.mu, mp.mu);
    if (cross_n) {
      add_to(I, bn[sa], -constants::q * f.phi_n);
      add_to(I, bn[sb], constants::q * f.phi_n);
    }
    if (cross_p) {
      add_to(I, bp[sa], constants::q * f.phi_p);
      add_to(I, bp[sb], -constants::q * f.phi_p);
    }
    magnitude += constants::q * f.magnitude;
  }
  // Recombination inside a basin: each event takes an electron from the
  // electron basin and a hole from the hole basin, so it cancels where both
  // basins belong to one contact.
  for (int s = 0; s < S; ++s) {
    if (bn[s] == bp[s]) continue;
    const double rate = detail::net_recombination(m, s, x[N + s], x[N + S + s]).r;
    const double amperes = constants::q * m.semi_volume_cm3[s] * rate;
    add_to(I, bn[s], -amperes);
    add_to(I, bp[s], amperes);
    magnitude += std::abs(amperes);
  }
  out.rounding_floor = 64 * 2.2e-16 * magnitude;
  return out;
}

}  // namespace tessera
