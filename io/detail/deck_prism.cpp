// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_prism.hpp"

#include <array>
#include <vector>

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kAxes{"x", "y", "z"};

std::optional<std::array<double, 2>> read_vertex(const ValueReader& values, const toml::node& node,
                                                 const std::string& what) {
  const toml::array* pair = node.as_array();
  if (pair == nullptr || pair->size() != 2) {
    const std::string got =
        pair ? "an array of " + std::to_string(pair->size()) + " values" : describe_type(node);
    values.problems().add(node, what + ": expected an array of two numbers [u, v], got " + got);
    return std::nullopt;
  }
  const std::optional<double> u = values.number(*pair->get(0), what + " (u)");
  const std::optional<double> v = values.number(*pair->get(1), what + " (v)");
  if (!u || !v) return std::nullopt;
  return std::array<double, 2>{*u, *v};
}

/// The polygon's vertices, then its shape checked as a whole.
std::optional<std::vector<std::array<double, 2>>> read_polygon(TableReader& prism) {
  const toml::node* node = prism.require("polygon");
  if (node == nullptr) return std::nullopt;
  const std::string what = prism.describe("polygon");
  const toml::array* array = node->as_array();
  if (array == nullptr) {
    prism.problems().add(
        *node, what + ": expected an array of [u, v] points, got " + describe_type(*node));
    return std::nullopt;
  }
  std::vector<std::array<double, 2>> polygon;
  bool complete = true;
  for (std::size_t k = 0; k < array->size(); ++k) {
    const auto vertex = read_vertex(prism.values(), *array->get(k),
                                    what + " (vertex " + std::to_string(k + 1) + ")");
    complete = complete && vertex.has_value();
    if (vertex) polygon.push_back(*vertex);
  }
  if (!complete) return std::nullopt;
  if (const std::string problem = simple_polygon_problem(polygon); !problem.empty()) {
    prism.problems().add(*node, what + " " + problem);
    return std::nullopt;
  }
  return polygon;
}

std::optional<std::array<double, 2>> read_range(TableReader& prism) {
  const toml::node* node = prism.require("range");
  if (node == nullptr) return std::nullopt;
  const std::string what = prism.describe("range");
  const std::optional<std::array<double, 2>> range = prism.values().pair(*node, what);
  if (!range) return std::nullopt;
  if (!((*range)[1] > (*range)[0])) {
    prism.problems().add(*node, what + " must have to > from, got [" + format_number((*range)[0]) +
                                    ", " + format_number((*range)[1]) + "]");
    return std::nullopt;
  }
  return range;
}

}  // namespace

std::optional<Prism> read_prism(TableReader& owner, const std::string& key) {
  const toml::table* table = owner.subtable(key);
  if (table == nullptr) return std::nullopt;
  TableReader reader(owner.values(), *table, owner.describe(key));
  const std::optional<std::size_t> axis = reader.required_choice("axis", kAxes);
  const auto polygon = read_polygon(reader);
  const auto range = read_range(reader);
  reader.report_key_problems();
  if (!axis || !polygon || !range) return std::nullopt;
  return Prism{static_cast<int>(*axis), *polygon, (*range)[0], (*range)[1]};
}

}  // namespace tessera::io_detail
