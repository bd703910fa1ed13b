// SPDX-License-Identifier: GPL-3.0-or-later
// A deck whose mesh is a file (`[mesh] type = "file"`): the pn bar meshed
// by `tessera mesh --format ...`, then run on that file, gives the currents
// of the tensor mesh it came from.
#include <gtest/gtest.h>

#include <cmath>

#include "io/io.hpp"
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

}  // namespace
}  // namespace tessera
