// SPDX-License-Identifier: GPL-3.0-or-later
// [[sweep]]: bias ramps of one contact, the others held.
#include "io/detail/deck_sweeps.hpp"

#include <algorithm>
#include <cmath>

#include "io/detail/deck_suggest.hpp"
#include "io/paths.hpp"

namespace tessera::io_detail {

bool check_contact(TableReader& reader, const std::string& what, const std::string& name,
                   const Location& where, const DeviceSpec& device) {
  std::vector<std::string> names;
  for (const Contact& contact : device.contacts) names.push_back(contact.name);
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  reader.problems().add(where, what + ": unknown contact '" + name + "'" +
                                   did_you_mean(name, names) + " (contacts: " + quoted_list(names) +
                                   ")");
  return false;
}

bool check_step(TableReader& reader, double start, double stop, double step) {
  const toml::node& node = *reader.find("step");
  if (step == 0) {
    reader.problems().add(node, reader.describe("step") + " must not be 0");
    return false;
  }
  if ((stop - start) * step < 0) {
    reader.problems().add(node, reader.describe("step") + " is " + format_number(step) +
                                    ", which leads away from stop: from start " +
                                    format_number(start) + " to stop " + format_number(stop) +
                                    " the step must be " + (step > 0 ? "negative" : "positive"));
    return false;
  }
  // Counted in double, before anything allocates or an int can overflow.
  const double points = std::floor(std::abs((stop - start) / step) + 1e-9) + 1;
  if (!(points <= kMaxSweepPoints)) {
    reader.problems().add(node, reader.describe("step") + " is " + format_number(step) +
                                    ", which makes " + format_number(points) +
                                    " points from start " + format_number(start) + " to stop " +
                                    format_number(stop) + "; a sweep has at most " +
                                    std::to_string(static_cast<long>(kMaxSweepPoints)));
    return false;
  }
  return true;
}

bool check_file_name(TableReader& reader, const std::string& name) {
  if (is_safe_file_name(name)) return true;
  reader.problems().add(*reader.find("name"), reader.describe("name") + ": '" + name +
                                                  "' names the output files, so it must be " +
                                                  safe_file_name_rule());
  return false;
}

namespace {

std::map<std::string, double> read_hold(TableReader& sweep, const std::string& swept,
                                        const DeviceSpec& device) {
  std::map<std::string, double> hold;
  const toml::table* table = sweep.subtable("hold");
  if (table == nullptr) return hold;
  const std::string what = sweep.describe("hold");
  for (auto&& [key, node] : *table) {
    const std::string contact(key.str());
    const Location where = sweep.problems().locate(key, node);
    std::optional<double> voltage = sweep.values().number(node, what + " '" + contact + "'");
    if (!check_contact(sweep, what, contact, where, device)) continue;
    if (contact == swept) {
      sweep.problems().add(
          where, what + ": '" + contact + "' is the swept contact; it cannot also be held");
      continue;
    }
    if (voltage) hold[contact] = *voltage;
  }
  return hold;
}

}  // namespace

std::vector<SweepSpec> read_sweeps(TableReader& root, const DeviceSpec& device) {
  std::vector<SweepSpec> sweeps;
  std::map<std::string, Location> seen;
  for (const toml::table* table : root.table_array("sweep")) {
    TableReader sweep(root.values(), *table, element_label("sweep", *table));
    SweepSpec spec;
    const std::optional<std::string> name = sweep.required_string("name");
    const std::optional<std::string> contact = sweep.required_string("contact");
    const std::optional<double> start = sweep.required_number("start");
    const std::optional<double> stop = sweep.required_number("stop");
    const std::optional<double> step = sweep.required_number("step");
    sweep.number_into("min_step", spec.min_step, Bound::positive);
    if (contact) {
      check_contact(sweep, sweep.describe("contact"), *contact,
                    sweep.problems().locate(*sweep.find("contact")), device);
    }
    spec.hold = read_hold(sweep, contact.value_or(""), device);
    read_outer(sweep, contact.value_or(""), device, spec);
    sweep.number_into("threshold_current", spec.threshold_current, Bound::positive);
    // How each point is solved: the coupled drift-diffusion system, or
    // thermal equilibrium (a MOS capacitor's quasi-static gate sweep).
    if (const auto solve = sweep.choice("solve", {"drift_diffusion", "equilibrium"}, 0))
      spec.equilibrium = *solve == 1;
    sweep.report_key_problems();
    if (start && stop && step && check_step(sweep, *start, *stop, *step) &&
        !spec.outer_values.empty()) {
      SweepSpec inner;
      inner.start = *start;
      inner.stop = *stop;
      inner.step = *step;
      const double total = static_cast<double>(sweep_values(inner).size()) *
                           static_cast<double>(spec.outer_values.size());
      if (total > kMaxSweepPoints)
        sweep.problems().add(sweep.table(), sweep.name() + ": " + format_number(total) +
                                                " points in all (outer values times inner "
                                                "points); a sweep has at most " +
                                                std::to_string(static_cast<long>(kMaxSweepPoints)));
    }
    if (name && check_file_name(sweep, *name))
      check_unique_name(seen, "sweep", *name, *sweep.find("name"), root.problems());
    spec.name = name.value_or("");
    spec.contact = contact.value_or("");
    spec.start = start.value_or(0);
    spec.stop = stop.value_or(0);
    spec.step = step.value_or(0);
    sweeps.push_back(spec);
  }
  return sweeps;
}

}  // namespace tessera::io_detail
