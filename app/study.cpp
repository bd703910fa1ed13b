// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera study`: the deck's [study] variants, each a `tessera run` of the
// deck with --set of its values into DIR/<variant> (docs/design.md,
// "Commands"). A variant's own state says whether it finished, so a re-run
// skips it, and --resume continues one that was interrupted; study.csv and
// figures.csv are rewritten, whole, as each variant ends. With
// [study.mesh_error] every variant has a refined twin, run alike into
// DIR/refined/<variant>, and mesh_error.csv compares the two.
#include <charconv>
#include <chrono>
#include <cstdio>
#include <map>

#include "app/commands.hpp"
#include "app/pipeline.hpp"
#include "app/study_jobs.hpp"
#include "io/paths.hpp"
#include "io/run_state.hpp"
#include "io/study_results.hpp"
#include "io/writers.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

/// A variant, or its refined twin, as the study runs it.
struct PlannedVariant {
  const StudyVariant* spec = nullptr;
  std::string name;                       ///< `<variant>`, or `refined/<variant>` for a twin
  std::vector<std::string> sets;          ///< the study's --set, then the variant's
  std::optional<StudyQuantity> quantity;  ///< from its own deck: `at` may use its parameters
  fs::path dir;                           ///< DIR/<name>, absolute
  std::string fingerprint;                ///< deck_fingerprint of its `tessera run`
};

/// One `tessera run` of the study: a variant or its refined twin.
struct Job {
  std::size_t variant = 0;
  bool refined = false;
};

/// What every step of a study reads.
struct Study {
  const CommonArgs& args;
  const StudyArgs& options;
  const StudySpec& spec;
  fs::path dir;
  std::vector<std::string> sweeps;  ///< the deck's sweep names
  std::vector<PlannedVariant> planned;
  std::vector<PlannedVariant> refined;  ///< the twins, as `planned`; none without mesh_error
};

const PlannedVariant& planned_run(const Study& study, Job job) {
  return job.refined ? study.refined[job.variant] : study.planned[job.variant];
}

/// The jobs of every variant, each followed by its twin.
std::vector<Job> all_jobs(const Study& study) {
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < study.planned.size(); ++i) {
    jobs.push_back({i, false});
    if (!study.refined.empty()) jobs.push_back({i, true});
  }
  return jobs;
}

std::vector<std::string> sweep_names(const Deck& deck) {
  std::vector<std::string> names;
  for (const SweepSpec& s : deck.sweeps) names.push_back(s.name);
  return names;
}

