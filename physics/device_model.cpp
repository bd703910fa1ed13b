// SPDX-License-Identifier: GPL-3.0-or-later
// Node and edge data of a device on a box mesh, in physics units (cm).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "physics/detail/setup.hpp"
#include "physics/physics.hpp"

namespace tessera {

namespace {

constexpr double kUm = 1e-4;  // cm per µm

bool is_semiconductor(const DeviceSpec& device, const RegionPart& part) {
  return device.materials.at(part.material).kind == MaterialKind::semiconductor;
}

/// Slotboom narrowing ΔEg (eV) at total doping N.
double bandgap_narrowing(const SlotboomParams& s, double N) {
  if (N <= 0) return 0.0;
  const double l = std::log(N / s.Nref);
  return s.E0 * (l + std::sqrt(l * l + s.C));
}

/// The intrinsic-level work function of the first semiconductor of the
/// device, the reference of ψ: Φi = χ + Eg/2 + (kT/2q) ln(Nc/Nv).
double intrinsic_work_function(const DeviceSpec& device, double Vt) {
  for (size_t r = 0; r < device.regions.size(); ++r) {
    const Material& m = device.material_of(static_cast<int>(r));
    if (m.kind == MaterialKind::semiconductor)
      return m.affinity + 0.5 * m.band_gap + 0.5 * Vt * std::log(m.Nc / m.Nv);
  }
  return 0.0;
}

}  // namespace

void DeviceModel::setup_nodes(const DeviceSpec& device) {
  const BoxMesh& box = mesh;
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
      if (options.bandgap_narrowing)
        ni[v] *= std::exp(bandgap_narrowing(m.slotboom, d.total()) / (2 * Vt));
    }
  }
  for (int v = 0; v < n; ++v)
    if (node_material[v]) {
      semi_index[v] = static_cast<int>(semi_nodes.size());
      semi_nodes.push_back(v);
      semi_volume_cm3.push_back(semi_volume[v] * kUm * kUm * kUm);
      const Material& m = *node_material[v];
      // Scharfetter's doping dependence of the SRH lifetimes, when asked.
      const double scale_n =
          options.srh_doping_dependent ? 1 + total_doping[v] / m.electrons.srh_nref : 1;
      const double scale_p =
          options.srh_doping_dependent ? 1 + total_doping[v] / m.holes.srh_nref : 1;
      semi_tau_n.push_back(m.electrons.tau_srh / scale_n);
      semi_tau_p.push_back(m.holes.tau_srh / scale_p);
      semi_n1.push_back(ni[v] * std::exp(m.trap_level / Vt));
      semi_p1.push_back(ni[v] * std::exp(-m.trap_level / Vt));
      semi_auger_n.push_back(options.auger ? m.electrons.auger : 0.0);
      semi_auger_p.push_back(options.auger ? m.holes.auger : 0.0);
      // log of a non-positive Nc or Nv is NaN or -inf; either way NaN here.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      semi_conduction_offset.push_back(m.Nc > 0 ? Vt * std::log(m.Nc / ni[v]) : nan);
      semi_valence_offset.push_back(m.Nv > 0 ? -Vt * std::log(m.Nv / ni[v]) : nan);
    }
}

void DeviceModel::setup_edges(const DeviceSpec& device) {
  for (const RegionPart& part : mesh.parts) {
    const Material& m = device.materials.at(part.material);
    const bool semi = is_semiconductor(device, part);
    for (size_t k = 0; k < part.edges.size(); ++k) {
      const auto& e = mesh.edges[part.edges[k]];
      const double coupling = part.edge_coupling[k] * kUm;
      poisson_edges.push_back({e[0], e[1], constants::eps0 * m.permittivity * coupling});
      if (!semi) continue;
      // Edge mobility: mean of the two end nodes' doping-dependent values.
      auto mu = [&](const CarrierParams& c) {
        return 0.5 * (mobility(options.mobility, c, total_doping[e[0]]) +
                      mobility(options.mobility, c, total_doping[e[1]]));
      };
      semi_edges.push_back({e[0], e[1], coupling, mu(m.electrons), mu(m.holes),
                            mesh.edge_length[part.edges[k]] * kUm,
                            0.5 * (total_doping[e[0]] + total_doping[e[1]]), &m});
    }
  }
}

void DeviceModel::setup_contacts(const DeviceSpec& device) {
  const double phi_i = intrinsic_work_function(device, Vt);
  node_contact.assign(mesh.n_nodes, -1);
  for (const BoxContact& c : mesh.contacts) {
    const auto spec = std::find_if(device.contacts.begin(), device.contacts.end(),
                                   [&](const Contact& d) { return d.name == c.name; });
    if (spec == device.contacts.end())
      throw std::invalid_argument("mesh contact '" + c.name + "' is not in the device");
    contact_names.push_back(c.name);
    contact_nodes.push_back(c.nodes);
    contact_kind.push_back(spec->kind);
    gate_offset.push_back(spec->kind == ContactKind::gate ? spec->work_function - phi_i : 0.0);
    for (int v : c.nodes) node_contact[v] = static_cast<int>(contact_names.size()) - 1;
  }
  contact_voltage.assign(contact_names.size(), 0.0);
}

void DeviceModel::setup_interface_charges(const DeviceSpec& device) {
  node_fixed_charge.assign(mesh.n_nodes, 0.0);
  for (const InterfaceCharge& q : device.interface_charges) {
    const int a = device.region_index(q.region_a), b = device.region_index(q.region_b);
    for (const BoxInterface& i : mesh.interfaces) {
      if (!(i.regions == std::array<int, 2>{std::min(a, b), std::max(a, b)})) continue;
      for (size_t k = 0; k < i.nodes.size(); ++k)
        node_fixed_charge[i.nodes[k]] += constants::q * q.density * i.node_area[k] * kUm * kUm;
    }
  }
}

DeviceModel::DeviceModel(const DeviceSpec& device, const BoxMesh& box, const PhysicsOptions& opts)
    : mesh(box), options(opts), temperature(device.temperature) {
  Vt = constants::thermal_voltage(temperature);
  setup_nodes(device);
  setup_edges(device);
  setup_contacts(device);
  setup_interface_charges(device);
  if (options.surface_mobility != SurfaceMobility::none) detail::setup_surface_field(device, *this);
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

double DeviceModel::contact_potential(int v) const {
  const int c = node_contact[v];
  if (contact_kind[c] == ContactKind::gate) return contact_voltage[c] - gate_offset[c];
  return psi_builtin(v) + contact_voltage[c];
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
