// SPDX-License-Identifier: GPL-3.0-or-later
// [[interface]]: settings of the interface between two regions. Today that
// is a fixed charge; further settings join InterfaceSettings.
#include <algorithm>
#include <array>

#include "io/detail/deck_box.hpp"
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_suggest.hpp"

namespace tessera::io_detail {

namespace {

using RegionPair = std::array<std::string, 2>;

/// The names in `regions = ["a", "b"]` that are regions of the device;
/// nullopt after a report.
std::optional<RegionPair> read_region_names(TableReader& reader, const DeviceDraft& draft) {
  const toml::node* node = reader.require("regions");
  if (node == nullptr) return std::nullopt;
  const std::string what = reader.describe("regions");
  const toml::array* array = node->as_array();
  if (array == nullptr || array->size() != 2) {
    const std::string got =
        array ? "an array of " + std::to_string(array->size()) + " values" : describe_type(*node);
    reader.problems().add(*node,
                          what + ": expected the names of two regions [\"a\", \"b\"], got " + got);
    return std::nullopt;
  }
  RegionPair names;
  bool known = true;
  const std::vector<std::string> defined = region_names(draft.spec);
  for (std::size_t i = 0; i < 2; ++i) {
    std::optional<std::string> name = reader.values().string(*array->get(i), what);
    if (name && find_region(draft.spec, *name) == nullptr) {
      reader.problems().add(*array->get(i), what + ": unknown region '" + *name + "'" +
                                                did_you_mean(*name, defined) +
                                                " (regions: " + quoted_list(defined) + ")");
      name.reset();
    }
    known = known && name.has_value();
    if (name) names[i] = *name;
  }
  if (!known) return std::nullopt;
  return names;
}

/// Two distinct regions whose boxes meet; nullopt after a report.
std::optional<RegionPair> read_region_pair(TableReader& reader, const DeviceDraft& draft) {
  const std::optional<RegionPair> names = read_region_names(reader, draft);
  if (!names) return std::nullopt;
  const toml::node& node = *reader.find("regions");
  const std::string what = reader.describe("regions");
  if ((*names)[0] == (*names)[1]) {
    reader.problems().add(node, what + ": both are '" + (*names)[0] +
                                    "'; an interface lies between two different regions");
    return std::nullopt;
  }
  const Region& a = *find_region(draft.spec, (*names)[0]);
  const Region& b = *find_region(draft.spec, (*names)[1]);
  if (region_is_complete(draft, a) && region_is_complete(draft, b) && !boxes_touch(a.box, b.box)) {
    reader.problems().add(node, what + ": regions '" + a.name + "' (" + describe_box(a.box) +
                                    ") and '" + b.name + "' (" + describe_box(b.box) +
                                    ") do not touch, so they have no interface");
    return std::nullopt;
  }
  return names;
}

/// Reports a pair of regions that an earlier [[interface]] already has, in
/// either order: two sets of settings for one interface would be ambiguous.
bool check_unique_pair(std::map<RegionPair, Location>& seen, const RegionPair& names,
                       TableReader& reader) {
  RegionPair key = names;
  std::sort(key.begin(), key.end());
  const toml::node& node = *reader.find("regions");
  auto [first, inserted] = seen.emplace(key, reader.problems().locate(node));
  if (inserted) return true;
  reader.problems().add(node, reader.describe("regions") + ": the interface between '" + names[0] +
                                  "' and '" + names[1] + "' is already set at " +
                                  describe_location(first->second) +
                                  "; give each pair of regions one [[interface]]");
  return false;
}

/// Everything an [[interface]] sets besides its regions; a new setting
/// is a field here, read in read_settings and stored in store_settings.
struct InterfaceSettings {
  double fixed_charge = 0;  ///< q/cm^2
};

InterfaceSettings read_settings(TableReader& reader) {
  InterfaceSettings settings;
  reader.number_into("fixed_charge", settings.fixed_charge);
  return settings;
}

void store_settings(const RegionPair& names, const InterfaceSettings& settings,
                    DeviceDraft& draft) {
  draft.spec.interface_charges.push_back(
      InterfaceCharge{names[0], names[1], settings.fixed_charge});
}

}  // namespace

void read_interfaces(TableReader& root, DeviceDraft& draft) {
  std::map<RegionPair, Location> seen;
  for (const toml::table* table : root.table_array("interface")) {
    TableReader reader(root.values(), *table, "[[interface]]");
    const std::optional<RegionPair> names = read_region_pair(reader, draft);
    // Read even without usable regions, so that the settings' own mistakes
    // show too; kept only for a valid pair that no earlier element has.
    const InterfaceSettings settings = read_settings(reader);
    reader.report_key_problems();
    if (names && check_unique_pair(seen, *names, reader)) store_settings(*names, settings, draft);
  }
}

}  // namespace tessera::io_detail
