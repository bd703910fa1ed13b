// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/sweep_recorder.hpp"

#include <cmath>
#include <cstdio>

#include "io/paths.hpp"
#include "solver/extract.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

fs::path csv_path(const fs::path& dir, const SweepSpec& sweep,
                  const std::vector<std::string>& contacts, std::optional<long> resume_rows) {
  const fs::path csv = path_under(dir, sweep.name + ".csv");
  if (resume_rows && fs::exists(csv)) truncate_curve_csv(csv, contacts, *resume_rows);
  if (resume_rows && !fs::exists(csv) && *resume_rows > 0)
    throw IoError(csv.string() + ": missing, but the saved state says " +
                  std::to_string(*resume_rows) + " rows were written; rerun with --overwrite");
  return csv;
}

std::string vtu_name(const SweepSpec& sweep, int index) {
  return sweep.name + "_" + std::to_string(index) + ".vtu";
}

/// A nested sweep's collection for one outer value: "<sweep>_<V>V.pvd",
/// the value as the CSV prints it (deck sweep names are safe file names,
/// and a number adds only digits, '.', '-', '+' and 'e').
std::string outer_pvd_name(const SweepSpec& sweep, double outer) {
  char value[32];
  std::snprintf(value, sizeof value, "%.12g", outer);
  return sweep.name + "_" + value + "V.pvd";
}

}  // namespace

SweepRecorder::SweepRecorder(const fs::path& dir, const Deck& deck, const Mesh& mesh,
                             const DeviceModel& model, const SweepSpec& sweep,
                             std::optional<long> resume_rows)
    : dir_(dir),
      deck_(deck),
      mesh_(mesh),
      model_(model),
      sweep_(sweep),
      csv_(csv_path(dir, sweep, model.contact_names, resume_rows), model.contact_names,
           resume_rows.has_value()),
      journal_(path_under(dir, fs::path("journal") / (sweep.name + ".states")),
               static_cast<size_t>(model.mesh.n_nodes) + 2 * model.semi_nodes.size(),
               resume_rows.value_or(0), resume_rows.value_or(0) > 0) {
  stored_.name = sweep.name;
  stored_.contacts = model.contact_names;
  if (deck.output.fields) fs::create_directories(path_under(dir, "fields"));
  if (resume_rows.value_or(0) > 0) adopt_previous();
}

void SweepRecorder::record(const BiasPoint& point, const std::vector<double>& state) {
  csv_.append(point);
  journal_.append(point.index, state);
  if (deck_.output.fields) {
    const std::string file = vtu_name(sweep_, point.index);
    const FieldsPoint info{point.index, model_.contact_names, point.voltages, point.currents};
    write_vtu(path_under(dir_, fs::path("fields") / file), mesh_,
              device_fields(model_, state, deck_.output.field_names), nullptr, &info);
    add_dataset(point, file);
    write_collections(point);
  }
  // The fields for results.h5 are made from the state when it is written.
  stored_.points.push_back({point, {}, state});
}

void SweepRecorder::add_dataset(const BiasPoint& point, const std::string& file) {
  datasets_.push_back({pvd_value(point), file});
  if (sweep_.outer_contact.empty()) return;
  const int swept = model_.contact_index(sweep_.contact);
  outer_datasets_[outer_value(point)].push_back({point.voltages[swept], file});
}

/// `<sweep>.pvd`, and for a nested sweep the collection of the point's
/// outer value, whose time is the swept voltage.
void SweepRecorder::write_collections(const BiasPoint& point) {
  write_pvd(path_under(dir_, fs::path("fields") / (sweep_.name + ".pvd")), datasets_);
  if (sweep_.outer_contact.empty()) return;
  const double outer = outer_value(point);
  write_pvd(path_under(dir_, fs::path("fields") / outer_pvd_name(sweep_, outer)),
            outer_datasets_[outer]);
}

double SweepRecorder::outer_value(const BiasPoint& point) const {
  return point.voltages[model_.contact_index(sweep_.outer_contact)];
}

std::vector<BiasPoint> SweepRecorder::points() const {
  std::vector<BiasPoint> out;
  for (const StoredPoint& p : stored_.points) out.push_back(p.point);
  return out;
}

double SweepRecorder::pvd_value(const BiasPoint& point) const {
  if (!sweep_.outer_contact.empty()) return point.index;
  return point.voltages[model_.contact_index(sweep_.contact)];
}

void SweepRecorder::adopt_previous() {
  const fs::path csv = path_under(dir_, sweep_.name + ".csv");
  const CurveTable table = read_curve_csv(csv);
  const auto states = journal_.read_all();
  if (states.size() != table.rows.size())
    throw IoError(csv.string() + ": " + std::to_string(table.rows.size()) +
                  " rows, but the journal holds " + std::to_string(states.size()) +
                  " points; rerun with --overwrite");
  const size_t n = model_.contact_names.size();
  for (size_t r = 0; r < table.rows.size(); ++r) {
    BiasPoint p;
    p.index = states[r].first;
    p.voltages.assign(table.rows[r].begin(), table.rows[r].begin() + n);
    p.currents.assign(table.rows[r].begin() + n, table.rows[r].begin() + 2 * n);
    p.newton_iterations = static_cast<int>(table.rows[r][2 * n]);
    stored_.points.push_back({p, {}, states[r].second});
    const std::string file = vtu_name(sweep_, p.index);
    if (deck_.output.fields && fs::exists(path_under(dir_, fs::path("fields") / file)))
      add_dataset(p, file);
  }
}

namespace {

/// The contact whose current the figures describe: the outer contact of a
/// nested gate sweep (the drain), else of the biased held ohmic contacts
/// the one carrying the largest current (solver/extract.hpp). -1 if the
/// sweep is not a transfer curve.
int output_contact(const DeviceModel& model, const SweepSpec& sweep, const SweepResult& result) {
  const int swept = model.contact_index(sweep.contact);
  if (swept < 0 || model.contact_kind[swept] != ContactKind::gate) return -1;
  if (!sweep.outer_contact.empty()) return model.contact_index(sweep.outer_contact);
  std::vector<int> biased;
  for (const auto& [name, v] : sweep.hold) {
    const int c = model.contact_index(name);
    if (c >= 0 && model.contact_kind[c] == ContactKind::ohmic && v != 0) biased.push_back(c);
  }
  std::vector<std::vector<double>> currents;
  for (const BiasPoint& p : result.points) currents.push_back(p.currents);
  return transfer_output_contact(biased, currents);
}

void put(std::map<std::string, double>& out, const std::string& key, std::optional<double> v) {
  if (v) out[key] = *v;
}

}  // namespace

std::map<std::string, double> SweepRecorder::figures(const SweepResult& result) const {
  std::map<std::string, double> out;
  const int out_c = output_contact(model_, sweep_, result);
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
    // At a high drain bias the device is saturated where gm peaks: the
    // threshold then comes from sqrt(Id) and says so in its name.
    const auto max_gm = threshold_max_gm_for_bias(c.first, c.second, vd);
    std::optional<double> vth;
    if (max_gm) vth = max_gm->vth;
    put(out,
        std::string(max_gm && max_gm->saturation ? "vth_max_gm_saturation_V" : "vth_max_gm_V") +
            suffix,
        vth);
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
