// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The deck as data: the output options, the [study] section and Deck,
// each stage's options as load_deck reads them from a TOML deck
// (docs/design.md, "Deck reading (io/)").
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "device/device.hpp"
#include "io/errors.hpp"
#include "mesher/mesher.hpp"
#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera {

/// The names of the node fields tessera can write, in the order written
/// (docs/results.md): psi, n, p, net_doping, E, Jn, Jp, J, phi_n, phi_p,
/// Ec, Ev, R, mu_n, mu_p, rho.
const std::vector<std::string>& node_field_names();

struct OutputOptions {
  bool fields = true;  ///< VTU per converged point
  /// Which node fields the VTU files and results.h5 hold, in the order of
  /// node_field_names(): `[output] fields` as "all", true or false (every
  /// field) or a list of names (those, also in results.h5).
  std::vector<std::string> field_names = node_field_names();
};

// ---- parameter studies (`tessera study`) -------------------------------------

/// A parameter of a study: a --set key and the values it takes.
struct StudyParameter {
  std::string name;   ///< a --set key: a parameter's name or a dotted deck path
  std::string label;  ///< stands for the name in folder names; the name by default
  /// Each value as written in folder names and CSV cells ("1e+16",
  /// "constant", "true"); a safe file name's characters.
  std::vector<std::string> values;
  /// Each value as TOML, for `--set name=...` ("1e+16", "\"constant\"").
  std::vector<std::string> set_values;
};

/// One run of the deck in a study: its parameters' values, the overrides
/// that set them and the folder, under the study's -o, that it writes.
struct StudyVariant {
  std::string name;                 ///< "LABEL-VALUE_LABEL-VALUE...", a safe file name
  std::vector<std::string> values;  ///< per parameter, as StudyParameter::values
  std::vector<std::string> sets;    ///< per parameter, "NAME=VALUE" for --set
};

/// The quantity a study tabulates per variant: the current of `contact`
/// in sweep `sweep` at the bias `at` (contact -> V; the swept contact, and
/// a nested sweep's outer contact, among them), interpolated linearly in
/// the swept voltage between the two points around it.
struct StudyQuantity {
  std::string name;  ///< its column in figures.csv
  std::string sweep;
  std::string contact;
  std::string swept_contact;         ///< the sweep's, interpolated along
  std::map<std::string, double> at;  ///< V
};

/// [study.mesh_error] (docs/deck.md): every variant also runs refined, with
/// its refinement parameter (which every mesh spacing is divided by)
/// multiplied by `factor`, and the difference gives a Richardson estimate
/// of the variant's discretization error.
struct StudyMeshError {
  std::string parameter;  ///< a [parameters] name
  double factor = 2;      ///< > 1
  double order = 1;       ///< the assumed order of convergence p, > 0
  /// The parameter's value in this deck (with its --set): a variant's own
  /// value when its deck is loaded with the variant's --set.
  double value = 1;
};

/// The deck's [study] section (docs/deck.md): `tessera run` and `check`
/// validate it and otherwise ignore it.
struct StudySpec {
  bool zip = false;  ///< the i-th values of every parameter together; else every combination
  std::vector<StudyParameter> parameters;
  std::optional<StudyQuantity> quantity;
  std::optional<StudyMeshError> mesh_error;
  /// Expanded: zipped, or the grid with the first parameter varying slowest.
  std::vector<StudyVariant> variants;
};

/// The most variants a study may have.
inline constexpr std::size_t kMaxStudyVariants = 10000;

/// [mesh.adapt] (docs/deck.md; docs/design.md, "Solution-adaptive
/// refinement"): mesh, solve at a few bias points, refine the boundary-first
/// cells where the solution's indicator is large, mesh again, until the
/// terminal currents change by less than `accuracy` between rounds.
struct AdaptOptions {
  double accuracy = 0.01;  ///< target relative change of the currents between rounds
  /// Adapt at every requested point of every sweep; else at each sweep's
  /// first and last point (nested: the first and last row's).
  bool all_points = false;
  double node_budget = 1e5;  ///< no round's mesh may have more nodes
  std::string quantity;      ///< the contact whose current must settle; empty: every contact
  int max_rounds = 6;        ///< refinements at most, after the first mesh
  /// An edge is refined along an axis where ψ, φn or φp varies by more
  /// than this many kT/q over the edge's extent along it.
  double threshold = 1.0;
  /// And only where it is at least this fraction of the largest indicator
  /// (the maximum marking strategy): each round refines the worst edges
  /// first, so one round does not multiply the nodes by the 8 of a
  /// uniform refinement.
  double fraction = 0.3;
};

/// Everything a deck says, split into each stage's options.
struct Deck {
  std::string path;
  DeviceSpec device;
  MesherOptions mesh;
  PhysicsOptions physics;
  SolverOptions solver;
  std::vector<SweepSpec> sweeps;
  OutputOptions output;
  std::optional<StudySpec> study;     ///< absent without a [study] section
  std::optional<AdaptOptions> adapt;  ///< absent without [mesh.adapt]
  /// Legal but suspicious values, "DECK:LINE:COL: warning: ..." each; the
  /// command line prints them, and `--strict` refuses the deck for them.
  std::vector<std::string> warnings;
};

/// Parses and validates a TOML deck. `overrides` are "KEY=VALUE" strings
/// from --set: a dotted path into the deck ("mesh.x.max_spacing",
/// "sweep.iv.stop" — arrays of tables by name or index) or a bare
/// parameter name. Throws DeckError listing every problem found.
Deck load_deck(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace tessera
