// SPDX-License-Identifier: GPL-3.0-or-later
// [physics]: which models the equations use. Their parameters are per
// material, in [materials.NAME].
#include <utility>

#include "io/detail/deck_sections.hpp"
#include "io/detail/deck_words.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kRecombinationModels{"srh", "auger"};

/// Sets `target` from the word under `key`; an absent key keeps it, so the
/// defaults stay those of PhysicsOptions.
template <typename Value>
void choice_into(TableReader& physics, std::string_view key, const Words<Value>& words,
                 Value& target) {
  if (std::optional<Value> value = read_word(physics, key, words, target)) target = *value;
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
  choice_into(physics, "mobility", mobility_words, options.mobility);
  choice_into(physics, "surface_mobility", surface_mobility_words, options.surface_mobility);
  choice_into(physics, "surface_field", surface_field_words, options.surface_field);
  choice_into(physics, "high_field", high_field_words, options.high_field);
  choice_into(physics, "driving_force", driving_force_words, options.driving_force);
  read_recombination(physics, options);
  if (std::optional<bool> dependent = physics.boolean("srh_doping_dependent")) {
    options.srh_doping_dependent = *dependent;
  }
  choice_into(physics, "bandgap_narrowing", bandgap_narrowing_words, options.bandgap_narrowing);
  physics.report_key_problems();
  return options;
}

}  // namespace tessera::io_detail
