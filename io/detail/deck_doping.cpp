// SPDX-License-Identifier: GPL-3.0-or-later
// [[doping]]: profiles that sum, each confined to a region (or every
// semiconductor) and at its peak inside a window box.
#include <algorithm>
#include <vector>

#include "io/detail/deck_box.hpp"
#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_suggest.hpp"
#include "io/detail/deck_words.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kAxes{"x", "y", "z"};

/// The region a profile names, if it exists and is a semiconductor; null
/// after a report otherwise (or silently, when the region itself is broken).
const Region* doping_region(TableReader& doping, const std::string& name,
                            const DeviceDraft& draft) {
  const toml::node& node = *doping.find("region");
  const Region* region = find_region(draft.spec, name);
  if (region == nullptr) {
    const std::vector<std::string> names = region_names(draft.spec);
    doping.problems().add(node, doping.describe("region") + ": unknown region '" + name + "'" +
                                    did_you_mean(name, names) + " (regions: " + quoted_list(names) +
                                    ")");
    return nullptr;
  }
  if (!region_is_complete(draft, *region)) return nullptr;
  const Material& material = draft.spec.materials.at(region->material);
  if (material.kind != MaterialKind::semiconductor) {
    doping.problems().add(node, doping.describe("region") + ": region '" + name + "' is " +
                                    region->material +
                                    ", not a semiconductor; only semiconductors are doped");
    return nullptr;
  }
  return region;
}

/// The smallest box holding every region whose box is known.
Box regions_bounds(const DeviceDraft& draft) {
  Box bounds;
  bool first = true;
  for (const Region& region : draft.spec.regions) {
    if (draft.incomplete_regions.count(region.name) != 0) continue;
    for (int axis = 0; axis < 3; ++axis) {
      bounds.lo[axis] =
          first ? region.box.lo[axis] : std::min(bounds.lo[axis], region.box.lo[axis]);
      bounds.hi[axis] =
          first ? region.box.hi[axis] : std::max(bounds.hi[axis], region.box.hi[axis]);
    }
    first = false;
  }
  return bounds;
}

}  // namespace

void read_doping(TableReader& root, DeviceDraft& draft) {
  for (const toml::table* table : root.table_array("doping")) {
    TableReader doping(root.values(), *table, "[[doping]]");
    DopingProfile profile;
    const Region* region = nullptr;
    if (std::optional<std::string> name = doping.string("region")) {
      profile.region = *name;
      region = doping_region(doping, *name, draft);
    }
    const std::optional<DopingSpecies> species =
        read_required_word(doping, "species", doping_species_words);
    const std::optional<ProfileShape> shape =
        read_word(doping, "profile", doping_profile_words, ProfileShape::uniform);
    const std::optional<double> peak = doping.required_number("peak", Bound::non_negative);
    const std::optional<Box> window = read_box(doping, "box", BoxShape::may_be_flat, false);
    const std::optional<std::size_t> axis = doping.choice("depth_axis", kAxes, 2);
    doping.number_into("depth", profile.depth, Bound::non_negative);
    doping.number_into("lateral", profile.lateral, Bound::non_negative);
    doping.report_key_problems();

    if (species) profile.species = *species;
    if (shape) profile.shape = *shape;
    if (peak) profile.peak = *peak;
    if (axis) profile.depth_axis = static_cast<int>(*axis);
    // Without a box the window is the whole region, or the whole device.
    profile.window = window ? *window : region ? region->box : regions_bounds(draft);
    draft.spec.doping.push_back(profile);
  }
}

}  // namespace tessera::io_detail
