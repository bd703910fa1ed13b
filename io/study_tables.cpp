// SPDX-License-Identifier: GPL-3.0-or-later
// study.csv and figures.csv (docs/design.md, "study.csv and figures.csv"):
// every variant's curves and figures in one table each, the parameter
// columns first, so that a spreadsheet or pandas reads the study at once.
#include <algorithm>
#include <cmath>

#include "io/detail/curve_columns.hpp"
#include "io/io.hpp"

namespace tessera {

namespace {

bool same_voltage(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

std::optional<std::size_t> column(const CurveText& curve, const std::string& name) {
  const auto it = std::find(curve.columns.begin(), curve.columns.end(), name);
  if (it == curve.columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - curve.columns.begin());
}

std::optional<double> cell(const std::vector<std::string>& row, std::size_t i) {
  try {
    return std::stod(row.at(i));
  } catch (const std::exception&) {
    return std::nullopt;  // a cell that is not a number has no value
  }
}

/// Appends `name` to `columns` unless it is there already.
void add_column(std::vector<std::string>& columns, const std::string& name) {
  if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
}

/// A cell as CSV: quoted only if it holds a comma or a quote (a figure's
/// name might; numbers and values never do).
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_cell(cells[i]);
  return line + "\n";
}

std::vector<std::string> parameter_columns(const StudySpec& study) {
  std::vector<std::string> columns;
  for (const StudyParameter& p : study.parameters) columns.push_back(p.name);
  return columns;
}

}  // namespace

std::optional<double> study_quantity(const StudyQuantity& q, const VariantFiles& files) {
  const auto curve = std::find_if(files.curves.begin(), files.curves.end(),
                                  [&](const CurveText& c) { return c.sweep == q.sweep; });
  if (curve == files.curves.end()) return std::nullopt;
  const auto current = column(*curve, "I(" + q.contact + ")");
  const auto swept = column(*curve, "V(" + q.swept_contact + ")");
  if (!current || !swept) return std::nullopt;
  // The points at the other voltages of `at`, in the sweep's order.
  std::vector<std::pair<double, double>> points;  // swept V, I
  for (const auto& row : curve->rows) {
    bool at_bias = true;
    for (const auto& [contact, v] : q.at) {
      if (contact == q.swept_contact) continue;
      const auto i = column(*curve, "V(" + contact + ")");
      const auto value = i ? cell(row, *i) : std::nullopt;
      at_bias = at_bias && value && same_voltage(*value, v);
    }
    const auto v = cell(row, *swept), i = cell(row, *current);
    if (at_bias && v && i) points.emplace_back(*v, *i);
  }
  const double target = q.at.at(q.swept_contact);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (same_voltage(points[k].first, target)) return points[k].second;
    if (k == 0) continue;
    const auto [v0, i0] = points[k - 1];
    const auto [v1, i1] = points[k];
    if ((target - v0) * (target - v1) < 0) return i0 + (i1 - i0) * (target - v0) / (v1 - v0);
  }
  return std::nullopt;
}

std::string study_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes) {
  std::vector<std::string> curve_columns;
  for (const VariantOutcome& o : outcomes)
    for (const CurveText& c : o.files.curves)
      for (const std::string& name : c.columns) add_column(curve_columns, name);
  std::vector<std::string> header = parameter_columns(study);
  header.push_back("variant");
  header.push_back("sweep");
  header.insert(header.end(), curve_columns.begin(), curve_columns.end());
  std::string text = join(header);
  for (std::size_t v = 0; v < outcomes.size() && v < study.variants.size(); ++v) {
    const StudyVariant& variant = study.variants[v];
    for (const CurveText& c : outcomes[v].files.curves) {
      for (const auto& row : c.rows) {
        std::vector<std::string> cells = variant.values;
        cells.push_back(variant.name);
        cells.push_back(c.sweep);
        // By name, so that a variant whose columns differ still lines up.
        for (const std::string& name : curve_columns) {
          const auto i = column(c, name);
          cells.push_back(i ? row[*i] : "");
        }
        text += join(cells);
      }
    }
  }
  return text;
}

std::string figures_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes) {
  std::vector<std::string> figures;
  for (const VariantOutcome& o : outcomes)
    for (const auto& [name, value] : o.files.figures) add_column(figures, name);
  std::vector<std::string> header = parameter_columns(study);
  for (const char* name : {"variant", "status", "exit_status"}) header.emplace_back(name);
  if (study.quantity) header.push_back(study.quantity->name);
  header.insert(header.end(), figures.begin(), figures.end());
  std::string text = join(header);
  for (std::size_t v = 0; v < outcomes.size() && v < study.variants.size(); ++v) {
    const VariantOutcome& o = outcomes[v];
    std::vector<std::string> cells = study.variants[v].values;
    cells.push_back(study.variants[v].name);
    cells.push_back(o.status);
    cells.push_back(o.exit_status >= 0 ? std::to_string(o.exit_status) : "");
    if (study.quantity) cells.push_back(o.quantity ? detail::format_number(*o.quantity) : "");
    for (const std::string& name : figures) {
      const auto it = std::find_if(o.files.figures.begin(), o.files.figures.end(),
                                   [&](const auto& f) { return f.first == name; });
      cells.push_back(it != o.files.figures.end() ? detail::format_number(it->second) : "");
    }
    text += join(cells);
  }
  return text;
}

}  // namespace tessera
