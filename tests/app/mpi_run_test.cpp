// SPDX-License-Identifier: GPL-3.0-or-later
// `mpirun -np 2 tessera run` (docs/design.md, "Parallel runs") gives the
// currents of a one-process run to 1e-8 relative, and only its first
// process writes: one CSV, one run.log with each point's line once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/run_state.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

/// `tessera ARGS` on `processes` processes through mpirun (OpenMPI, as root
/// in CI, oversubscribed on a machine with fewer cores).
test::CommandResult run_parallel(int processes, const std::string& args) {
  return test::run_tessera_with("mpirun --oversubscribe -np " + std::to_string(processes) + " ",
                                args);
}

struct Case {
  std::string deck, sweep, sets;
};

/// Both runs converge every point to the Newton tolerance; with the
/// currents' test tightened to 1e-10 (solver.current_tolerance) the two
/// partitions' iterates agree far inside 1e-8.
const std::string kTight = " --set output.fields=false --set solver.current_tolerance=1e-10";

/// Below this a current is rounding in the Scharfetter-Gummel sums (about
/// 1e-13 of the fluxes, which reach 1e-4 A here), not a result: the
/// smallest current a row reports that matters is above 1e-15 A.
constexpr double kFloor = 1e-18;

size_t count_csv(const fs::path& dir) {
  size_t n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().extension() == ".csv") ++n;
  return n;
}

size_t count_occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

void expect_same_currents(const Case& c) {
  SCOPED_TRACE(c.deck);
  const fs::path root = test::fresh_dir("mpi_" + c.sweep);
  const std::string args = "run " + test::deck_path(c.deck) + kTight + " " + c.sets + " -o ";
  const auto one = test::run_tessera(args + (root / "np1").string());
  ASSERT_EQ(one.status, 0) << one.output;
  const auto two = run_parallel(2, args + (root / "np2").string());
  ASSERT_EQ(two.status, 0) << two.output;
  const CurveTable a = read_curve_csv(root / "np1" / (c.sweep + ".csv"));
  const CurveTable b = read_curve_csv(root / "np2" / (c.sweep + ".csv"));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_GT(a.rows.size(), 1u);
  const size_t n_contacts = (a.columns.size() - 1) / 2;
  for (size_t r = 0; r < a.rows.size(); ++r)
    for (size_t k = n_contacts; k < 2 * n_contacts; ++k)
      EXPECT_NEAR(a.rows[r][k], b.rows[r][k], 1e-8 * std::abs(a.rows[r][k]) + kFloor)
          << a.columns[k] << " at row " << r;
  // The second process wrote nothing: one CSV, and each point once in
  // the log (the first process's lines).
  EXPECT_EQ(count_csv(root / "np2"), 1u);
  const std::string log = test::read_text(root / "np2" / "run.log");
  EXPECT_EQ(count_occurrences(log, "sweep '" + c.sweep + "' point 1/"), 1u) << log;
  EXPECT_EQ(count_occurrences(two.output, "sweep '" + c.sweep + "' point 1/"), 1u) << two.output;
  fs::remove_all(root);
}

TEST(MpiRun, TwoProcessesGiveTheCurrentsOfOneOnTheShortNmos) {
  expect_same_currents({"nmos_idvg.toml", "idvg", "--set sweep.idvg.step=0.5 --set mc=0.5"});
}

TEST(MpiRun, TwoProcessesGiveTheCurrentsOfOneOnThePnDiode) {
  expect_same_currents({"pn_diode.toml", "forward", "--set sweep.forward.step=0.1"});
}

}  // namespace
}  // namespace tessera
