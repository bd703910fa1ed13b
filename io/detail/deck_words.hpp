// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The words of the deck's enumerated keys, each with the value it selects:
// one table per key, which the deck reader reads and the reports write
// back, so that every word is spelled once (docs/deck.md lists them, and
// tests/io/deck_words_test.cpp checks that it lists each).
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "device/device.hpp"
#include "io/detail/deck_table.hpp"
#include "mesher/mesher.hpp"
#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera::io_detail {

/// The words a key allows, each with the value it selects.
template <typename Value>
using Words = std::vector<std::pair<std::string, Value>>;

// Each table is read at run time only, never by another static
// initializer, so no order of initialization can show it empty.
/// [physics] mobility
inline const Words<MobilityModel> mobility_words{{"constant", MobilityModel::constant},
                                                 {"masetti", MobilityModel::masetti},
                                                 {"caughey_thomas", MobilityModel::caughey_thomas}};
/// [physics] surface_mobility
inline const Words<SurfaceMobility> surface_mobility_words{{"none", SurfaceMobility::none},
                                                           {"lombardi", SurfaceMobility::lombardi}};
/// [physics] surface_field
inline const Words<SurfaceField> surface_field_words{
    {"interface_normal", SurfaceField::interface_normal}, {"transverse", SurfaceField::transverse}};
/// [physics] high_field
inline const Words<HighFieldMobility> high_field_words{{"none", HighFieldMobility::none},
                                                       {"canali", HighFieldMobility::canali}};
/// [physics] driving_force
inline const Words<DrivingForce> driving_force_words{{"field", DrivingForce::field},
                                                     {"quasi_fermi", DrivingForce::quasi_fermi}};
/// [physics] bandgap_narrowing
inline const Words<bool> bandgap_narrowing_words{{"none", false}, {"slotboom", true}};
/// [mesh] type
inline const Words<MeshType> mesh_type_words{{"tensor", MeshType::tensor},
                                             {"boundary_first", MeshType::boundary_first},
                                             {"file", MeshType::file}};
/// [solver] linear_solver
inline const Words<LinearMethod> linear_solver_words{{"direct", LinearMethod::direct},
                                                     {"iterative", LinearMethod::iterative},
                                                     {"auto", LinearMethod::automatic}};
/// [[contact]] type
inline const Words<ContactKind> contact_type_words{{"ohmic", ContactKind::ohmic},
                                                   {"gate", ContactKind::gate}};
/// [[doping]] species
inline const Words<DopingSpecies> doping_species_words{{"donor", DopingSpecies::donor},
                                                       {"acceptor", DopingSpecies::acceptor}};
/// [[doping]] profile
inline const Words<ProfileShape> doping_profile_words{{"uniform", ProfileShape::uniform},
                                                      {"gaussian", ProfileShape::gaussian},
                                                      {"erfc", ProfileShape::erfc}};

/// The words alone, in the table's order.
template <typename Value>
std::vector<std::string> words_of(const Words<Value>& words) {
  std::vector<std::string> out;
  for (const auto& [word, value] : words) out.push_back(word);
  return out;
}

/// The word that selects `value`. Every value of an enum has its word, so
/// a value without one is a table left incomplete.
template <typename Value>
const std::string& word_for(const Words<Value>& words, Value value) {
  for (const auto& [word, v] : words)
    if (v == value) return word;
  throw std::logic_error("deck_words: a value without its word");
}

/// The value of the word under `key`: `fallback` when the key is absent,
/// nullopt (after a report) when the word is not one of `words`.
template <typename Value>
std::optional<Value> read_word(TableReader& table, std::string_view key, const Words<Value>& words,
                               Value fallback) {
  std::size_t fallback_index = 0;
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i].second == fallback) fallback_index = i;
  const std::optional<std::size_t> index = table.choice(key, words_of(words), fallback_index);
  if (!index) return std::nullopt;
  return words[*index].second;
}

/// The value of the word under `key`, which the table must have.
template <typename Value>
std::optional<Value> read_required_word(TableReader& table, std::string_view key,
                                        const Words<Value>& words) {
  const std::optional<std::size_t> index = table.required_choice(key, words_of(words));
  if (!index) return std::nullopt;
  return words[*index].second;
}

}  // namespace tessera::io_detail
