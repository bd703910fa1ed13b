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

int mesh_command(const CommonArgs& args, const std::string& out_dir) {
  const Deck deck = load_deck(args.deck, args.sets);
  prepare_output_dir(out_dir, /*overwrite=*/true, /*resume=*/false);
  const MeshedDevice meshed = mesh_device(deck);
  write_mesh_outputs(out_dir, meshed);
  return kDone;
}

}  // namespace tessera::app
