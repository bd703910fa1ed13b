// SPDX-License-Identifier: GPL-3.0-or-later
// The `outer` sweep of a [[sweep]]: another contact stepped through a list
// of voltages, the inner sweep run in full at each (e.g. Id–Vg curves at
// several drain voltages).
#include "io/detail/deck_sweeps.hpp"

namespace tessera::io_detail {

namespace {

const std::vector<std::string> kRampKeys{"start", "stop", "step"};

/// `values = [...]`: at least one voltage; nullopt after a report.
std::optional<std::vector<double>> read_values(TableReader& outer) {
  const toml::array* array = outer.array("values");
  if (array == nullptr) return std::nullopt;
  const std::string what = outer.describe("values");
  if (array->empty()) {
    outer.problems().add(*array, what + " is empty; list at least one voltage");
    return std::nullopt;
  }
  std::vector<double> values;
  for (const toml::node& node : *array) {
    if (std::optional<double> value = outer.values().number(node, what)) values.push_back(*value);
  }
  if (values.size() != array->size()) return std::nullopt;
  return values;
}

/// `start`, `stop`, `step`: the points of a ramp, by the inner sweep's rules
/// (the same sweep_values, so both kinds of sweep list the same points).
std::optional<std::vector<double>> read_ramp(TableReader& outer) {
  const std::optional<double> start = outer.required_number("start");
  const std::optional<double> stop = outer.required_number("stop");
  const std::optional<double> step = outer.required_number("step");
  if (!start || !stop || !step || !check_step(outer, *start, *stop, *step)) return std::nullopt;
  SweepSpec ramp;
  ramp.start = *start;
  ramp.stop = *stop;
  ramp.step = *step;
  return sweep_values(ramp);
}

/// The outer voltages, written one way or the other; nullopt after a report.
std::optional<std::vector<double>> read_outer_values(TableReader& outer) {
  const bool listed = outer.table().contains("values");
  bool ramp = false;
  for (const std::string& key : kRampKeys) ramp = ramp || outer.table().contains(key);
  if (listed && ramp) {
    for (const std::string& key : kRampKeys) outer.find(key);  // known keys, just misplaced
    outer.find("values");
    outer.problems().add(outer.table(), outer.name() +
                                            ": give either 'values' or 'start', 'stop' and "
                                            "'step', not both");
    return std::nullopt;
  }
  if (ramp) return read_ramp(outer);
  if (listed) return read_values(outer);
  outer.problems().add(outer.table(), outer.name() +
                                          " gives no voltages: add 'values = [...]' or 'start', "
                                          "'stop' and 'step'");
  return std::nullopt;
}

/// The outer contact must be a contact that the inner sweep neither sweeps
/// nor holds: the outer sweep sets its voltage.
bool check_outer_contact(TableReader& outer, const TableReader& sweep, const std::string& name,
                         const std::string& swept, const DeviceSpec& device) {
  const std::string what = outer.describe("contact");
  const Location where = outer.problems().locate(*outer.find("contact"));
  if (!check_contact(outer, what, name, where, device)) return false;
  if (name == swept) {
    outer.problems().add(where, what + ": '" + name +
                                    "' is the swept contact; the outer sweep must step another "
                                    "contact");
    return false;
  }
  const toml::table* hold = sweep.table().get_as<toml::table>("hold");
  if (hold != nullptr && hold->contains(name)) {
    outer.problems().add(where, what + ": '" + name +
                                    "' is also held; remove it from 'hold', the outer sweep "
                                    "sets its voltage");
    return false;
  }
  return true;
}

}  // namespace

void read_outer(TableReader& sweep, const std::string& swept, const DeviceSpec& device,
                SweepSpec& spec) {
  const toml::table* table = sweep.subtable("outer");
  if (table == nullptr) return;
  TableReader outer(sweep.values(), *table, sweep.child_name("outer"));
  const std::optional<std::string> contact = outer.required_string("contact");
  const bool contact_ok = contact && check_outer_contact(outer, sweep, *contact, swept, device);
  std::optional<std::vector<double>> values = read_outer_values(outer);
  outer.report_key_problems();
  if (!contact_ok || !values) return;
  spec.outer_contact = *contact;
  spec.outer_values = std::move(*values);
}

}  // namespace tessera::io_detail
