// SPDX-License-Identifier: GPL-3.0-or-later
// [mesh] options of the boundary-first mesher (type = "boundary_first"):
// cell size limits, per region and in refinement boxes, and the doping
// criterion.
#include "io/detail/deck_box.hpp"
#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

namespace {

/// A size per axis: one number for all three, or [x, y, z]; all > 0.
std::optional<Vec3> read_sizes(const ValueReader& values, const toml::node& node,
                               const std::string& what) {
  if (const toml::array* a = node.as_array()) {
    if (a->size() != 3) {
      values.problems().add(node, what + " must be a number or [x, y, z]");
      return std::nullopt;
    }
    Vec3 out{};
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> v = values.number(*a->get(k), what, Bound::positive);
      if (!v) return std::nullopt;
      out[k] = *v;
    }
    return out;
  }
  const std::optional<double> v = values.number(node, what, Bound::positive);
  if (!v) return std::nullopt;
  return Vec3{*v, *v, *v};
}

void sizes_into(TableReader& reader, std::string_view key, Vec3& target) {
  if (const toml::node* node = reader.find(key))
    if (std::optional<Vec3> v = read_sizes(reader.values(), *node, reader.describe(key)))
      target = *v;
}

std::map<std::string, Vec3> read_region_sizes(TableReader& mesh) {
  std::map<std::string, Vec3> out;
  const toml::table* table = mesh.subtable("region_max_size");
  if (table == nullptr) return out;
  for (const auto& [key, node] : *table) {
    const std::string name(key.str());
    if (std::optional<Vec3> v =
            read_sizes(mesh.values(), node, "'" + name + "' in [mesh.region_max_size]"))
      out[name] = *v;
  }
  return out;
}

std::vector<RefinementBox> read_refinements(TableReader& mesh) {
  std::vector<RefinementBox> out;
  for (const toml::table* table : mesh.table_array("refine")) {
    TableReader reader(mesh.values(), *table, mesh.describe("refine"));
    RefinementBox r;
    const std::optional<Box> box = read_box(reader, "box", BoxShape::may_be_flat, true);
    const toml::node* sizes = reader.require("max_size");
    std::optional<Vec3> h;
    if (sizes) h = read_sizes(reader.values(), *sizes, reader.describe("max_size"));
    reader.report_key_problems();
    if (!box || !h) continue;
    out.push_back({*box, *h});
  }
  return out;
}

}  // namespace

CellOptions read_cell_options(TableReader& mesh) {
  CellOptions o;
  sizes_into(mesh, "max_size", o.max_size);
  sizes_into(mesh, "min_size", o.min_size);
  o.region_max_size = read_region_sizes(mesh);
  o.refine = read_refinements(mesh);
  mesh.number_into("doping_step", o.doping_step, Bound::non_negative);
  mesh.number_into("edge_clearance", o.edge_clearance, Bound::non_negative);
  return o;
}

}  // namespace tessera::io_detail
