// SPDX-License-Identifier: GPL-3.0-or-later
// [materials.NAME]: overrides of a built-in material's parameters, or a new
// material started from a built-in `base`.
#include "io/detail/deck_materials.hpp"

#include <algorithm>

#include "io/detail/deck_suggest.hpp"

namespace tessera::io_detail {

std::vector<std::string> builtin_material_names() {
  // device/ has no list of its materials, so the candidates are named here
  // and confirmed with is_known_material().
  std::vector<std::string> names;
  for (const char* name : {"Si", "SiO2"}) {
    if (is_known_material(name)) names.emplace_back(name);
  }
  return names;
}

std::vector<std::string> known_material_names(const DeviceDraft& draft) {
  std::vector<std::string> names = builtin_material_names();
  for (const auto& [name, material] : draft.spec.materials) names.push_back(name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

namespace {

/// The material that [materials.NAME] modifies: its `base`, or the built-in
/// material of the same name. Nullopt after a report if there is none.
std::optional<Material> starting_material(TableReader& reader, const std::string& name) {
  const std::vector<std::string> builtins = builtin_material_names();
  if (const toml::node* base_node = reader.find("base")) {
    std::optional<std::string> base = reader.values().string(*base_node, reader.describe("base"));
    if (!base) return std::nullopt;
    if (is_known_material(*base)) return material_defaults(*base);
    reader.problems().add(*base_node, reader.describe("base") + ": '" + *base +
                                          "' is not a built-in material" +
                                          did_you_mean(*base, builtins) +
                                          " (built-in: " + quoted_list(builtins) + ")");
    return std::nullopt;
  }
  if (is_known_material(name)) return material_defaults(name);
  reader.problems().add(reader.table(),
                        "material '" + name + "' is not built in, so " + reader.name() +
                            " needs a `base` to start from (built-in: " + quoted_list(builtins) +
                            ")");
  return std::nullopt;
}

void read_material_parameters(TableReader& reader, Material& material) {
  reader.number_into("permittivity", material.permittivity, Bound::positive);
  reader.number_into("band_gap", material.band_gap, Bound::non_negative);
  reader.number_into("Nc", material.Nc, Bound::positive);
  reader.number_into("Nv", material.Nv, Bound::positive);
  if (std::optional<double> ni = reader.number("ni", Bound::positive)) material.ni = *ni;
  reader.number_into("trap_level", material.trap_level);
  // Any sign: some surfaces (hydrogenated diamond) have a negative affinity.
  reader.number_into("affinity", material.affinity);
  read_slotboom(reader, material.slotboom);
  read_carrier(reader, "electrons", material.electrons);
  read_carrier(reader, "holes", material.holes);
}

}  // namespace

void read_materials(TableReader& root, DeviceDraft& draft) {
  const toml::table* materials = root.subtable("materials");
  if (materials == nullptr) return;
  const std::string materials_name = root.child_name("materials");
  for (auto&& [key, node] : *materials) {
    const std::string name(key.str());
    const toml::table* table = node.as_table();
    if (table == nullptr) {
      root.problems().add(node, "'" + name + "' in " + materials_name +
                                    ": expected a table [materials." + name + "], got " +
                                    describe_type(node));
      draft.spec.materials[name].name = name;
      draft.incomplete_materials.insert(name);
      continue;
    }
    TableReader reader(root.values(), *table, "[materials." + name + "]");
    std::optional<Material> start = starting_material(reader, name);
    Material material = start.value_or(Material{});
    // Read the rest even without a start, so that its mistakes show too.
    read_material_parameters(reader, material);
    reader.report_key_problems();
    material.name = name;
    draft.spec.materials[name] = material;
    if (!start) draft.incomplete_materials.insert(name);
  }
}

}  // namespace tessera::io_detail
