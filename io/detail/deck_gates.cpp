// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/deck_gates.hpp"

#include <cmath>

#include "io/detail/deck_suggest.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kGateMaterials{"n+poly", "p+poly", "metal"};
constexpr std::size_t kMetal = 2;

/// A work function and a gate material agree when they differ by less than
/// this (eV): far below kT, so a value copied with a few digits still agrees.
constexpr double kAgreement = 1e-3;

/// Where a polysilicon gate takes its band edges from: the material of the
/// first semiconductor region, as the deck left it.
struct PolySource {
  const Material* material = nullptr;  ///< null: there is no semiconductor region
  bool known = true;                   ///< false: a region before it came with a problem
};

PolySource poly_source(const DeviceDraft& draft) {
  if (draft.region_left_out) return {nullptr, false};
  for (const Region& region : draft.spec.regions) {
    if (!region_is_complete(draft, region)) return {nullptr, false};
    const Material& material = draft.spec.materials.at(region.material);
    if (material.kind == MaterialKind::semiconductor) return {&material, true};
  }
  return {};
}

/// An ohmic contact has no work function: each of the gate keys is a mistake.
void reject_gate_keys(TableReader& contact) {
  for (const char* key : {"work_function", "gate_material"}) {
    if (const toml::node* node = contact.find(key)) {
      contact.problems().add(*node, contact.describe(key) +
                                        ": only a gate has a work function; set type = "
                                        "\"gate\" or remove '" +
                                        key + "'");
    }
  }
}

/// The work function of an n+ or p+ polysilicon gate, checked against the
/// one the deck also gives, if any.
std::optional<double> poly_work_function_of(TableReader& contact, std::size_t gate_material,
                                            std::optional<double> given, const DeviceDraft& draft) {
  const std::string& word = kGateMaterials[gate_material];
  const PolySource source = poly_source(draft);
  if (!source.known) return std::nullopt;
  if (source.material == nullptr) {
    contact.problems().add(*contact.find("gate_material"),
                           contact.describe("gate_material") + ": '" + word +
                               "' takes its band edges from the first semiconductor region, but "
                               "the deck has none; give 'work_function' (eV) instead");
    return std::nullopt;
  }
  const double poly = poly_work_function(*source.material, gate_material == 0);
  if (given && std::fabs(*given - poly) > kAgreement) {
    contact.problems().add(*contact.find("work_function"),
                           contact.describe("work_function") + " is " + format_number(*given) +
                               " eV, but gate_material '" + word + "' gives " +
                               format_number(poly) + " eV (from material '" +
                               source.material->name + "'); give only one of them");
    return std::nullopt;
  }
  return given.value_or(poly);
}

}  // namespace

std::optional<double> read_work_function(TableReader& contact, std::optional<ContactKind> kind,
                                         const DeviceDraft& draft) {
  if (kind == ContactKind::ohmic) reject_gate_keys(contact);
  if (kind != ContactKind::gate) {
    contact.find("work_function");  // part of the schema whatever the type
    contact.find("gate_material");
    return std::nullopt;
  }
  const toml::node* given_node = contact.find("work_function");
  const toml::node* material_node = contact.find("gate_material");
  if (given_node == nullptr && material_node == nullptr) {
    contact.problems().add(contact.table(),
                           contact.name() +
                               " is a gate but has no work function: give 'work_function' (eV) "
                               "or 'gate_material' (" +
                               quoted_list(kGateMaterials) + ")");
    return std::nullopt;
  }
  // Both read before either can stop the checks, so both mistakes show.
  const std::optional<double> given = contact.number("work_function", Bound::positive);
  const std::optional<std::size_t> material = contact.choice("gate_material", kGateMaterials, 0);
  if ((given_node != nullptr && !given) || !material) return std::nullopt;
  if (material_node == nullptr) return given;
  if (*material != kMetal) return poly_work_function_of(contact, *material, given, draft);
  if (!given) {
    contact.problems().add(*material_node,
                           contact.describe("gate_material") +
                               ": a 'metal' gate has no built-in work function; add "
                               "'work_function' (eV)");
  }
  return given;
}

}  // namespace tessera::io_detail
