// SPDX-License-Identifier: GPL-3.0-or-later
// [[contact]]: named boxes whose intersection with the semiconductor
// boundary is the contact.
#include "io/detail/deck_box.hpp"
#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kContactTypes{"ohmic"};

/// The regions a contact could lie on. Nullopt when some region's box or
/// material is unknown (already reported), so the answer would be a guess.
std::optional<std::vector<const Region*>> semiconductor_regions(const DeviceDraft& draft) {
  if (draft.region_left_out) return std::nullopt;
  std::vector<const Region*> regions;
  for (const Region& region : draft.spec.regions) {
    if (draft.incomplete_regions.count(region.name) != 0 ||
        draft.incomplete_materials.count(region.material) != 0) {
      return std::nullopt;
    }
    if (draft.spec.materials.at(region.material).kind == MaterialKind::semiconductor) {
      regions.push_back(&region);
    }
  }
  return regions;
}

void check_touches_semiconductor(TableReader& contact, const std::string& name, const Box& box,
                                 const DeviceDraft& draft) {
  const std::optional<std::vector<const Region*>> regions = semiconductor_regions(draft);
  if (!regions) return;
  std::string semiconductors;
  for (const Region* region : *regions) {
    if (boxes_touch(box, region->box)) return;
    semiconductors += (semiconductors.empty() ? "" : "; ") + ("'" + region->name + "' at ") +
                      describe_box(region->box);
  }
  contact.problems().add(*contact.find("box"),
                         "contact '" + name + "': its box (" + describe_box(box) +
                             ") touches no semiconductor region (semiconductor regions: " +
                             (semiconductors.empty() ? "none" : semiconductors) + ")");
}

}  // namespace

void read_contacts(TableReader& root, DeviceDraft& draft) {
  const std::vector<const toml::table*> tables = root.table_array("contact");
  if (tables.empty()) report_empty_array(root, "contact", "contact", "with name and box");
  std::map<std::string, Location> seen;
  for (const toml::table* table : tables) {
    TableReader contact(root.values(), *table, element_label("contact", *table));
    const std::optional<std::string> name = contact.required_string("name");
    contact.choice("type", kContactTypes, 0);
    const std::optional<Box> box = read_box(contact, "box", BoxShape::may_be_flat, true);
    contact.report_key_problems();
    if (!name ||
        !check_unique_name(seen, "contact", *name, *contact.find("name"), root.problems())) {
      continue;
    }
    if (box) check_touches_semiconductor(contact, *name, *box, draft);
    // Kept even without a box, so that sweeps naming it are not misreported.
    draft.spec.contacts.push_back(Contact{*name, ContactKind::ohmic, box.value_or(Box{})});
  }
}

}  // namespace tessera::io_detail
