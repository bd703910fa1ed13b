// SPDX-License-Identifier: GPL-3.0-or-later
// mesh_error.csv and mesh_error_flags.csv (docs/design.md, "mesh_error.csv"):
// each variant's currents beside its refined twin's, the Richardson
// estimate of their discretization error, and the trends of the study's
// quantity that are smaller than that error.
#include <algorithm>
#include <cmath>
#include <map>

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

/// The `V(...)` columns and the contacts of the `I(...)` ones, in the
/// order first met.
void columns_of(const std::vector<VariantOutcome>& outcomes, std::vector<std::string>& voltages,
                std::vector<std::string>& contacts) {
  for (const VariantOutcome& o : outcomes)
    for (const CurveText& c : o.files.curves)
      for (const std::string& name : c.columns) {
        if (name.rfind("V(", 0) == 0) add_column(voltages, name);
        if (name.rfind("I(", 0) == 0 && name.back() == ')')
          add_column(contacts, name.substr(2, name.size() - 3));
      }
}

const CurveText* curve_of(const VariantFiles& files, const std::string& sweep) {
  for (const CurveText& c : files.curves)
    if (c.sweep == sweep) return &c;
  return nullptr;
}

/// The cell of column `name` in row `k` of `curve`, if it has one.
std::optional<std::string> text_at(const CurveText* curve, std::size_t k, const std::string& name) {
  if (curve == nullptr || k >= curve->rows.size()) return std::nullopt;
  const auto i = column(*curve, name);
  if (!i) return std::nullopt;
  return curve->rows[k][*i];
}

std::optional<double> number(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  return cell({*text}, 0);
}

/// I(c), I(c) refined, I(c) mesh_error, I(c) mesh_error_rel.
void current_cells(const StudyMeshError& m, const std::optional<std::string>& coarse,
                   const std::optional<std::string>& fine, std::vector<std::string>& cells) {
  cells.push_back(coarse.value_or(""));
  cells.push_back(fine.value_or(""));
  const auto h = number(coarse), h_fine = number(fine);
  if (!h || !h_fine) {
    cells.insert(cells.end(), 2, "");
    return;
  }
  const double e = richardson_error(*h, *h_fine, m.factor, m.order);
  cells.push_back(detail::format_number(e));
  cells.push_back(*h != 0 ? detail::format_number(e / std::abs(*h)) : "");
}

/// The positions of the parameter's values in their order: numeric when
/// every value is a number, else as listed.
std::map<std::string, std::size_t> value_ranks(const StudyParameter& parameter) {
  std::vector<std::string> order = parameter.values;
  const bool numeric = std::all_of(order.begin(), order.end(),
                                   [](const std::string& v) { return cell({v}, 0).has_value(); });
  if (numeric)
    std::stable_sort(order.begin(), order.end(), [](const std::string& a, const std::string& b) {
      return std::stod(a) < std::stod(b);
    });
  std::map<std::string, std::size_t> ranks;
  for (std::size_t k = 0; k < order.size(); ++k) ranks.emplace(order[k], k);
  return ranks;
}

/// The variants in groups that agree on every parameter but `p`, each
/// group in the order of p's values.
std::vector<std::vector<std::size_t>> groups_varying(const StudySpec& study, std::size_t p) {
  const std::map<std::string, std::size_t> ranks = value_ranks(study.parameters[p]);
  std::vector<std::vector<std::string>> keys;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t v = 0; v < study.variants.size(); ++v) {
    std::vector<std::string> key = study.variants[v].values;
    key.erase(key.begin() + static_cast<std::ptrdiff_t>(p));
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      groups.push_back({v});
    } else {
      groups[static_cast<std::size_t>(it - keys.begin())].push_back(v);
    }
  }
  for (auto& group : groups)
    std::stable_sort(group.begin(), group.end(), [&](std::size_t a, std::size_t b) {
      return ranks.at(study.variants[a].values[p]) < ranks.at(study.variants[b].values[p]);
    });
  return groups;
}

}  // namespace

