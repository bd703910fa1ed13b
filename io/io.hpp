// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// io/ — reads decks into each stage's options and writes every output
// file. No pipeline stage includes io/.
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "device/device.hpp"
#include "discretization/discretization.hpp"
#include "mesher/mesher.hpp"
#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera {

/// A malformed deck. what() holds one line per problem, each
/// "DECK:LINE:COL: message" (or "--set KEY: message" for an override).
struct DeckError : InputError {
  explicit DeckError(std::vector<std::string> problems);
  std::vector<std::string> problems;
};

/// A file that cannot be read or written.
struct IoError : InputError {
  using InputError::InputError;
};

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

/// Everything a deck says, split into each stage's options.
struct Deck {
  std::string path;
  DeviceSpec device;
  MesherOptions mesh;
  PhysicsOptions physics;
  SolverOptions solver;
  std::vector<SweepSpec> sweeps;
  OutputOptions output;
  std::optional<StudySpec> study;  ///< absent without a [study] section
  /// Legal but suspicious values, "DECK:LINE:COL: warning: ..." each; the
  /// command line prints them, and `--strict` refuses the deck for them.
  std::vector<std::string> warnings;
};

/// Parses and validates a TOML deck. `overrides` are "KEY=VALUE" strings
/// from --set: a dotted path into the deck ("mesh.x.max_spacing",
/// "sweep.iv.stop" — arrays of tables by name or index) or a bare
/// parameter name. Throws DeckError listing every problem found.
Deck load_deck(const std::string& path, const std::vector<std::string>& overrides = {});

// ---- output paths --------------------------------------------------------

/// The longest name (a sweep's, a study variant's) that becomes a file name.
inline constexpr std::size_t kMaxFileNameLength = 64;

/// Whether a name from a deck may become part of a file name: see
/// safe_file_name_rule(). Such a name has no separator and no "..", so it
/// cannot lead out of the output directory.
bool is_safe_file_name(std::string_view name);
/// The rule of is_safe_file_name in words, for messages.
std::string safe_file_name_rule();

/// `dir / relative`, checked to lie under `dir` before anything opens it:
/// lexically (no absolute part, no ".." that climbs out), through
/// symbolic links of its parent folders, and not itself a symbolic link
/// (which an append would write through). Throws IoError otherwise. Every
/// file a command writes under its -o directory is named through this.
std::filesystem::path path_under(const std::filesystem::path& dir,
                                 const std::filesystem::path& relative);

// ---- writing -------------------------------------------------------------

/// Writes `content` to a temporary file beside `path`, then renames it over
/// `path`, so that `path` is never half-written. Throws IoError.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

std::string mesh_report_json(const MeshReport& report, int indent = 2);

struct SweepSummary {
  SweepResult result;
  std::map<std::string, double> figures;  ///< extracted figures, by name
};

/// run_report.json: the mesh report, the parameters used, per sweep the
/// points done and failed, iterations, times and figures.
std::string run_report_json(const Deck& deck, const MeshReport& mesh_report,
                            const DeviceModel& model, const std::vector<SweepSummary>& sweeps);

/// DIR/<sweep>.csv: header V(<c>)...,I(<c>)...,newton_iterations; one row
/// per converged point, appended and flushed as it comes.
class CsvCurveWriter {
 public:
  CsvCurveWriter(const std::filesystem::path& path, const std::vector<std::string>& contacts,
                 bool append);
  void append(const BiasPoint& point);

 private:
  std::ofstream out_;
  std::filesystem::path path_;
};

/// Node fields written with a mesh. A field has 1 component (one value
/// per node) or 3 (x, y, z per node, node after node); `components` and
/// `units` may be left empty (scalars without units).
struct NodeFields {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  ///< n_nodes × components values each
  std::vector<int> components;              ///< per field, 1 or 3; empty: all 1
  std::vector<std::string> units;           ///< per field ("V/cm"); empty: none
  int components_of(std::size_t field) const { return components.empty() ? 1 : components[field]; }
  std::string unit_of(std::size_t field) const { return units.empty() ? "" : units[field]; }
};
/// The fields `names` (each one of node_field_names(), written in that
/// order) of a converged drift-diffusion state, with their units. Throws std::invalid_argument
/// for a potential-only state or an unknown name.
NodeFields device_fields(const DeviceModel& model, const std::vector<double>& state,
                         const std::vector<std::string>& names = node_field_names());

