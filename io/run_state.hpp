// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a run leaves to be resumed and read back: the resume state, the
// state journal, curve CSVs cut back and read, and the deck and mesh
// fingerprints.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "io/errors.hpp"
#include "mesher/mesher.hpp"
#include "solver/solver.hpp"

namespace tessera {

/// What `tessera run --resume` needs to continue: written after each
/// converged point (atomically, by rename) to DIR/state, after that point's
/// CSV row and journal record. Whatever those hold beyond `rows` is a point
/// whose state was never saved; resume cuts it off and computes it again.
struct ResumeState {
  std::string fingerprint;  ///< of the deck text and overrides; resume refuses a changed deck
  std::string mesh_hash;    ///< mesh_fingerprint; resume refuses a changed mesh
  int sweep = 0;            ///< index of the sweep in progress; the number of sweeps when all ran
  bool finished = false;    ///< results.h5 and run_report.json written after the last sweep
  std::vector<long> rows;   ///< per sweep up to `sweep`: rows committed to its CSV and journal
  SweepCursor cursor;       ///< of sweep `sweep`; an empty history: not started
};

void write_resume_state(const std::filesystem::path& path, const ResumeState& s);
/// Throws IoError if the file is missing or damaged.
ResumeState read_resume_state(const std::filesystem::path& path);

/// A stable fingerprint (hex) of a mesh: points, tetrahedra, regions and
/// contacts, so that an imported mesh file that changed is noticed.
std::string mesh_fingerprint(const Mesh& mesh);

/// Cuts a curve CSV back to its header and first `rows` rows. Throws
/// IoError if it holds fewer, or another header than `contacts` give.
void truncate_curve_csv(const std::filesystem::path& path, const std::vector<std::string>& contacts,
                        long rows);

/// DIR/journal/<sweep>.states: each converged point's index and state,
/// appended as it comes, so that results.h5 holds the fields of every point
/// however often the run was interrupted. Opening it for a resumed run cuts
/// it to the `rows` committed records.
class StateJournal {
 public:
  StateJournal(const std::filesystem::path& path, std::size_t n_state, long rows, bool resume);
  void append(int index, const std::vector<double>& state);
  /// Every record: (point index, state).
  std::vector<std::pair<int, std::vector<double>>> read_all() const;

 private:
  std::filesystem::path path_;
  std::size_t n_state_;
  std::ofstream out_;
};

/// Columns and rows of a curve CSV written by CsvCurveWriter.
struct CurveTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
CurveTable read_curve_csv(const std::filesystem::path& path);

/// A stable fingerprint (hex) of a deck file's bytes and its overrides.
std::string deck_fingerprint(const std::string& deck_path,
                             const std::vector<std::string>& overrides);

}  // namespace tessera
