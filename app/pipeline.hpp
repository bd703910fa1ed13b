// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Steps the subcommands share.
#include <filesystem>

#include "io/io.hpp"

namespace tessera::app {

struct MeshedDevice {
  Mesh mesh;
  MeshFlags flags;
  MeshReport report;
};

/// Meshes the deck's device and verifies the mesh, timing each stage.
MeshedDevice mesh_device(const Deck& deck);

/// Writes DIR/mesh_report.json and DIR/mesh.vtu (with the violation flags).
void write_mesh_outputs(const std::filesystem::path& dir, const MeshedDevice& meshed);

/// Creates DIR, refusing one that already holds results unless
/// `overwrite` (results are removed) or `resume`. Throws InputError.
void prepare_output_dir(const std::filesystem::path& dir, bool overwrite, bool resume);

}  // namespace tessera::app