/// One bias point, for the field data of its VTU.
struct FieldsPoint {
  int index = 0;  ///< in the sweep's requested list
  std::vector<std::string> contacts;
  std::vector<double> voltages, currents;  ///< V, A per contact
};

/// An unstructured-grid VTU of the mesh: cell data region (and the mesh
/// flags if given), point data `contact` and one `interface A/B` per pair of
/// touching regions, point data from `fields`, field data region_names,
/// contact_names, units and, given a point, its index, V(c) and I(c).
/// Written atomically.
void write_vtu(const std::filesystem::path& path, const Mesh& mesh, const NodeFields& fields,
               const MeshFlags* flags = nullptr, const FieldsPoint* point = nullptr);

/// Named node sets of a mesh: each region's nodes (of its tetrahedra),
/// and per pair of regions that share nodes ("A/B", A before B in the
/// mesh's region order) the nodes they share. Sorted node indices.
struct NodeSet {
  std::string name;
  std::vector<int> nodes;
};
std::vector<NodeSet> region_node_sets(const Mesh& mesh);
std::vector<NodeSet> interface_node_sets(const Mesh& mesh);

/// A ParaView collection file listing (value, file) pairs; rewritten
/// atomically after each point.
void write_pvd(const std::filesystem::path& path,
               const std::vector<std::pair<double, std::string>>& datasets);

/// results.h5: /mesh (points, tets, regions), /fields/<sweep>/<point>/<name>,
/// /curves/<sweep> (columns as in the CSV). Written atomically. A point's
/// fields are either given or, with `state` set and `fields` empty, made
/// by the writer's `make_fields` one point at a time, so that a long
/// sweep's fields need not all be held at once.
struct StoredPoint {
  BiasPoint point;
  NodeFields fields;
  std::vector<double> state;
};
struct StoredSweep {
  std::string name;
  std::vector<std::string> contacts;
  std::vector<StoredPoint> points;
};
/// Group name of point `index` under /fields/<sweep>: zero-padded to five
/// digits (a sweep has at most 100000 points), so names sort as numbers.
std::string point_group_name(int index);
using FieldMaker = std::function<NodeFields(const std::vector<double>& state)>;
void write_results_h5(const std::filesystem::path& path, const Mesh& mesh,
                      const std::vector<StoredSweep>& sweeps, const FieldMaker& make_fields = {});

// ---- mesh files from and for other tools (Gmsh, TetGen) ---------------------
//
// Read meshes have no PLC and no materials (MeshRegion::material is empty);
// nodes no tetrahedron uses are dropped; inverted tetrahedra are turned
// around. Coordinates in the file times `scale` are µm. Every malformed file
// is an IoError "FILE:LINE: what was wrong". Writers go through
// write_file_atomically.

enum class MshVersion { v2_2, v4_1 };

/// A Gmsh ASCII .msh, version 2.x or 4.1: 4-node tetrahedra; 3D physical
/// groups are regions (named by $PhysicalNames, else "region<tag>";
/// tetrahedra in no group form the region "unnamed"), 2D physical groups of
/// triangles are contacts (their nodes; "contact<tag>" without a name).
Mesh read_msh(const std::filesystem::path& path, double scale = 1);

/// Regions as 3D physical groups; each contact as a 2D one made of the
/// region-boundary triangles whose three nodes are all contact nodes.
void write_msh(const std::filesystem::path& path, const Mesh& mesh,
               MshVersion version = MshVersion::v4_1);

/// TetGen BASE.node, BASE.ele and, if present, BASE.face; `path` is BASE
/// or any of the three files. The first .ele attribute gives the region
/// ("region<attr>"), nonzero .face markers the contacts ("contact<marker>");
/// "# region A: NAME" and "# contact M: NAME" comment lines name them.
Mesh read_tetgen(const std::filesystem::path& path, double scale = 1);

/// BASE.node, BASE.ele (attribute = region index + 1) and BASE.face (the
/// region-boundary triangles, marker = contact index + 1 or 0), numbered
/// from 1, with the naming comments read_tetgen understands.
void write_tetgen(const std::filesystem::path& base, const Mesh& mesh);

/// read_msh for a .msh path, read_tetgen for anything else.
Mesh read_mesh_file(const std::filesystem::path& path, double scale = 1);

}  // namespace tessera

