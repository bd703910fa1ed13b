// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera run`: mesh, discretize, solve the equilibrium, run every sweep,
// writing each converged point as it comes, and the state to resume from.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/commands.hpp"
#include "app/pipeline.hpp"
#include "app/sweep_recorder.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) {
  g_interrupted = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C stops at once
}

struct Interrupted {};

/// Points of an earlier session, read back from the sweep's CSV.
StoredSweep stored_from_csv(const fs::path& csv, const SweepSpec& sweep,
                            const std::vector<std::string>& contacts) {
  StoredSweep s{sweep.name, contacts, {}};
  if (!fs::exists(csv)) return s;
  const CurveTable t = read_curve_csv(csv);
  const size_t n = contacts.size();
  for (size_t r = 0; r < t.rows.size(); ++r) {
    BiasPoint p;
    p.index = static_cast<int>(r);
    p.voltages.assign(t.rows[r].begin(), t.rows[r].begin() + n);
    p.currents.assign(t.rows[r].begin() + n, t.rows[r].begin() + 2 * n);
    p.newton_iterations = static_cast<int>(t.rows[r][2 * n]);
    s.points.push_back({p, {}});
  }
  return s;
}

SweepSummary summary_from_stored(const StoredSweep& s) {
  SweepSummary summary;
  summary.result.name = s.name;
  for (const StoredPoint& p : s.points) summary.result.points.push_back(p.point);
  summary.result.points_requested = static_cast<int>(s.points.size());
  summary.result.completed = true;
  return summary;
}

}  // namespace

int run_command(const CommonArgs& args, const std::string& out_dir, bool overwrite, bool resume,
                int argc, char** argv) {
  Deck deck = load_deck(args.deck, args.sets);
  // Per-iteration Newton output for diagnosing convergence.
  if (const char* v = std::getenv("TESSERA_NEWTON_VERBOSE"); v && *v && *v != '0')
    deck.solver.newton.verbose = true;
  const fs::path dir(out_dir);
  const std::string fingerprint = deck_fingerprint(args.deck, args.sets);
  ResumeState saved;
  if (resume) {
    saved = read_resume_state(path_under(dir, "state"));
    if (saved.fingerprint != fingerprint)
      throw InputError(dir.string() +
                       ": the deck or its --set values changed since this run "
                       "started; rerun with --overwrite");
  }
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
  std::vector<SweepSummary> summaries;
  auto write_report = [&] {
    write_file_atomically(path_under(dir, "run_report.json"),
                          run_report_json(deck, meshed.report, model, summaries) + "\n");
  };
  if (!solve_equilibrium(model, equilibrium, deck.solver)) {
    std::fprintf(stderr, "tessera: the equilibrium solution did not converge\n");
    write_report();
    return kNotConverged;
  }
  if (resume && saved.state.size() != equilibrium.size())
    throw InputError(dir.string() + "/state: saved for a different mesh; rerun with --overwrite");

  std::signal(SIGINT, on_interrupt);
  std::vector<StoredSweep> stored;
  bool all_converged = true, interrupted = false;
  for (size_t i = 0; i < deck.sweeps.size() && !interrupted; ++i) {
    const SweepSpec& sweep = deck.sweeps[i];
    const fs::path csv = path_under(dir, sweep.name + ".csv");
    if (resume && static_cast<int>(i) < saved.sweep) {
      stored.push_back(stored_from_csv(csv, sweep, model.contact_names));
      summaries.push_back(summary_from_stored(stored.back()));
      continue;
    }
    const bool continuing = resume && static_cast<int>(i) == saved.sweep && saved.next_point > 0;
    std::vector<double> state = continuing ? saved.state : equilibrium;
    if (continuing)
      model.contact_voltage = saved.voltages;
    else
      std::fill(model.contact_voltage.begin(), model.contact_voltage.end(), 0.0);
    SweepRecorder recorder(dir, deck, meshed.mesh, model, sweep, continuing);
    if (continuing) recorder.adopt_previous(stored_from_csv(csv, sweep, model.contact_names));
    SweepSummary summary;
    try {
      summary.result = run_sweep(
          model, sweep, state, deck.solver,
          [&](const BiasPoint& p, const std::vector<double>& x) {
            recorder.record(p, x);
            write_resume_state(path_under(dir, "state"), {fingerprint, static_cast<int>(i),
                                                          p.index + 1, model.contact_voltage, x});
            if (g_interrupted) throw Interrupted{};
          },
          continuing ? saved.next_point : 0);
    } catch (const Interrupted&) {
      interrupted = true;
      summary.result.name = sweep.name;
      for (const StoredPoint& p : recorder.stored().points)
        summary.result.points.push_back(p.point);
    }
    if (!interrupted)
      write_resume_state(path_under(dir, "state"),
                         {fingerprint, static_cast<int>(i) + 1, 0, {}, {}});
    summary.figures = recorder.figures(summary.result);
    all_converged = all_converged && summary.result.completed;
    summaries.push_back(std::move(summary));
    stored.push_back(std::move(recorder.stored()));
    write_report();
  }
  write_results_h5(dir / "results.h5", meshed.mesh, stored);
  write_report();
  if (interrupted) {
    std::fprintf(stderr, "tessera: interrupted; converged points saved, continue with --resume\n");
    return 130;
  }
  std::fprintf(stderr, "results in %s\n", dir.string().c_str());
  return all_converged ? kDone : kNotConverged;
}

}  // namespace tessera::app
