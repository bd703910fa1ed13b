// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera run`: mesh, discretize, solve the equilibrium, run every sweep,
// writing each converged point as it comes.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/commands.hpp"
#include "app/pipeline.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

/// Everything written while one sweep runs: CSV rows, VTU per point, the
/// PVD listing them, and the fields kept for results.h5.
class SweepRecorder {
 public:
  SweepRecorder(const fs::path& dir, const Deck& deck, const Mesh& mesh, const DeviceModel& model,
                const SweepSpec& sweep)
      : dir_(dir),
        deck_(deck),
        mesh_(mesh),
        model_(model),
        sweep_(sweep),
        csv_(dir / (sweep.name + ".csv"), model.contact_names, false) {
    stored_.name = sweep.name;
    stored_.contacts = model.contact_names;
    if (deck.output.fields) fs::create_directories(dir / "fields");
  }

  void record(const BiasPoint& point, const std::vector<double>& state) {
    csv_.append(point);
    NodeFields fields = device_fields(model_, state);
    if (deck_.output.fields) {
      const std::string file = sweep_.name + "_" + std::to_string(point.index) + ".vtu";
      write_vtu(dir_ / "fields" / file, mesh_, fields);
      const int swept = model_.contact_index(sweep_.contact);
      datasets_.push_back({point.voltages[swept], file});
      write_pvd(dir_ / "fields" / (sweep_.name + ".pvd"), datasets_);
    }
    stored_.points.push_back({point, std::move(fields)});
  }

  StoredSweep& stored() { return stored_; }

 private:
  fs::path dir_;
  const Deck& deck_;
  const Mesh& mesh_;
  const DeviceModel& model_;
  const SweepSpec& sweep_;
  CsvCurveWriter csv_;
  std::vector<std::pair<double, std::string>> datasets_;
  StoredSweep stored_;
};

}  // namespace

int run_command(const CommonArgs& args, const std::string& out_dir, bool overwrite, bool resume,
                int argc, char** argv) {
  if (resume) throw InputError("--resume: not supported yet; rerun with --overwrite");
  const Deck deck = load_deck(args.deck, args.sets);
  const fs::path dir(out_dir);
  prepare_output_dir(dir, overwrite, resume);
  MeshedDevice meshed = mesh_device(deck);
  write_mesh_outputs(dir, meshed);

  auto t0 = std::chrono::steady_clock::now();
  const BoxMesh box = build_box_mesh(meshed.mesh);
  DeviceModel model(deck.device, box, deck.physics);
  meshed.report.timings_s["discretization"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  PetscSession petsc(&argc, &argv, deck.solver.petsc_options);
  std::vector<double> equilibrium;
  if (!solve_equilibrium(model, equilibrium, deck.solver)) {
    std::fprintf(stderr, "tessera: the equilibrium solution did not converge\n");
    write_file_atomically(dir / "run_report.json",
                          run_report_json(deck, meshed.report, model, {}) + "\n");
    return kNotConverged;
  }
  std::vector<SweepSummary> summaries;
  std::vector<StoredSweep> stored;
  bool all_converged = true;
  for (const SweepSpec& sweep : deck.sweeps) {
    std::vector<double> state = equilibrium;
    std::fill(model.contact_voltage.begin(), model.contact_voltage.end(), 0.0);
    SweepRecorder recorder(dir, deck, meshed.mesh, model, sweep);
    SweepSummary summary;
    summary.result = run_sweep(model, sweep, state, deck.solver,
                               [&](const BiasPoint& p, const std::vector<double>& x) {
                                 recorder.record(p, x);
                               });
    all_converged = all_converged && summary.result.completed;
    summaries.push_back(std::move(summary));
    stored.push_back(std::move(recorder.stored()));
    write_file_atomically(dir / "run_report.json",
                          run_report_json(deck, meshed.report, model, summaries) + "\n");
  }
  write_results_h5(dir / "results.h5", meshed.mesh, stored);
  write_file_atomically(dir / "run_report.json",
                        run_report_json(deck, meshed.report, model, summaries) + "\n");
  std::fprintf(stderr, "results in %s\n", dir.string().c_str());
  return all_converged ? kDone : kNotConverged;
}

}  // namespace tessera::app
