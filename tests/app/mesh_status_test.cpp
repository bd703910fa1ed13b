// SPDX-License-Identifier: GPL-3.0-or-later
// What `tessera mesh` says about a mesh that is not all it was asked to be:
// layer stacks given up (the terminal's second layer line, the report's
// counts, causes and places; require_full_stacks makes it exit 2), and a
// mesh that is not well fitted (every violation located in the report,
// exit 4; `run` and `check` refuse it with exit 2 unless
// mesh.allow_violations).
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string data(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/" + name;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A recessed mesa whose gate oxide wraps the sidewalls: 32 of its 48
// interface triangles lose their stacks, though the mesh is well fitted.
TEST(MeshStatus, GivenUpStacksAreReportedOnTheTerminalAndInTheReport) {
  const fs::path dir = test::fresh_dir("mesh_status_layers");
  const auto r =
      test::run_tessera("mesh " + data("recessed_mesa_layers.toml") + " -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "layers silicon/gate_oxide (into silicon): 4 requested, 0..4"))
      << r.output;
  EXPECT_TRUE(has(r.output, "\n  short of 4 layers: ")) << r.output;
  EXPECT_TRUE(has(r.output, " given up, ")) << r.output;
  EXPECT_TRUE(has(r.output, "shallowest 0 layers at (")) << r.output;
  const json l =
      json::parse(test::read_text(dir / "mesh_report.json"))["layers"]["silicon/gate_oxide"];
  const long triangles = l["interface_triangles"], stacked = l["interface_triangles_stacked"],
             cut = l["interface_triangles_cut_short"], given_up = l["interface_triangles_given_up"];
  EXPECT_GT(given_up, 0);
  EXPECT_LT(stacked, triangles);
  EXPECT_EQ(stacked + cut + given_up, triangles);
  EXPECT_EQ(l["achieved_min"], 0);
  // Every short triangle has a cause; the shallowest vertex of a triangle
  // along the sidewalls' foot has no direction (the gate oxide's face
  // continues in the field oxide's plane).
  long by_cause = 0;
  for (const auto& [cause, n] : l["short_by_cause"].items()) by_cause += n.get<long>();
  EXPECT_EQ(by_cause, cut + given_up);
  EXPECT_GT(l["short_by_cause"]["no_direction"].get<long>(), 0);
  // Where: the short triangles lie on the mesa's top and sidewalls (y in
  // [0.15, 0.55], z in [0.58, 0.6]), and the worst places inside that box.
  const json& box = l["short_box_um"];
  ASSERT_TRUE(box.is_object()) << l.dump(1);
  EXPECT_NEAR(box["lo"][1].get<double>(), 0.15, 1e-9);
  EXPECT_NEAR(box["hi"][1].get<double>(), 0.55, 1e-9);
  EXPECT_NEAR(box["lo"][2].get<double>(), 0.58, 1e-9);
  EXPECT_NEAR(box["hi"][2].get<double>(), 0.6, 1e-9);
  ASSERT_FALSE(l["short_worst"].empty());
  EXPECT_LE(l["short_worst"].size(), 5u);
  for (const json& w : l["short_worst"]) {
    EXPECT_EQ(w["layers"], 0) << w.dump();
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(w["at_um"][a].get<double>(), box["lo"][a].get<double>() - 1e-12) << w.dump();
      EXPECT_LE(w["at_um"][a].get<double>(), box["hi"][a].get<double>() + 1e-12) << w.dump();
    }
  }
}

TEST(MeshStatus, RequiredFullStacksMakeTheMeshAnErrorNamingTheInterface) {
  const fs::path dir = test::fresh_dir("mesh_status_full_stacks");
  const auto r = test::run_tessera("mesh " + data("recessed_mesa_layers.toml") + " -o " +
                                   dir.string() + " --set mesh.layer.0.require_full_stacks=true");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "mesh.layer 'silicon/gate_oxide': require_full_stacks = true, but "))
      << r.output;
  EXPECT_TRUE(has(r.output, " of 48 interface triangles fell short of 4 layers")) << r.output;
  const auto check = test::run_tessera("check " + data("recessed_mesa_layers.toml") +
                                       " --set mesh.layer.0.require_full_stacks=true");
  EXPECT_EQ(check.status, 2) << check.output;
  // A fully stacked interface passes: the same mesa with the oxide on its
  // top only (the wrap cut off at the top face).
  const auto top =
      test::run_tessera("mesh " + data("recessed_mesa_layers.toml") + " -o " + dir.string() +
                        " --set mesh.layer.0.require_full_stacks=true" + " --set level=0.6");
  EXPECT_EQ(top.status, 0) << top.output;
  EXPECT_FALSE(has(top.output, "short of")) << top.output;
}

