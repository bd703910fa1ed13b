// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Everything written while one sweep runs: CSV rows, the state journal, a
// VTU per point, the PVD listing them, and the fields kept for results.h5.
#include <filesystem>
#include <map>
#include <optional>

#include "io/deck.hpp"
#include "io/run_state.hpp"
#include "io/writers.hpp"

namespace tessera::app {

class SweepRecorder {
 public:
  /// `resume_rows`: the rows earlier sessions committed; the CSV and the
  /// journal are cut back to them and their points (with their fields,
  /// from the journal) and VTU files taken over. nullopt: a fresh sweep.
  SweepRecorder(const std::filesystem::path& dir, const Deck& deck, const Mesh& mesh,
                const DeviceModel& model, const SweepSpec& sweep, std::optional<long> resume_rows);
  /// Appends the point's CSV row and journal record, writes its VTU and
  /// the PVD. The point is committed once the caller saves the state.
  void record(const BiasPoint& point, const std::vector<double>& state);
  StoredSweep& stored() { return stored_; }
  const StoredSweep& stored() const { return stored_; }
  /// The recorded points, earlier sessions' included, without their fields.
  std::vector<BiasPoint> points() const;
  /// The points recorded so far, earlier sessions' included.
  long rows() const { return static_cast<long>(stored_.points.size()); }
  /// Figures extracted from the curve so far (threshold, swing, ...).
  std::map<std::string, double> figures(const SweepResult& result) const;

 private:
  std::filesystem::path dir_;
  const Deck& deck_;
  const Mesh& mesh_;
  const DeviceModel& model_;
  const SweepSpec& sweep_;
  CsvCurveWriter csv_;
  StateJournal journal_;
  std::vector<std::pair<double, std::string>> datasets_;
  /// Nested sweeps: per outer value, (swept voltage, VTU) of its points.
  std::map<double, std::vector<std::pair<double, std::string>>> outer_datasets_;
  StoredSweep stored_;
  /// PVD time value of a point: the swept voltage, or the point index for
  /// nested sweeps, whose voltages repeat from curve to curve.
  double pvd_value(const BiasPoint& point) const;
  double outer_value(const BiasPoint& point) const;
  void add_dataset(const BiasPoint& point, const std::string& file);
  void write_collections(const BiasPoint& point);
  /// On resume: the committed points, from the CSV and the journal.
  void adopt_previous();
};

}  // namespace tessera::app
