// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Everything written while one sweep runs: CSV rows, a VTU per point, the
// PVD listing them, and the fields kept for results.h5.
#include <filesystem>

#include "io/io.hpp"

namespace tessera::app {

class SweepRecorder {
 public:
  SweepRecorder(const std::filesystem::path& dir, const Deck& deck, const Mesh& mesh,
                const DeviceModel& model, const SweepSpec& sweep, bool append);
  void record(const BiasPoint& point, const std::vector<double>& state);
  StoredSweep& stored() { return stored_; }
  /// On resume: takes the points of the earlier session (from the CSV) and
  /// the VTU files already written for them.
  void adopt_previous(StoredSweep previous);
  /// Figures extracted from the curve so far (threshold, swing, ...).
  std::map<std::string, double> figures(const SweepResult& result) const;

 private:
  std::filesystem::path dir_;
  const Deck& deck_;
  const Mesh& mesh_;
  const DeviceModel& model_;
  const SweepSpec& sweep_;
  CsvCurveWriter csv_;
  std::vector<std::pair<double, std::string>> datasets_;
  StoredSweep stored_;
  /// PVD time value of a point: the swept voltage, or the point index for
  /// nested sweeps, whose voltages repeat from curve to curve.
  double pvd_value(const BiasPoint& point) const;
};

}  // namespace tessera::app
