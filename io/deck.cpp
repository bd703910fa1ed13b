// SPDX-License-Identifier: GPL-3.0-or-later
// load_deck: parse, apply --set overrides, resolve parameters, then read and
// check every section, collecting all problems before throwing them at once.
#include <filesystem>
#include <fstream>
#include <optional>

#include <toml++/toml.h>

#include "io/deck.hpp"
#include "io/detail/deck_overrides.hpp"
#include "io/detail/deck_parameters.hpp"
#include "io/detail/deck_plausibility.hpp"
#include "io/detail/deck_problems.hpp"
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_study.hpp"

namespace tessera {

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

/// The deck's TOML tree, or nullopt after reporting why it cannot be read.
std::optional<toml::table> parse_deck_file(const std::string& path,
                                           io_detail::DeckProblems& problems) {
  // Checked before opening: opening a FIFO would wait for a writer forever.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    problems.add(io_detail::Location{},
                 "not a regular file (a directory, FIFO or device); give the deck's file");
    return std::nullopt;
  }
  constexpr std::uintmax_t kMaxDeckBytes = 16u << 20;
  if (!ec && std::filesystem::exists(status) &&
      std::filesystem::file_size(path, ec) > kMaxDeckBytes) {
    problems.add(io_detail::Location{}, "larger than 16 MiB; a deck is a text file of a few kB");
    return std::nullopt;
  }
  if (!std::ifstream(path)) {
    problems.add(io_detail::Location{}, "cannot open the deck file for reading");
    return std::nullopt;
  }
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& error) {
    const toml::source_position& begin = error.source().begin;
    problems.add(
        io_detail::Location{{}, static_cast<int>(begin.line), static_cast<int>(begin.column)},
        "TOML syntax error: " + std::string(error.description()));
    return std::nullopt;
  }
}

/// Reads every section, in the order that lets each check its references
/// against the sections before it.
Deck read_sections(const toml::table& root_table, const io_detail::ValueReader& values,
                   const std::string& path) {
  using namespace io_detail;
  TableReader root(values, root_table, std::string(kTopLevelName));
  root.find("parameters");  // resolved before the sections, see load_deck
  DeviceDraft draft;
  read_device_table(root, path, draft);
  read_materials(root, draft);
  read_regions(root, draft);
  read_doping(root, draft);
  read_contacts(root, draft);
  read_interfaces(root, draft);
  Deck deck;
  deck.path = path;
  deck.mesh = read_mesh(root);
  deck.adapt = read_mesh_adapt(root, deck.mesh, draft.spec);
  deck.physics = read_physics(root);
  deck.solver = read_solver(root);
  deck.output = read_output(root);
  deck.sweeps = read_sweeps(root, draft.spec);
  // Read by `tessera run` and `check` too, so that a bad study is found
  // by `check` before `tessera study` starts any variant.
  deck.study = read_study(root, draft.spec, deck.sweeps);
  root.report_key_problems();
  deck.device = std::move(draft.spec);
  return deck;
}

}  // namespace

DeckError::DeckError(std::vector<std::string> problems_found)
    : InputError(join_lines(problems_found)), problems(std::move(problems_found)) {}

Deck load_deck(const std::string& path, const std::vector<std::string>& overrides) {
  io_detail::DeckProblems problems(path);
  std::optional<toml::table> root = parse_deck_file(path, problems);
  if (!root) throw DeckError(problems.formatted());
  io_detail::apply_overrides(*root, overrides, problems);
  // Parameters first: every other number may be an expression of them.
  const io_detail::ParameterValues parameters =
      io_detail::resolve_parameters(root->get("parameters"), problems);
  const io_detail::ValueReader values(problems, parameters);
  Deck deck = read_sections(*root, values, path);
  deck.device.parameters = parameters.values;
  if (problems.empty()) io_detail::check_plausibility(*root, deck, problems);
  if (!problems.empty()) throw DeckError(problems.formatted());
  deck.warnings = problems.formatted_warnings();
  return deck;
}

}  // namespace tessera
