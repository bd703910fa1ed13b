// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera check` and `tessera mesh`.
#include <cstdio>

#include "app/commands.hpp"
#include "app/pipeline.hpp"

namespace tessera::app {

int check_command(const CommonArgs& args) {
  const Deck deck = load_deck(args.deck, args.sets);
  deck.device.validate();
  std::printf("%s: ok (%zu regions, %zu contacts, %zu sweeps)\n", args.deck.c_str(),
              deck.device.regions.size(), deck.device.contacts.size(), deck.sweeps.size());
  return kDone;
}

namespace {

/// The mesh for another tool: DIR/mesh.msh or DIR/mesh.node/.ele/.face.
void export_mesh(const std::filesystem::path& dir, const Mesh& mesh, const std::string& format) {
  if (format == "msh") write_msh(dir / "mesh.msh", mesh, MshVersion::v4_1);
  if (format == "msh2") write_msh(dir / "mesh.msh", mesh, MshVersion::v2_2);
  if (format == "tetgen") write_tetgen(dir / "mesh", mesh);
}

}  // namespace

int mesh_command(const CommonArgs& args, const std::string& out_dir, const std::string& format) {
  const Deck deck = load_deck(args.deck, args.sets);
  prepare_output_dir(out_dir, /*overwrite=*/true, /*resume=*/false);
  const MeshedDevice meshed = mesh_device(deck);
  write_mesh_outputs(out_dir, meshed);
  export_mesh(out_dir, meshed.mesh, format);
  return kDone;
}

}  // namespace tessera::app
