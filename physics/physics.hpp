// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// physics/ — the box-method equations of a device: Poisson everywhere,
// electron and hole continuity with Scharfetter–Gummel fluxes in
// semiconductors. Each system hands residuals and Jacobian entries to a
// generic sparse Assembly (rows, columns, values); solver/ owns the
// linear algebra.
//
// Units inside physics: lengths in cm, densities in cm^-3, potentials in V,
// currents in A. Unknown vectors hold ψ in V and n, p in cm^-3.
#include <memory>
#include <string>
#include <vector>

#include "device/device.hpp"
#include "discretization/discretization.hpp"

namespace tessera {

enum class MobilityModel { constant, masetti, caughey_thomas };

enum class SurfaceMobility { none, lombardi };
/// Which field degrades surface mobility: the field's component across the
/// edge (transverse to the current), or along the normal of the nearest
/// semiconductor/insulator interface. At a channel's edge against trench
/// oxide the nodes lie on the sidewall, whose normal misses the gate's
/// field; the transverse component does not (docs/deck.md).
enum class SurfaceField { interface_normal, transverse };
enum class HighFieldMobility { none, canali };
/// What drives velocity saturation: the field along the edge (the current
/// direction in a box method) or the quasi-Fermi-potential gradient.
enum class DrivingForce { field, quasi_fermi };

/// Models in use; their parameters live in each Material. Low-field,
/// surface (Lombardi) mobilities combine by Matthiessen's rule, then the
/// high-field model applies to the combined low-field mobility.
struct PhysicsOptions {
  MobilityModel mobility = MobilityModel::masetti;
  SurfaceMobility surface_mobility = SurfaceMobility::none;
  SurfaceField surface_field = SurfaceField::transverse;
  HighFieldMobility high_field = HighFieldMobility::none;
  DrivingForce driving_force = DrivingForce::field;
  bool srh = true;
  bool srh_doping_dependent = false;
  bool auger = false;
  bool bandgap_narrowing = false;
};

/// Sparse residual/Jacobian sink. Duplicate (row, col) entries add up.
struct Assembly {
  std::vector<double> residual;
  std::vector<int> rows, cols;
  std::vector<double> values;
  void reset(int n) {
    residual.assign(n, 0.0);
    rows.clear();
    cols.clear();
    values.clear();
  }
  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
};

/// Terminal currents (A), one per contact (empty if not meaningful), and
/// the scale of the edge fluxes summed into them (A): a current below about
/// 1e-13 of it is rounding.
struct TerminalCurrents {
  std::vector<double> amperes;
  double rounding_floor = 0;
};

/// Which process assembles each node's rows in a parallel run
/// (docs/design.md, "Parallel runs"): every process holds the whole state,
/// but assembles only the residual and Jacobian rows of the nodes it owns,
/// from the edges and control volumes that touch them. Chosen by solver/.
struct NodePartition {
  std::vector<int> owner;  ///< process per node; empty: this process owns every node
  int process = 0;         ///< this process
  bool owns(int node) const { return owner.empty() || owner[node] == process; }
};

/// A nonlinear system F(x) = 0 that solver/'s Newton method drives.
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  virtual int n_unknowns() const = 0;
  /// Residual and Jacobian at x.
  virtual void assemble(const std::vector<double>& x, Assembly& out) const = 0;
  /// x + dx, damped so that potentials move by a bounded amount and
  /// densities stay positive. Returns the new state.
  virtual std::vector<double> apply_update(const std::vector<double>& x,
                                           const std::vector<double>& dx) const = 0;
  /// Size of an update in units of the tolerance: converged when <= 1.
  virtual double update_measure(const std::vector<double>& x,
                                const std::vector<double>& dx) const = 0;
  /// Terminal currents at x, with the rounding floor of the contact
  /// fluxes they sum, from one pass over the contacts.
  virtual TerminalCurrents terminal_currents(const std::vector<double>& x) const = 0;
  /// The node an unknown belongs to, and the partition of the nodes whose
  /// rows assemble() fills (nullptr: all rows, one process).
  virtual int node_of(int unknown) const { return unknown; }
  virtual const NodePartition* partition() const { return nullptr; }
};

struct Tolerances {
  double psi = 1e-7 /*V*/;
  double density_relative = 1e-7;
};

/// Node-wise data of a device on a box mesh, shared by the systems below.
struct DeviceModel {
  DeviceModel(const DeviceSpec& device, const BoxMesh& mesh, const PhysicsOptions& options);

