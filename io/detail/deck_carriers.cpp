// SPDX-License-Identifier: GPL-3.0-or-later
// The model parameters of a material: per carrier (mobility models,
// lifetimes, Auger) and of the band gap (narrowing). Bounds keep each model
// finite: a zero saturation velocity or Lombardi delta would divide by zero.
#include "io/detail/deck_materials.hpp"

namespace tessera::io_detail {

namespace {

/// The reader of the sub-table `key` of `owner`, or nullopt if it is absent.
std::optional<TableReader> model_table(TableReader& owner, const std::string& key) {
  const toml::table* table = owner.subtable(key);
  if (table == nullptr) return std::nullopt;
  return TableReader(owner.values(), *table, owner.child_name(key));
}

void read_masetti(TableReader& carrier, MasettiParams& params) {
  std::optional<TableReader> reader = model_table(carrier, "masetti");
  if (!reader) return;
  reader->number_into("mu_max", params.mu_max, Bound::non_negative);
  reader->number_into("mu_min1", params.mu_min1, Bound::non_negative);
  reader->number_into("mu_min2", params.mu_min2, Bound::non_negative);
  reader->number_into("mu1", params.mu1, Bound::non_negative);
  reader->number_into("Pc", params.Pc, Bound::non_negative);
  reader->number_into("Cr", params.Cr, Bound::positive);
  reader->number_into("Cs", params.Cs, Bound::positive);
  reader->number_into("alpha", params.alpha);
  reader->number_into("beta", params.beta);
  reader->report_key_problems();
}

void read_caughey_thomas(TableReader& carrier, CaugheyThomasParams& params) {
  std::optional<TableReader> reader = model_table(carrier, "caughey_thomas");
  if (!reader) return;
  reader->number_into("mu_min", params.mu_min, Bound::non_negative);
  reader->number_into("mu_max", params.mu_max, Bound::non_negative);
  reader->number_into("Nref", params.Nref, Bound::positive);
  reader->number_into("alpha", params.alpha);
  reader->report_key_problems();
}

void read_lombardi(TableReader& carrier, LombardiParams& params) {
  std::optional<TableReader> reader = model_table(carrier, "lombardi");
  if (!reader) return;
  // B and delta divide the field in mu_ac and mu_sr: zero would make the
  // surface mobility vanish.
  reader->number_into("B", params.B, Bound::positive);
  reader->number_into("C", params.C, Bound::non_negative);
  reader->number_into("lambda", params.lambda);
  reader->number_into("delta", params.delta, Bound::positive);
  reader->report_key_problems();
}

void read_canali(TableReader& carrier, CanaliParams& params) {
  std::optional<TableReader> reader = model_table(carrier, "canali");
  if (!reader) return;
  reader->number_into("vsat", params.vsat, Bound::positive);
  reader->number_into("beta", params.beta, Bound::positive);
  reader->report_key_problems();
}

}  // namespace

void read_carrier(TableReader& material, const std::string& key, CarrierParams& params) {
  std::optional<TableReader> reader = model_table(material, key);
  if (!reader) return;
  reader->number_into("mu_constant", params.mu_constant, Bound::non_negative);
  reader->number_into("tau_srh", params.tau_srh, Bound::positive);
  reader->number_into("srh_nref", params.srh_nref, Bound::positive);
  reader->number_into("auger", params.auger, Bound::non_negative);
  read_masetti(*reader, params.masetti);
  read_caughey_thomas(*reader, params.caughey_thomas);
  read_lombardi(*reader, params.lombardi);
  read_canali(*reader, params.canali);
  reader->report_key_problems();
}

void read_slotboom(TableReader& material, SlotboomParams& params) {
  std::optional<TableReader> reader = model_table(material, "slotboom");
  if (!reader) return;
  reader->number_into("E0", params.E0, Bound::non_negative);
  reader->number_into("Nref", params.Nref, Bound::positive);  // inside a logarithm
  reader->number_into("C", params.C, Bound::non_negative);    // inside a square root
  reader->report_key_problems();
}

}  // namespace tessera::io_detail
