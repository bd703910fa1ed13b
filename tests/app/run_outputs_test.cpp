// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera run` on the pn diode, every output file read back and checked.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(test::read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::vector<hsize_t> dataset_shape(hid_t file, const char* name) {
  const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t s = H5Dget_space(d);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(s));
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return dims;
}

class PnDiodeRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_dir("pn_run");
    result_ = test::run_tessera("run " + test::deck_path("pn_diode.toml") + " -o " + dir_.string());
  }
  static fs::path dir_;
  static test::CommandResult result_;
};
fs::path PnDiodeRun::dir_;
test::CommandResult PnDiodeRun::result_;

TEST_F(PnDiodeRun, ExitsZeroAndReportsProgress) {
  EXPECT_EQ(result_.status, 0) << result_.output;
  EXPECT_NE(result_.output.find("point 15/15"), std::string::npos) << result_.output;
  EXPECT_NE(result_.output.find("Newton"), std::string::npos);
  // Every point but the last says how long the rest of its sweep will take.
  EXPECT_NE(result_.output.find("point 14/15: "), std::string::npos);
  EXPECT_NE(result_.output.find(" to go\nsweep 'forward' point 15/15"), std::string::npos)
      << result_.output;
  EXPECT_EQ(result_.output.find(" to go", result_.output.find("point 15/15")), std::string::npos)
      << result_.output;
  // The summary closes the run: the sweep's points and time, the total.
  EXPECT_NE(result_.output.find("summary:\n  sweep 'forward': 15/15 points, "), std::string::npos)
      << result_.output;
  EXPECT_NE(result_.output.find("\ntotal "), std::string::npos) << result_.output;
}

TEST_F(PnDiodeRun, RunLogHoldsWhatTheTerminalShowed) {
  const std::string log = test::read_text(dir_ / "run.log");
  const std::size_t eol = log.find('\n');
  ASSERT_NE(eol, std::string::npos) << log;
  const std::string header = log.substr(0, eol);
  EXPECT_EQ(header.rfind("==== ", 0), 0u) << header;
  EXPECT_NE(header.find(" UTC: tessera "), std::string::npos) << header;
  EXPECT_NE(header.find(" run " + test::deck_path("pn_diode.toml") + " -o "), std::string::npos)
      << header;
  // Everything the run printed came after the folder was claimed.
  EXPECT_EQ(log.substr(eol + 1), result_.output);
}

TEST_F(PnDiodeRun, CsvHasContactColumnsInVoltsAndAmperes) {
  const auto rows = read_csv(dir_ / "forward.csv");
  ASSERT_EQ(rows.size(), 16u);  // header + 0, 0.05, ..., 0.7 V
  EXPECT_EQ(rows[0], (std::vector<std::string>{"V(anode)", "V(cathode)", "I(anode)", "I(cathode)",
                                               "newton_iterations"}));
  for (size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 5u);
    EXPECT_NEAR(std::stod(rows[k][0]), 0.05 * (k - 1), 1e-12);
    EXPECT_EQ(std::stod(rows[k][1]), 0.0);
    if (k > 1) {
      EXPECT_GT(std::stod(rows[k][2]), 0.0);  // forward current flows into the anode
      EXPECT_GT(std::stod(rows[k][2]), std::stod(rows[k - 1][2]));
    }
    EXPECT_GE(std::stoi(rows[k][4]), 1);
  }
  // 0.7 V on 1 µm² of a 1e16 diode: a fraction of a microampere.
  EXPECT_GT(std::stod(rows.back()[2]), 1e-8);
  EXPECT_LT(std::stod(rows.back()[2]), 1e-5);
}

TEST_F(PnDiodeRun, ReportsCarryTheDocumentedKeys) {
  const json mesh = json::parse(test::read_text(dir_ / "mesh_report.json"));
  for (const char* key : {"nodes", "tetrahedra", "boundary_triangles", "regions", "quality",
                          "layers", "timings_s", "format_version"})
    EXPECT_TRUE(mesh.contains(key)) << key;
  for (const char* key :
       {"missing_boundary_faces", "non_delaunay_faces", "circumcenters_outside_region",
        "face_circumcenters_outside_region", "negative_couplings", "isolated_boundary_nodes"})
    EXPECT_EQ(mesh["quality"][key], 0) << key;
  EXPECT_GT(mesh["quality"]["min_dihedral_deg"].get<double>(), 0);
  EXPECT_NEAR(mesh["regions"]["silicon"]["volume_um3"].get<double>(), 20.0, 1e-9);
  const json run = json::parse(test::read_text(dir_ / "run_report.json"));
  for (const char* key : {"mesh", "parameters", "sweeps", "format_version"})
    EXPECT_TRUE(run.contains(key)) << key;
  EXPECT_EQ(run["mesh"]["nodes"], mesh["nodes"]);
  ASSERT_EQ(run["sweeps"].size(), 1u);
  EXPECT_EQ(run["sweeps"][0]["points_done"], 15);
  EXPECT_EQ(run["sweeps"][0]["points_failed"], 0);
  EXPECT_EQ(run["parameters"]["Na"], 1e16);
}

