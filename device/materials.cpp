// SPDX-License-Identifier: GPL-3.0-or-later
// Built-in materials. Every default is stated with its source.
#include <string>

#include <cmath>

#include "device/device.hpp"

namespace tessera {

namespace {

Material silicon() {
  Material m;
  m.name = "Si";
  m.kind = MaterialKind::semiconductor;
  m.permittivity = 11.7;  // Sze & Ng, Physics of Semiconductor Devices, App. G
  // Band gap at 300 K and effective densities of states: Green, J. Appl.
  // Phys. 67 (1990) 2944 — give n_i = 1.08e10 cm^-3 at 300 K.
  m.band_gap = 1.1241;
  m.Nc = 2.86e19;
  m.Nv = 3.10e19;
  m.trap_level = 0.0;  // SRH trap at midgap
  m.affinity = 4.05;   // Sze & Ng, App. G
  // Lattice mobilities of Masetti et al., IEEE TED 30 (1983) 764, Table I
  // (electrons: arsenic set; holes: boron set).
  m.electrons.mu_constant = 1417.0;
  m.electrons.masetti = {1417.0, 52.2, 52.2, 43.4, 0.0, 9.68e16, 3.43e20, 0.680, 2.0};
  m.holes.mu_constant = 470.5;
  m.holes.masetti = {470.5, 44.9, 0.0, 29.0, 9.23e16, 2.23e17, 6.10e20, 0.719, 2.0};
  // Caughey & Thomas, Proc. IEEE 55 (1967) 2192, as fitted in the
  // "Analytic" model of Genius / Charon at 300 K.
  m.electrons.caughey_thomas = {55.24, 1429.23, 1.072e17, 0.73};
  m.holes.caughey_thomas = {49.7, 479.37, 1.606e17, 0.70};
  // SRH lifetimes: 1e-7 s and the Scharfetter doping dependence with
  // Nref = 5e16 cm^-3, the Genius/Charon defaults.
  m.electrons.tau_srh = 1e-7;
  m.holes.tau_srh = 1e-7;
  m.electrons.srh_nref = 5e16;
  m.holes.srh_nref = 5e16;
  // Auger: Dziewior & Schmid, Appl. Phys. Lett. 31 (1977) 346.
  m.electrons.auger = 2.8e-31;
  m.holes.auger = 9.9e-32;
  // Lombardi et al. (1988), Table I.
  m.electrons.lombardi = {4.75e7, 1.74e5, 0.125, 5.82e14};
  m.holes.lombardi = {9.925e6, 8.842e5, 0.0317, 2.0546e14};
  // Canali et al. (1975) at 300 K.
  m.electrons.canali = {1.07e7, 1.109};
  m.holes.canali = {8.37e6, 1.213};
  return m;
}

Material silicon_dioxide() {
  Material m;
  m.name = "SiO2";
  m.kind = MaterialKind::insulator;
  m.permittivity = 3.9;  // Sze & Ng, App. G
  return m;
}

}  // namespace

double poly_work_function(const Material& semiconductor, bool n_type) {
  return semiconductor.affinity + (n_type ? 0.0 : semiconductor.band_gap);
}

bool is_known_material(const std::string& name) {
  return name == "Si" || name == "SiO2";
}

Material material_defaults(const std::string& name) {
  if (name == "Si") return silicon();
  if (name == "SiO2") return silicon_dioxide();
  throw GeometryError("unknown material '" + name + "' (built in: Si, SiO2)");
}

double intrinsic_density(const Material& m, double T) {
  if (m.ni) return *m.ni;
  return std::sqrt(m.Nc * m.Nv) * std::exp(-m.band_gap / (2.0 * constants::thermal_voltage(T)));
}

}  // namespace tessera
