// SPDX-License-Identifier: GPL-3.0-or-later
// [physics], [solver] and [output]: small tables of run settings.
#include <algorithm>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kMobilityModels{"constant", "masetti", "caughey_thomas"};
const std::vector<MobilityModel> kMobilityValues{MobilityModel::constant, MobilityModel::masetti,
                                                 MobilityModel::caughey_thomas};
const std::vector<std::string> kRecombinationModels{"srh"};

/// Whether `recombination` lists SRH; `fallback` when the key is absent.
bool read_srh(TableReader& physics, bool fallback) {
  const toml::array* models = physics.array("recombination");
  if (models == nullptr) return fallback;
  bool srh = false;
  for (const toml::node& node : *models) {
    std::optional<std::size_t> model =
        physics.values().choice(node, physics.describe("recombination"), kRecombinationModels);
    srh = srh || (model && kRecombinationModels[*model] == "srh");
  }
  return srh;
}

}  // namespace

PhysicsOptions read_physics(TableReader& root) {
  PhysicsOptions options;
  const toml::table* table = root.subtable("physics");
  if (table == nullptr) return options;
  TableReader physics(root.values(), *table, root.child_name("physics"));
  const auto fallback = static_cast<std::size_t>(
      std::find(kMobilityValues.begin(), kMobilityValues.end(), options.mobility) -
      kMobilityValues.begin());
  if (std::optional<std::size_t> model = physics.choice("mobility", kMobilityModels, fallback)) {
    options.mobility = kMobilityValues[*model];
  }
  options.srh = read_srh(physics, options.srh);
  physics.report_key_problems();
  return options;
}

SolverOptions read_solver(TableReader& root) {
  SolverOptions options;
  const toml::table* table = root.subtable("solver");
  if (table == nullptr) return options;
  TableReader solver(root.values(), *table, root.child_name("solver"));
  if (std::optional<long> iterations = solver.integer("max_newton_iterations", Bound::positive)) {
    options.newton.max_iterations = static_cast<int>(*iterations);
  }
  solver.number_into("current_tolerance", options.newton.current_relative, Bound::positive);
  if (std::optional<std::string> petsc = solver.string("petsc_options")) {
    options.petsc_options = *petsc;
  }
  solver.report_key_problems();
  return options;
}

OutputOptions read_output(TableReader& root) {
  OutputOptions options;
  const toml::table* table = root.subtable("output");
  if (table == nullptr) return options;
  TableReader output(root.values(), *table, root.child_name("output"));
  if (std::optional<bool> fields = output.boolean("fields")) options.fields = *fields;
  output.report_key_problems();
  return options;
}

}  // namespace tessera::io_detail
