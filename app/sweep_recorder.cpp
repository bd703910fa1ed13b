// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/sweep_recorder.hpp"

#include <cmath>
#include <cstdio>

#include "solver/extract.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

SweepRecorder::SweepRecorder(const fs::path& dir, const Deck& deck, const Mesh& mesh,
                             const DeviceModel& model, const SweepSpec& sweep, bool append)
    : dir_(dir),
      deck_(deck),
      mesh_(mesh),
      model_(model),
      sweep_(sweep),
      csv_(path_under(dir, sweep.name + ".csv"), model.contact_names, append) {
  stored_.name = sweep.name;
  stored_.contacts = model.contact_names;
  if (deck.output.fields) fs::create_directories(path_under(dir, "fields"));
}

void SweepRecorder::record(const BiasPoint& point, const std::vector<double>& state) {
  csv_.append(point);
  NodeFields fields = device_fields(model_, state);
  if (deck_.output.fields) {
    const std::string file = sweep_.name + "_" + std::to_string(point.index) + ".vtu";
    write_vtu(path_under(dir_, fs::path("fields") / file), mesh_, fields);
    datasets_.push_back({pvd_value(point), file});
    write_pvd(path_under(dir_, fs::path("fields") / (sweep_.name + ".pvd")), datasets_);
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
    if (fs::exists(path_under(dir_, fs::path("fields") / file)))
      datasets_.push_back({pvd_value(p.point), file});
  }
}

namespace {

/// The contact whose current the figures describe: the outer contact of a
/// nested gate sweep (the drain), else the held ohmic contact with the
/// largest bias. -1 if the sweep is not a transfer curve.
int output_contact(const DeviceModel& model, const SweepSpec& sweep) {
  const int swept = model.contact_index(sweep.contact);
  if (swept < 0 || model.contact_kind[swept] != ContactKind::gate) return -1;
  if (!sweep.outer_contact.empty()) return model.contact_index(sweep.outer_contact);
  int best = -1;
  double largest = 0;
  for (const auto& [name, v] : sweep.hold) {
    const int c = model.contact_index(name);
    if (c >= 0 && model.contact_kind[c] == ContactKind::ohmic && std::abs(v) > largest) {
      largest = std::abs(v);
      best = c;
    }
  }
  return best;
}

void put(std::map<std::string, double>& out, const std::string& key, std::optional<double> v) {
  if (v) out[key] = *v;
}

}  // namespace

std::map<std::string, double> SweepRecorder::figures(const SweepResult& result) const {
  std::map<std::string, double> out;
  const int out_c = output_contact(model_, sweep_);
  if (out_c < 0) return out;
  const int gate = model_.contact_index(sweep_.contact);
  // One transfer curve per drain bias (per outer row).
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> curves;
  for (const BiasPoint& p : result.points) {
    auto& c = curves[p.voltages[out_c]];
    c.first.push_back(p.voltages[gate]);
    c.second.push_back(p.currents[out_c]);
  }
  // DIBL from the constant-current thresholds when a criterion is given
  // (max-gm extrapolation assumes the linear region, which a high drain
  // bias leaves), else from max-gm.
  std::vector<std::pair<double, double>> thresholds;  // (Vd, Vth)
  for (const auto& [vd, c] : curves) {
    char suffix[64];
    std::snprintf(suffix, sizeof suffix, "@V(%s)=%g", model_.contact_names[out_c].c_str(), vd);
    const auto vth = threshold_max_gm(c.first, c.second, vd);
    put(out, std::string("vth_max_gm_V") + suffix, vth);
    std::optional<double> vth_cc;
    if (sweep_.threshold_current > 0) {
      vth_cc = threshold_constant_current(c.first, c.second, sweep_.threshold_current);
      put(out, std::string("vth_constant_current_V") + suffix, vth_cc);
    }
    if (vth)
      put(out, std::string("swing_mV_per_dec") + suffix,
          subthreshold_swing_below(c.first, c.second, *vth));
    const std::optional<double> for_dibl = sweep_.threshold_current > 0 ? vth_cc : vth;
    if (for_dibl) thresholds.push_back({vd, *for_dibl});
    put(out, std::string("i_on_A") + suffix, on_current(c.first, c.second));
    put(out, std::string("i_off_A") + suffix, off_current(c.first, c.second, 0.0));
  }
  if (thresholds.size() >= 2)
    put(out, "dibl_mV_per_V",
        dibl_mv_per_v(thresholds.front().second, thresholds.front().first, thresholds.back().second,
                      thresholds.back().first));
  return out;
}

}  // namespace tessera::app