TEST_F(PnDiodeRun, HdfHoldsMeshFieldsAndCurves) {
  const hid_t f = H5Fopen((dir_ / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const json mesh = json::parse(test::read_text(dir_ / "mesh_report.json"));
  const auto points = dataset_shape(f, "/mesh/points");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], mesh["nodes"].get<hsize_t>());
  EXPECT_EQ(points[1], 3u);
  EXPECT_EQ(dataset_shape(f, "/mesh/tetrahedra")[0], mesh["tetrahedra"].get<hsize_t>());
  const auto curve = dataset_shape(f, "/curves/forward");
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_EQ(curve[0], 15u);
  EXPECT_EQ(curve[1], 5u);
  EXPECT_EQ(dataset_shape(f, "/fields/forward/00014/psi")[0], points[0]);
  H5Fclose(f);
}

TEST_F(PnDiodeRun, VtuReadsBackInVtkAndPvdListsEveryPoint) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir_ / "fields" / "forward_14.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  const json mesh = json::parse(test::read_text(dir_ / "mesh_report.json"));
  EXPECT_EQ(grid->GetNumberOfPoints(), mesh["nodes"].get<long>());
  EXPECT_EQ(grid->GetNumberOfCells(), mesh["tetrahedra"].get<long>());
  ASSERT_NE(grid->GetPointData()->GetArray("psi"), nullptr);
  ASSERT_NE(grid->GetPointData()->GetArray("n"), nullptr);
  ASSERT_NE(grid->GetCellData()->GetArray("region"), nullptr);
  const std::string pvd = test::read_text(dir_ / "fields" / "forward.pvd");
  for (int k = 0; k < 15; ++k)
    EXPECT_NE(pvd.find("forward_" + std::to_string(k) + ".vtu"), std::string::npos) << k;
}

TEST_F(PnDiodeRun, ReportAndResultsNameTheBuildThatMadeThem) {
  const json report = json::parse(test::read_text(dir_ / "run_report.json"));
  ASSERT_TRUE(report.contains("tessera")) << report.dump(2);
  EXPECT_EQ(report["tessera"]["version"], "0.1.0");
  EXPECT_FALSE(report["tessera"]["commit"].get<std::string>().empty());
  EXPECT_NE(report["tessera"]["libraries"].get<std::string>().find("PETSc 3."), std::string::npos);
  const hid_t file = H5Fopen((dir_ / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* name : {"tessera_version", "tessera_commit", "tessera_libraries"})
    EXPECT_GT(H5Aexists(file, name), 0) << name;
  H5Fclose(file);
  const test::CommandResult version = test::run_tessera("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("tessera 0.1.0 (commit "), std::string::npos) << version.output;
  EXPECT_NE(version.output.find(report["tessera"]["commit"].get<std::string>()), std::string::npos)
      << version.output;
}

TEST_F(PnDiodeRun, ExistingResultsAreRefusedUnlessOverwritten) {
  const auto again = test::run_tessera("run " + test::deck_path("pn_diode.toml") + " -o " +
                                       dir_.string() + " --set sweep.forward.stop=0.1");
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
}

TEST(Run, NonConvergenceKeepsConvergedPointsAndExitsThree) {
  const auto dir = test::fresh_dir("pn_fail");
  // One Newton iteration per step cannot follow a 0.35 V step; the 0 V
  // point converges at once and must be kept.
  const auto r =
      test::run_tessera("run " + test::deck_path("pn_diode.toml") + " -o " + dir.string() +
                        " --set solver.max_newton_iterations=1 --set sweep.forward.step=0.35"
                        " --set sweep.forward.min_step=0.1");
  EXPECT_EQ(r.status, 3) << r.output;
  const auto rows = read_csv(dir / "forward.csv");
  EXPECT_GE(rows.size(), 2u);
  const json run = json::parse(test::read_text(dir / "run_report.json"));
  EXPECT_GT(run["sweeps"][0]["points_failed"].get<int>(), 0);
  EXPECT_FALSE(run["sweeps"][0]["completed"].get<bool>());
}

}  // namespace
}  // namespace tessera
