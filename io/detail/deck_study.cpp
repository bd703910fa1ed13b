// SPDX-License-Identifier: GPL-3.0-or-later
// [study]: its parameters combined into variants, each named by its values
// (docs/deck.md). The names are checked here, with the deck, so that a
// study never starts a variant it cannot name.
#include "io/detail/deck_study.hpp"
#include "io/paths.hpp"

#include <set>

namespace tessera::io_detail {

namespace {

/// "Na-1e+16_tau-1e-05": each parameter's label and value.
StudyVariant make_variant(const std::vector<StudyParameter>& parameters,
                          const std::vector<std::size_t>& picks) {
  StudyVariant variant;
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    const StudyParameter& parameter = parameters[p];
    const std::size_t k = picks[p];
    variant.name += (p ? "_" : "") + parameter.label + "-" + parameter.values[k];
    variant.values.push_back(parameter.values[k]);
    variant.sets.push_back(parameter.name + "=" + parameter.set_values[k]);
  }
  return variant;
}

/// The number of variants, counted in double before anything allocates.
double count_variants(TableReader& study, const std::vector<StudyParameter>& parameters, bool zip) {
  if (!zip) {
    double n = 1;
    for (const StudyParameter& p : parameters) n *= static_cast<double>(p.values.size());
    return n;
  }
  for (const StudyParameter& p : parameters) {
    if (p.values.size() == parameters.front().values.size()) continue;
    study.problems().add(study.table(), study.name() +
                                            ": combine = \"zip\" takes the i-th value of every "
                                            "parameter together, but '" +
                                            parameters.front().name + "' has " +
                                            std::to_string(parameters.front().values.size()) +
                                            " values and '" + p.name + "' " +
                                            std::to_string(p.values.size()));
    return 0;
  }
  return static_cast<double>(parameters.front().values.size());
}

/// The next grid point, the last parameter varying fastest; false after
/// the last one.
bool advance(std::vector<std::size_t>& picks, const std::vector<StudyParameter>& parameters) {
  for (std::size_t p = parameters.size(); p-- > 0;) {
    if (++picks[p] < parameters[p].values.size()) return true;
    picks[p] = 0;
  }
  return false;
}

bool check_names(TableReader& study, const std::vector<StudyVariant>& variants) {
  std::set<std::string> seen;
  for (const StudyVariant& v : variants) {
    if (v.name.size() > kMaxFileNameLength) {
      study.problems().add(study.table(), study.name() + ": the variant folder name '" + v.name +
                                              "' has " + std::to_string(v.name.size()) +
                                              " characters, more than " +
                                              std::to_string(kMaxFileNameLength) +
                                              "; give the parameters shorter names with 'label'");
      return false;
    }
    if (!seen.insert(v.name).second) {
      study.problems().add(study.table(), study.name() + ": two variants are both named '" +
                                              v.name + "' (the same values twice)");
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<StudyVariant> expand_study(TableReader& study,
                                       const std::vector<StudyParameter>& parameters, bool zip) {
  if (parameters.empty()) return {};
  const double n = count_variants(study, parameters, zip);
  if (n == 0) return {};
  if (n > static_cast<double>(kMaxStudyVariants)) {
    study.problems().add(study.table(), study.name() + ": " + format_number(n) +
                                            " variants; a study has at most " +
                                            std::to_string(kMaxStudyVariants));
    return {};
  }
  std::vector<StudyVariant> variants;
  std::vector<std::size_t> picks(parameters.size(), 0);
  if (zip) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
      std::fill(picks.begin(), picks.end(), k);
      variants.push_back(make_variant(parameters, picks));
    }
  } else {
    do variants.push_back(make_variant(parameters, picks));
    while (advance(picks, parameters));
  }
  if (!check_names(study, variants)) return {};
  return variants;
}

std::optional<StudySpec> read_study(TableReader& root, const DeviceSpec& device,
                                    const std::vector<SweepSpec>& sweeps) {
  const toml::table* table = root.subtable("study");
  if (table == nullptr) return std::nullopt;
  TableReader study(root.values(), *table, root.child_name("study"));
  StudySpec spec;
  if (const auto combine = study.choice("combine", {"grid", "zip"}, 0)) spec.zip = *combine == 1;
  const bool has_parameters = table->contains("parameter");
  spec.parameters = read_study_parameters(study, root.table());
  spec.quantity = read_study_quantity(study, device, sweeps);
  spec.mesh_error = read_study_mesh_error(study, root.table());
  study.report_key_problems();
  if (!has_parameters)
    study.problems().add(*table, study.name() +
                                     " varies nothing: add a [[study.parameter]] with a name "
                                     "and its values");
  // A parameter left out after a problem would make other variants.
  const std::size_t given = has_parameters && (*table)["parameter"].as_array()
                                ? (*table)["parameter"].as_array()->size()
                                : 0;
  if (spec.parameters.size() == given)
    spec.variants = expand_study(study, spec.parameters, spec.zip);
  return spec;
}

}  // namespace tessera::io_detail
