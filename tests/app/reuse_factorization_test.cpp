// SPDX-License-Identifier: GPL-3.0-or-later
// A reused factorization (GMRES preconditioned by an earlier Jacobian's LU,
// [solver] reuse_factorization) gives the direct path's currents to within
// the Newton tolerance, with fewer factorizations than linear solves, on
// the pn diode and the short nMOS at CI size. run_report.json says where
// the linear solves' time went.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/io.hpp"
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

void expect_same_currents(const Case& c) {
  SCOPED_TRACE(c.deck);
  const fs::path root = test::fresh_dir("reuse_" + c.sweep);
  const std::string base =
      "run " + test::deck_path(c.deck) + " --set output.fields=false " + c.sets;
  const auto direct = test::run_tessera(base + " -o " + (root / "direct").string());
  ASSERT_EQ(direct.status, 0) << direct.output;
  const auto reuse = test::run_tessera(base + " --set solver.reuse_factorization=true -o " +
                                       (root / "reuse").string());
  ASSERT_EQ(reuse.status, 0) << reuse.output;
  const CurveTable a = read_curve_csv(root / "direct" / (c.sweep + ".csv"));
  const CurveTable b = read_curve_csv(root / "reuse" / (c.sweep + ".csv"));
  ASSERT_EQ(a.rows.size(), b.rows.size());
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
  const auto reuse_linear = linear_report(root / "reuse", c.sweep);
  EXPECT_EQ(direct_linear["factorizations"], direct_linear["solves"]);
  EXPECT_EQ(direct_linear["krylov_iterations"], 0);
  EXPECT_LT(reuse_linear["factorizations"].get<long>(), reuse_linear["solves"].get<long>());
  EXPECT_GT(reuse_linear["krylov_iterations"].get<long>(), 0);
  EXPECT_GT(direct_linear["seconds_factorization"].get<double>(), 0);
  fs::remove_all(root);
}

TEST(ReuseFactorization, PnDiodeCurrentsMatchTheDirectPath) {
  expect_same_currents({"pn_diode.toml", "forward", ""});
}

TEST(ReuseFactorization, ShortNmosCurrentsMatchTheDirectPath) {
  expect_same_currents({"nmos_idvg.toml", "idvg", "--set sweep.idvg.step=0.5 --set mc=0.5"});
}

}  // namespace
}  // namespace tessera
