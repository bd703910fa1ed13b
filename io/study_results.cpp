// SPDX-License-Identifier: GPL-3.0-or-later
// What a study variant's folder holds: its state, its curve CSVs as text and
// the figures of its run report (docs/design.md, "study.csv and
// figures.csv"). The folder may be mid-write by its own `tessera run`, so
// whatever is missing or partial is read as absent, never as an error.
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/detail/split.hpp"
#include "io/paths.hpp"
#include "io/run_state.hpp"
#include "io/study_results.hpp"

namespace tessera {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> read_whole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The header and the rows that end in a line break (the last may be a
/// point being written); rows of another width are left out.
std::optional<CurveText> read_curve_text(const fs::path& path, const std::string& sweep) {
  const std::optional<std::string> text = read_whole(path);
  if (!text) return std::nullopt;
  CurveText curve{sweep, {}, {}};
  std::size_t begin = 0;
  for (std::size_t end; (end = text->find('\n', begin)) != std::string::npos; begin = end + 1) {
    std::vector<std::string> cells = io_detail::split_at(text->substr(begin, end - begin), ',');
    if (curve.columns.empty())
      curve.columns = std::move(cells);
    else if (cells.size() == curve.columns.size())
      curve.rows.push_back(std::move(cells));
  }
  if (curve.columns.empty()) return std::nullopt;
  return curve;
}

void read_report(const fs::path& path, const std::vector<std::string>& sweeps, VariantFiles& out) {
  const std::optional<std::string> text = read_whole(path);
  if (!text) return;
  const nlohmann::json report = nlohmann::json::parse(*text, nullptr, false);
  if (!report.is_object() || !report.contains("sweeps") || !report["sweeps"].is_array()) return;
  std::size_t completed = 0;
  for (const nlohmann::json& sweep : report["sweeps"]) {
    const std::string name = sweep.value("name", "");
    if (sweep.value("completed", false)) ++completed;
    if (!sweep.contains("figures") || !sweep["figures"].is_object()) continue;
    for (const auto& [figure, value] : sweep["figures"].items())
      if (value.is_number()) out.figures.emplace_back(name + ":" + figure, value.get<double>());
  }
  out.sweeps_completed = completed == sweeps.size();
}

}  // namespace

VariantFiles read_variant_files(const fs::path& dir, const std::vector<std::string>& sweeps) {
  VariantFiles out;
  std::error_code ec;
  out.exists = fs::is_directory(dir, ec);
  if (!out.exists) return out;
  try {
    const ResumeState state = read_resume_state(path_under(dir, "state"));
    out.has_state = true;
    out.finished = state.finished;
    out.fingerprint = state.fingerprint;
  } catch (const IoError&) {
    // No state yet (killed before its first point) or one being replaced.
  }
  for (const std::string& sweep : sweeps)
    if (auto curve = read_curve_text(path_under(dir, sweep + ".csv"), sweep))
      out.curves.push_back(std::move(*curve));
  read_report(path_under(dir, "run_report.json"), sweeps, out);
  return out;
}

std::string folder_status(const VariantFiles& files) {
  if (!files.exists) return "not_run";
  if (!files.finished) return "incomplete";
  return files.sweeps_completed ? "finished" : "not_converged";
}

}  // namespace tessera
