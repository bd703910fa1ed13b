// SPDX-License-Identifier: GPL-3.0-or-later
// Crash consistency: a run killed at random moments (SIGKILL, some of them
// during the resumed run too) and resumed ends with every requested point
// exactly once, each number equal to an uninterrupted run's to 1e-10
// relative, in the CSVs and in results.h5 (curves and fields). The deck has
// a plain sweep, a nested one and a third after them.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "io/run_state.hpp"
#include "io/writers.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSweeps = {"forward", "family", "reverse"};

std::string kill_deck() {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/pn_kill.toml";
}

/// Starts `tessera ARGS...` with its output discarded; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(TESSERA_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    execv(TESSERA_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

/// Runs to the end, or sends `signal` after `seconds` if it is still
/// running. Returns the exit status, or -1 if the signal killed it.
int run_and_signal(const std::vector<std::string>& args, double seconds, int signal) {
  const pid_t pid = spawn(args);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int raw = 0;
  while (waitpid(pid, &raw, WNOHANG) == 0) {
    if (seconds >= 0 && std::chrono::steady_clock::now() >= deadline) {
      kill(pid, signal);
      waitpid(pid, &raw, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// The deck's run; `extra`: overrides (e.g. another linear path).
std::vector<std::string> run_args(const fs::path& dir, bool resume,
                                  const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"run", kill_deck(), "-o", dir.string(),
                                resume ? "--resume" : "--overwrite"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// /curves/<sweep> (rows x columns) and /fields/<sweep>/<kkkkk>/psi, flattened.
struct H5Sweep {
  std::vector<double> curve;
  std::vector<std::vector<double>> psi;
};

std::vector<double> read_doubles(hid_t file, const std::string& name) {
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

H5Sweep read_h5(const fs::path& file_path, const std::string& sweep, size_t rows) {
  H5Sweep out;
  const hid_t file = H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return out;
  out.curve = read_doubles(file, "/curves/" + sweep);
  hsize_t n_points = 0;
  const hid_t group = H5Gopen2(file, ("/fields/" + sweep).c_str(), H5P_DEFAULT);
  if (group >= 0) {
    H5Gget_num_objs(group, &n_points);
    H5Gclose(group);
  }
  for (size_t k = 0; k < std::max<size_t>(rows, n_points); ++k)
    out.psi.push_back(read_doubles(
        file, "/fields/" + sweep + "/" + point_group_name(static_cast<int>(k)) + "/psi"));
  H5Fclose(file);
  return out;
}

void expect_close(const std::vector<double>& a, const std::vector<double>& b,
                  const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i)
    ASSERT_LE(std::abs(a[i] - b[i]), 1e-10 * std::max(std::abs(a[i]), std::abs(b[i])))
        << what << " value " << i << ": " << a[i] << " vs " << b[i];
}

void expect_same_results(const fs::path& ref, const fs::path& got) {
  for (const std::string& sweep : kSweeps) {
    SCOPED_TRACE(sweep);
    const CurveTable a = read_curve_csv(ref / (sweep + ".csv"));
    const CurveTable b = read_curve_csv(got / (sweep + ".csv"));
    EXPECT_EQ(a.columns, b.columns);
    ASSERT_EQ(a.rows.size(), b.rows.size()) << "rows missing or doubled";
    for (size_t r = 0; r < a.rows.size(); ++r) expect_close(a.rows[r], b.rows[r], "CSV row");
    const H5Sweep ha = read_h5(ref / "results.h5", sweep, a.rows.size());
    const H5Sweep hb = read_h5(got / "results.h5", sweep, b.rows.size());
    expect_close(ha.curve, hb.curve, "results.h5 curve");
    ASSERT_EQ(ha.psi.size(), hb.psi.size()) << "results.h5 points";
    for (size_t k = 0; k < ha.psi.size(); ++k) {
      EXPECT_FALSE(hb.psi[k].empty()) << "results.h5 lacks the fields of point " << k;
      expect_close(ha.psi[k], hb.psi[k], "results.h5 psi of point " + std::to_string(k));
    }
  }
}

class KillResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::fresh_dir("kill_resume");
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(run_and_signal(run_args(root_ / "reference", false), -1, 0), 0);
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path root_;
  static double seconds_;
};
fs::path KillResume::root_;
double KillResume::seconds_ = 0;

TEST_F(KillResume, EveryPointOnceAndExactAfterRandomKills) {
  std::mt19937 random(20261221);
  std::uniform_real_distribution<double> moment(0.0, 1.1 * seconds_);
  constexpr int kTrials = 24;
  int landed = 0;  // trials whose kill came before the run ended
  for (int trial = 0; trial < kTrials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const fs::path dir = root_ / ("trial" + std::to_string(trial));
    const double first = moment(random);
    if (run_and_signal(run_args(dir, false), first, SIGKILL) == -1) ++landed;
    // Every third trial is killed once more while it resumes.
    if (trial % 3 == 2) run_and_signal(run_args(dir, true), moment(random), SIGKILL);
    const int status = run_and_signal(run_args(dir, true), -1, 0);
    ASSERT_EQ(status, 0) << "resume failed after a kill at " << first << " s";
    expect_same_results(root_ / "reference", dir);
    fs::remove_all(dir);
  }
  EXPECT_GE(landed, kTrials / 2) << "most kills should land before the run ends";
}

// The iterative path carries its ILU across bias points as the direct path
// carries its LU; a resumed run rebuilds it from the Jacobian the cursor
// records and ends with every point once and the numbers of an
// uninterrupted iterative run (to 1e-10: GMRES solves to 1e-14 whichever
// ILU preconditions it).
TEST_F(KillResume, TheIterativePathIsExactAfterRandomKills) {
  const std::vector<std::string> iterative{"--set", "solver.linear_solver=iterative"};
  const fs::path reference = root_ / "iterative_reference";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_and_signal(run_args(reference, false, iterative), -1, 0), 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 random(20261222);
  std::uniform_real_distribution<double> moment(0.0, seconds);
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const fs::path dir = root_ / ("iterative" + std::to_string(trial));
    run_and_signal(run_args(dir, false, iterative), moment(random), SIGKILL);
    ASSERT_EQ(run_and_signal(run_args(dir, true, iterative), -1, 0), 0);
    expect_same_results(reference, dir);
    fs::remove_all(dir);
  }
}

TEST_F(KillResume, TerminateSavesResultsLikeInterrupt) {
  for (int signal : {SIGTERM, SIGHUP, SIGINT}) {
    SCOPED_TRACE(signal);
    const fs::path dir = root_ / ("signal" + std::to_string(signal));
    const pid_t pid = spawn(run_args(dir, false));
    // Once the first sweep has rows, the signal lands inside the sweeps.
    for (int i = 0; i < 20000; ++i) {
      const std::string csv = test::read_text(dir / "forward.csv");
      if (std::count(csv.begin(), csv.end(), '\n') >= 3) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(pid, signal);
    int raw = 0;
    waitpid(pid, &raw, 0);
    ASSERT_TRUE(WIFEXITED(raw)) << "the signal killed the run instead of stopping it";
    if (WEXITSTATUS(raw) == 0) continue;  // finished first; nothing to see
    EXPECT_EQ(WEXITSTATUS(raw), 130);
    EXPECT_TRUE(fs::exists(dir / "results.h5"));
    EXPECT_EQ(run_and_signal(run_args(dir, true), -1, 0), 0);
    expect_same_results(root_ / "reference", dir);
  }
}

TEST_F(KillResume, ResumingAFinishedRunSaysSoAndExitsZero) {
  const auto r = test::run_tessera("run " + kill_deck() + " -o " + (root_ / "reference").string() +
                                   " --resume");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("already finished"), std::string::npos) << r.output;
  expect_same_results(root_ / "reference", root_ / "reference");
}

TEST_F(KillResume, ASecondRunIntoALockedFolderIsRefused) {
  const fs::path dir = root_ / "locked";
  const pid_t first = spawn(run_args(dir, false));
  // Wait until the first run holds the lock (its lock file has its pid).
  for (int i = 0; i < 2000 && test::read_text(dir / ".lock").empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const auto second = test::run_tessera("run " + kill_deck() + " -o " + dir.string() + " --resume");
  int raw = 0;
  waitpid(first, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0);
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("in use by another tessera process (pid " + std::to_string(first)),
            std::string::npos)
      << second.output;
  expect_same_results(root_ / "reference", dir);
}

TEST_F(KillResume, MeshIntoARunsFolderKeepsItsResults) {
  const fs::path dir = root_ / "reference";
  const auto r = test::run_tessera("mesh " + kill_deck() + " -o " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("holds the results of a run"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "forward.csv"));
  EXPECT_TRUE(fs::exists(dir / "state"));
}

}  // namespace
}  // namespace tessera
