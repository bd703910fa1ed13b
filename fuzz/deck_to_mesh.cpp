// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: the path of `tessera mesh`, from deck to mesh: load
// the deck, validate the device, mesh it (tensor or boundary-first) and
// verify the mesh, with the deck's sizes bounded (fuzz/deck_mesh.hpp). A
// typed InputError is a legitimate answer; anything else is a finding.
#include <cstdint>

#include "fuzz/deck_file.hpp"
#include "fuzz/deck_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tessera::fuzz::deck_to_mesh(tessera::fuzz::write_deck(data, size));
  } catch (const tessera::InputError&) {
  }
  return 0;
}