/// The shortest text that reads back as `value`, for --set.
std::string number_text(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

/// `name`'s run of `variant` with `sets` after the study's own; its deck
/// loaded, any problem added to `problems`.
PlannedVariant plan_run(const CommonArgs& args, const StudyVariant& variant,
                        const std::string& name, const std::vector<std::string>& sets,
                        const fs::path& dir, std::vector<std::string>& problems,
                        std::optional<StudyMeshError>* mesh_error = nullptr) {
  PlannedVariant p{&variant, name, args.sets, std::nullopt, fs::absolute(path_under(dir, name)),
                   ""};
  p.sets.insert(p.sets.end(), sets.begin(), sets.end());
  p.fingerprint = deck_fingerprint(args.deck, p.sets);
  try {
    const Deck deck = load_deck(args.deck, p.sets);
    if (deck.study) p.quantity = deck.study->quantity;
    if (deck.study && mesh_error) *mesh_error = deck.study->mesh_error;
  } catch (const DeckError& e) {
    for (const std::string& line : e.problems) problems.push_back("variant " + name + ": " + line);
  }
  return p;
}

/// Every variant's deck (and its twin's) is loaded before any runs, so that
/// a value its deck refuses stops the study at once, with every such
/// problem listed. A twin sets the refinement parameter to the variant's
/// own value of it (as its deck evaluates it) times the factor.
void plan_variants(const CommonArgs& args, const StudySpec& study, const fs::path& dir,
                   std::vector<PlannedVariant>& planned, std::vector<PlannedVariant>& refined) {
  std::vector<std::string> problems;
  for (const StudyVariant& variant : study.variants) {
    std::optional<StudyMeshError> own;
    const std::size_t known = problems.size();
    planned.push_back(plan_run(args, variant, variant.name, variant.sets, dir, problems, &own));
    if (!study.mesh_error || problems.size() > known) continue;  // a bad variant is refused
    const StudyMeshError& m = own ? *own : *study.mesh_error;
    std::vector<std::string> sets = variant.sets;
    sets.push_back(m.parameter + "=" + number_text(m.value * m.factor));
    refined.push_back(plan_run(args, variant, "refined/" + variant.name, sets, dir, problems));
  }
  if (!problems.empty()) throw DeckError(problems);
}

std::vector<std::string> run_argv(const Study& study, const PlannedVariant& v) {
  std::vector<std::string> argv{tessera_executable(),
                                "run",
                                fs::absolute(study.args.deck).string(),
                                "-o",
                                v.dir.string(),
                                study.options.overwrite ? "--overwrite" : "--resume"};
  if (study.args.strict) argv.emplace_back("--strict");
  for (const std::string& s : v.sets) {
    argv.emplace_back("--set");
    argv.push_back(s);
  }
  return argv;
}

/// The run's folder as it is. A run that finished with another deck or
/// --set is `outdated`: its numbers are not this study's.
RefinedOutcome outcome_from_folder(const Study& study, const PlannedVariant& v) {
  RefinedOutcome o;
  o.files = read_variant_files(v.dir, study.sweeps);
  o.status = folder_status(o.files);
  if (o.files.finished && o.files.fingerprint != v.fingerprint) o.status = "outdated";
  if (v.quantity) o.quantity = study_quantity(*v.quantity, o.files);
  return o;
}

/// Puts a run's outcome in its place: the variant's own or its twin's.
void store(VariantOutcome& o, const Job& job, RefinedOutcome run) {
  if (job.refined) {
    o.refined = std::move(run);
    return;
  }
  o.status = std::move(run.status);
  o.exit_status = run.exit_status;
  o.files = std::move(run.files);
  o.quantity = run.quantity;
}

/// The word for a run's exit status in figures.csv (docs/design.md, "Exit status").
std::string status_word(int exit_status) {
  switch (exit_status) {
    case kDone:
      return "finished";
    case kNotConverged:
      return "not_converged";
    case kBadInput:
      return "bad_input";
    case 130:
      return "interrupted";
    default:
      return "failed";
  }
}

void write_tables(const Study& study, const std::vector<VariantOutcome>& outcomes) {
  write_file_atomically(path_under(study.dir, "study.csv"), study_csv(study.spec, outcomes));
  write_file_atomically(path_under(study.dir, "figures.csv"), figures_csv(study.spec, outcomes));
  if (!study.spec.mesh_error) return;
  write_file_atomically(path_under(study.dir, "mesh_error.csv"),
                        mesh_error_csv(study.spec, outcomes));
  write_file_atomically(path_under(study.dir, "mesh_error_flags.csv"),
                        mesh_error_flags_csv(mesh_error_flags(study.spec, outcomes)));
}

/// A warning per trend of the quantity smaller than the mesh error.
void warn_mesh_error_flags(const Study& study, const std::vector<VariantOutcome>& outcomes) {
  for (const MeshErrorFlag& flag : mesh_error_flags(study.spec, outcomes))
    std::fprintf(stderr, "study: warning: %s: %s\n", study.spec.quantity->name.c_str(),
                 describe_flag(flag).c_str());
}

/// 0 when every variant (and twin) finished; else bad input (2) before a
/// failure of another kind (1) before the rest (3: not converged, not run).
int study_status(const Study& study, const std::vector<VariantOutcome>& outcomes) {
  std::vector<const std::string*> statuses;
  for (const VariantOutcome& o : outcomes) {
    statuses.push_back(&o.status);
    if (!study.refined.empty()) statuses.push_back(&o.refined.status);
  }
  int status = kDone;
  for (const std::string* s : statuses) {
    if (*s == "finished") continue;
    if (*s == "bad_input") return kBadInput;
    if (*s == "failed") status = kInternal;
    if (status == kDone) status = kNotConverged;
  }
  return status;
}

/// The study's folder: refused if it is a run's output folder; temporaries
/// of a killed study (write_file_atomically) removed.
void prepare_study_dir(const Study& study) {
  const fs::path& dir = study.dir;
  for (const char* name : {"state", "run_report.json", "results.h5"})
    if (fs::exists(path_under(dir, name)))
      throw InputError(dir.string() + ": holds the results of a `tessera run` (" + name +
                       "); give the study a folder of its own");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove(entry.path(), ec);
  fs::create_directories(path_under(dir, "logs"), ec);
  if (!study.refined.empty()) {
    fs::create_directories(path_under(dir, "logs/refined"), ec);
    fs::create_directories(path_under(dir, "refined"), ec);
  }
}

int collect(const Study& study) {
  std::vector<VariantOutcome> outcomes(study.planned.size());
  std::map<std::string, int> counts;
  for (const Job& job : all_jobs(study)) {
    RefinedOutcome run = outcome_from_folder(study, planned_run(study, job));
    ++counts[(job.refined ? "refined " : "") + run.status];
    store(outcomes[job.variant], job, std::move(run));
  }
  write_tables(study, outcomes);
  std::string summary;
  for (const auto& [status, n] : counts)
    summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  std::fprintf(stderr, "study: collected %zu variants (%s) into %s\n", study.planned.size(),
               summary.c_str(), study.dir.string().c_str());
  warn_mesh_error_flags(study, outcomes);
  const int finished = counts["finished"] + counts["refined finished"];
  return finished == static_cast<int>(all_jobs(study).size()) ? kDone : kNotConverged;
}

/// The outcomes as the folders stand, and the runs left to do: all but
/// those that finished with this deck and --set (unless --overwrite).
std::vector<Job> skip_finished(const Study& study, std::vector<VariantOutcome>& outcomes) {
  std::vector<Job> queue;
  const std::size_t n = study.planned.size();
  outcomes.assign(n, {});
  for (const Job& job : all_jobs(study)) {
    const PlannedVariant& v = planned_run(study, job);
    RefinedOutcome o = outcome_from_folder(study, v);
    const bool done = o.status == "finished" || o.status == "not_converged";
    if (study.options.overwrite || !done) {
      store(outcomes[job.variant], job, std::move(o));
      queue.push_back(job);
      continue;
    }
    o.exit_status = o.status == "finished" ? kDone : kNotConverged;
    std::fprintf(stderr, "study: [%zu/%zu] %s already finished (%s); skipped\n", job.variant + 1, n,
                 v.name.c_str(), o.status.c_str());
    store(outcomes[job.variant], job, std::move(o));
  }
  return queue;
}

/// Runs the queued jobs, `--jobs` at a time, rewriting the tables as
/// each ends; no new one starts once a stop is requested.
void run_queue(const Study& study, const std::vector<Job>& queue,
               std::vector<VariantOutcome>& outcomes) {
  using Clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<Job, Clock::time_point>> running;
  const std::size_t n = study.planned.size();
  const auto jobs = static_cast<std::size_t>(std::max(1, study.options.jobs));
  std::size_t next = 0;
  while (true) {
    while (!study_stop_requested() && running.size() < jobs && next < queue.size()) {
      const Job job = queue[next++];
      const PlannedVariant& v = planned_run(study, job);
      const fs::path log = path_under(study.dir, "logs/" + v.name + ".log");
      running[start_child(run_argv(study, v), log)] = {job, Clock::now()};
      std::fprintf(stderr, "study: [%zu/%zu] %s started (log %s)\n", job.variant + 1, n,
                   v.name.c_str(), log.string().c_str());
    }
    if (running.empty()) return;
    std::vector<pid_t> pids;
    for (const auto& [pid, entry] : running) pids.push_back(pid);
    const ChildExit ended = wait_for_child(pids);
    const auto it = running.find(ended.pid);
    if (it == running.end()) return;  // no child left to wait for
    const auto [job, started] = it->second;
    running.erase(it);
    const PlannedVariant& v = planned_run(study, job);
    RefinedOutcome o = outcome_from_folder(study, v);
    o.exit_status = ended.status;
    o.status = status_word(ended.status);
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    std::fprintf(stderr, "study: [%zu/%zu] %s %s (exit %d, %.1f s)\n", job.variant + 1, n,
                 v.name.c_str(), o.status.c_str(), ended.status, seconds);
    store(outcomes[job.variant], job, std::move(o));
    write_tables(study, outcomes);
  }
}

}  // namespace

