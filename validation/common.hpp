// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared set-up of the validation tests: PETSc, decks, and the theory
// constants taken from what a run used.
#include <string>

#include "io/deck.hpp"
#include "validation/theory/mos_theory.hpp"

namespace tessera::validation {

inline PetscSession& petsc() {
  static PetscSession session(nullptr, nullptr, "");
  return session;
}

inline Deck deck(const std::string& name, const std::vector<std::string>& sets = {}) {
  return load_deck(std::string(TESSERA_SOURCE_DIR) + "/decks/" + name, sets);
}

/// A deck meshed, discretized and at equilibrium, ready for sweeps.
struct Prepared {
  explicit Prepared(Deck d)
      : deck(std::move(d)),
        mesh(build_tensor_mesh(deck.device, deck.mesh)),
        box(build_box_mesh(mesh)),
        model(deck.device, box, deck.physics) {
    petsc();
    converged = solve_equilibrium(model, equilibrium, deck.solver);
  }
  Deck deck;
  Mesh mesh;
  BoxMesh box;
  DeviceModel model;
  std::vector<double> equilibrium;
  bool converged = false;
};

/// MOS theory constants from the run: n_i, permittivities, oxide, doping,
/// fixed charge and the gate's work-function difference.
inline theory::MosParams mos_params(const Prepared& run, const std::string& substrate,
                                    double tox_um, double NA, double fixed_charge_cm2) {
  const Material& si = run.deck.device.materials.at(
      run.deck.device.regions[run.deck.device.region_index(substrate)].material);
  theory::MosParams p;
  p.T = run.deck.device.temperature;
  p.Vt = run.model.Vt;
  p.ni = intrinsic_density(si, p.T);
  p.eps_si = constants::eps0 * si.permittivity;
  p.eps_ox = constants::eps0 * run.deck.device.materials.at("SiO2").permittivity;
  p.tox = tox_um * 1e-4;
  p.NA = NA;
  p.Qf = constants::q * fixed_charge_cm2;
  p.q = constants::q;
  const int gate = run.model.contact_index("gate");
  p.phi_ms = theory::work_function_difference(p, run.model.gate_offset.at(gate));
  return p;
}

}  // namespace tessera::validation
