// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// device/ — the device description as plain data: regions and their
// geometry, materials and their parameters, doping profiles, contacts.
//
// Units: lengths in micrometres (µm), concentrations in cm^-3, energies in
// eV, times in s, mobilities in cm^2/(V s), temperature in K.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "device/errors.hpp"

namespace tessera {

using Vec3 = std::array<double, 3>;

/// Axis-aligned box [lo, hi] in µm. A box may be flat along one axis
/// (lo == hi), which is how a contact face is described.
struct Box {
  Vec3 lo{0, 0, 0};
  Vec3 hi{0, 0, 0};
  bool contains(const Vec3& p, double tol_um) const;
  double volume() const;
};

/// Whether two closed boxes share at least a point, to a rounding tolerance
/// of 1e-9 of their largest coordinate (at least 1e-9 µm): bounds computed
/// by different expressions ("0.1*3" and "0.3") still touch.
bool boxes_touch(const Box& a, const Box& b);

enum class MaterialKind { semiconductor, insulator, conductor };

/// Doping-dependent mobility of Masetti et al., IEEE TED 30 (1983) 764:
/// mu = mu_min1 exp(-Pc/N) + (mu_max - mu_min2)/(1 + (N/Cr)^alpha)
///      - mu1/(1 + (Cs/N)^beta),  N = total doping in cm^-3.
struct MasettiParams {
  double mu_max = 0, mu_min1 = 0, mu_min2 = 0, mu1 = 0;
  double Pc = 0, Cr = 1, Cs = 1, alpha = 1, beta = 1;
};

/// Caughey–Thomas: mu = mu_min + (mu_max - mu_min)/(1 + (N/Nref)^alpha).
struct CaugheyThomasParams {
  double mu_min = 0, mu_max = 0, Nref = 1, alpha = 1;
};

/// Surface degradation by the field normal to an interface, Lombardi et
/// al., IEEE TCAD 7 (1988) 1164: mu_ac = B/E + C N^lambda / (T E^(1/3)),
/// mu_sr = delta / E^2 (E in V/cm, N total doping in cm^-3, T in K).
struct LombardiParams {
  double B = 0, C = 0, lambda = 0, delta = 0;
};

/// High-field saturation, Canali et al., IEEE TED 22 (1975) 1045:
/// mu = mu_low / (1 + (mu_low F / vsat)^beta)^(1/beta).
struct CanaliParams {
  double vsat = 1e7;  ///< cm/s
  double beta = 1;
};

struct CarrierParams {
  double mu_constant = 0;  ///< cm^2/(V s), used by the constant model
  MasettiParams masetti;
  CaugheyThomasParams caughey_thomas;
  LombardiParams lombardi;
  CanaliParams canali;
  double tau_srh = 1e-7;   ///< SRH lifetime (maximum, if doping dependent), s
  double srh_nref = 5e16;  ///< tau = tau_srh / (1 + N/srh_nref) when doping dependent, cm^-3
  double auger = 0;        ///< Auger coefficient, cm^6/s
};

/// Band-gap narrowing of Slotboom & de Graaff, Solid-State Electron. 19
/// (1976) 857: dEg = E0 [ln(N/Nref) + sqrt(ln(N/Nref)^2 + C)].
struct SlotboomParams {
  double E0 = 6.92e-3;   ///< eV
  double Nref = 1.3e17;  ///< cm^-3
  double C = 0.5;
};

namespace constants {
inline constexpr double q = 1.602176634e-19;      ///< C
inline constexpr double k_B = 1.380649e-23;       ///< J/K
inline constexpr double eps0 = 8.8541878128e-14;  ///< F/cm
inline double thermal_voltage(double T) {
  return k_B * T / q;
}  ///< V
}  // namespace constants

/// A material and every parameter the physics reads from it. The
/// defaults for silicon are in material_defaults(); each is documented there.
struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::semiconductor;
  double permittivity = 1;  ///< relative
  // Semiconductor band parameters, at the device temperature.
  double band_gap = 0;       ///< eV
  double Nc = 0;             ///< cm^-3
  double Nv = 0;             ///< cm^-3
  std::optional<double> ni;  ///< cm^-3; when absent, sqrt(Nc Nv) exp(-Eg / 2kT)
  double trap_level = 0;     ///< SRH trap energy above midgap level, eV
  double affinity = 0;       ///< electron affinity, eV (sets gate work-function differences)
  SlotboomParams slotboom;
  CarrierParams electrons, holes;
};

/// Work function (eV) of degenerately doped polysilicon of a semiconductor:
/// the Fermi level at the conduction band edge (n+) or valence band edge (p+).
double poly_work_function(const Material& semiconductor, bool n_type);

/// Built-in materials ("Si", "SiO2"); throws GeometryError for an unknown name.
Material material_defaults(const std::string& name);

