// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera study`: the deck's [study] variants, each a `tessera run` of the
// deck with --set of its values into DIR/<variant> (docs/design.md,
// "Commands"). A variant's own state says whether it finished, so a re-run
// skips it, and --resume continues one that was interrupted; study.csv and
// figures.csv are rewritten, whole, as each variant ends.
#include <chrono>
#include <cstdio>
#include <map>

#include "app/commands.hpp"
#include "app/pipeline.hpp"
#include "app/study_jobs.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

namespace {

/// A variant as the study runs it.
struct PlannedVariant {
  const StudyVariant* spec = nullptr;
  std::vector<std::string> sets;          ///< the study's --set, then the variant's
  std::optional<StudyQuantity> quantity;  ///< from its own deck: `at` may use its parameters
  fs::path dir;                           ///< DIR/<variant>, absolute
  std::string fingerprint;                ///< deck_fingerprint of its `tessera run`
};

/// What every step of a study reads.
struct Study {
  const CommonArgs& args;
  const StudyArgs& options;
  const StudySpec& spec;
  fs::path dir;
  std::vector<std::string> sweeps;  ///< the deck's sweep names
  std::vector<PlannedVariant> planned;
};

std::vector<std::string> sweep_names(const Deck& deck) {
  std::vector<std::string> names;
  for (const SweepSpec& s : deck.sweeps) names.push_back(s.name);
  return names;
}

/// Every variant's deck is loaded before any runs, so that a value its deck
/// refuses stops the study at once, with every such problem listed.
std::vector<PlannedVariant> plan_variants(const CommonArgs& args, const StudySpec& study,
                                          const fs::path& dir) {
  std::vector<PlannedVariant> planned;
  std::vector<std::string> problems;
  for (const StudyVariant& variant : study.variants) {
    PlannedVariant p{&variant, args.sets, std::nullopt, fs::absolute(path_under(dir, variant.name)),
                     ""};
    p.sets.insert(p.sets.end(), variant.sets.begin(), variant.sets.end());
    p.fingerprint = deck_fingerprint(args.deck, p.sets);
    try {
      const Deck deck = load_deck(args.deck, p.sets);
      if (deck.study) p.quantity = deck.study->quantity;
    } catch (const DeckError& e) {
      for (const std::string& line : e.problems)
        problems.push_back("variant " + variant.name + ": " + line);
    }
    planned.push_back(std::move(p));
  }
  if (!problems.empty()) throw DeckError(problems);
  return planned;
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

/// The variant's folder as it is. A run that finished with another deck or
/// --set is `outdated`: its numbers are not this study's.
VariantOutcome outcome_from_folder(const Study& study, const PlannedVariant& v) {
  VariantOutcome o;
  o.files = read_variant_files(v.dir, study.sweeps);
  o.status = folder_status(o.files);
  if (o.files.finished && o.files.fingerprint != v.fingerprint) o.status = "outdated";
  if (v.quantity) o.quantity = study_quantity(*v.quantity, o.files);
  return o;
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
}

/// 0 when every variant finished; else bad input (2) before a failure of
/// another kind (1) before the rest (3: not converged, not run).
int study_status(const std::vector<VariantOutcome>& outcomes) {
  int status = kDone;
  for (const VariantOutcome& o : outcomes) {
    if (o.status == "finished") continue;
    if (o.status == "bad_input") return kBadInput;
    if (o.status == "failed") status = kInternal;
    if (status == kDone) status = kNotConverged;
  }
  return status;
}

/// The study's folder: refused if it is a run's output folder; temporaries
/// of a killed study (write_file_atomically) removed.
void prepare_study_dir(const fs::path& dir) {
  for (const char* name : {"state", "run_report.json", "results.h5"})
    if (fs::exists(path_under(dir, name)))
      throw InputError(dir.string() + ": holds the results of a `tessera run` (" + name +
                       "); give the study a folder of its own");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove(entry.path(), ec);
  fs::create_directories(path_under(dir, "logs"), ec);
}

int collect(const Study& study) {
  std::vector<VariantOutcome> outcomes;
  std::map<std::string, int> counts;
  for (const PlannedVariant& v : study.planned) {
    outcomes.push_back(outcome_from_folder(study, v));
    ++counts[outcomes.back().status];
  }
  write_tables(study, outcomes);
  std::string summary;
  for (const auto& [status, n] : counts)
    summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  std::fprintf(stderr, "study: collected %zu variants (%s) into %s\n", study.planned.size(),
               summary.c_str(), study.dir.string().c_str());
  return counts["finished"] == static_cast<int>(study.planned.size()) ? kDone : kNotConverged;
}

/// The outcomes as the folders stand, and the variants left to run: all
/// but those that finished with this deck and --set (unless --overwrite).
std::vector<std::size_t> skip_finished(const Study& study, std::vector<VariantOutcome>& outcomes) {
  std::vector<std::size_t> queue;
  const std::size_t n = study.planned.size();
  for (std::size_t i = 0; i < n; ++i) {
    outcomes.push_back(outcome_from_folder(study, study.planned[i]));
    VariantOutcome& o = outcomes.back();
    const bool done = o.status == "finished" || o.status == "not_converged";
    if (study.options.overwrite || !done) {
      queue.push_back(i);
      continue;
    }
    o.exit_status = o.status == "finished" ? kDone : kNotConverged;
    std::fprintf(stderr, "study: [%zu/%zu] %s already finished (%s); skipped\n", i + 1, n,
                 study.planned[i].spec->name.c_str(), o.status.c_str());
  }
  return queue;
}

/// Runs the queued variants, `--jobs` at a time, rewriting the tables as
/// each ends; no new one starts once a stop is requested.
void run_queue(const Study& study, const std::vector<std::size_t>& queue,
               std::vector<VariantOutcome>& outcomes) {
  using Clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  const std::size_t n = study.planned.size();
  const auto jobs = static_cast<std::size_t>(std::max(1, study.options.jobs));
  std::size_t next = 0;
  while (true) {
    while (!study_stop_requested() && running.size() < jobs && next < queue.size()) {
      const std::size_t i = queue[next++];
      const PlannedVariant& v = study.planned[i];
      const fs::path log = path_under(study.dir, "logs/" + v.spec->name + ".log");
      running[start_child(run_argv(study, v), log)] = {i, Clock::now()};
      std::fprintf(stderr, "study: [%zu/%zu] %s started (log %s)\n", i + 1, n, v.spec->name.c_str(),
                   log.string().c_str());
    }
    if (running.empty()) return;
    std::vector<pid_t> pids;
    for (const auto& [pid, job] : running) pids.push_back(pid);
    const ChildExit ended = wait_for_child(pids);
    const auto it = running.find(ended.pid);
    if (it == running.end()) return;  // no child left to wait for
    const auto [i, started] = it->second;
    running.erase(it);
    VariantOutcome& o = outcomes[i];
    o = outcome_from_folder(study, study.planned[i]);
    o.exit_status = ended.status;
    o.status = status_word(ended.status);
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    std::fprintf(stderr, "study: [%zu/%zu] %s %s (exit %d, %.1f s)\n", i + 1, n,
                 study.planned[i].spec->name.c_str(), o.status.c_str(), ended.status, seconds);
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
  const Study study{args, options,           *deck.study,
                    dir,  sweep_names(deck), plan_variants(args, *deck.study, dir)};
  if (options.list) {
    for (const PlannedVariant& v : study.planned)
      std::printf("%s\n", shell_command(run_argv(study, v)).c_str());
    return kDone;
  }
  handle_study_stop_signals();
  const OutputLock lock(dir);
  prepare_study_dir(dir);
  if (options.collect) return collect(study);
  std::vector<VariantOutcome> outcomes;
  const std::vector<std::size_t> queue = skip_finished(study, outcomes);
  write_tables(study, outcomes);
  run_queue(study, queue, outcomes);
  if (study_stop_requested()) {
    std::fprintf(stderr, "study: interrupted; run it again to continue where it stopped\n");
    return 130;
  }
  const int status = study_status(outcomes);
  std::fprintf(stderr, "study: %zu variants, %s; study.csv and figures.csv in %s\n",
               study.planned.size(), status == kDone ? "all finished" : "not all finished",
               dir.string().c_str());
  return status;
}

}  // namespace tessera::app
