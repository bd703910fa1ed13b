// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Drift-diffusion states made from functions of position, for tests that
// check what physics/ computes from a state.
#include <vector>

#include "physics/physics.hpp"

namespace tessera::test {

/// A drift-diffusion state with ψ(r) and densities n(r), p(r) (r in µm).
template <typename Psi, typename N, typename P>
std::vector<double> state_of(const DeviceModel& m, Psi psi, N n, P p) {
  const int nodes = m.mesh.n_nodes, S = static_cast<int>(m.semi_nodes.size());
  std::vector<double> x(nodes + 2 * S);
  for (int v = 0; v < nodes; ++v) x[v] = psi(m.mesh.points[v]);
  for (int s = 0; s < S; ++s) {
    x[nodes + s] = n(m.mesh.points[m.semi_nodes[s]]);
    x[nodes + S + s] = p(m.mesh.points[m.semi_nodes[s]]);
  }
  return x;
}

}  // namespace tessera::test