namespace tessera {

/// What `tessera run --resume` needs to continue: written after each
/// converged point (atomically, by rename) to DIR/state, after that point's
/// CSV row and journal record. Whatever those hold beyond `rows` is a point
/// whose state was never saved; resume cuts it off and computes it again.
struct ResumeState {
  std::string fingerprint;  ///< of the deck text and overrides; resume refuses a changed deck
  std::string mesh_hash;    ///< mesh_fingerprint; resume refuses a changed mesh
  int sweep = 0;            ///< index of the sweep in progress; the number of sweeps when all ran
  bool finished = false;    ///< results.h5 and run_report.json written after the last sweep
  std::vector<long> rows;   ///< per sweep up to `sweep`: rows committed to its CSV and journal
  SweepCursor cursor;       ///< of sweep `sweep`; an empty history: not started
};

void write_resume_state(const std::filesystem::path& path, const ResumeState& s);
/// Throws IoError if the file is missing or damaged.
ResumeState read_resume_state(const std::filesystem::path& path);

/// A stable fingerprint (hex) of a mesh: points, tetrahedra, regions and
/// contacts, so that an imported mesh file that changed is noticed.
std::string mesh_fingerprint(const Mesh& mesh);

/// Cuts a curve CSV back to its header and first `rows` rows. Throws
/// IoError if it holds fewer, or another header than `contacts` give.
void truncate_curve_csv(const std::filesystem::path& path, const std::vector<std::string>& contacts,
                        long rows);

/// DIR/journal/<sweep>.states: each converged point's index and state,
/// appended as it comes, so that results.h5 holds the fields of every point
/// however often the run was interrupted. Opening it for a resumed run cuts
/// it to the `rows` committed records.
class StateJournal {
 public:
  StateJournal(const std::filesystem::path& path, std::size_t n_state, long rows, bool resume);
  void append(int index, const std::vector<double>& state);
  /// Every record: (point index, state).
  std::vector<std::pair<int, std::vector<double>>> read_all() const;

 private:
  std::filesystem::path path_;
  std::size_t n_state_;
  std::ofstream out_;
};

/// Columns and rows of a curve CSV written by CsvCurveWriter.
struct CurveTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
CurveTable read_curve_csv(const std::filesystem::path& path);

/// A stable fingerprint (hex) of a deck file's bytes and its overrides.
std::string deck_fingerprint(const std::string& deck_path,
                             const std::vector<std::string>& overrides);

// ---- the results of a study's variants (docs/design.md, "study.csv and figures.csv")

/// A curve CSV as text: its header's columns and its complete rows' cells,
/// unchanged, so that study.csv repeats each variant's numbers exactly.
struct CurveText {
  std::string sweep;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// What a variant's folder holds.
struct VariantFiles {
  bool exists = false;
  bool has_state = false;
  bool finished = false;          ///< its state says the run finished
  std::string fingerprint;        ///< the state's: deck_fingerprint of the run's deck and --set
  bool sweeps_completed = false;  ///< run_report.json: every sweep completed
  std::vector<CurveText> curves;  ///< each sweep with a CSV, in the deck's order
  /// From run_report.json, "SWEEP:FIGURE" (e.g. "idvg:swing_mV_per_dec@V(drain)=0.05").
  std::vector<std::pair<std::string, double>> figures;
};

/// Reads DIR, a variant's folder, for the deck's sweeps. A missing,
/// partial or damaged file counts as absent, so that a folder still being
/// written can be read; a partial last CSV row is left out.
VariantFiles read_variant_files(const std::filesystem::path& dir,
                                const std::vector<std::string>& sweeps);

/// The quantity from the variant's curve (StudyQuantity), or nullopt when
/// its sweep did not reach that bias.
std::optional<double> study_quantity(const StudyQuantity& quantity, const VariantFiles& files);

/// A variant's refined twin ([study.mesh_error]), as VariantOutcome.
struct RefinedOutcome {
  std::string status = "not_run";
  int exit_status = -1;
  VariantFiles files;
  std::optional<double> quantity;
};

/// A variant's rows of study.csv and figures.csv.
struct VariantOutcome {
  /// finished, not_converged, bad_input, interrupted, failed, outdated, incomplete or not_run
  std::string status = "not_run";
  int exit_status = -1;  ///< of its `tessera run`; -1 when not known
  VariantFiles files;
  std::optional<double> quantity;
  RefinedOutcome refined;  ///< its refined twin's, with [study.mesh_error]
};

/// The status a folder shows by itself (`tessera study --collect`):
/// not_run, incomplete, finished or not_converged (finished with a sweep
/// that did not complete).
std::string folder_status(const VariantFiles& files);

/// study.csv: the parameters' columns, `variant`, `sweep`, then the curves'
/// columns (by name, in the order first met); a row per variant and point.
/// `outcomes` are in the order of study.variants.
std::string study_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes);
/// figures.csv: the parameters' columns, `variant`, `status`,
/// `exit_status`, the quantity's column, then every figure any variant
/// has; a row per variant, empty cells for what it lacks.
std::string figures_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes);

