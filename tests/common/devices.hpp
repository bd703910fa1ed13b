// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small devices built in code for unit tests (no deck parsing).
#include "device/device.hpp"
#include "mesher/mesher.hpp"

namespace tessera::test {

inline Box box(Vec3 lo, Vec3 hi) { return Box{lo, hi}; }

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

}  // namespace tessera::test
