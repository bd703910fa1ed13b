// SPDX-License-Identifier: GPL-3.0-or-later
// Replays the inputs the fuzzers found (tests/fuzz_regressions/, kept by
// scripts/fuzz) in the default build: each deck must load, or be refused
// with a typed InputError; nothing else may escape, and under the
// sanitizer build (scripts/sanitize) nothing may crash or report. The
// deck_to_mesh cases also go through that harness's bounded meshing.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <vector>

#include "fuzz/deck_mesh.hpp"
#include "io/deck.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

/// The kept inputs of one harness, sorted; none (and no folder) is fine.
std::vector<fs::path> regression_inputs(const std::string& target) {
  const fs::path dir = fs::path(TESSERA_SOURCE_DIR) / "tests" / "fuzz_regressions" / target;
  std::vector<fs::path> inputs;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().filename() != "README.md")
      inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

/// Runs `replay` on every input; a non-InputError exception fails the test
/// (a crash or sanitizer report ends it, which fails it too).
template <class Replay>
void expect_typed_outcomes(const std::string& target, Replay replay) {
  const std::vector<fs::path> inputs = regression_inputs(target);
  if (inputs.empty()) GTEST_SKIP() << "no kept inputs in tests/fuzz_regressions/" << target;
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.filename().string());
    try {
      replay(input.string());
    } catch (const InputError&) {
      // the documented answer to a bad deck
    } catch (const std::exception& error) {
      ADD_FAILURE() << "untyped exception: " << error.what();
    } catch (...) {
      ADD_FAILURE() << "exception not derived from std::exception";
    }
  }
}

TEST(FuzzRegressions, DeckReaderInputsLoadOrThrowInputError) {
  expect_typed_outcomes("deck_reader", [](const std::string& path) {
    const Deck deck = load_deck(path);
    deck.device.validate();
  });
}

TEST(FuzzRegressions, DeckToMeshInputsMeshOrThrowInputError) {
  expect_typed_outcomes("deck_to_mesh", [](const std::string& path) { fuzz::deck_to_mesh(path); });
}

}  // namespace
}  // namespace tessera