// ---- the mesh error of a study's variants (docs/design.md, "mesh_error.csv")

/// The Richardson estimate of the error of `coarse`, a value computed on
/// a mesh `factor` times coarser than `refined`'s by a method of order
/// `order`: |coarse - refined| f^p / (f^p - 1).
double richardson_error(double coarse, double refined, double factor, double order);

/// mesh_error.csv: the parameters' columns, `variant`, `sweep`, the `V(...)`
/// columns, then per contact `I(c)`, `I(c) refined`, `I(c) mesh_error` and
/// `I(c) mesh_error_rel`; a row per variant and point of its own curves,
/// its twin's point taken at the same row of the same sweep (empty cells
/// where the twin lacks it). `study.mesh_error` must be set.
std::string mesh_error_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes);

/// Two variants, differing only in `parameter` and neighbours in its
/// values, whose quantities differ by less than their mesh errors together.
struct MeshErrorFlag {
  std::string parameter;
  std::string variant_a, variant_b;
  double q_a = 0, q_b = 0;
  double difference = 0;      ///< q_b - q_a
  double combined_error = 0;  ///< e_a + e_b
};

/// Every such pair of the study's quantity, per parameter in the study's
/// order; none without a quantity or [study.mesh_error].
std::vector<MeshErrorFlag> mesh_error_flags(const StudySpec& study,
                                            const std::vector<VariantOutcome>& outcomes);
/// mesh_error_flags.csv: `parameter,variant_a,variant_b,q_a,q_b,difference,combined_error`.
std::string mesh_error_flags_csv(const std::vector<MeshErrorFlag>& flags);
/// "trend from A to B (X A) is within the mesh error (Y A)".
std::string describe_flag(const MeshErrorFlag& flag);

}  // namespace tessera

namespace tessera {

// ---- the PLC for other meshers (bench/mesher) -------------------------------
//
// Coordinates in µm, as in tessera. Vertices shared by polygons are merged
// (build_plc lifts them from one arrangement, so they are equal exactly).
// Written atomically; throws IoError.

/// Points strictly inside region `region` (index into device.regions),
/// one for each shell of its polygons in `plc` (polygons connected through
/// shared vertices: one per piece of the region, and one per cavity
/// boundary), each as far from every polygon as it is from the polygon it
/// was found on. Found from the region's own faces, so a region of any
/// nonzero volume has them, however thin or oblique (a 0.3 nm film on
/// tilted silicon). Throws GeometryError for a region with no polygon.
std::vector<Vec3> region_interior_points(const Plc& plc, const DeviceSpec& device, int region);

/// TetGen .poly: the merged vertices, one facet per polygon (its outer ring,
/// its holes as further rings, a hole point inside each), boundary marker 1
/// on the outer boundary and 0 inside, no volume holes, and the region
/// points of region_interior_points, each with attribute region index + 1
/// (read with tetgen -A).
void write_plc_poly(const std::filesystem::path& path, const Plc& plc, const DeviceSpec& device);

/// Gmsh .geo (built-in kernel): Points, Lines, Curve Loops, Plane Surfaces
/// with holes, one Surface Loop per closed shell of each region, Volumes
/// and a Physical Volume named after each region. The characteristic length
/// is `DefineConstant[lc = max_size_um]`, also Mesh.CharacteristicLengthMax,
/// so `gmsh -3 plc.geo -setnumber lc V` changes it.
void write_plc_geo(const std::filesystem::path& path, const Plc& plc, const DeviceSpec& device,
                   double max_size_um);

}  // namespace tessera
