// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The fuzzers' one bridge to load_deck, which reads decks from a path only
// (io/deck.hpp has no in-memory entry point): each input is written to one
// temporary file per process, rewritten for every input. Per process, so
// that libFuzzer's -jobs/-workers and several harnesses never share it.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace tessera::fuzz {

inline const std::string& deck_path() {
  static const std::string path = [] {
    // /dev/shm when present: no disk writes for millions of inputs.
    const char* dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    std::string p = std::string(dir) + "/tessera_fuzz_" + std::to_string(::getpid()) + ".toml";
    static std::string removed_at_exit;
    removed_at_exit = p;
    std::atexit([] { std::remove(removed_at_exit.c_str()); });
    return p;
  }();
  return path;
}

/// Writes the input as the deck file; aborts if it cannot (not a finding
/// about the library, but a fuzzer that silently tests nothing is worse).
inline const std::string& write_deck(const std::uint8_t* data, std::size_t size) {
  const std::string& path = deck_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

}  // namespace tessera::fuzz
