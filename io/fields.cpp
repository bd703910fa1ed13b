// SPDX-License-Identifier: GPL-3.0-or-later
// The node fields written to VTU and HDF5 for a converged state.
#include <stdexcept>
#include <string>
#include <utility>

#include "io/io.hpp"

namespace tessera {

NodeFields device_fields(const DeviceModel& model, const std::vector<double>& state) {
  // Only a coupled drift-diffusion state has n and p; a potential-only
  // state would be written as zero densities, which no reader should see.
  const std::size_t n_nodes = static_cast<std::size_t>(model.mesh.n_nodes);
  const std::size_t expected = n_nodes + 2 * model.semi_nodes.size();
  if (state.size() != expected || model.net_doping.size() != n_nodes) {
    throw std::invalid_argument("device_fields: state has " + std::to_string(state.size()) +
                                " values, a drift-diffusion state has " + std::to_string(expected));
  }
  FieldView view = split_state(model, state);
  NodeFields fields;
  // Units: psi in V; n, p and net_doping (donors - acceptors) in cm^-3.
  fields.names = {"psi", "n", "p", "net_doping"};
  fields.values = {std::move(view.psi), std::move(view.n), std::move(view.p), model.net_doping};
  return fields;
}

}  // namespace tessera
