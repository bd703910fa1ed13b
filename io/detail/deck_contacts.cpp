// SPDX-License-Identifier: GPL-3.0-or-later
// [[contact]]: named boxes whose intersection with a region boundary is the
// contact: the semiconductor boundary for an ohmic contact, the insulator
// boundary for a gate.
#include "io/detail/deck_box.hpp"
#include "io/detail/deck_gates.hpp"
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_words.hpp"

namespace tessera::io_detail {

namespace {

/// The regions of material kind `kind`. Nullopt when some region's box or
/// material is unknown (already reported), so the answer would be a guess.
std::optional<std::vector<const Region*>> regions_of_kind(const DeviceDraft& draft,
                                                          MaterialKind kind) {
  if (draft.region_left_out) return std::nullopt;
  std::vector<const Region*> regions;
  for (const Region& region : draft.spec.regions) {
    if (!region_is_complete(draft, region)) return std::nullopt;
    if (draft.spec.materials.at(region.material).kind == kind) regions.push_back(&region);
  }
  return regions;
}

bool touches_any(const Box& box, const std::vector<const Region*>& regions) {
  for (const Region* region : regions) {
    if (boxes_touch(box, region->box)) return true;
  }
  return false;
}

std::string describe_regions(const std::vector<const Region*>& regions) {
  std::string text;
  for (const Region* region : regions) {
    text += (text.empty() ? "" : "; ") + ("'" + region->name + "' at ") + describe_box(region->box);
  }
  return text.empty() ? "none" : text;
}

/// An ohmic contact lies on a semiconductor and a gate on an insulator;
/// when a contact misses its own kind but touches the other, the hint says
/// which type it probably meant.
void check_touches_its_region(TableReader& contact, const std::string& name, const Box& box,
                              ContactKind kind, const DeviceDraft& draft) {
  const bool gate = kind == ContactKind::gate;
  const MaterialKind wanted = gate ? MaterialKind::insulator : MaterialKind::semiconductor;
  const MaterialKind other = gate ? MaterialKind::semiconductor : MaterialKind::insulator;
  const std::optional<std::vector<const Region*>> regions = regions_of_kind(draft, wanted);
  const std::optional<std::vector<const Region*>> others = regions_of_kind(draft, other);
  if (!regions || !others || touches_any(box, *regions)) return;
  const std::string noun = gate ? "insulator" : "semiconductor";
  std::string message = "contact '" + name + "': its box (" + describe_box(box) + ") touches no " +
                        noun + " region (" + noun + " regions: " + describe_regions(*regions) + ")";
  if (touches_any(box, *others)) {
    message += gate ? "; a gate lies on an insulator: for a contact on the semiconductor, set "
                      "type = \"ohmic\""
                    : "; for a gate on the insulator, set type = \"gate\"";
  }
  contact.problems().add(*contact.find("box"), message);
}

std::optional<ContactKind> read_kind(TableReader& contact) {
  return read_word(contact, "type", contact_type_words, ContactKind::ohmic);
}

}  // namespace

void read_contacts(TableReader& root, DeviceDraft& draft) {
  const std::vector<const toml::table*> tables = root.table_array("contact");
  if (tables.empty()) report_empty_array(root, "contact", "contact", "with name and box");
  std::map<std::string, Location> seen;
  for (const toml::table* table : tables) {
    TableReader contact(root.values(), *table, element_label("contact", *table));
    const std::optional<std::string> name = contact.required_string("name");
    const std::optional<ContactKind> kind = read_kind(contact);
    const std::optional<Box> box = read_box(contact, "box", BoxShape::may_be_flat, true);
    const std::optional<double> work_function = read_work_function(contact, kind, draft);
    contact.report_key_problems();
    if (!name ||
        !check_unique_name(seen, "contact", *name, *contact.find("name"), root.problems())) {
      continue;
    }
    if (box && kind) check_touches_its_region(contact, *name, *box, *kind, draft);
    // Kept even without a box, so that sweeps naming it are not misreported.
    draft.spec.contacts.push_back(Contact{*name, kind.value_or(ContactKind::ohmic),
                                          box.value_or(Box{}), work_function.value_or(0)});
  }
}

}  // namespace tessera::io_detail
