// SPDX-License-Identifier: GPL-3.0-or-later
// The other linear paths give the direct path's currents to within the
// Newton tolerance on the pn diode and the short nMOS at CI size: a reused
// factorization (GMRES preconditioned by an earlier Jacobian's LU, [solver]
// reuse_factorization) with fewer factorizations than linear solves, and
// the iterative path (GMRES with ILU, linear_solver = "iterative") with no
// LU at all. run_report.json says where the linear solves' time went. A
// reused LU carried across bias points (the default) factors less than one
// kept within each Newton solve.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "io/run_state.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string deck, sweep, sets;
};

nlohmann::json linear_report(const fs::path& dir, const std::string& sweep) {
  const auto report = nlohmann::json::parse(test::read_text(dir / "run_report.json"));
  for (const auto& s : report["sweeps"])
    if (s["name"] == sweep) return s["linear"];
  return {};
}

/// The alternative path's --set and what its run_report.json must say.
struct Path {
  std::string name, sets;
  std::function<void(const nlohmann::json& linear)> check;
};

/// The direct path: a fresh LU of every Jacobian, solved alone.
const std::string kDirect = "--set solver.reuse_factorization=false";

/// Runs the direct path and `path`; expects the same currents and the
/// reports `path.check` wants. Returns the other path's linear report.
nlohmann::json expect_same_currents(const Case& c, const Path& path) {
  SCOPED_TRACE(c.deck + " " + path.name);
  const fs::path root = test::fresh_dir(path.name + "_" + c.sweep);
  const std::string base =
      "run " + test::deck_path(c.deck) + " --set output.fields=false " + c.sets;
  const auto direct = test::run_tessera(base + " " + kDirect + " -o " + (root / "direct").string());
  EXPECT_EQ(direct.status, 0) << direct.output;
  if (direct.status != 0) return {};
  const auto other = test::run_tessera(base + " " + path.sets + " -o " + (root / "other").string());
  EXPECT_EQ(other.status, 0) << other.output;
  if (other.status != 0) return {};
  const CurveTable a = read_curve_csv(root / "direct" / (c.sweep + ".csv"));
  const CurveTable b = read_curve_csv(root / "other" / (c.sweep + ".csv"));
  EXPECT_EQ(a.rows.size(), b.rows.size());
  if (a.rows.size() != b.rows.size()) return {};
  const size_t n_contacts = (a.columns.size() - 1) / 2;
  for (size_t r = 0; r < a.rows.size(); ++r) {
    double largest = 0;
    for (size_t k = n_contacts; k < 2 * n_contacts; ++k)
      largest = std::max(largest, std::abs(a.rows[r][k]));
    for (size_t k = n_contacts; k < 2 * n_contacts; ++k)
      // The Newton tolerance: 1e-7 of the largest current (NewtonOptions),
      // both paths within it of the exact solution.
      EXPECT_NEAR(a.rows[r][k], b.rows[r][k], 2e-7 * largest + 1e-20)
          << a.columns[k] << " at row " << r;
  }
  const auto direct_linear = linear_report(root / "direct", c.sweep);
  EXPECT_EQ(direct_linear["factorizations"], direct_linear["solves"]);
  EXPECT_EQ(direct_linear["krylov_iterations"], 0);
  EXPECT_EQ(direct_linear["direct_fallbacks"], 0);
  EXPECT_GT(direct_linear["seconds_factorization"].get<double>(), 0);
  EXPECT_EQ(direct_linear["factorizations_carried_across_solves"], 0);
  const nlohmann::json other_linear = linear_report(root / "other", c.sweep);
  path.check(other_linear);
  fs::remove_all(root);
  return other_linear;
}

/// Reuse as it was first built: the LU never leaves its Newton solve.
const Path kReuse{"reuse",
                  "--set solver.reuse_factorization=true --set solver.reuse_across_points=false",
                  [](const nlohmann::json& l) {
                    EXPECT_LT(l["factorizations"].get<long>(), l["solves"].get<long>());
                    EXPECT_GT(l["krylov_iterations"].get<long>(), 0);
                    EXPECT_EQ(l["factorizations_carried_across_solves"], 0);
                  }};

/// The default: the LU carried from one bias point to the next.
const Path kReuseAcross{"reuse_across", "", [](const nlohmann::json& l) {
                          EXPECT_LT(l["factorizations"].get<long>(), l["solves"].get<long>());
                          EXPECT_GT(l["krylov_iterations"].get<long>(), 0);
                          EXPECT_GT(l["factorizations_carried_across_solves"].get<long>(), 0);
                        }};

// No solve may fall back to LU here: then the currents would be the direct
// path's by construction. The ILU is reused (reuse_factorization), so
// there are fewer ILUs than solves.
void expect_iterative_alone(const nlohmann::json& l) {
  EXPECT_EQ(l["factorizations"], 0);
  EXPECT_EQ(l["direct_fallbacks"], 0);
  EXPECT_GT(l["krylov_iterations"].get<long>(), 0);
}
const Path kIterative{
    "iterative", "--set solver.linear_solver=iterative", [](const nlohmann::json& l) {
      expect_iterative_alone(l);
      EXPECT_GT(l["incomplete_factorizations"].get<long>(), 0);
      EXPECT_LT(l["incomplete_factorizations"].get<long>(), l["solves"].get<long>());
    }};