/// Intrinsic density n_i (cm^-3) of a semiconductor at T (K): the
/// material's own value when given, else sqrt(Nc Nv) exp(-Eg / 2kT).
double intrinsic_density(const Material& m, double T);
bool is_known_material(const std::string& name);

/// A simple polygon (convex or not, no repeated vertex, no self-crossing)
/// in the plane of the two axes other than `axis`, extruded along `axis`
/// over [from, to]. Polygon coordinates (u, v) are the other two axes in
/// increasing order: axis x -> (y, z), axis y -> (x, z), axis z -> (x, y).
struct Prism {
  int axis = 1;
  std::vector<std::array<double, 2>> polygon;  ///< µm, either orientation
  double from = 0, to = 0;                     ///< µm along axis, from < to
  bool contains(const Vec3& p, double tol_um) const;
  /// The smallest box holding the prism (what Region::box must be).
  Box bounds() const;
};

/// The two polygon axes (u, v) of a prism extruded along `axis`.
std::array<int, 2> polygon_axes(int axis);

/// Distance (µm) from p to the segment ab in a plane: the 2D geometry of
/// prism cross-sections, which the mesher shares.
double distance_to_segment(const std::array<double, 2>& p, const std::array<double, 2>& a,
                           const std::array<double, 2>& b);

/// Why `polygon` is not a simple polygon of non-zero area — fewer than 3
/// vertices, a repeated vertex, zero area, an edge folding back on its
/// neighbour, non-adjacent edges that touch or cross — or "" if it is one.
/// Vertices and edges are numbered from 1 (edge k runs from vertex k to k+1).
std::string simple_polygon_problem(const std::vector<std::array<double, 2>>& polygon);

struct Region {
  std::string name;
  std::string material;  ///< key into DeviceSpec::materials
  /// The region's shape if it is a box; for a prism, its bounding box.
  Box box;
  std::optional<Prism> prism{};  ///< absent: the shape is `box`
  /// Where shapes overlap, the higher priority takes the overlap; equal
  /// priorities: the region later in the deck wins (default 0).
  int priority = 0;
  /// Whether p is inside the shape (closed, within tol), ignoring priority.
  bool shape_contains(const Vec3& p, double tol_um) const;
};

enum class DopingSpecies { donor, acceptor };
enum class ProfileShape { uniform, gaussian, erfc };

/// A doping profile: the peak concentration inside `window`; outside it the
/// profile decays with the distance d from the window — along `depth_axis`
/// over `depth` and along the two other axes over `lateral` — as
/// exp(-(d/len)^2) (gaussian) or erfc(d/len) (erfc). A zero length, and the
/// uniform shape, make that edge abrupt. Profiles sum.
struct DopingProfile {
  std::string region;  ///< empty: every semiconductor region
  DopingSpecies species = DopingSpecies::donor;
  ProfileShape shape = ProfileShape::uniform;
  double peak = 0;  ///< cm^-3
  Box window;
  int depth_axis = 2;
  double depth = 0;    ///< µm
  double lateral = 0;  ///< µm
  double evaluate(const Vec3& p_um) const;
};

/// ohmic: on a semiconductor boundary, charge neutral with equilibrium
/// carriers. gate: on an insulator boundary, a metal of the given work
/// function (ψ = V - (Φm - Φi) there). The enum leaves room for floating
/// and current-driven contacts.
enum class ContactKind { ohmic, gate };

/// A contact: the boundary of the semiconductor (ohmic) or of an insulator
/// (gate) that lies inside `box`.
struct Contact {
  std::string name;
  ContactKind kind = ContactKind::ohmic;
  Box box;
  double work_function = 0;  ///< eV, gates only
};

/// Fixed charge on the interface between two regions, in units of the
/// elementary charge per cm^2 (positive: donor-like, e.g. oxide charge).
struct InterfaceCharge {
  std::string region_a, region_b;
  double density = 0;  ///< q/cm^2
};

struct Doping {
  double donors = 0;     ///< cm^-3
  double acceptors = 0;  ///< cm^-3
  double net() const { return donors - acceptors; }
  double total() const { return donors + acceptors; }
};

struct DeviceSpec {
  std::string name;
  double temperature = 300.0;  ///< K
  std::vector<Region> regions;
  std::map<std::string, Material> materials;
  std::vector<DopingProfile> doping;
  std::vector<Contact> contacts;
  std::vector<InterfaceCharge> interface_charges;
  std::map<std::string, double> parameters;  ///< named deck parameters, as used

  /// Doping at a point of region `region` (index into regions).
  Doping doping_at(const Vec3& p_um, int region) const;
  const Material& material_of(int region) const;
  int region_index(const std::string& name) const;  ///< -1 if absent
  /// The region that owns point p after priorities are resolved (index
  /// into regions), or -1 outside every region. Points on an interface go
  /// to the region of highest priority among those touching it.
  int region_at(const Vec3& p_um) const;
  /// Bounding box of all regions.
  Box bounds() const;
  /// Throws GeometryError naming the offending object.
  void validate() const;
};

}  // namespace tessera
