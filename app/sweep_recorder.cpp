// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/sweep_recorder.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

SweepRecorder::SweepRecorder(const fs::path& dir, const Deck& deck, const Mesh& mesh,
                             const DeviceModel& model, const SweepSpec& sweep, bool append)
    : dir_(dir),
      deck_(deck),
      mesh_(mesh),
      model_(model),
      sweep_(sweep),
      csv_(dir / (sweep.name + ".csv"), model.contact_names, append) {
  stored_.name = sweep.name;
  stored_.contacts = model.contact_names;
  if (deck.output.fields) fs::create_directories(dir / "fields");
}

void SweepRecorder::record(const BiasPoint& point, const std::vector<double>& state) {
  csv_.append(point);
  NodeFields fields = device_fields(model_, state);
  if (deck_.output.fields) {
    const std::string file = sweep_.name + "_" + std::to_string(point.index) + ".vtu";
    write_vtu(dir_ / "fields" / file, mesh_, fields);
    datasets_.push_back({pvd_value(point), file});
    write_pvd(dir_ / "fields" / (sweep_.name + ".pvd"), datasets_);
  }
  stored_.points.push_back({point, std::move(fields)});
}

double SweepRecorder::pvd_value(const BiasPoint& point) const {
  if (!sweep_.outer_contact.empty()) return point.index;
  return point.voltages[model_.contact_index(sweep_.contact)];
}

void SweepRecorder::adopt_previous(StoredSweep previous) {
  stored_ = std::move(previous);
  for (const StoredPoint& p : stored_.points) {
    const std::string file = sweep_.name + "_" + std::to_string(p.point.index) + ".vtu";
    if (fs::exists(dir_ / "fields" / file)) datasets_.push_back({pvd_value(p.point), file});
  }
}

std::map<std::string, double> SweepRecorder::figures(const SweepResult&) const { return {}; }

}  // namespace tessera::app
