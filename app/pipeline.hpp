// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Steps the subcommands share.
#include <filesystem>

#include "io/deck.hpp"
#include "io/errors.hpp"

namespace tessera::app {

struct MeshedDevice {
  Mesh mesh;
  MeshFlags flags;
  MeshReport report;
};

/// load_deck, then its warnings on stderr; with `strict` they refuse the
/// deck (DeckError) instead.
Deck load_deck_for(const std::string& path, const std::vector<std::string>& sets, bool strict);

/// Refuses (InputError) a deck whose estimated node count exceeds
/// mesh.max_nodes, before any time is spent meshing it.
void check_mesh_size(const Deck& deck);

/// Meshes the deck's device and verifies the mesh, timing each stage;
/// check_mesh_size first. Prints the layer stacks achieved and, for a mesh
/// with violations, where they are. `for_solving` (run, check): a built
/// mesh (tensor or boundary-first) with any violation is refused
/// (MeshError naming the counts and how to allow it) unless
/// mesh.allow_violations, which makes it a warning; `tessera mesh` passes
/// false, writes the mesh and exits kViolations.
MeshedDevice mesh_device(const Deck& deck, bool for_solving = true);

/// The mesh of a deck with `[mesh] type = "file"`: read, its regions mapped
/// to the deck's by name (materials from the deck; a region on one side
/// only is an error), contacts from the file's surface groups named like
/// the deck's contacts, the others by their boxes (assign_contacts).
/// Throws IoError or MeshError.
Mesh read_deck_mesh(const DeviceSpec& device, const MesherOptions& options);

/// Writes DIR/mesh_report.json and DIR/mesh.vtu (with the violation flags).
void write_mesh_outputs(const std::filesystem::path& dir, const MeshedDevice& meshed);

/// An exclusive lock (flock) on DIR/.lock, held for the object's life, so
/// that two processes never write one output folder. Creates DIR. The lock
/// file holds the owner's pid, named in the message when DIR is taken.
/// Throws InputError if another process holds it.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

/// Whether DIR holds results of `tessera run` (CSV, state, results.h5, ...).
bool holds_run_results(const std::filesystem::path& dir);

/// Creates DIR, refusing one that already holds results unless
/// `overwrite` (results are removed) or `resume`. Removes the temporaries
/// of killed writers; call it with DIR locked. Throws InputError.
void prepare_output_dir(const std::filesystem::path& dir, bool overwrite, bool resume);

}  // namespace tessera::app
