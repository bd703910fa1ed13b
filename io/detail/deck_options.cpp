// SPDX-License-Identifier: GPL-3.0-or-later
// [solver] and [output]: small tables of run settings.
#include <algorithm>

#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_suggest.hpp"
#include "io/detail/deck_words.hpp"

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
  if (std::optional<bool> across = solver.boolean("reuse_across_points"))
    options.newton.reuse_across_solves = *across;
  if (std::optional<int> its = solver.integer_in("reuse_max_iterations", 1, 500))
    options.newton.reuse_max_iterations = *its;
  if (std::optional<LinearMethod> linear =
          read_word(solver, "linear_solver", linear_solver_words, LinearMethod::automatic))
    options.newton.linear = *linear;
  if (std::optional<int> from = solver.integer_in("iterative_from_unknowns", 1, 1000000000))
    options.newton.iterative_from_unknowns = *from;
  if (std::optional<double> blr = solver.number("blr_tolerance", Bound::non_negative)) {
    if (*blr < 1)
      options.newton.blr_tolerance = *blr;
    else
      solver.problems().add(*solver.find("blr_tolerance"),
                            solver.describe("blr_tolerance") +
                                ": must be below 1 (a relative dropping tolerance such as "
                                "1e-8; 0: full-rank LU)");
  }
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

namespace {

/// `fields = ["psi", "E", ...]`: those fields, each known and listed once,
/// in the order of node_field_names(); an empty list writes no fields.
void read_field_list(TableReader& output, const toml::array& list, OutputOptions& options) {
  const std::string what = output.describe("fields");
  const std::vector<std::string>& known = node_field_names();
  std::vector<bool> listed(known.size(), false);
  for (const toml::node& node : list) {
    const std::optional<std::size_t> field = output.values().choice(node, what, known);
    if (!field) continue;
    if (listed[*field])
      output.problems().add(node, what + ": '" + known[*field] + "' is listed twice");
    listed[*field] = true;
  }
  options.field_names.clear();
  for (std::size_t f = 0; f < known.size(); ++f)
    if (listed[f]) options.field_names.push_back(known[f]);
  options.fields = !options.field_names.empty();
}

/// A single word other than "all": one field name, which needs a list, or
/// a misspelling.
void report_field_word(TableReader& output, const toml::node& node, const std::string& word) {
  const std::vector<std::string>& known = node_field_names();
  const bool is_field = std::find(known.begin(), known.end(), word) != known.end();
  output.problems().add(node, output.describe("fields") + ": '" + word + "' is not allowed" +
                                  (is_field ? "; a list of fields is written [\"" + word + "\"]"
                                            : did_you_mean(word, {"all"})) +
                                  " (allowed: true, false, \"all\" or a list of " +
                                  quoted_list(known) + ")");
}

}  // namespace

OutputOptions read_output(TableReader& root) {
  OutputOptions options;
  const toml::table* table = root.subtable("output");
  if (table == nullptr) return options;
  TableReader output(root.values(), *table, root.child_name("output"));
  // true or "all": every field in VTU and results.h5; false: no VTU files,
  // results.h5 still with every field; a list: those fields in both.
  if (const toml::node* node = output.find("fields")) {
    if (const auto* flag = node->as_boolean()) {
      options.fields = flag->get();
    } else if (const auto* word = node->as_string()) {
      if (word->get() != "all") report_field_word(output, *node, word->get());
    } else if (const toml::array* list = node->as_array()) {
      read_field_list(output, *list, options);
    } else {
      output.problems().add(*node,
                            output.describe("fields") +
                                ": expected a boolean, \"all\" or a list of field names, got " +
                                describe_type(*node));
    }
  }
  output.report_key_problems();
  return options;
}

}  // namespace tessera::io_detail
