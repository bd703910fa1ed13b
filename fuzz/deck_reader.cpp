// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: arbitrary bytes as a TOML deck through load_deck.
// A typed InputError (DeckError, IoError, GeometryError, MeshError) is the
// reader's documented answer to a bad deck; anything else escaping it (any
// other exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstdint>

#include "fuzz/deck_file.hpp"
#include "io/deck.hpp"
#include "io/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = tessera::fuzz::write_deck(data, size);
  try {
    const tessera::Deck deck = tessera::load_deck(path);
    // What `tessera check` does next: a deck that loads must validate or
    // say why with a GeometryError.
    deck.device.validate();
  } catch (const tessera::InputError&) {
  }
  return 0;
}
