// SPDX-License-Identifier: GPL-3.0-or-later
// [study.quantity]: the current a study tabulates per variant, at one bias
// of one sweep (docs/deck.md).
#include <algorithm>

#include "io/detail/deck_study.hpp"
#include "io/detail/deck_suggest.hpp"
#include "io/detail/deck_sweeps.hpp"

namespace tessera::io_detail {

namespace {

const SweepSpec* find_sweep(TableReader& quantity, const std::string& name,
                            const std::vector<SweepSpec>& sweeps) {
  std::vector<std::string> names;
  for (const SweepSpec& s : sweeps) {
    if (s.name == name) return &s;
    names.push_back(s.name);
  }
  quantity.problems().add(*quantity.find("sweep"),
                          quantity.describe("sweep") + ": the deck has no sweep '" + name + "'" +
                              did_you_mean(name, names) + " (sweeps: " + quoted_list(names) + ")");
  return nullptr;
}

/// `at = {contact = V, ...}`; false after a report.
bool read_at(TableReader& quantity, const DeviceSpec& device, StudyQuantity& out) {
  const toml::table* at = quantity.required_subtable("at");
  if (at == nullptr) return false;
  const std::string what = quantity.describe("at");
  bool ok = true;
  for (auto&& [key, node] : *at) {
    const std::string contact(key.str());
    const std::optional<double> v = quantity.values().number(node, what + " '" + contact + "'");
    ok = check_contact(quantity, what, contact, quantity.problems().locate(key, node), device) &&
         v && ok;
    if (v) out.at[contact] = *v;
  }
  return ok;
}

/// The bias must pick one point: the swept voltage (interpolated along)
/// and a nested sweep's outer voltage.
bool check_at_covers(TableReader& quantity, const SweepSpec& sweep, const StudyQuantity& q) {
  for (const std::string& needed : {sweep.contact, sweep.outer_contact}) {
    if (needed.empty() || q.at.count(needed)) continue;
    quantity.problems().add(*quantity.find("at"), quantity.describe("at") +
                                                      " must give the voltage of '" + needed +
                                                      "', which sweep '" + sweep.name + "' steps");
    return false;
  }
  return true;
}

/// "I(drain)@V(drain)=0.05;V(gate)=1".
std::string default_name(const StudyQuantity& q) {
  std::string name = "I(" + q.contact + ")@";
  bool first = true;
  for (const auto& [contact, v] : q.at) {
    name += (first ? "" : ";") + std::string("V(") + contact + ")=" + format_number(v);
    first = false;
  }
  return name;
}

bool check_column_name(TableReader& quantity, const std::string& name) {
  const bool plain = !name.empty() && std::none_of(name.begin(), name.end(), [](char c) {
    return c == ',' || c == '"' || c == '\n' || c == '\r';
  });
  if (plain) return true;
  quantity.problems().add(*quantity.find("name"),
                          quantity.describe("name") +
                              " heads a column of figures.csv, so it must be non-empty and hold "
                              "no comma, quote or line break");
  return false;
}

}  // namespace

std::optional<StudyQuantity> read_study_quantity(TableReader& study, const DeviceSpec& device,
                                                 const std::vector<SweepSpec>& sweeps) {
  const toml::table* table = study.subtable("quantity");
  if (table == nullptr) return std::nullopt;
  TableReader quantity(study.values(), *table, study.child_name("quantity"));
  StudyQuantity out;
  const std::optional<std::string> sweep = quantity.required_string("sweep");
  const std::optional<std::string> contact = quantity.required_string("contact");
  const std::optional<std::string> name = quantity.string("name");
  bool ok = read_at(quantity, device, out);
  quantity.report_key_problems();
  const SweepSpec* spec = sweep ? find_sweep(quantity, *sweep, sweeps) : nullptr;
  if (contact)
    ok = check_contact(quantity, quantity.describe("contact"), *contact,
                       quantity.problems().locate(*quantity.find("contact")), device) &&
         ok;
  if (!spec || !contact || !ok || !check_at_covers(quantity, *spec, out)) return std::nullopt;
  out.sweep = *sweep;
  out.contact = *contact;
  out.swept_contact = spec->contact;
  out.name = name.value_or(default_name(out));
  if (name && !check_column_name(quantity, *name)) return std::nullopt;
  return out;
}

}  // namespace tessera::io_detail
