// SPDX-License-Identifier: GPL-3.0-or-later
// [mesh] and its per-axis tables [mesh.x], [mesh.y], [mesh.z].
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_words.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kAxisKeys{"x", "y", "z"};

std::vector<double> read_lines(TableReader& axis) {
  std::vector<double> lines;
  const toml::array* array = axis.array("lines");
  if (array == nullptr) return lines;
  for (const toml::node& node : *array) {
    if (std::optional<double> line = axis.values().number(node, axis.describe("lines"))) {
      lines.push_back(*line);
    }
  }
  return lines;
}

std::vector<AxisGrading> read_grading(TableReader& axis) {
  std::vector<AxisGrading> gradings;
  for (const toml::table* table : axis.table_array("grading")) {
    TableReader reader(axis.values(), *table, axis.describe("grading"));
    AxisGrading grading;
    const std::optional<double> at = reader.required_number("at");
    const std::optional<double> h = reader.required_number("h", Bound::positive);
    reader.number_into("ratio", grading.ratio, Bound::at_least_one);
    reader.report_key_problems();
    if (!at || !h) continue;
    grading.at = *at;
    grading.h = *h;
    gradings.push_back(grading);
  }
  return gradings;
}

/// zones = [{ from, to, max_spacing }]: a finer limit over an interval.
std::vector<AxisZone> read_zones(TableReader& axis) {
  std::vector<AxisZone> zones;
  for (const toml::table* table : axis.table_array("zones")) {
    TableReader reader(axis.values(), *table, axis.describe("zones"));
    const std::optional<double> from = reader.required_number("from");
    const std::optional<double> to = reader.required_number("to");
    const std::optional<double> h = reader.required_number("max_spacing", Bound::positive);
    reader.report_key_problems();
    if (!from || !to || !h) continue;
    if (!(*to > *from)) {
      reader.problems().add(reader.problems().locate(*reader.find("to")),
                            reader.describe("to") + " must be > 'from'");
      continue;
    }
    zones.push_back({*from, *to, *h});
  }
  return zones;
}

AxisOptions read_axis(TableReader& mesh, const std::string& key, const toml::table* table) {
  AxisOptions options;
  if (table == nullptr) return options;
  TableReader axis(mesh.values(), *table, mesh.child_name(key));
  if (std::optional<double> spacing = axis.required_number("max_spacing", Bound::positive)) {
    options.max_spacing = *spacing;
  }
  options.lines = read_lines(axis);
  options.grading = read_grading(axis);
  options.zones = read_zones(axis);
  axis.report_key_problems();
  return options;
}

}  // namespace

MesherOptions read_mesh(TableReader& root) {
  MesherOptions options;
  const toml::table* table = root.required_subtable("mesh");
  if (table == nullptr) return options;
  TableReader mesh(root.values(), *table, root.child_name("mesh"));
  options.type =
      read_word(mesh, "type", mesh_type_words, MeshType::tensor).value_or(MeshType::tensor);
  if (options.type == MeshType::tensor)
    for (std::size_t axis = 0; axis < kAxisKeys.size(); ++axis)
      options.axes[axis] =
          read_axis(mesh, kAxisKeys[axis], mesh.required_subtable(kAxisKeys[axis]));
  if (options.type == MeshType::boundary_first) {
    options.cells = read_cell_options(mesh);
    // Optional per-axis lines seed the root grid of cells.
    for (std::size_t axis = 0; axis < kAxisKeys.size(); ++axis)
      if (const toml::table* table = mesh.subtable(kAxisKeys[axis]))
        options.cells.grid[axis] = read_axis(mesh, kAxisKeys[axis], table);
  }
  if (options.type == MeshType::file) read_mesh_file_options(mesh, options);
  // A file mesh that fails the topology checks, a built one that is not
  // well fitted: used anyway (with a warning) instead of refused.
  if (const std::optional<bool> allow = mesh.boolean("allow_violations"))
    options.allow_violations = *allow;
  // A deliberate limit: the estimate of a deck past it is refused up front.
  mesh.number_into("max_nodes", options.max_nodes, Bound::positive);
  mesh.find("adapt");  // read by read_mesh_adapt, which knows the contacts
  mesh.report_key_problems();
  return options;
}

}  // namespace tessera::io_detail
