// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera inspect` on meshes written by `tessera mesh --format` (tensor and
// boundary-first), on hand-made meshes that break the guarantees, and on
// malformed files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "tests/common/bad_meshes.hpp"
#include "tests/common/inspect_output.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string data_path(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/" + name;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

using test::kTopologyChecks;
using test::reported;

class InspectWritten : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_dir("inspect_written");
    for (const char* format : {"msh", "msh2", "tetgen"}) {
      const auto r = test::run_tessera("mesh " + test::deck_path("pn_diode.toml") + " -o " +
                                       (dir_ / format).string() + " --format " + format);
      ASSERT_EQ(r.status, 0) << r.output;
    }
  }
  static fs::path dir_;
};
fs::path InspectWritten::dir_;

TEST_F(InspectWritten, WellFormedTensorMeshesPassInEveryFormat) {
  for (const char* file : {"msh/mesh.msh", "msh2/mesh.msh", "tetgen/mesh", "tetgen/mesh.ele"}) {
    SCOPED_TRACE(file);
    const auto r = test::run_tessera("inspect " + (dir_ / file).string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("violations: 0"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("missing_boundary_faces             n/a"), std::string::npos);
    EXPECT_NE(r.output.find("isolated_boundary_nodes            n/a"), std::string::npos);
    EXPECT_EQ(reported(r.output, "non_delaunay_faces"), 0) << r.output;
    for (const char* check : kTopologyChecks) EXPECT_EQ(reported(r.output, check), 0) << check;
    EXPECT_NE(r.output.find("min_dihedral_deg"), std::string::npos);
    EXPECT_NE(r.output.find("max_radius_edge_ratio"), std::string::npos);
    EXPECT_NE(r.output.find("484 nodes, 720 tetrahedra"), std::string::npos) << r.output;
  }
}

TEST_F(InspectWritten, WritesNothingWithoutOutputDirectory) {
  const auto before = listing(dir_ / "msh");
  const auto r = test::run_tessera("inspect " + (dir_ / "msh/mesh.msh").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(listing(dir_ / "msh"), before);
}

TEST_F(InspectWritten, OutputDirectoryGetsReportAndFlaggedVtu) {
  const fs::path out = dir_ / "inspected";
  const auto r =
      test::run_tessera("inspect " + (dir_ / "msh/mesh.msh").string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(listing(out), (std::vector<std::string>{"mesh.vtu", "mesh_report.json"}));
  const json report = json::parse(test::read_text(out / "mesh_report.json"));
  EXPECT_EQ(report["nodes"], 484);
  EXPECT_EQ(report["quality"]["missing_boundary_faces"], "n/a");
  EXPECT_EQ(report["quality"]["isolated_boundary_nodes"], "n/a");
  EXPECT_EQ(report["quality"]["non_delaunay_faces"], 0);
  EXPECT_TRUE(report["regions"].contains("silicon"));
  EXPECT_NE(test::read_text(out / "mesh.vtu").find("non_delaunay"), std::string::npos);
}

// tessera reads back its own boundary-first meshes, slivers and all
// (volumes down to ~1e-17 of the edge's cube, positive by the exact
// predicate), and finds what the mesher reported.
TEST(Inspect, BoundaryFirstMeshReadsBackWithItsOwnCounts) {
  const fs::path dir = test::fresh_dir("inspect_oblique");
  for (const auto& [format, file] :
       {std::pair<std::string, std::string>{"msh", "mesh.msh"}, {"tetgen", "mesh"}}) {
    SCOPED_TRACE(format);
    const fs::path d = dir / format;
    const auto m = test::run_tessera("mesh " + test::deck_path("nmos_oblique.toml") + " -o " +
                                     d.string() + " --format " + format);
    ASSERT_EQ(m.status, 0) << m.output;
    const fs::path out = d / "inspected";
    const auto r = test::run_tessera("inspect " + (d / file).string() + " -o " + out.string());
    const json made = json::parse(test::read_text(d / "mesh_report.json"));
    const json read = json::parse(test::read_text(out / "mesh_report.json"));
    EXPECT_EQ(r.status, made["quality"]["non_delaunay_faces"] == 0 ? 0 : 4) << r.output;
    EXPECT_EQ(read["nodes"], made["nodes"]);
    EXPECT_EQ(read["tetrahedra"], made["tetrahedra"]);
    for (const char* check : {"non_delaunay_faces", "circumcenters_outside_region",
                              "face_circumcenters_outside_region", "negative_couplings"})
      EXPECT_EQ(read["quality"][check], made["quality"][check]) << check;
    EXPECT_EQ(read["quality"]["missing_boundary_faces"], "n/a");
    for (const char* check : kTopologyChecks) {
      EXPECT_EQ(made["topology"][check], 0) << check;
      EXPECT_EQ(read["topology"][check], 0) << check;
    }
  }
}

TEST(Inspect, NonDelaunayMeshExitsFourWithTheCount) {
  const auto r = test::run_tessera("inspect " + data_path("non_delaunay.msh"));
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_EQ(reported(r.output, "non_delaunay_faces"), 1) << r.output;
}

TEST(Inspect, IllFittedDelaunayMeshExitsFourWithTheCounts) {
  // Delaunay, but the flat tetrahedron's circumcenter lies in the other region.
  const auto r = test::run_tessera("inspect " + data_path("ill_fitted.msh"));
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_EQ(reported(r.output, "non_delaunay_faces"), 0) << r.output;
  EXPECT_EQ(reported(r.output, "circumcenters_outside_region"), 1) << r.output;
  EXPECT_GT(reported(r.output, "negative_couplings"), 0) << r.output;
  EXPECT_NE(r.output.find("violations: 7"), std::string::npos) << r.output;
}

TEST(Inspect, MalformedFilesExitTwoNamingFileAndLine) {
  const std::string bad = std::string(TESSERA_SOURCE_DIR) + "/tests/io/bad_meshes/";
  const auto r = test::run_tessera("inspect " + bad + "unknown_node.msh");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(bad + "unknown_node.msh:13: unknown node 9"), std::string::npos)
      << r.output;
  const auto t = test::run_tessera("inspect " + bad + "tet_gap");
  EXPECT_EQ(t.status, 2) << t.output;
  EXPECT_NE(t.output.find(bad + "tet_gap.node:4: "), std::string::npos) << t.output;
}

TEST(Inspect, EveryMalformedFileExitsTwoWithItsMessage) {
  const std::string bad = std::string(TESSERA_SOURCE_DIR) + "/tests/io/bad_meshes/";
  for (const test::BadMesh& b : test::kBadMeshes) {
    SCOPED_TRACE(b.file);
    const auto r = test::run_tessera("inspect " + bad + b.file);
    EXPECT_EQ(r.status, 2) << r.output;
    const std::string where = bad + b.file + ":" + std::to_string(b.line) + ": ";
    const auto at = r.output.find(where);
    ASSERT_NE(at, std::string::npos) << r.output;
    EXPECT_NE(r.output.find(b.message, at), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
}

TEST(Inspect, MissingFileExitsTwo) {
  const auto r = test::run_tessera("inspect /nonexistent/mesh.msh");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/mesh.msh"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tessera
