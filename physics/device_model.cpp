// SPDX-License-Identifier: GPL-3.0-or-later
// Node and edge data of a device on a box mesh, in physics units (cm).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/physics.hpp"

namespace tessera {

namespace {

constexpr double kUm = 1e-4;  // cm per µm

bool is_semiconductor(const DeviceSpec& device, const RegionPart& part) {
  return device.materials.at(part.material).kind == MaterialKind::semiconductor;
}

}  // namespace

DeviceModel::DeviceModel(const DeviceSpec& device, const BoxMesh& box, const PhysicsOptions& opts)
    : mesh(box), options(opts), temperature(device.temperature) {
  Vt = constants::thermal_voltage(temperature);
  const int n = box.n_nodes;
  net_doping.assign(n, 0.0);
  total_doping.assign(n, 0.0);
  ni.assign(n, 0.0);
  semi_index.assign(n, -1);
  std::vector<const Material*> node_material(n, nullptr);
  std::vector<double> semi_volume(n, 0.0);
  for (const RegionPart& part : box.parts) {
    if (!is_semiconductor(device, part)) continue;
    const int region = device.region_index(part.name);
    const Material& m = device.materials.at(part.material);
    for (size_t k = 0; k < part.nodes.size(); ++k) {
      const int v = part.nodes[k];
      semi_volume[v] += part.node_volume[k];
      if (node_material[v]) continue;  // first semiconductor region sets the node's doping
      node_material[v] = &m;
      const Doping d = device.doping_at(box.points[v], region);
      net_doping[v] = d.net();
      total_doping[v] = d.total();
      ni[v] = intrinsic_density(m, temperature);
    }
  }
  for (int v = 0; v < n; ++v)
    if (node_material[v]) {
      semi_index[v] = static_cast<int>(semi_nodes.size());
      semi_nodes.push_back(v);
      semi_volume_cm3.push_back(semi_volume[v] * kUm * kUm * kUm);
      const Material& m = *node_material[v];
      semi_tau_n.push_back(m.electrons.tau_srh);
      semi_tau_p.push_back(m.holes.tau_srh);
      semi_n1.push_back(ni[v] * std::exp(m.trap_level / Vt));
      semi_p1.push_back(ni[v] * std::exp(-m.trap_level / Vt));
    }
  for (const RegionPart& part : box.parts) {
    const Material& m = device.materials.at(part.material);
    const bool semi = is_semiconductor(device, part);
    for (size_t k = 0; k < part.edges.size(); ++k) {
      const auto& e = box.edges[part.edges[k]];
      const double coupling = part.edge_coupling[k] * kUm;
      poisson_edges.push_back({e[0], e[1], constants::eps0 * m.permittivity * coupling});
      if (!semi) continue;
      // Edge mobility: mean of the two end nodes' doping-dependent values.
      auto mu = [&](const CarrierParams& c) {
        return 0.5 * (mobility(options.mobility, c, total_doping[e[0]]) +
                      mobility(options.mobility, c, total_doping[e[1]]));
      };
      semi_edges.push_back({e[0], e[1], coupling, mu(m.electrons), mu(m.holes)});
    }
  }
  node_contact.assign(n, -1);
  for (const BoxContact& c : box.contacts) {
    contact_names.push_back(c.name);
    contact_nodes.push_back(c.nodes);
    for (int v : c.nodes) node_contact[v] = static_cast<int>(contact_names.size()) - 1;
  }
  contact_voltage.assign(contact_names.size(), 0.0);
}

double DeviceModel::n_equilibrium(int v) const {
  const double N = net_doping[v];
  if (N >= 0) return 0.5 * N + std::sqrt(0.25 * N * N + ni[v] * ni[v]);
  return ni[v] * ni[v] / p_equilibrium(v);
}

double DeviceModel::p_equilibrium(int v) const {
  const double N = net_doping[v];
  if (N < 0) return -0.5 * N + std::sqrt(0.25 * N * N + ni[v] * ni[v]);
  return ni[v] * ni[v] / n_equilibrium(v);
}

double DeviceModel::psi_builtin(int v) const {
  if (ni[v] <= 0) return 0.0;
  return Vt * std::asinh(net_doping[v] / (2.0 * ni[v]));
}

int DeviceModel::contact_index(const std::string& name) const {
  for (size_t c = 0; c < contact_names.size(); ++c)
    if (contact_names[c] == name) return static_cast<int>(c);
  return -1;
}

FieldView split_state(const DeviceModel& model, const std::vector<double>& x) {
  const int n = model.mesh.n_nodes;
  const int s = static_cast<int>(model.semi_nodes.size());
  if (static_cast<int>(x.size()) < n)
    throw std::invalid_argument("split_state: the state has fewer entries than mesh nodes");
  FieldView view;
  view.psi.assign(x.begin(), x.begin() + n);
  view.n.assign(n, 0.0);
  view.p.assign(n, 0.0);
  if (static_cast<int>(x.size()) == n + 2 * s)
    for (int k = 0; k < s; ++k) {
      view.n[model.semi_nodes[k]] = x[n + k];
      view.p[model.semi_nodes[k]] = x[n + s + k];
    }
  return view;
}

}  // namespace tessera
