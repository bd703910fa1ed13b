// SPDX-License-Identifier: GPL-3.0-or-later
// The [device] table and the [[region]] array, and the helpers the other
// array readers share.
#include <filesystem>
#include <utility>

#include "io/detail/deck_box.hpp"
#include "io/detail/deck_materials.hpp"
#include "io/detail/deck_prism.hpp"
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_suggest.hpp"

namespace tessera::io_detail {

std::string element_label(const std::string& array_key, const toml::table& element) {
  std::string label = "[[" + array_key + "]]";
  if (const auto* name = element.get_as<std::string>("name")) label += " '" + name->get() + "'";
  return label;
}

const Region* find_region(const DeviceSpec& spec, const std::string& name) {
  for (const Region& region : spec.regions) {
    if (region.name == name) return &region;
  }
  return nullptr;
}

std::vector<std::string> region_names(const DeviceSpec& spec) {
  std::vector<std::string> names;
  for (const Region& region : spec.regions) names.push_back(region.name);
  return names;
}

bool region_is_complete(const DeviceDraft& draft, const Region& region) {
  return draft.incomplete_regions.count(region.name) == 0 &&
         draft.incomplete_materials.count(region.material) == 0;
}

std::string describe_location(const Location& where) {
  if (!where.override_key.empty()) return "--set " + where.override_key;
  return "line " + std::to_string(where.line);
}

bool check_unique_name(std::map<std::string, Location>& seen, const std::string& kind,
                       const std::string& name, const toml::node& node, DeckProblems& problems) {
  auto [first, inserted] = seen.emplace(name, problems.locate(node));
  if (inserted) return true;
  problems.add(node, "duplicate " + kind + " name '" + name + "' (first defined at " +
                         describe_location(first->second) + "); names must be unique");
  return false;
}

void report_empty_array(TableReader& root, const std::string& key, const std::string& noun,
                        const std::string& needs) {
  const toml::node* node = root.table().get(key);
  const bool absent = node == nullptr;
  const bool empty = node != nullptr && node->is_array() && node->as_array()->empty();
  if (!absent && !empty) return;  // the wrong type is reported where it is read
  root.problems().add(absent ? static_cast<const toml::node&>(root.table()) : *node,
                      "the deck defines no " + noun + ": add a [[" + key + "]] " + needs);
}

void read_device_table(TableReader& root, const std::string& deck_path, DeviceDraft& draft) {
  draft.spec.name = std::filesystem::path(deck_path).stem().string();
  const toml::table* table = root.subtable("device");
  if (table == nullptr) return;
  TableReader device(root.values(), *table, root.child_name("device"));
  if (std::optional<std::string> name = device.string("name")) draft.spec.name = *name;
  device.number_into("temperature", draft.spec.temperature, Bound::positive);
  device.report_key_problems();
}

namespace {

/// Checks a region's material name, making sure a built-in one is in the
/// spec's materials. False (after a report) if the name is unknown.
bool use_material(TableReader& region, const std::string& material, DeviceDraft& draft) {
  if (draft.spec.materials.count(material) != 0) return true;
  if (is_known_material(material)) {
    draft.spec.materials.emplace(material, material_defaults(material));
    return true;
  }
  const std::vector<std::string> known = known_material_names(draft);
  region.problems().add(*region.find("material"),
                        region.describe("material") + ": unknown material '" + material + "'" +
                            did_you_mean(material, known) + " (known materials: " +
                            quoted_list(known) + "; define others in [materials.NAME])");
  return false;
}

}  // namespace

namespace {

/// A region's shape: its `box`, or its `prism` and the prism's bounding
/// box. Exactly one of the two keys must be given; nullopt after a report.
std::optional<std::pair<Box, std::optional<Prism>>> read_shape(TableReader& region) {
  region.require_one_of("box", "prism");
  const toml::node* box_node = region.find("box");
  const toml::node* prism_node = region.find("prism");
  if (box_node == nullptr && prism_node == nullptr) return std::nullopt;
  if (box_node != nullptr && prism_node != nullptr) {
    region.problems().add(
        *prism_node, region.describe("prism") + ": a region has either a box or a prism, not both");
    return std::nullopt;
  }
  if (box_node != nullptr) {
    const std::optional<Box> box = read_box(region, "box", BoxShape::solid, true);
    if (!box) return std::nullopt;
    return std::pair{*box, std::optional<Prism>{}};
  }
  const std::optional<Prism> prism = read_prism(region, "prism");
  if (!prism) return std::nullopt;
  return std::pair{prism->bounds(), prism};
}

/// The first prism's region and axis: build_plc extrudes every prism along
/// one axis, so a prism along another is reported where it is written.
struct FirstPrism {
  std::string region;
  int axis = -1;
};

void check_prism_axis(TableReader& region, const std::string& name, const Prism& prism,
                      FirstPrism& first) {
  if (first.axis < 0) {
    first = {name, prism.axis};
    return;
  }
  if (prism.axis == first.axis) return;
  const auto axis_name = [](int axis) { return std::string(1, char('x' + axis)); };
  region.problems().add(*region.find("prism"),
                        region.describe("prism") + ": extruded along " + axis_name(prism.axis) +
                            ", but region '" + first.region + "' is extruded along " +
                            axis_name(first.axis) +
                            "; mixed extrusion axes are not supported, all prisms must share one");
}

/// `priority`, an integer that fits an int (0 when absent or invalid).
int read_priority(TableReader& region) {
  const std::optional<long> priority = region.integer("priority");
  if (!priority) return 0;
  constexpr long kLimit = 1'000'000'000;
  if (*priority >= -kLimit && *priority <= kLimit) return static_cast<int>(*priority);
  region.problems().add(
      *region.find("priority"),
      region.describe("priority") + " must lie in [-1e9, 1e9], got " + std::to_string(*priority));
  return 0;
}

}  // namespace

void read_regions(TableReader& root, DeviceDraft& draft) {
  const std::vector<const toml::table*> tables = root.table_array("region");
  if (tables.empty())
    report_empty_array(root, "region", "region", "with name, material and box (or prism)");
  std::map<std::string, Location> seen;
  FirstPrism first_prism;
  for (const toml::table* table : tables) {
    TableReader region(root.values(), *table, element_label("region", *table));
    const std::optional<std::string> name = region.required_string("name");
    const std::optional<std::string> material = region.required_string("material");
    const auto shape = read_shape(region);
    const int priority = read_priority(region);
    region.report_key_problems();
    const bool material_ok = material && use_material(region, *material, draft);
    // A region without a name cannot be referred to, so nothing more to check.
    if (!name || !check_unique_name(seen, "region", *name, *region.find("name"), root.problems())) {
      draft.region_left_out = true;
      continue;
    }
    if (shape && shape->second) check_prism_axis(region, *name, *shape->second, first_prism);
    Region r{*name, material.value_or(""), shape ? shape->first : Box{},
             shape ? shape->second : std::nullopt, priority};
    draft.spec.regions.push_back(std::move(r));
    if (!material_ok || !shape) draft.incomplete_regions.insert(*name);
  }
}

}  // namespace tessera::io_detail