int study_command(const CommonArgs& args, const StudyArgs& options) {
  const Deck deck = load_deck_for(args.deck, args.sets, args.strict);
  if (!deck.study)
    throw InputError(args.deck +
                     ": has no [study] section; add one to say which parameters to vary "
                     "(docs/deck.md, [study])");
  const fs::path dir(options.out_dir);
  std::vector<PlannedVariant> planned, refined;
  plan_variants(args, *deck.study, dir, planned, refined);
  const Study study{
      args, options, *deck.study, dir, sweep_names(deck), std::move(planned), std::move(refined)};
  if (options.list) {
    for (const Job& job : all_jobs(study))
      std::printf("%s\n", shell_command(run_argv(study, planned_run(study, job))).c_str());
    return kDone;
  }
  handle_study_stop_signals();
  const OutputLock lock(dir);
  prepare_study_dir(study);
  if (options.collect) return collect(study);
  std::vector<VariantOutcome> outcomes;
  const std::vector<Job> queue = skip_finished(study, outcomes);
  write_tables(study, outcomes);
  run_queue(study, queue, outcomes);
  if (study_stop_requested()) {
    std::fprintf(stderr, "study: interrupted; run it again to continue where it stopped\n");
    return 130;
  }
  warn_mesh_error_flags(study, outcomes);
  const int status = study_status(study, outcomes);
  std::fprintf(stderr, "study: %zu variants, %s; study.csv and figures.csv in %s\n",
               study.planned.size(), status == kDone ? "all finished" : "not all finished",
               dir.string().c_str());
  return status;
}

}  // namespace tessera::app
