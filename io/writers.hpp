// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writing results: atomic writes, the mesh and run reports (JSON), curve
// CSVs, node fields, VTU and PVD files and results.h5
// (docs/design.md, "Writers (io/)").
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/deck.hpp"
#include "io/errors.hpp"
#include "mesher/mesher.hpp"
#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera {

// ---- writing -------------------------------------------------------------

/// Writes `content` to a temporary file beside `path`, then renames it over
/// `path`, so that `path` is never half-written. Throws IoError.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

std::string mesh_report_json(const MeshReport& report, int indent = 2);

struct SweepSummary {
  SweepResult result;
  std::map<std::string, double> figures;  ///< extracted figures, by name
};

/// A bias point at which adaptation compared the currents.
struct AdaptPoint {
  std::string sweep;
  std::vector<double> voltages, currents;  ///< per contact, V and A
};

/// One round of [mesh.adapt] (docs/design.md, "Solution-adaptive refinement").
struct AdaptRound {
  int round = 0;
  long nodes = 0, tetrahedra = 0;
  long violations = 0;  ///< the six checks and topology, summed: 0 on every round run
  std::vector<AdaptPoint> points;
  /// The largest relative change of the compared currents since the
  /// previous round: the estimated error of the previous round's; none on
  /// the first round.
  std::optional<double> change;
  double max_indicator = 0;  ///< kT/q, over the edges and points
  long refined_edges = 0;    ///< edges this round's indicator flags for the next
  double seconds = 0;
};

struct AdaptHistory {
  AdaptOptions options;
  std::vector<AdaptRound> rounds;
  /// Why the rounds stopped: "converged" (change within accuracy),
  /// "node_budget", "max_rounds", "no_refinement" (no edge above the
  /// threshold), "not_converged" (a round's solve failed).
  std::string stopped;
  int final_round = 0;  ///< the round whose mesh the run's outputs use
  bool reached_target() const { return stopped == "converged"; }
};

/// run_report.json: the mesh report, the parameters used, per sweep the
/// points done and failed, iterations, times and figures; with `adapt`,
/// the adaptation's history.
std::string run_report_json(const Deck& deck, const MeshReport& mesh_report,
                            const DeviceModel& model, const std::vector<SweepSummary>& sweeps,
                            const AdaptHistory* adapt = nullptr);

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

}  // namespace tessera