// Two films side by side on tilted silicon, with layers under one: the
// boundary-first mesher does not yet fit it well
// (tests/app/data/films_side_by_side_9.toml says how much). If these fail
// because the mesh came out all zero, the mesher got better: point them at
// a structure it still gets wrong (the two films side by side these tests
// used first became well fitted on 2026-12-22, and the tilted layered film
// after them on branch fit2 the same night).
class IllFitted : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_dir("mesh_status_ill_fitted");
    mesh_ = test::run_tessera("mesh " + data("films_side_by_side_9.toml") + " -o " + dir_.string());
  }
  static fs::path dir_;
  static test::CommandResult mesh_;
};
fs::path IllFitted::dir_;
test::CommandResult IllFitted::mesh_;

TEST_F(IllFitted, MeshWritesItsFilesAndExitsFour) {
  EXPECT_EQ(mesh_.status, 4) << mesh_.output;
  EXPECT_TRUE(fs::exists(dir_ / "mesh_report.json"));
  EXPECT_TRUE(fs::exists(dir_ / "mesh.vtu"));
  EXPECT_TRUE(has(mesh_.output, "mesh: not well fitted:\n")) << mesh_.output;
  EXPECT_TRUE(has(mesh_.output, " face_circumcenters_outside_region, worst ")) << mesh_.output;
  EXPECT_TRUE(has(mesh_.output, "(exit status 4: not well fitted)")) << mesh_.output;
}

TEST_F(IllFitted, ReportLocatesEveryViolationWithItsCause) {
  const json report = json::parse(test::read_text(dir_ / "mesh_report.json"));
  const json& q = report["quality"];
  std::map<std::string, long> listed;
  for (const json& s : report["violation_sites"]) {
    ++listed[s["check"].get<std::string>()];
    ASSERT_TRUE(s["centroid_um"].is_array()) << s.dump();
    const std::string check = s["check"];
    if (check == "circumcenters_outside_region" || check == "face_circumcenters_outside_region") {
      // How far outside, and where the centre is instead.
      EXPECT_GT(s["outside_um"].get<double>(), 0) << s.dump();
      EXPECT_NE(s["centre_region"], s["region"]) << s.dump();
      EXPECT_EQ(s["nodes"].size(), check == "circumcenters_outside_region" ? 4u : 3u);
      EXPECT_GE(s["tetrahedron"].get<long>(), 0);
    }
    if (check == "negative_couplings") {
      EXPECT_LT(s["coupling_um"].get<double>(), 0) << s.dump();
      EXPECT_EQ(s["nodes"].size(), 2u);
    }
  }
  EXPECT_EQ(report["violation_sites_omitted"], 0);
  long total = 0;
  for (const char* check :
       {"missing_boundary_faces", "non_delaunay_faces", "circumcenters_outside_region",
        "face_circumcenters_outside_region", "negative_couplings", "isolated_boundary_nodes"}) {
    EXPECT_EQ(listed[check], q[check].get<long>()) << check;
    total += q[check].get<long>();
  }
  EXPECT_GT(total, 0) << "the film is well fitted now: give these tests another structure";
}

TEST_F(IllFitted, RunAndCheckRefuseItUnlessAllowed) {
  const auto run = test::run_tessera("run " + data("films_side_by_side_9.toml") + " -o " +
                                     (dir_ / "run").string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_TRUE(has(run.output, "the boundary-first mesh is not well fitted (")) << run.output;
  EXPECT_TRUE(has(run.output, "circumcenters_outside_region")) << run.output;
  EXPECT_TRUE(has(run.output, "allow_violations = true")) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "results.h5"));
  const auto check = test::run_tessera("check " + data("films_side_by_side_9.toml"));
  EXPECT_EQ(check.status, 2) << check.output;
  const auto allowed = test::run_tessera("check " + data("films_side_by_side_9.toml") +
                                         " --set mesh.allow_violations=true");
  EXPECT_EQ(allowed.status, 0) << allowed.output;
  EXPECT_TRUE(has(allowed.output, "used as mesh.allow_violations says")) << allowed.output;
}

}  // namespace
}  // namespace tessera
