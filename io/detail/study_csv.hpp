// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The pieces every study table is made of (io/study_tables.cpp,
// io/study_mesh_error.cpp): curve cells found by column name, CSV cells
// and lines, the parameter columns.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "io/deck.hpp"
#include "io/study_results.hpp"

namespace tessera::io_detail {

inline std::optional<std::size_t> column(const CurveText& curve, const std::string& name) {
  const auto it = std::find(curve.columns.begin(), curve.columns.end(), name);
  if (it == curve.columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - curve.columns.begin());
}

inline std::optional<double> cell(const std::vector<std::string>& row, std::size_t i) {
  try {
    return std::stod(row.at(i));
  } catch (const std::exception&) {
    return std::nullopt;  // a cell that is not a number has no value
  }
}

/// Appends `name` to `columns` unless it is there already.
inline void add_column(std::vector<std::string>& columns, const std::string& name) {
  if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
}

/// A cell as CSV: quoted only if it holds a comma or a quote (a figure's
/// name might; numbers and values never do).
inline std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

inline std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_cell(cells[i]);
  return line + "\n";
}

inline std::vector<std::string> parameter_columns(const StudySpec& study) {
  std::vector<std::string> columns;
  for (const StudyParameter& p : study.parameters) columns.push_back(p.name);
  return columns;
}

}  // namespace tessera::io_detail
