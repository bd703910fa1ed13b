// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera run`: mesh, discretize, solve the equilibrium, run every sweep,
// writing each converged point as it comes, and the state to resume from.
//
// Crash consistency: per point, the CSV row and the journal record are
// appended first, the state naming them committed is renamed into place
// last. Killed at any moment, the outputs hold at most one point beyond
// the state, which --resume cuts off and computes again from the saved
// cursor, so every point appears once and with the numbers of an
// uninterrupted run.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <unistd.h>

#include "app/adapt.hpp"
#include "app/commands.hpp"
#include "app/pipeline.hpp"
#include "app/run_log.hpp"
#include "app/run_summary.hpp"
#include "app/sweep_recorder.hpp"
#include "device/build_info.hpp"
#include "io/paths.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_stop_signal(int signal) {
  g_interrupted = true;
  std::signal(signal, SIG_DFL);  // a second one stops at once
}

/// Ctrl-C, `kill` and a closed terminal all stop after the point in
/// progress, with what converged saved.
void handle_stop_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, on_stop_signal);
}

struct Interrupted {};

SweepSummary summary_from_stored(const SweepRecorder& recorder) {
  SweepSummary summary;
  summary.result.name = recorder.stored().name;
  summary.result.points = recorder.points();
  summary.result.points_requested = static_cast<int>(summary.result.points.size());
  summary.result.completed = true;
  summary.figures = recorder.figures(summary.result);
  return summary;
}

ResumeState read_matching_state(const fs::path& dir, const std::string& fingerprint) {
  ResumeState saved = read_resume_state(path_under(dir, "state"));
  if (saved.fingerprint != fingerprint)
    throw InputError(dir.string() +
                     ": the deck or its --set values changed since this run "
                     "started; rerun with --overwrite");
  return saved;
}

void check_same_mesh(const fs::path& dir, const ResumeState& saved, const std::string& mesh_hash,
                     const Deck& deck) {
  if (saved.mesh_hash == mesh_hash) return;
  std::string which = "the mesh";
  if (deck.mesh.type == MeshType::file) which += " file " + deck.mesh.file;
  throw InputError(dir.string() + ": " + which +
                   " changed since this run started (the saved state belongs to another "
                   "mesh); rerun with --overwrite");
}

/// The line that opens each invocation's part of run.log (a resumed run
/// appends to it): what ran, with which build, when.
std::string run_log_header(int argc, char** argv, bool resume) {
  const BuildInfo& build = build_info();
  std::string command;
  for (int k = 0; k < argc; ++k) command += (k ? " " : "") + std::string(argv[k]);
  return std::string(resume ? "\n" : "") + "==== " + utc_time_stamp() + ": tessera " +
         build.version + " (commit " + build.commit + ", " + build.build_type +
         " build): " + command + "\n";
}

/// The silenced process's own stderr, for an error of its own.
int g_own_stderr = -1;

/// In a parallel run the processes other than the first print nothing:
/// they run the same steps, and the first one's lines say it all
/// (docs/design.md, "Parallel runs").
void silence_other_processes() {
  if (process_rank() == 0) return;
  std::fflush(stdout);
  std::fflush(stderr);
  g_own_stderr = ::dup(STDERR_FILENO);
  if (std::freopen("/dev/null", "w", stdout) == nullptr ||
      std::freopen("/dev/null", "w", stderr) == nullptr) {
    // Nothing to do: the lines would only repeat the first process's.
  }
}

int run_deck(const CommonArgs& args, Deck& deck, const fs::path& dir, bool overwrite, bool resume,
             int argc, char** argv, std::chrono::steady_clock::time_point started);

}  // namespace