double richardson_error(double coarse, double refined, double factor, double order) {
  const double fp = std::pow(factor, order);
  return std::abs(coarse - refined) * fp / (fp - 1);
}

std::string mesh_error_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes) {
  const StudyMeshError& m = *study.mesh_error;
  std::vector<std::string> voltages, contacts;
  columns_of(outcomes, voltages, contacts);
  std::vector<std::string> header = parameter_columns(study);
  header.push_back("variant");
  header.push_back("sweep");
  header.insert(header.end(), voltages.begin(), voltages.end());
  for (const std::string& c : contacts)
    for (const char* suffix : {"", " refined", " mesh_error", " mesh_error_rel"})
      header.push_back("I(" + c + ")" + suffix);
  std::string text = join(header);
  for (std::size_t v = 0; v < outcomes.size() && v < study.variants.size(); ++v) {
    const StudyVariant& variant = study.variants[v];
    for (const CurveText& c : outcomes[v].files.curves) {
      // The twin runs the same bias list: its k-th point is the variant's k-th.
      const CurveText* twin = curve_of(outcomes[v].refined.files, c.sweep);
      for (std::size_t k = 0; k < c.rows.size(); ++k) {
        std::vector<std::string> cells = variant.values;
        cells.push_back(variant.name);
        cells.push_back(c.sweep);
        for (const std::string& name : voltages) cells.push_back(text_at(&c, k, name).value_or(""));
        for (const std::string& contact : contacts) {
          const std::string name = "I(" + contact + ")";
          current_cells(m, text_at(&c, k, name), text_at(twin, k, name), cells);
        }
        text += join(cells);
      }
    }
  }
  return text;
}

std::vector<MeshErrorFlag> mesh_error_flags(const StudySpec& study,
                                            const std::vector<VariantOutcome>& outcomes) {
  std::vector<MeshErrorFlag> flags;
  if (!study.quantity || !study.mesh_error || outcomes.size() < study.variants.size()) return flags;
  const StudyMeshError& m = *study.mesh_error;
  const auto error = [&](const VariantOutcome& o) -> std::optional<double> {
    if (!o.quantity || !o.refined.quantity) return std::nullopt;
    return richardson_error(*o.quantity, *o.refined.quantity, m.factor, m.order);
  };
  for (std::size_t p = 0; p < study.parameters.size(); ++p) {
    for (const std::vector<std::size_t>& group : groups_varying(study, p)) {
      for (std::size_t k = 1; k < group.size(); ++k) {
        const VariantOutcome &a = outcomes[group[k - 1]], &b = outcomes[group[k]];
        const auto e_a = error(a), e_b = error(b);
        if (!e_a || !e_b) continue;
        const double difference = *b.quantity - *a.quantity;
        if (std::abs(difference) >= *e_a + *e_b) continue;
        flags.push_back({study.parameters[p].name, study.variants[group[k - 1]].name,
                         study.variants[group[k]].name, *a.quantity, *b.quantity, difference,
                         *e_a + *e_b});
      }
    }
  }
  return flags;
}

std::string mesh_error_flags_csv(const std::vector<MeshErrorFlag>& flags) {
  std::string text =
      join({"parameter", "variant_a", "variant_b", "q_a", "q_b", "difference", "combined_error"});
  for (const MeshErrorFlag& f : flags)
    text += join({f.parameter, f.variant_a, f.variant_b, detail::format_number(f.q_a),
                  detail::format_number(f.q_b), detail::format_number(f.difference),
                  detail::format_number(f.combined_error)});
  return text;
}

std::string describe_flag(const MeshErrorFlag& flag) {
  return "trend from " + flag.variant_a + " to " + flag.variant_b + " (" +
         detail::format_number(flag.difference) + " A) is within the mesh error (" +
         detail::format_number(flag.combined_error) + " A)";
}

}  // namespace tessera
