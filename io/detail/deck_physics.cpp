// SPDX-License-Identifier: GPL-3.0-or-later
// [physics]: which models the equations use. Their parameters are per
// material, in [materials.NAME].
#include <utility>

#include "io/detail/deck_sections.hpp"

namespace tessera::io_detail {

namespace {

/// The words a key allows, each with the value it selects.
template <typename Value>
using Words = std::vector<std::pair<std::string, Value>>;

const Words<MobilityModel> kMobilityModels{{"constant", MobilityModel::constant},
                                           {"masetti", MobilityModel::masetti},
                                           {"caughey_thomas", MobilityModel::caughey_thomas}};
const Words<SurfaceMobility> kSurfaceMobilities{{"none", SurfaceMobility::none},
                                                {"lombardi", SurfaceMobility::lombardi}};
const Words<SurfaceField> kSurfaceFields{{"interface_normal", SurfaceField::interface_normal},
                                         {"transverse", SurfaceField::transverse}};
const Words<HighFieldMobility> kHighFieldModels{{"none", HighFieldMobility::none},
                                                {"canali", HighFieldMobility::canali}};
const Words<DrivingForce> kDrivingForces{{"field", DrivingForce::field},
                                         {"quasi_fermi", DrivingForce::quasi_fermi}};
const Words<bool> kBandgapNarrowing{{"none", false}, {"slotboom", true}};

const std::vector<std::string> kRecombinationModels{"srh", "auger"};

/// Sets `target` from the word under `key`; an absent key keeps it, so the
/// defaults stay those of PhysicsOptions.
template <typename Value>
void choice_into(TableReader& physics, std::string_view key, const Words<Value>& words,
                 Value& target) {
  std::vector<std::string> allowed;
  std::size_t fallback = 0;
  for (std::size_t i = 0; i < words.size(); ++i) {
    allowed.push_back(words[i].first);
    if (words[i].second == target) fallback = i;
  }
  if (std::optional<std::size_t> index = physics.choice(key, allowed, fallback)) {
    target = words[*index].second;
  }
}

/// `recombination`: the models listed, each at most once. When the key is
/// absent the defaults stay.
void read_recombination(TableReader& physics, PhysicsOptions& options) {
  const toml::array* models = physics.array("recombination");
  if (models == nullptr) return;
  const std::string what = physics.describe("recombination");
  std::vector<bool> listed(kRecombinationModels.size(), false);
  for (const toml::node& node : *models) {
    const std::optional<std::size_t> model =
        physics.values().choice(node, what, kRecombinationModels);
    if (!model) continue;
    if (listed[*model]) {
      physics.problems().add(node, what + ": '" + kRecombinationModels[*model] +
                                       "' is listed twice; list each model once");
    }
    listed[*model] = true;
  }
  options.srh = listed[0];
  options.auger = listed[1];
}

}  // namespace

PhysicsOptions read_physics(TableReader& root) {
  PhysicsOptions options;
  const toml::table* table = root.subtable("physics");
  if (table == nullptr) return options;
  TableReader physics(root.values(), *table, root.child_name("physics"));
  choice_into(physics, "mobility", kMobilityModels, options.mobility);
  choice_into(physics, "surface_mobility", kSurfaceMobilities, options.surface_mobility);
  choice_into(physics, "surface_field", kSurfaceFields, options.surface_field);
  choice_into(physics, "high_field", kHighFieldModels, options.high_field);
  choice_into(physics, "driving_force", kDrivingForces, options.driving_force);
  read_recombination(physics, options);
  if (std::optional<bool> dependent = physics.boolean("srh_doping_dependent")) {
    options.srh_doping_dependent = *dependent;
  }
  choice_into(physics, "bandgap_narrowing", kBandgapNarrowing, options.bandgap_narrowing);
  physics.report_key_problems();
  return options;
}

}  // namespace tessera::io_detail