int run_command(const CommonArgs& args, const std::string& out_dir, bool overwrite, bool resume,
                int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  Deck deck = load_deck_for(args.deck, args.sets, args.strict);
  // Per-iteration Newton output for diagnosing convergence.
  if (const char* v = std::getenv("TESSERA_NEWTON_VERBOSE"); v && *v && *v != '0')
    deck.solver.newton.verbose = true;
  // Before anything is written: only the first process of a parallel run
  // writes, so each must know which it is.
  PetscSession petsc(&argc, &argv, deck.solver.petsc_options);
  silence_other_processes();
  if (process_count() == 1)
    return run_deck(args, deck, out_dir, overwrite, resume, argc, argv, started);
  // An error on one process must end them all, not leave the others
  // waiting in a collective solve; the status is the one main would give.
  try {
    return run_deck(args, deck, out_dir, overwrite, resume, argc, argv, started);
  } catch (...) {
    // The error may be this process's alone: it is printed, even if the
    // first process prints the same.
    if (g_own_stderr >= 0) {
      std::fflush(stderr);
      ::dup2(g_own_stderr, STDERR_FILENO);
      std::fprintf(stderr, "tessera (process %d): ", process_rank());
    }
    abort_all_processes(report_current_exception());
  }
}

namespace {

int run_deck(const CommonArgs& args, Deck& deck, const fs::path& dir, bool overwrite, bool resume,
             int argc, char** argv, std::chrono::steady_clock::time_point started) {
  // The first process alone writes (docs/design.md, "Parallel runs").
  const bool writer = process_rank() == 0;
  // From the start: a signal during meshing stops the run at the first
  // point rather than killing it with nothing saved. After
  // PetscInitialize, which installs handlers of its own (SIGHUP, ...).
  handle_stop_signals();
  std::optional<OutputLock> lock;
  if (writer) lock.emplace(dir);
  // The others wait for the lock: a folder in use stops every process
  // (abort_all_processes) before any reads it.
  on_any_process(false);
  const std::string fingerprint = deck_fingerprint(args.deck, args.sets);
  ResumeState saved;
  if (resume && !fs::exists(path_under(dir, "state"))) {
    // Killed before its first point: nothing was committed, so resuming is
    // starting over.
    std::fprintf(stderr, "%s: no point was saved yet; starting from the first point\n",
                 dir.string().c_str());
    resume = false;
    overwrite = true;
  }
  if (resume) {
    saved = read_matching_state(dir, fingerprint);
    if (saved.finished) {
      std::fprintf(stderr, "%s: this run already finished (%zu sweeps); nothing to resume\n",
                   dir.string().c_str(), deck.sweeps.size());
      return kDone;
    }
  }
  if (writer) {
    prepare_output_dir(dir, overwrite, resume);
    start_run_log(path_under(dir, "run.log"), run_log_header(argc, argv, resume));
  }
  // Adaptation first: the run's outputs use its last solved round's mesh.
  // Every process runs the rounds, as it runs the sweeps.
  std::optional<AdaptHistory> adapted;
  std::optional<MeshedDevice> adapted_mesh;
  if (deck.adapt) {
    Adapted a = adapt_mesh(deck);
    adapted = std::move(a.history);
    adapted_mesh = std::move(a.meshed);
  }
  // Every process meshes, the same mesh: the mesher is deterministic.
  MeshedDevice meshed = adapted_mesh ? std::move(*adapted_mesh) : mesh_device(deck);
  const std::string mesh_hash = mesh_fingerprint(meshed.mesh);
  if (resume) check_same_mesh(dir, saved, mesh_hash, deck);
  if (writer) write_mesh_outputs(dir, meshed);

  auto t0 = std::chrono::steady_clock::now();
  const BoxMesh box = build_box_mesh(meshed.mesh);
  DeviceModel model(deck.device, box, deck.physics);
  meshed.report.timings_s["discretization"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  check_linear_solver_options(deck.solver.newton);
  std::vector<double> equilibrium;
  std::vector<SweepSummary> summaries;
  auto write_report = [&] {
    if (!writer) return;
    write_file_atomically(
        path_under(dir, "run_report.json"),
        run_report_json(deck, meshed.report, model, summaries, adapted ? &*adapted : nullptr) +
            "\n");
  };
  if (!solve_equilibrium(model, equilibrium, deck.solver)) {
    std::fprintf(stderr, "tessera: the equilibrium solution did not converge\n");
    write_report();
    return kNotConverged;
  }

  const fs::path state_path = path_under(dir, "state");
  ResumeState progress{fingerprint, mesh_hash, 0, false, {}, {}};
  std::vector<StoredSweep> stored;
  bool all_converged = true, interrupted = false;
  for (size_t i = 0; i < deck.sweeps.size() && !interrupted; ++i) {
    const SweepSpec& sweep = deck.sweeps[i];
    const int index = static_cast<int>(i);
    const bool done_before = resume && index < saved.sweep;
    const bool in_progress = resume && index == saved.sweep;
    std::optional<long> resume_rows;
    if (done_before || in_progress) resume_rows = i < saved.rows.size() ? saved.rows[i] : 0;
    progress.sweep = index;
    if (done_before) {
      if (writer) {
        SweepRecorder recorder(dir, deck, meshed.mesh, model, sweep, resume_rows);
        progress.rows.push_back(recorder.rows());
        summaries.push_back(summary_from_stored(recorder));
        stored.push_back(std::move(recorder.stored()));
      }
      continue;
    }
    std::optional<SweepRecorder> recorder;
    if (writer) recorder.emplace(dir, deck, meshed.mesh, model, sweep, resume_rows);
    progress.rows.push_back(recorder ? recorder->rows() : 0);
    SweepCursor cursor;
    if (in_progress && !saved.cursor.history.empty()) {
      cursor = saved.cursor;
    } else {
      std::fill(model.contact_voltage.begin(), model.contact_voltage.end(), 0.0);
      cursor = start_cursor(model, sweep, equilibrium);
    }
    SweepSummary summary;
    try {
      summary.result = run_sweep(model, sweep, cursor, deck.solver,
                                 [&](const BiasPoint& p, const SweepCursor& after) {
                                   if (writer) {
                                     recorder->record(p, after.state());
                                     progress.rows.back() = recorder->rows();
                                     progress.cursor = after;
                                     write_resume_state(state_path, progress);
                                   }
                                   // A signal may reach one process only.
                                   if (on_any_process(g_interrupted)) throw Interrupted{};
                                 });
    } catch (const Interrupted&) {
      interrupted = true;
      summary.result.name = sweep.name;
    }
    all_converged = all_converged && summary.result.completed;
    if (!writer) continue;
    summary.result.points = recorder->points();
    if (!interrupted) {
      progress.sweep = index + 1;
      progress.cursor = {};
      write_resume_state(state_path, progress);
    }
    summary.figures = recorder->figures(summary.result);
    summaries.push_back(std::move(summary));
    stored.push_back(std::move(recorder->stored()));
    write_report();
  }
  // Every process holds the whole state, so the first writes the fields
  // and results.h5 alone, as on one process.
  if (writer)
    write_results_h5(path_under(dir, "results.h5"), meshed.mesh, stored,
                     [&](const std::vector<double>& state) {
                       return device_fields(model, state, deck.output.field_names);
                     });
  write_report();
  if (interrupted) {
    std::fprintf(stderr, "tessera: interrupted; converged points saved, continue with --resume\n");
    return 130;
  }
  progress.finished = true;
  if (writer) write_resume_state(state_path, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "%s", run_summary(summaries, seconds).c_str());
  std::fprintf(stderr, "results in %s\n", dir.string().c_str());
  // Adaptation that stopped short of its target (the node budget, ...)
  // is a result like a sweep that did not converge: kept, and exit 3.
  if (adapted && !adapted->reached_target())
    std::fprintf(stderr, "tessera: mesh adaptation stopped short of its target (%s)\n",
                 adapted->stopped.c_str());
  const bool adapt_ok = !adapted || adapted->reached_target();
  return all_converged && adapt_ok ? kDone : kNotConverged;
}

}  // namespace

}  // namespace tessera::app
