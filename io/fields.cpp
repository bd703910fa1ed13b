// SPDX-License-Identifier: GPL-3.0-or-later
// The node fields written to VTU and HDF5 for a converged state: the
// unknowns, the doping and what physics/ derives from them
// (device_quantities). Units follow docs/results.md.
#include <algorithm>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/deck.hpp"
#include "io/writers.hpp"

namespace tessera {

namespace {

struct FieldSpec {
  const char* name;
  const char* unit;
  int components;
};

// The order fields are written in; node_field_names() lists these names.
constexpr FieldSpec kFields[] = {
    {"psi", "V", 1},           {"n", "cm^-3", 1},
    {"p", "cm^-3", 1},         {"net_doping", "cm^-3", 1},
    {"E", "V/cm", 3},          {"Jn", "A/cm^2", 3},
    {"Jp", "A/cm^2", 3},       {"J", "A/cm^2", 3},
    {"phi_n", "V", 1},         {"phi_p", "V", 1},
    {"Ec", "eV", 1},           {"Ev", "eV", 1},
    {"R", "cm^-3 s^-1", 1},    {"mu_n", "cm^2/(V s)", 1},
    {"mu_p", "cm^2/(V s)", 1}, {"rho", "C/cm^3", 1},
};

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), x.begin(), x.end());
  return out;
}

std::vector<Vec3> total(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<Vec3> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) out[i][c] = a[i][c] + b[i][c];
  return out;
}

/// The values of field `name`; `q` is computed on first need only, since
/// the unknowns alone need none of it.
std::vector<double> values_of(const std::string& name, const DeviceModel& model,
                              const FieldView& view,
                              const std::function<const DeviceQuantities&()>& q) {
  if (name == "psi") return view.psi;
  if (name == "n") return view.n;
  if (name == "p") return view.p;
  if (name == "net_doping") return model.net_doping;
  if (name == "E") return flatten(q().electric_field);
  if (name == "Jn") return flatten(q().electron_current);
  if (name == "Jp") return flatten(q().hole_current);
  if (name == "J") return flatten(total(q().electron_current, q().hole_current));
  if (name == "phi_n") return q().phi_n;
  if (name == "phi_p") return q().phi_p;
  if (name == "Ec") return q().conduction_band;
  if (name == "Ev") return q().valence_band;
  if (name == "R") return q().recombination;
  if (name == "mu_n") return q().mu_n;
  if (name == "mu_p") return q().mu_p;
  if (name == "rho") return q().space_charge;
  throw std::invalid_argument("device_fields: unknown field '" + name + "'");
}

}  // namespace

const std::vector<std::string>& node_field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const FieldSpec& f : kFields) out.push_back(f.name);
    return out;
  }();
  return names;
}

NodeFields device_fields(const DeviceModel& model, const std::vector<double>& state,
                         const std::vector<std::string>& names) {
  // Only a coupled drift-diffusion state has n and p; a potential-only
  // state would be written as zero densities, which no reader should see.
  const std::size_t n_nodes = static_cast<std::size_t>(model.mesh.n_nodes);
  const std::size_t expected = n_nodes + 2 * model.semi_nodes.size();
  if (state.size() != expected || model.net_doping.size() != n_nodes) {
    throw std::invalid_argument("device_fields: state has " + std::to_string(state.size()) +
                                " values, a drift-diffusion state has " + std::to_string(expected));
  }
  for (const std::string& name : names)
    if (std::find(node_field_names().begin(), node_field_names().end(), name) ==
        node_field_names().end())
      throw std::invalid_argument("device_fields: unknown field '" + name + "'");
  const FieldView view = split_state(model, state);
  std::optional<DeviceQuantities> quantities;
  const std::function<const DeviceQuantities&()> q = [&]() -> const DeviceQuantities& {
    if (!quantities) quantities = device_quantities(model, state);
    return *quantities;
  };
  NodeFields fields;
  for (const FieldSpec& f : kFields) {
    if (std::find(names.begin(), names.end(), f.name) == names.end()) continue;
    fields.names.push_back(f.name);
    fields.values.push_back(values_of(f.name, model, view, q));
    fields.components.push_back(f.components);
    fields.units.push_back(f.unit);
  }
  return fields;
}

}  // namespace tessera
