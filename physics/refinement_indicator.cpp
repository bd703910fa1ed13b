// SPDX-License-Identifier: GPL-3.0-or-later
// Error indicators for solution-adaptive refinement (docs/design.md,
// "Solution-adaptive refinement"): how much the potentials that drive the
// Scharfetter–Gummel fluxes vary across each semiconductor edge, per axis,
// in units of the thermal voltage.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/physics.hpp"

namespace tessera {

namespace {

constexpr double kUm = 1e-4;  // cm per µm

/// Per node, the gradient of `q` (V) in thermal voltages per µm, fitted to
/// its differences along the semiconductor edges (reconstruct_node_vectors,
/// weighted as the device's fields are).
std::vector<Vec3> gradient_per_vt(const DeviceModel& m, const std::vector<double>& q) {
  std::vector<EdgeSample> samples;
  samples.reserve(m.semi_edges.size());
  for (const DeviceModel::Edge& e : m.semi_edges)
    samples.push_back(
        {e.a, e.b, (q[e.b] - q[e.a]) / (m.Vt * e.length / kUm), e.coupling * e.length * e.length});
  return reconstruct_node_vectors(m.mesh, samples);
}

/// The edge's share of a carrier: the larger, over its two ends, of its
/// density over n + p. A quasi-Fermi potential swings by volts where its
/// carrier is a vanishing minority (φn across a reverse-biased drain
/// junction into the body) without carrying current that matters.
double carrier_share(double a, double a_other, double b, double b_other) {
  return std::max(a / (a + a_other), b / (b + b_other));
}

}  // namespace

std::vector<Vec3> refinement_indicators(const DeviceModel& m, const std::vector<double>& x) {
  const int N = m.mesh.n_nodes, S = static_cast<int>(m.semi_nodes.size());
  if (x.size() != static_cast<std::size_t>(N + 2 * S))
    throw std::invalid_argument("refinement_indicators: state has " + std::to_string(x.size()) +
                                " values, a drift-diffusion state has " +
                                std::to_string(N + 2 * S));
  const FieldView f = split_state(m, x);
  const std::vector<double>& psi = f.psi;
  const std::vector<double>& n = f.n;
  const std::vector<double>& p = f.p;
  std::vector<double> phi_n(N, 0.0), phi_p(N, 0.0);
  for (int v : m.semi_nodes) {
    phi_n[v] = psi[v] - m.Vt * std::log(n[v] / m.ni[v]);
    phi_p[v] = psi[v] + m.Vt * std::log(p[v] / m.ni[v]);
  }
  const std::vector<Vec3> g_psi = gradient_per_vt(m, psi), g_n = gradient_per_vt(m, phi_n),
                          g_p = gradient_per_vt(m, phi_p);
  std::vector<Vec3> out(m.semi_edges.size(), Vec3{0, 0, 0});
  for (std::size_t k = 0; k < m.semi_edges.size(); ++k) {
    const int a = m.semi_edges[k].a, b = m.semi_edges[k].b;
    const double share_n = carrier_share(n[a], p[a], n[b], p[b]);
    const double share_p = carrier_share(p[a], n[a], p[b], n[b]);
    for (int axis = 0; axis < 3; ++axis) {
      // The variation over the edge's extent along the axis, from the
      // gradient at its middle: a diagonal edge across a 1D junction
      // varies along the junction's axis only, and only that one is split.
      const double extent = std::abs(m.mesh.points[b][axis] - m.mesh.points[a][axis]);
      auto along = [&](const std::vector<Vec3>& g) {
        return 0.5 * std::abs(g[a][axis] + g[b][axis]) * extent;
      };
      out[k][axis] = std::max({along(g_psi), share_n * along(g_n), share_p * along(g_p)});
    }
  }
  return out;
}

}  // namespace tessera
