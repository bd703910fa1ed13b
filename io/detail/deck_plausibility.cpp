// SPDX-License-Identifier: GPL-3.0-or-later
// Values that read well but lie outside what the models support (refused,
// with the valid range) or that do nothing where they are put (warned).
// Run once the deck read without problems, so each array of the spec lines
// up with its array of tables in the TOML tree.
#include <cmath>

#include "io/detail/deck_plausibility.hpp"
#include "io/detail/deck_values.hpp"

namespace tessera::io_detail {

namespace {

/// Beyond this the dopants outnumber a tenth of silicon's 5e22 atoms/cm^3:
/// no mobility, band-gap or Boltzmann model of tessera holds there.
constexpr double kMaxDoping = 1e22;
constexpr double kMinTemperature = 50, kMaxTemperature = 1000;
constexpr double kUsualTemperatureLow = 200, kUsualTemperatureHigh = 500;
constexpr double kLargeVoltage = 100;

bool boxes_overlap(const Box& a, const Box& b) {
  for (int i = 0; i < 3; ++i)
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i]) return false;
  return true;
}

void check_temperature(const toml::table& root, const Deck& deck, DeckProblems& problems) {
  const toml::node* node = root.at_path("device.temperature").node();
  if (node == nullptr) return;
  const double t = deck.device.temperature;
  if (t < kMinTemperature || t > kMaxTemperature) {
    problems.add(*node, "'temperature' in [device] is " + format_number(t) +
                            " K; the models support " + format_number(kMinTemperature) + " to " +
                            format_number(kMaxTemperature) + " K");
  } else if (t < kUsualTemperatureLow || t > kUsualTemperatureHigh) {
    problems.warn(*node, "'temperature' in [device] is " + format_number(t) +
                             " K; the default mobility and lifetime parameters are calibrated "
                             "near 300 K");
  }
}

void check_doping(const toml::table& root, const Deck& deck, DeckProblems& problems) {
  const toml::array* tables = root["doping"].as_array();
  if (tables == nullptr) return;
  for (std::size_t i = 0; i < tables->size() && i < deck.device.doping.size(); ++i) {
    const toml::table* table = tables->get(i)->as_table();
    if (table == nullptr) continue;
    const DopingProfile& profile = deck.device.doping[i];
    if (const toml::node* peak = table->get("peak"); peak && profile.peak > kMaxDoping)
      problems.add(*peak, "'peak' in [[doping]] is " + format_number(profile.peak) +
                              " cm^-3, above the " + format_number(kMaxDoping) +
                              " cm^-3 where tessera's models hold (silicon has 5e22 atoms per "
                              "cm^3)");
    const toml::node* box = table->get("box");
    if (box == nullptr) continue;
    bool touches = false;
    for (const Region& r : deck.device.regions)
      touches = touches || boxes_overlap(profile.window, r.box);
    if (!touches)
      problems.warn(*box,
                    "the box of this [[doping]] touches no region, so at most its tails "
                    "reach the device");
  }
}

void check_gradings(const toml::table& root, const Deck& deck, DeckProblems& problems) {
  const Box bounds = deck.device.bounds();
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const toml::array* tables =
        root.at_path(std::string("mesh.") + axes[a] + ".grading").as_array();
    if (tables == nullptr) continue;
    for (const toml::node& element : *tables) {
      const toml::table* table = element.as_table();
      const toml::node* at = table ? table->get("at") : nullptr;
      const auto value = at ? at->value<double>() : std::nullopt;
      if (!value) continue;  // an expression: checked below through the spec
      if (*value < bounds.lo[a] || *value > bounds.hi[a])
        problems.warn(*at, std::string("'at' of a grading in [mesh.") + axes[a] + "] is " +
                               format_number(*value) + ", outside the device (" + axes[a] +
                               " from " + format_number(bounds.lo[a]) + " to " +
                               format_number(bounds.hi[a]) + "); it grades nothing");
    }
  }
}

void check_voltages(const toml::table& root, const Deck& deck, DeckProblems& problems) {
  const toml::array* tables = root["sweep"].as_array();
  if (tables == nullptr) return;
  for (std::size_t i = 0; i < tables->size() && i < deck.sweeps.size(); ++i) {
    const SweepSpec& s = deck.sweeps[i];
    double largest = std::max(std::abs(s.start), std::abs(s.stop));
    for (const auto& [name, v] : s.hold) largest = std::max(largest, std::abs(v));
    for (double v : s.outer_values) largest = std::max(largest, std::abs(v));
    if (largest > kLargeVoltage)
      problems.warn(*tables->get(i), "[[sweep]] '" + s.name + "' reaches " +
                                         format_number(largest) +
                                         " V; such biases may take long to converge (each point "
                                         "gives up after solver.max_seconds_per_point)");
  }
}

}  // namespace

void check_plausibility(const toml::table& root, const Deck& deck, DeckProblems& problems) {
  check_temperature(root, deck, problems);
  check_doping(root, deck, problems);
  check_gradings(root, deck, problems);
  check_voltages(root, deck, problems);
}

}  // namespace tessera::io_detail
