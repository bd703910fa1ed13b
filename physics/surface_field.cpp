// SPDX-License-Identifier: GPL-3.0-or-later
// Geometry for surface mobility: which interface each semiconductor node
// feels, and a gradient stencil to measure the field normal to it.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <queue>

#include "physics/detail/setup.hpp"

namespace tessera::detail {

namespace {

constexpr double kUm = 1e-4;

bool semi_insulator(const DeviceSpec& device, const BoxInterface& i) {
  auto kind = [&](int r) { return device.materials.at(device.regions[r].material).kind; };
  const MaterialKind a = kind(i.regions[0]), b = kind(i.regions[1]);
  return (a == MaterialKind::semiconductor && b == MaterialKind::insulator) ||
         (a == MaterialKind::insulator && b == MaterialKind::semiconductor);
}

/// Multi-source Dijkstra from the interface nodes along semiconductor
/// edges; each node inherits the normal of its nearest interface node.
void nearest_interface_normals(const DeviceSpec& device, DeviceModel& m,
                               const std::vector<std::vector<std::pair<int, double>>>& adj) {
  const int S = static_cast<int>(m.semi_nodes.size());
  m.surface_normal.assign(S, Vec3{0, 0, 0});
  std::vector<double> dist(S, 1e300);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const BoxInterface& i : m.mesh.interfaces) {
    if (!semi_insulator(device, i)) continue;
    for (size_t k = 0; k < i.nodes.size(); ++k) {
      const int s = m.semi_index[i.nodes[k]];
      if (s < 0) continue;
      dist[s] = 0;
      m.surface_normal[s] = i.node_normal[k];
      queue.push({0.0, s});
    }
  }
  while (!queue.empty()) {
    const auto [d, s] = queue.top();
    queue.pop();
    if (d > dist[s]) continue;
    for (const auto& [t, len] : adj[s])
      if (d + len < dist[t]) {
        dist[t] = d + len;
        m.surface_normal[t] = m.surface_normal[s];
        queue.push({dist[t], t});
      }
  }
}

/// ∇ψ ≈ G⁻¹ Σ_j w_j d_j (ψ_j - ψ_i), G = Σ_j w_j d_j d_jᵀ, w_j = 1/|d_j|².
void gradient_stencils(DeviceModel& m,
                       const std::vector<std::vector<std::pair<int, double>>>& adj) {
  const int S = static_cast<int>(m.semi_nodes.size());
  m.gradient_start.assign(1, 0);
  m.gradient_node.clear();
  m.gradient_coeff.clear();
  for (int s = 0; s < S; ++s) {
    const Vec3& xi = m.mesh.points[m.semi_nodes[s]];
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    std::vector<Eigen::Vector3d> d;
    for (const auto& [t, len] : adj[s]) {
      const Vec3& xj = m.mesh.points[m.semi_nodes[t]];
      Eigen::Vector3d v((xj[0] - xi[0]) * kUm, (xj[1] - xi[1]) * kUm, (xj[2] - xi[2]) * kUm);
      G += v * v.transpose() / v.squaredNorm();
      d.push_back(v);
    }
    const Eigen::Matrix3d Ginv = G.completeOrthogonalDecomposition().pseudoInverse();
    for (size_t k = 0; k < d.size(); ++k) {
      const Eigen::Vector3d c = Ginv * d[k] / d[k].squaredNorm();
      m.gradient_node.push_back(m.semi_nodes[adj[s][k].first]);
      m.gradient_coeff.push_back({c[0], c[1], c[2]});
    }
    m.gradient_start.push_back(static_cast<int>(m.gradient_node.size()));
  }
}

}  // namespace

void setup_surface_field(const DeviceSpec& device, DeviceModel& m) {
  const int S = static_cast<int>(m.semi_nodes.size());
  std::vector<std::vector<std::pair<int, double>>> adj(S);
  for (const auto& e : m.semi_edges) {
    const int a = m.semi_index[e.a], b = m.semi_index[e.b];
    adj[a].push_back({b, e.length});
    adj[b].push_back({a, e.length});
  }
  // Interface nodes between two semiconductor regions appear once per
  // region's edge: keep one entry per neighbour.
  for (auto& list : adj) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end(),
                           [](const auto& x, const auto& y) { return x.first == y.first; }),
               list.end());
  }
  nearest_interface_normals(device, m, adj);
  gradient_stencils(m, adj);
}

}  // namespace tessera::detail
