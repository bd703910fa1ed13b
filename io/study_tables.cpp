// SPDX-License-Identifier: GPL-3.0-or-later
// study.csv and figures.csv (docs/design.md, "study.csv and figures.csv"):
// every variant's curves and figures in one table each, the parameter
// columns first, so that a spreadsheet or pandas reads the study at once.
#include <algorithm>
#include <cmath>

#include "io/deck.hpp"
#include "io/detail/curve_columns.hpp"
#include "io/detail/study_csv.hpp"
#include "io/study_results.hpp"

namespace tessera {

using io_detail::add_column;
using io_detail::cell;
using io_detail::column;
using io_detail::join;
using io_detail::parameter_columns;

namespace {

bool same_voltage(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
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
  const bool refined = study.mesh_error.has_value();
  if (refined) header.emplace_back("refined_status");
  if (study.quantity) header.push_back(study.quantity->name);
  if (study.quantity && refined) {
    header.push_back(study.quantity->name + "_refined");
    header.push_back(study.quantity->name + "_mesh_error");
  }
  header.insert(header.end(), figures.begin(), figures.end());
  std::string text = join(header);
  for (std::size_t v = 0; v < outcomes.size() && v < study.variants.size(); ++v) {
    const VariantOutcome& o = outcomes[v];
    std::vector<std::string> cells = study.variants[v].values;
    cells.push_back(study.variants[v].name);
    cells.push_back(o.status);
    cells.push_back(o.exit_status >= 0 ? std::to_string(o.exit_status) : "");
    if (refined) cells.push_back(o.refined.status);
    if (study.quantity) cells.push_back(o.quantity ? detail::format_number(*o.quantity) : "");
    if (study.quantity && refined) {
      const auto& twin = o.refined.quantity;
      cells.push_back(twin ? detail::format_number(*twin) : "");
      cells.push_back(o.quantity && twin ? detail::format_number(richardson_error(
                                               *o.quantity, *twin, study.mesh_error->factor,
                                               study.mesh_error->order))
                                         : "");
    }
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