  const BoxMesh& mesh;
  PhysicsOptions options;
  double temperature = 300;
  double Vt = 0;                        ///< thermal voltage, V
  std::vector<double> net_doping;       ///< cm^-3 per node (semiconductor nodes)
  std::vector<double> total_doping;     ///< cm^-3 per node
  std::vector<double> ni;               ///< cm^-3 per node (0 off semiconductor)
  std::vector<int> semi_index;          ///< node -> semiconductor unknown slot or -1
  std::vector<int> semi_nodes;          ///< slot -> node
  std::vector<double> contact_voltage;  ///< V, per contact
  std::vector<std::vector<int>> contact_nodes;
  std::vector<int> node_contact;  ///< node -> contact index or -1
  std::vector<std::string> contact_names;
  std::vector<ContactKind> contact_kind;
  /// Gates: Φm - Φi, the work-function difference to the reference
  /// semiconductor's intrinsic level, so that ψ = V - gate_offset there.
  std::vector<double> gate_offset;
  std::vector<double> semi_volume_cm3;    ///< per semiconductor slot
  std::vector<double> node_fixed_charge;  ///< C per node, from interface charges
  /// The rows this process assembles; set by solver/ in a parallel run.
  NodePartition partition;

  /// Per edge of the semiconductor parts: node pair and ε-weighted data.
  struct Edge {
    int a, b;             ///< global nodes
    double coupling;      ///< cm (area/length), this region's piece
    double mu_n, mu_p;    ///< low-field bulk mobility, cm^2/(V s)
    double length;        ///< cm
    double total_doping;  ///< mean of the end nodes, cm^-3
    const Material* material;
  };
  std::vector<Edge> semi_edges;
  struct PoissonEdge {
    int a, b;
    double eps_coupling;  ///< F (ε0 ε_r · area/length in cm)
  };
  std::vector<PoissonEdge> poisson_edges;
  std::vector<double> semi_tau_n, semi_tau_p, semi_n1, semi_p1;  ///< per slot
  std::vector<double> semi_auger_n, semi_auger_p;                ///< per slot, cm^6/s (0 when off)
  /// Per slot, eV: the conduction and valence band edges are Ec = offset_c - ψ
  /// and Ev = offset_v - ψ, with the Fermi level of the contacts at 0 eV
  /// (Ec - Ei = Vt ln(Nc/ni), with the node's ni, narrowed or not). NaN for
  /// a material given by ni alone.
  std::vector<double> semi_conduction_offset, semi_valence_offset;

  /// The field normal to the nearest semiconductor/insulator interface, for
  /// surface mobility: per slot the unit normal of that interface (zero if
  /// none) and a least-squares gradient stencil, ∇ψ ≈ Σ_k coeff_k (ψ_k - ψ_i)
  /// over gradient_node[gradient_start[s] .. gradient_start[s+1]) (1/cm).
  std::vector<Vec3> surface_normal;
  std::vector<int> gradient_start, gradient_node;
  std::vector<Vec3> gradient_coeff;

  /// Equilibrium carrier densities of a neutral, ohmic node at zero bias.
  double n_equilibrium(int node) const;
  double p_equilibrium(int node) const;
  /// Built-in potential ψ (V) of an ohmic node at zero applied voltage.
  double psi_builtin(int node) const;
  /// Dirichlet potential of a contact node at the contact's present voltage.
  double contact_potential(int node) const;
  int contact_index(const std::string& name) const;  ///< -1 if absent

 private:
  void setup_nodes(const DeviceSpec& device);
  void setup_edges(const DeviceSpec& device);
  void setup_contacts(const DeviceSpec& device);
  void setup_interface_charges(const DeviceSpec& device);
};

/// Nonlinear Poisson with Boltzmann carriers at the contacts' Fermi levels:
/// unknowns ψ per node. Used to start every run.
std::unique_ptr<NonlinearSystem> make_equilibrium_poisson(const DeviceModel& model,
                                                          Tolerances tol = {});

/// Coupled Poisson + electron + hole continuity: unknowns ψ (all nodes),
/// then n and p per semiconductor slot.
std::unique_ptr<NonlinearSystem> make_drift_diffusion(const DeviceModel& model,
                                                      Tolerances tol = {});

/// Coupled state from an equilibrium-Poisson solution ψ.
std::vector<double> drift_diffusion_state_from_potential(const DeviceModel& model,
                                                         const std::vector<double>& psi);

