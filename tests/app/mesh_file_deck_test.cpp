// SPDX-License-Identifier: GPL-3.0-or-later
// A deck whose mesh is a file (`[mesh] type = "file"`): the pn bar meshed
// by `tessera mesh --format ...`, then run on that file, gives the currents
// of the tensor mesh it came from.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/run_state.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string data_path(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/" + name;
}

class MeshFileDeck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_dir("mesh_file_deck");
    const auto tensor =
        test::run_tessera("run " + data_path("pn_bar.toml") + " -o " + (dir_ / "tensor").string());
    ASSERT_EQ(tensor.status, 0) << tensor.output;
  }

  /// DIR/NAME with the tensor mesh in `format` and the file deck beside it.
  static fs::path mesh_dir(const std::string& name, const std::string& format) {
    const fs::path d = dir_ / name;
    const auto r = test::run_tessera("mesh " + data_path("pn_bar.toml") + " -o " + d.string() +
                                     " --format " + format);
    EXPECT_EQ(r.status, 0) << r.output;
    fs::copy_file(data_path("pn_bar_file.toml"), d / "deck.toml");
    return d;
  }

  static void expect_tensor_currents(const fs::path& run_dir) {
    const CurveTable a = read_curve_csv(dir_ / "tensor" / "forward.csv");
    const CurveTable b = read_curve_csv(run_dir / "forward.csv");
    EXPECT_EQ(a.columns, b.columns);
    ASSERT_EQ(a.rows.size(), 4u);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t r = 0; r < a.rows.size(); ++r)
      for (std::size_t c = 0; c < 4; ++c)  // V and I of both contacts
        EXPECT_NEAR(a.rows[r][c], b.rows[r][c], 1e-6 * std::abs(a.rows[r][c]) + 1e-18)
            << a.columns[c] << " at row " << r;
  }

  static fs::path dir_;
};
fs::path MeshFileDeck::dir_;

TEST_F(MeshFileDeck, MshWithContactGroupsGivesTheTensorCurrents) {
  const fs::path d = mesh_dir("msh", "msh");
  const auto r =
      test::run_tessera("run " + (d / "deck.toml").string() + " -o " + (d / "run").string());
  ASSERT_EQ(r.status, 0) << r.output;
  expect_tensor_currents(d / "run");
  const std::string report = test::read_text(d / "run" / "mesh_report.json");
  EXPECT_NE(report.find("\"missing_boundary_faces\": \"n/a\""), std::string::npos) << report;
}

TEST_F(MeshFileDeck, ContactsWithoutGroupsComeFromTheirBoxes) {
  const fs::path d = mesh_dir("tetgen", "tetgen");
  fs::remove(d / "mesh.face");  // no boundary markers: every contact by its box
  const auto r = test::run_tessera("run " + (d / "deck.toml").string() + " -o " +
                                   (d / "run").string() + " --set mesh.file=mesh");
  ASSERT_EQ(r.status, 0) << r.output;
  expect_tensor_currents(d / "run");
}

TEST_F(MeshFileDeck, RegionsMustMatchByName) {
  const fs::path d = mesh_dir("renamed", "msh2");
  const auto r = test::run_tessera("run " + (d / "deck.toml").string() + " -o " +
                                   (d / "run").string() + " --set region.n_side.name=bulk");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mesh region 'n_side' is not a region of the deck"), std::string::npos)
      << r.output;
}

TEST_F(MeshFileDeck, MissingMeshFileIsADeckError) {
  const fs::path d = dir_ / "missing";
  fs::create_directories(d);
  fs::copy_file(data_path("pn_bar_file.toml"), d / "deck.toml");
  const auto r = test::run_tessera("check " + (d / "deck.toml").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((d / "deck.toml").string() + ":43:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot open"), std::string::npos) << r.output;
}

TEST_F(MeshFileDeck, TensorDeckSwitchesToAFileWithSet) {
  const fs::path d = mesh_dir("switched", "msh");
  const auto r =
      test::run_tessera("run " + data_path("pn_bar.toml") + " -o " + (d / "run").string() +
                        " --set mesh.type=file --set mesh.file=" + (d / "mesh.msh").string());
  ASSERT_EQ(r.status, 0) << r.output;
  expect_tensor_currents(d / "run");
}

/// DIR/FILE with its one occurrence of `from` replaced by `to`.
void replace_once(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = test::read_text(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::binary) << text;
}

TEST_F(MeshFileDeck, AMisnamedContactGroupIsRefusedWithASuggestion) {
  const fs::path d = mesh_dir("misnamed", "msh");
  // The anode's group misspelt: the contact would silently come from its box.
  replace_once(d / "mesh.msh", "\"anode\"", "\"anodx\"");
  const auto r = test::run_tessera("check " + (d / "deck.toml").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mesh.msh: surface group 'anodx' names no contact of the deck; did you "
                          "mean 'anode'?"),
            std::string::npos)
      << r.output;
  // A group no contact is close to: the contact from its box, with a warning.
  replace_once(d / "mesh.msh", "\"anodx\"", "\"top_face\"");
  const auto w = test::run_tessera("check " + (d / "deck.toml").string());
  EXPECT_EQ(w.status, 0) << w.output;
  EXPECT_NE(w.output.find("warning: " + (d / "mesh.msh").string() +
                          ": contact 'anode' has no surface group of its name and is taken from "
                          "its box; the file's surface group 'top_face' names no contact"),
            std::string::npos)
      << w.output;
}

/// Marks the run in DIR as unfinished, as if it had been stopped after its
/// last point but before its results were written.
void mark_unfinished(const fs::path& dir) {
  ResumeState state = read_resume_state(dir / "state");
  ASSERT_TRUE(state.finished);
  state.finished = false;
  write_resume_state(dir / "state", state);
}

TEST_F(MeshFileDeck, ResumeRefusesAChangedMeshFile) {
  const fs::path d = mesh_dir("changed", "msh");
  const std::string args = "run " + (d / "deck.toml").string() + " -o " + (d / "run").string();
  ASSERT_EQ(test::run_tessera(args).status, 0);
  // The same file resumes (nothing left to compute) ...
  mark_unfinished(d / "run");
  const auto same = test::run_tessera(args + " --resume");
  ASSERT_EQ(same.status, 0) << same.output;
  expect_tensor_currents(d / "run");
  // ... another one, with the same regions and contacts, does not.
  const fs::path other = dir_ / "changed_other";
  ASSERT_EQ(test::run_tessera("mesh " + data_path("pn_bar.toml") + " -o " + other.string() +
                              " --format msh --set mesh.x.max_spacing=0.2")
                .status,
            0);
  fs::copy_file(other / "mesh.msh", d / "mesh.msh", fs::copy_options::overwrite_existing);
  mark_unfinished(d / "run");
  const auto changed = test::run_tessera(args + " --resume");
  EXPECT_EQ(changed.status, 2) << changed.output;
  EXPECT_NE(changed.output.find(": the mesh file " + (d / "mesh.msh").string() +
                                " changed since this run started"),
            std::string::npos)
      << changed.output;
  expect_tensor_currents(d / "run");
}

}  // namespace
}  // namespace tessera
