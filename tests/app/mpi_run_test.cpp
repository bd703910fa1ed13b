// SPDX-License-Identifier: GPL-3.0-or-later
// `mpirun -np 2 tessera run` (docs/design.md, "Parallel runs") gives the
// currents of a one-process run to 1e-8 relative (with an absolute floor
// far below the smallest current that matters), and only its first
// process writes: one CSV, one run.log with each point's line once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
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

/// The deck's own solver settings: Newton converges quadratically, so the
/// last iterates of the two runs agree far inside their tolerance (on the
/// short nMOS at CI size 1e-9 relative at worst, the off-state drain
/// current).
const std::string kOptions = " --set output.fields=false";

/// An absolute floor, for the currents that are rounding: the body
/// current of the nMOS (1e-18 A) is the sum of fluxes up to 5e-5 A, whose
/// rounding floor (64 eps of them) is 1e-18 A, and differs between the runs
/// by 2e-21 A. The smallest current that means something, the nMOS's
/// off-state drain current, is 2e-13 A, and the pn diode's at 0.1 V 5e-17 A.
constexpr double kFloor = 1e-19;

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

/// The parallel iterative path solved every system by GMRES on its
/// overlapping subdomains' ILU: no solve fell back to LU (then its
/// currents would agree with one process's by construction).
void expect_no_lu(const fs::path& dir, const Case& c) {
  const auto report = nlohmann::json::parse(test::read_text(dir / "run_report.json"));
  for (const auto& sweep : report["sweeps"]) {
    if (sweep["name"] != c.sweep) continue;
    EXPECT_EQ(sweep["linear"]["direct_fallbacks"], 0);
    EXPECT_EQ(sweep["linear"]["factorizations"], 0);
    EXPECT_GT(sweep["linear"]["incomplete_factorizations"].get<long>(), 0);
  }
}

void expect_same_currents(const Case& c) {
  SCOPED_TRACE(c.deck);
  const fs::path root = test::fresh_dir("mpi_" + c.sweep);
  const std::string args = "run " + test::deck_path(c.deck) + kOptions + " " + c.sets + " -o ";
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
  if (c.sets.find("linear_solver=iterative") != std::string::npos) expect_no_lu(root / "np2", c);
  fs::remove_all(root);
}

TEST(MpiRun, TwoProcessesGiveTheCurrentsOfOneOnTheShortNmos) {
  expect_same_currents({"nmos_idvg.toml", "idvg", "--set sweep.idvg.step=0.75 --set mc=0.5"});
}

TEST(MpiRun, TwoProcessesOnTheIterativePathGiveTheCurrentsOfOneWithoutLu) {
  expect_same_currents(
      {"nmos_idvg.toml", "idvg",
       "--set sweep.idvg.step=0.5 --set mc=0.5 --set solver.linear_solver=iterative "
       "--set 'sweep.idvg.outer.values=[\"Vd_low\"]'"});
}

TEST(MpiRun, TwoProcessesGiveTheCurrentsOfOneOnThePnDiode) {
  expect_same_currents({"pn_diode.toml", "forward", "--set sweep.forward.step=0.1"});
}

}  // namespace
}  // namespace tessera