/// Views into a coupled drift-diffusion state.
struct FieldView {
  std::vector<double> psi;  ///< V per node
  std::vector<double> n;    ///< cm^-3 per node (0 off semiconductor)
  std::vector<double> p;    ///< cm^-3 per node
};
FieldView split_state(const DeviceModel& model, const std::vector<double>& x);

/// What a converged drift-diffusion state means at each node, for the
/// fields a user reads (docs/results.md). Vectors are reconstructed at the
/// nodes from their components along the edges (reconstruct_node_vectors):
/// E·t = -(ψ_b - ψ_a)/L on every edge, J·t = the Scharfetter–Gummel current
/// over the edge's Voronoi face. A semiconductor node takes the field from
/// its semiconductor edges only, the side its carriers feel at an
/// interface with an insulator. NaN marks what does not exist off the
/// semiconductor; current densities and rates are zero there.
struct DeviceQuantities {
  std::vector<Vec3> electric_field;    ///< V/cm
  std::vector<Vec3> electron_current;  ///< A/cm^2
  std::vector<Vec3> hole_current;      ///< A/cm^2
  std::vector<double> phi_n, phi_p;    ///< quasi-Fermi potentials, V (NaN off semiconductor)
  std::vector<double> conduction_band, valence_band;  ///< eV (NaN off semiconductor)
  std::vector<double> recombination;  ///< net SRH + Auger, cm^-3 s^-1 (0 off semiconductor)
  /// Edge mobilities (every model in use, at this state) averaged at the
  /// node, weighted by each edge's share of the control volume; cm^2/(V s).
  std::vector<double> mu_n, mu_p;
  std::vector<double> space_charge;  ///< q (p - n + N_D - N_A), C/cm^3 (0 off semiconductor)
};
/// Throws std::invalid_argument unless `state` is a drift-diffusion state.
DeviceQuantities device_quantities(const DeviceModel& model, const std::vector<double>& state);

/// Terminal currents by current integration (docs/design.md, "Terminal
/// currents"): per carrier, each semiconductor slot is counted toward one
/// contact (or none, -1). A contact's current is the carriers its basins
/// must supply: the flux across the basins' borders plus the recombination
/// inside them. For any assignment that holds each contact's own nodes this
/// equals the continuity balance at the contact nodes, and when every slot
/// is assigned the currents sum to zero to rounding.
struct CurrentBasins {
  std::vector<int> electrons;  ///< per semiconductor slot: contact index or -1
  std::vector<int> holes;
};

/// The basins terminal_currents() uses: each ohmic contact's basin of a
/// carrier grows from its nodes through the nodes where that carrier is the
/// majority (so a border sits where the carrier is scarce and its fluxes do
/// not cancel), then every other slot joins the basin nearest to it.
CurrentBasins majority_basins(const DeviceModel& model, const std::vector<double>& state);

/// Only the contacts' own nodes: the continuity balance at the contacts.
CurrentBasins contact_node_basins(const DeviceModel& model);

/// The currents of `basins` at a drift-diffusion state (A, into the
/// device), with the rounding floor of the terms they sum.
TerminalCurrents basin_currents(const DeviceModel& model, const std::vector<double>& state,
                                const CurrentBasins& basins);

/// Error indicators for solution-adaptive refinement (docs/design.md,
/// "Solution-adaptive refinement"), per semiconductor edge (in the order of
/// model.semi_edges) and axis: how many thermal voltages ψ, φn or φp
/// (the largest of the three) vary over the edge's extent along the axis,
/// from the potentials' gradients fitted at its two ends. Each quasi-Fermi
/// potential counts in proportion to its carrier's share n/(n+p) (the
/// larger of the two ends'), so a minority carrier's potential, which
/// swings where the carrier is negligible, does not call for refinement.
/// The Scharfetter–Gummel flux is exact for a linear ψ and a constant
/// current along the edge; its error grows with these variations. Doping
/// is the mesher's own criterion (CellOptions::doping_step). Throws
/// std::invalid_argument unless `state` is a drift-diffusion state.
std::vector<Vec3> refinement_indicators(const DeviceModel& model, const std::vector<double>& state);

// Material models, exposed for tests and reports.
double mobility(MobilityModel model, const CarrierParams& params, double total_doping);
double bernoulli(double x);  ///< x / (e^x - 1)
double bernoulli_derivative(double x);

}  // namespace tessera
