// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The results of a study (`tessera study`): what a variant's folder holds,
// study.csv, figures.csv and the mesh error of the variants
// (mesh_error.csv, mesh_error_flags.csv).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/deck.hpp"

namespace tessera {

// ---- the results of a study's variants (docs/design.md, "study.csv and figures.csv")

/// A curve CSV as text: its header's columns and its complete rows' cells,
/// unchanged, so that study.csv repeats each variant's numbers exactly.
struct CurveText {
  std::string sweep;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// What a variant's folder holds.
struct VariantFiles {
  bool exists = false;
  bool has_state = false;
  bool finished = false;          ///< its state says the run finished
  std::string fingerprint;        ///< the state's: deck_fingerprint of the run's deck and --set
  bool sweeps_completed = false;  ///< run_report.json: every sweep completed
  std::vector<CurveText> curves;  ///< each sweep with a CSV, in the deck's order
  /// From run_report.json, "SWEEP:FIGURE" (e.g. "idvg:swing_mV_per_dec@V(drain)=0.05").
  std::vector<std::pair<std::string, double>> figures;
};

/// Reads DIR, a variant's folder, for the deck's sweeps. A missing,
/// partial or damaged file counts as absent, so that a folder still being
/// written can be read; a partial last CSV row is left out.
VariantFiles read_variant_files(const std::filesystem::path& dir,
                                const std::vector<std::string>& sweeps);

/// The quantity from the variant's curve (StudyQuantity), or nullopt when
/// its sweep did not reach that bias.
std::optional<double> study_quantity(const StudyQuantity& quantity, const VariantFiles& files);

/// A variant's refined twin ([study.mesh_error]), as VariantOutcome.
struct RefinedOutcome {
  std::string status = "not_run";
  int exit_status = -1;
  VariantFiles files;
  std::optional<double> quantity;
};

/// A variant's rows of study.csv and figures.csv.
struct VariantOutcome {
  /// finished, not_converged, bad_input, interrupted, failed, outdated, incomplete or not_run
  std::string status = "not_run";
  int exit_status = -1;  ///< of its `tessera run`; -1 when not known
  VariantFiles files;
  std::optional<double> quantity;
  RefinedOutcome refined;  ///< its refined twin's, with [study.mesh_error]
};

/// The status a folder shows by itself (`tessera study --collect`):
/// not_run, incomplete, finished or not_converged (finished with a sweep
/// that did not complete).
std::string folder_status(const VariantFiles& files);

/// study.csv: the parameters' columns, `variant`, `sweep`, then the curves'
/// columns (by name, in the order first met); a row per variant and point.
/// `outcomes` are in the order of study.variants.
std::string study_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes);
/// figures.csv: the parameters' columns, `variant`, `status`,
/// `exit_status`, the quantity's column, then every figure any variant
/// has; a row per variant, empty cells for what it lacks.
std::string figures_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes);

// ---- the mesh error of a study's variants (docs/design.md, "mesh_error.csv")

/// The Richardson estimate of the error of `coarse`, a value computed on
/// a mesh `factor` times coarser than `refined`'s by a method of order
/// `order`: |coarse - refined| f^p / (f^p - 1).
double richardson_error(double coarse, double refined, double factor, double order);

/// mesh_error.csv: the parameters' columns, `variant`, `sweep`, the `V(...)`
/// columns, then per contact `I(c)`, `I(c) refined`, `I(c) mesh_error` and
/// `I(c) mesh_error_rel`; a row per variant and point of its own curves,
/// its twin's point taken at the same row of the same sweep (empty cells
/// where the twin lacks it). `study.mesh_error` must be set.
std::string mesh_error_csv(const StudySpec& study, const std::vector<VariantOutcome>& outcomes);

/// Two variants, differing only in `parameter` and neighbours in its
/// values, whose quantities differ by less than their mesh errors together.
struct MeshErrorFlag {
  std::string parameter;
  std::string variant_a, variant_b;
  double q_a = 0, q_b = 0;
  double difference = 0;      ///< q_b - q_a
  double combined_error = 0;  ///< e_a + e_b
};

/// Every such pair of the study's quantity, per parameter in the study's
/// order; none without a quantity or [study.mesh_error].
std::vector<MeshErrorFlag> mesh_error_flags(const StudySpec& study,
                                            const std::vector<VariantOutcome>& outcomes);
/// mesh_error_flags.csv: `parameter,variant_a,variant_b,q_a,q_b,difference,combined_error`.
std::string mesh_error_flags_csv(const std::vector<MeshErrorFlag>& flags);
/// "trend from A to B (X A) is within the mesh error (Y A)".
std::string describe_flag(const MeshErrorFlag& flag);

}  // namespace tessera