/// The iterative path as first built: a fresh ILU of every Jacobian.
const Path kIterativeFreshIlu{
    "iterative_fresh",
    "--set solver.linear_solver=iterative --set solver.reuse_factorization=false",
    [](const nlohmann::json& l) {
      expect_iterative_alone(l);
      EXPECT_EQ(l["incomplete_factorizations"], l["solves"]);
    }};

/// linear_solver = "auto" (the default) on a system above its threshold.
const Path kAutomaticIterative{"auto_iterative", "--set solver.iterative_from_unknowns=1000",
                               kIterative.check};

/// The reused LU compressed by MUMPS's block low-rank factorization: GMRES
/// corrects what the compression drops.
const Path kBlockLowRank{"blr", "--set solver.blr_tolerance=1e-6", kReuseAcross.check};

// GMRES must reach 1e-14 without the Krylov basis losing orthogonality:
// with one Gram-Schmidt pass per step the short nMOS at CI size needs up
// to 117 iterations on one solve, with two at most 31. A limit between
// the two makes a lost refinement a fallback to LU, which fails here.
const Path kIterativeFewIterations{
    "iterative_few",
    "--set solver.linear_solver=iterative --set solver.iterative_max_iterations=60",
    kIterative.check};

const Case kPnDiode{"pn_diode.toml", "forward", ""};
const Case kShortNmos{"nmos_idvg.toml", "idvg", "--set sweep.idvg.step=0.5 --set mc=0.5"};

TEST(ReuseFactorization, PnDiodeCurrentsMatchTheDirectPath) {
  expect_same_currents(kPnDiode, kReuse);
}

TEST(ReuseFactorization, ShortNmosCurrentsMatchTheDirectPath) {
  expect_same_currents(kShortNmos, kReuse);
}

TEST(ReuseFactorization, CarriedAcrossPointsFactorsLessThanWithinEachSolve) {
  // Three bias points of the short nMOS at CI size.
  const Case three{"nmos_idvg.toml", "idvg",
                   "--set sweep.idvg.step=0.5 --set sweep.idvg.stop=1.0 --set mc=0.5 "
                   "--set 'sweep.idvg.outer.values=[\"Vd_low\"]'"};
  const nlohmann::json across = expect_same_currents(three, kReuseAcross);
  const nlohmann::json within = expect_same_currents(three, kReuse);
  ASSERT_FALSE(across.is_null());
  ASSERT_FALSE(within.is_null());
  EXPECT_LT(across["factorizations"].get<long>(), within["factorizations"].get<long>());
}

TEST(ReuseFactorization, PnDiodeCarriedAcrossPointsMatchesTheDirectPath) {
  expect_same_currents(kPnDiode, kReuseAcross);
}

TEST(IterativeSolver, PnDiodeCurrentsMatchTheDirectPath) {
  expect_same_currents(kPnDiode, kIterative);
}

TEST(IterativeSolver, ShortNmosCurrentsMatchTheDirectPath) {
  expect_same_currents(kShortNmos, kIterative);
}

TEST(IterativeSolver, ShortNmosStaysIterativeWithinSixtyIterationsPerSolve) {
  expect_same_currents(kShortNmos, kIterativeFewIterations);
}

TEST(IterativeSolver, ShortNmosWithAFreshIluEverySolveMatchesTheDirectPath) {
  expect_same_currents(kShortNmos, kIterativeFreshIlu);
}

TEST(IterativeSolver, AutomaticChoiceAboveItsThresholdIsTheIterativePath) {
  expect_same_currents(kShortNmos, kAutomaticIterative);
}

TEST(ReuseFactorization, BlockLowRankLuGivesTheDirectPathsCurrents) {
  expect_same_currents(kShortNmos, kBlockLowRank);
}

/// run_report.json and the terminal say which path ran and why.
TEST(LinearChoice, TheRunSaysWhichPathItTookAndWhy) {
  for (const auto& [sets, method] : {std::pair<std::string, std::string>{"", "direct"},
                                     {"--set solver.iterative_from_unknowns=100", "iterative"}}) {
    SCOPED_TRACE(method);
    const fs::path dir = test::fresh_dir("choice_" + method);
    const auto run =
        test::run_tessera("run " + test::deck_path("pn_diode.toml") +
                          " --set output.fields=false " + sets + " -o " + dir.string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("linear solver: " + method + ":"), std::string::npos) << run.output;
    const auto report = nlohmann::json::parse(test::read_text(dir / "run_report.json"));
    EXPECT_EQ(report["solver"]["linear_solver"], method);
    EXPECT_NE(report["solver"]["linear_solver_why"].get<std::string>().find("unknowns"),
              std::string::npos);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace tessera
