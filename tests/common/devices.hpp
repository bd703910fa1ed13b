// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small devices built in code for unit tests (no deck parsing).
#include "device/device.hpp"
#include "mesher/mesher.hpp"

namespace tessera::test {

inline Box box(Vec3 lo, Vec3 hi) {
  return Box{lo, hi};
}

/// A silicon bar [0, L] x [0, w] x [0, w], abrupt junction at L/2, ohmic
/// contacts on both ends.
inline DeviceSpec silicon_bar(double L, double w, double Na, double Nd) {
  DeviceSpec d;
  d.name = "bar";
  d.materials["Si"] = material_defaults("Si");
  d.regions.push_back({"silicon", "Si", box({0, 0, 0}, {L, w, w})});
  if (Na > 0)
    d.doping.push_back({"", DopingSpecies::acceptor, ProfileShape::uniform, Na,
                        box({0, 0, 0}, {L / 2, w, w}), 2, 0, 0});
  if (Nd > 0)
    d.doping.push_back({"", DopingSpecies::donor, ProfileShape::uniform, Nd,
                        box({L / 2, 0, 0}, {L, w, w}), 2, 0, 0});
  d.contacts.push_back({"anode", ContactKind::ohmic, box({0, 0, 0}, {0, w, w})});
  d.contacts.push_back({"cathode", ContactKind::ohmic, box({L, 0, 0}, {L, w, w})});
  return d;
}

inline MesherOptions uniform_options(double hx, double hy, double hz) {
  MesherOptions o;
  o.axes[0].max_spacing = hx;
  o.axes[1].max_spacing = hy;
  o.axes[2].max_spacing = hz;
  return o;
}

/// Silicon block with an oxide slab on top and a second silicon island.
inline DeviceSpec layered_stack() {
  DeviceSpec d;
  d.materials["Si"] = material_defaults("Si");
  d.materials["SiO2"] = material_defaults("SiO2");
  d.regions.push_back({"substrate", "Si", box({0, 0, 0}, {2, 1, 1})});
  d.regions.push_back({"oxide", "SiO2", box({0, 0, 1}, {2, 1, 1.2})});
  d.regions.push_back({"island", "Si", box({0.5, 0.25, 0.5}, {1.5, 0.75, 1.0})});
  d.contacts.push_back({"body", ContactKind::ohmic, box({0, 0, 0}, {2, 1, 0})});
  return d;
}

/// A small planar nMOS: p silicon [0,L]x[0,W]x[0,H] with n+ source and
/// drain boxes at both ends of the top, oxide of thickness tox on top,
/// a gate on the oxide, ohmic source, drain and body contacts.
inline DeviceSpec small_nmos(double L = 1.0, double W = 0.5, double H = 0.5, double tox = 0.02) {
  DeviceSpec d;
  d.name = "nmos";
  d.materials["Si"] = material_defaults("Si");
  d.materials["SiO2"] = material_defaults("SiO2");
  d.regions.push_back({"silicon", "Si", box({0, 0, 0}, {L, W, H})});
  d.regions.push_back({"oxide", "SiO2", box({0.25 * L, 0, H}, {0.75 * L, W, H + tox})});
  d.doping.push_back({"", DopingSpecies::acceptor, ProfileShape::uniform, 1e17,
                      box({0, 0, 0}, {L, W, H}), 2, 0, 0});
  for (double x0 : {0.0, 0.75 * L})
    d.doping.push_back({"", DopingSpecies::donor, ProfileShape::gaussian, 1e19,
                        box({x0, 0, 0.8 * H}, {x0 + 0.25 * L, W, H}), 2, 0.05, 0.03});
  d.contacts.push_back({"source", ContactKind::ohmic, box({0, 0, H}, {0.2 * L, W, H})});
  d.contacts.push_back({"drain", ContactKind::ohmic, box({0.8 * L, 0, H}, {L, W, H})});
  d.contacts.push_back({"body", ContactKind::ohmic, box({0, 0, 0}, {L, W, 0})});
  Contact gate{"gate", ContactKind::gate, box({0.25 * L, 0, H + tox}, {0.75 * L, W, H + tox})};
  gate.work_function = poly_work_function(d.materials["Si"], true);
  d.contacts.push_back(gate);
  d.interface_charges.push_back({"silicon", "oxide", 3e10});
  return d;
}

}  // namespace tessera::test
