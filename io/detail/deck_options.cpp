// SPDX-License-Identifier: GPL-3.0-or-later
// [solver] and [output]: small tables of run settings.
#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

SolverOptions read_solver(TableReader& root) {
  SolverOptions options;
  const toml::table* table = root.subtable("solver");
  if (table == nullptr) return options;
  TableReader solver(root.values(), *table, root.child_name("solver"));
  if (std::optional<int> iterations = solver.integer_in("max_newton_iterations", 1, 10000))
    options.newton.max_iterations = *iterations;
  solver.number_into("current_tolerance", options.newton.current_relative, Bound::positive);
  if (std::optional<bool> reuse = solver.boolean("reuse_factorization"))
    options.newton.reuse_factorization = *reuse;
  if (std::optional<int> its = solver.integer_in("reuse_max_iterations", 1, 500))
    options.newton.reuse_max_iterations = *its;
  if (std::optional<std::size_t> linear =
          solver.choice("linear_solver", {"direct", "iterative"}, 0))
    options.newton.linear = static_cast<LinearMethod>(*linear);
  if (std::optional<int> levels = solver.integer_in("ilu_levels", 0, 8))
    options.newton.ilu_levels = *levels;
  if (std::optional<int> its = solver.integer_in("iterative_max_iterations", 1, 10000))
    options.newton.iterative_max_iterations = *its;
  solver.number_into("max_seconds_per_point", options.max_seconds_per_point, Bound::non_negative);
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
