// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes whose tetrahedra do not form a mesh (tests/app/data/broken/, made
// by make_broken_meshes.py from a tensor mesh of the pn bar): `inspect`
// exits 4 naming the check, `check` and `run` refuse them (exit 2) naming
// the first offending object, and `run` goes on with
// mesh.allow_violations = true.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

#include "io/run_state.hpp"
#include "tests/common/inspect_output.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string broken(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/broken/" + name;
}

using test::kTopologyChecks;
using test::reported;

struct BrokenMesh {
  const char* file;
  const char* check;  ///< the first check it fails, named in the refusal
  long count;         ///< that check's count (-1: some)
  /// Whether a run allowed to use it gets through; a flat tetrahedron
  /// contributes no volume and no coupling (voronoi_pieces), so the flat
  /// diode gives the good one's currents, but discretization refuses a
  /// triangle in three tetrahedra.
  bool runs;
};

const BrokenMesh kBroken[] = {
    {"cracked.msh", "coincident_nodes", 9, true},  // the 3 x 3 nodes of the junction plane
    {"soup.msh", "coincident_nodes", 1536 - 153, true},
    {"flat.msh", "flat_tetrahedra", 1, true},
    {"inverted.msh", "folded_faces", -1, true},
    {"overlapping.msh", "folded_faces", 1, true},
    {"non_manifold_face.msh", "non_manifold_faces", 1, false},
    {"pinched.msh", "non_manifold_boundary_edges", 1, true},
};

class BrokenMeshes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = test::fresh_dir("broken_meshes"); }
  static std::string run(const std::string& file, const std::string& out,
                         const std::string& extra = "") {
    return "run " + broken("deck.toml") + " -o " + (dir_ / out).string() +
           " --set mesh.file=" + file + extra;
  }
  static fs::path dir_;
};
fs::path BrokenMeshes::dir_;

TEST_F(BrokenMeshes, GoodMeshHasZeroOnEveryCheck) {
  const auto r = test::run_tessera("inspect " + broken("good.msh"));
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* check : kTopologyChecks) EXPECT_EQ(reported(r.output, check), 0) << check;
  EXPECT_NE(r.output.find("violations: 0"), std::string::npos) << r.output;
}

TEST_F(BrokenMeshes, InspectExitsFourNamingTheCheck) {
  for (const BrokenMesh& b : kBroken) {
    SCOPED_TRACE(b.file);
    const auto r = test::run_tessera("inspect " + broken(b.file));
    EXPECT_EQ(r.status, 4) << r.output;
    if (b.count >= 0)
      EXPECT_EQ(reported(r.output, b.check), b.count) << r.output;
    else
      EXPECT_GT(reported(r.output, b.check), 0) << r.output;
    EXPECT_NE(r.output.find("not a valid mesh"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(std::string("\n  ") + b.check + ": "), std::string::npos) << r.output;
  }
}

TEST_F(BrokenMeshes, InspectReportHasTheCountsAndProblems) {
  const fs::path out = dir_ / "inspect_cracked";
  const auto r = test::run_tessera("inspect " + broken("cracked.msh") + " -o " + out.string());
  ASSERT_EQ(r.status, 4) << r.output;
  const json report = json::parse(test::read_text(out / "mesh_report.json"));
  EXPECT_EQ(report["topology"]["coincident_nodes"], 9);
  // Each side of the crack's 8 triangles sees the other side.
  EXPECT_EQ(report["topology"]["internal_boundary_faces"], 16);
  for (const char* check : kTopologyChecks)
    if (std::string(check) != "coincident_nodes" &&
        std::string(check) != "internal_boundary_faces") {
      EXPECT_EQ(report["topology"][check], 0) << check;
    }
  ASSERT_EQ(report["topology"]["problems"].size(), 2u);
  const std::string problem = report["topology"]["problems"][0];
  EXPECT_EQ(problem.rfind("coincident_nodes: node ", 0), 0u) << problem;
  EXPECT_NE(problem.find("at (2, "), std::string::npos) << problem;  // on the junction plane
}

TEST_F(BrokenMeshes, RunAndCheckRefuseThemNamingTheFirstObject) {
  for (const BrokenMesh& b : kBroken) {
    SCOPED_TRACE(b.file);
    const auto r = test::run_tessera(run(b.file, std::string("refused_") + b.file));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(broken(b.file) + ": not a valid mesh: " + b.check + ": "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(" um"), std::string::npos) << r.output;  // coordinates
    EXPECT_NE(r.output.find("allow_violations"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / (std::string("refused_") + b.file) / "forward.csv"));
    const auto c = test::run_tessera("check " + broken("deck.toml") + " --set mesh.file=" + b.file);
    EXPECT_EQ(c.status, 2) << c.output;
    EXPECT_NE(c.output.find("not a valid mesh: " + std::string(b.check)), std::string::npos)
        << c.output;
  }
  const auto good = test::run_tessera("check " + broken("deck.toml"));
  EXPECT_EQ(good.status, 0) << good.output;
}

/// I(anode) at the last bias point of DIR/forward.csv.
double last_anode_current(const fs::path& dir) {
  const CurveTable table = read_curve_csv(dir / "forward.csv");
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c] == "I(anode)") return table.rows.back()[c];
  ADD_FAILURE() << "no I(anode) column";
  return 0;
}

TEST_F(BrokenMeshes, AllowViolationsRunsTheCrackedDiodeWithAWarning) {
  const auto good = test::run_tessera(run("good.msh", "good"));
  ASSERT_EQ(good.status, 0) << good.output;
  const auto r =
      test::run_tessera(run("cracked.msh", "cracked", " --set mesh.allow_violations=true"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + broken("cracked.msh") +
                          ": not a valid mesh (9 "
                          "coincident_nodes"),
            std::string::npos)
      << r.output;
  // What the refusal protects from: no current crosses the crack.
  const double forward = last_anode_current(dir_ / "good");
  EXPECT_GT(std::abs(forward), 0);
  EXPECT_LT(std::abs(last_anode_current(dir_ / "cracked")), 1e-6 * std::abs(forward));
}

TEST_F(BrokenMeshes, AllowViolationsLetsEveryBrokenMeshPastTheRefusal) {
  for (const BrokenMesh& b : kBroken) {
    SCOPED_TRACE(b.file);
    const auto r = test::run_tessera(
        run(b.file, std::string("allowed_") + b.file, " --set mesh.allow_violations=true"));
    EXPECT_NE(r.output.find("warning: " + broken(b.file) + ": not a valid mesh"), std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("not a valid mesh: "), std::string::npos) << r.output;
    if (b.runs) {
      EXPECT_EQ(r.status, 0) << r.output;
    }
  }
}

}  // namespace
}  // namespace tessera
