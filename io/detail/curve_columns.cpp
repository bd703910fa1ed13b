// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/curve_columns.hpp"

#include <cstdio>
#include <stdexcept>

namespace tessera::detail {

std::vector<std::string> curve_columns(const std::vector<std::string>& contacts) {
  std::vector<std::string> columns;
  columns.reserve(2 * contacts.size() + 1);
  for (const auto& c : contacts) columns.push_back("V(" + c + ")");
  for (const auto& c : contacts) columns.push_back("I(" + c + ")");
  columns.push_back("newton_iterations");
  return columns;
}

std::vector<double> curve_row(const BiasPoint& point, std::size_t n_contacts) {
  if (point.voltages.size() != n_contacts || point.currents.size() != n_contacts) {
    throw std::invalid_argument("bias point " + std::to_string(point.index) + " has " +
                                std::to_string(point.voltages.size()) + " voltages and " +
                                std::to_string(point.currents.size()) + " currents for " +
                                std::to_string(n_contacts) + " contacts");
  }
  std::vector<double> row(point.voltages);
  row.insert(row.end(), point.currents.begin(), point.currents.end());
  row.push_back(point.newton_iterations);
  return row;
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

}  // namespace tessera::detail
