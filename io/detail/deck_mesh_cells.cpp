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

/// between = ["a", "b"]: two region names or materials.
std::optional<std::array<std::string, 2>> read_between(TableReader& reader) {
  const toml::node* node = reader.require("between");
  if (node == nullptr) return std::nullopt;
  const toml::array* a = node->as_array();
  std::array<std::string, 2> out;
  bool ok = a && a->size() == 2;
  for (size_t k = 0; ok && k < 2; ++k) {
    const auto* s = a->get(k)->as_string();
    ok = s != nullptr;
    if (ok) out[k] = s->get();
  }
  if (!ok || out[0] == out[1]) {
    reader.problems().add(*node, reader.describe("between") +
                                     ": expected two different region names or materials "
                                     "[\"a\", \"b\"]");
    return std::nullopt;
  }
  return out;
}

/// distances = [...], or first (with ratio, default 1.5, and count).
std::optional<std::vector<double>> read_layer_distances(TableReader& reader) {
  if (const toml::array* list = reader.array("distances")) {
    std::vector<double> out;
    for (const toml::node& node : *list)
      if (auto d = reader.values().number(node, reader.describe("distances"), Bound::positive))
        out.push_back(*d);
      else
        return std::nullopt;
    for (size_t k = 1; k < out.size(); ++k)
      if (!(out[k] > out[k - 1])) {
        reader.problems().add(*reader.find("distances"),
                              reader.describe("distances") + " must increase");
        return std::nullopt;
      }
    if (!out.empty()) return out;
  }
  reader.require_one_of("distances", "first");
  const std::optional<double> first = reader.number("first", Bound::positive);
  double ratio = 1.5;
  reader.number_into("ratio", ratio, Bound::at_least_one);
  const std::optional<int> count = reader.integer_in("count", 1, 1000);
  if (!first) return std::nullopt;
  if (!count) {
    reader.problems().add(*reader.find("first"),
                          reader.describe("first") + " needs 'count' (the number of layers)");
    return std::nullopt;
  }
  return geometric_layers(*first, ratio, *count);
}

/// [[mesh.layer]] tables; `layers = false` keeps them read (checked) but
/// unused, so one deck runs with and without layers.
std::vector<LayerOptions> read_layers(TableReader& mesh) {
  std::vector<LayerOptions> out;
  const std::vector<const toml::table*> tables = mesh.table_array("layer");
  for (const toml::table* table : tables) {
    TableReader reader(mesh.values(), *table, mesh.describe("layer"));
    const auto between = read_between(reader);
    const std::optional<std::string> side = reader.string("side");
    const auto distances = read_layer_distances(reader);
    const std::optional<bool> full = reader.boolean("require_full_stacks");
    reader.report_key_problems();
    if (!between || !distances) continue;
    LayerOptions o{*between, side.value_or((*between)[0]), *distances, full.value_or(false)};
    if (o.side != o.between[0] && o.side != o.between[1]) {
      reader.problems().add(*reader.find("side"),
                            reader.describe("side") + ": '" + o.side + "' is not one of 'between'");
      continue;
    }
    out.push_back(std::move(o));
  }
  const std::optional<bool> on = mesh.boolean("layers");
  if (on.value_or(true)) {
    if (on && tables.empty())
      mesh.problems().add(*mesh.find("layers"),
                          mesh.describe("layers") + " = true needs at least one [[mesh.layer]]");
    return out;
  }
  return {};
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
  o.layers = read_layers(mesh);
  return o;
}

}  // namespace tessera::io_detail
