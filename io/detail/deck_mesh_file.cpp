// SPDX-License-Identifier: GPL-3.0-or-later
// [mesh] type = "file": a mesh made by another tool (Gmsh .msh, TetGen
// .node/.ele), read at run time and mapped onto the deck's regions by name.
#include <filesystem>
#include <system_error>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

namespace {

namespace fs = std::filesystem;

/// A relative path is relative to the deck's directory, so that a deck and
/// its mesh can move together.
fs::path resolve(const std::string& deck_path, const std::string& file) {
  const fs::path path(file);
  return path.is_absolute() ? path : fs::path(deck_path).parent_path() / path;
}

/// The file itself, or for TetGen the BASE.node a base name stands for.
bool mesh_file_exists(const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return true;
  return path.extension() != ".msh" && fs::is_regular_file(path.string() + ".node", ec);
}

}  // namespace

void read_mesh_file_options(TableReader& mesh, MesherOptions& options) {
  // The tensor grid's tables may stay, so that `--set mesh.type=file`
  // switches a deck to a file; they are not used.
  for (const char* axis : {"x", "y", "z"}) mesh.find(axis);
  mesh.number_into("scale", options.file_scale, Bound::positive);
  const std::optional<std::string> file = mesh.required_string("file");
  if (!file) return;
  const fs::path path = resolve(mesh.problems().deck_path(), *file);
  if (!mesh_file_exists(path)) {
    mesh.problems().add(*mesh.find("file"),
                        mesh.describe("file") + ": cannot open '" + path.string() +
                            "' (a .msh file, or a TetGen .node/.ele base name)");
    return;
  }
  options.file = path.string();
}

}  // namespace tessera::io_detail
