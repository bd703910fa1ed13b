// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Readers of the deck's sections, one per table of docs/deck.md. Each reads
// its table through a TableReader, so unknown keys are reported, and checks
// what it can against the sections read before it (materials before
// regions, regions before doping, contacts and interfaces, contacts before
// sweeps).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "device/device.hpp"
#include "io/deck.hpp"
#include "io/detail/deck_table.hpp"
#include "mesher/mesher.hpp"
#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera::io_detail {

/// The device as read so far, and the names that exist but came with a
/// problem already reported: checks that would need them stay silent, so
/// that one mistake gives one message.
struct DeviceDraft {
  DeviceSpec spec;
  std::set<std::string> incomplete_materials;
  std::set<std::string> incomplete_regions;
  /// A [[region]] was left out (no usable name, or a duplicate one), so the
  /// device's geometry is not fully known.
  bool region_left_out = false;
};

void read_device_table(TableReader& root, const std::string& deck_path, DeviceDraft& draft);
void read_materials(TableReader& root, DeviceDraft& draft);
void read_regions(TableReader& root, DeviceDraft& draft);
void read_doping(TableReader& root, DeviceDraft& draft);
void read_contacts(TableReader& root, DeviceDraft& draft);
void read_interfaces(TableReader& root, DeviceDraft& draft);

MesherOptions read_mesh(TableReader& root);
/// [mesh.adapt], if present: checked against the mesh type and the contacts.
std::optional<AdaptOptions> read_mesh_adapt(TableReader& root, const MesherOptions& mesh,
                                            const DeviceSpec& device);
/// The boundary-first mesher's keys of [mesh].
CellOptions read_cell_options(TableReader& mesh);
/// type = "file": `file` (relative to the deck's directory) and `scale`.
void read_mesh_file_options(TableReader& mesh, MesherOptions& options);
PhysicsOptions read_physics(TableReader& root);
SolverOptions read_solver(TableReader& root);
OutputOptions read_output(TableReader& root);
std::vector<SweepSpec> read_sweeps(TableReader& root, const DeviceSpec& device);

// ---- shared by the readers ------------------------------------------------

/// "[[region]] 'silicon'": an array element named by its `name`, if it has one.
std::string element_label(const std::string& array_key, const toml::table& element);

/// Reports an array of tables that the deck must have but that is absent or
/// empty: "the deck defines no NOUN: add a [[KEY]] NEEDS".
void report_empty_array(TableReader& root, const std::string& key, const std::string& noun,
                        const std::string& needs);

/// The region of that name, or null.
const Region* find_region(const DeviceSpec& spec, const std::string& name);
std::vector<std::string> region_names(const DeviceSpec& spec);
/// Whether a region's box and material came without a problem, so that
/// checks of its geometry or kind can be trusted.
bool region_is_complete(const DeviceDraft& draft, const Region& region);

/// "line 12" or "--set KEY", for "first defined at ..." notes.
std::string describe_location(const Location& where);

/// Reports a name already used by an earlier element of the same array.
/// Returns false for a duplicate.
bool check_unique_name(std::map<std::string, Location>& seen, const std::string& kind,
                       const std::string& name, const toml::node& node, DeckProblems& problems);

}  // namespace tessera::io_detail
