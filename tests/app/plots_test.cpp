// SPDX-License-Identifier: GPL-3.0-or-later
// `--plots` and tools/plots/tessera_plots.py: a run's report.html references
// PNGs that exist, with SVGs beside them; the study mode draws a fake study
// folder with and without the mesh-error files; a bad folder is a non-zero
// exit with a message; a failing plot step leaves the results and the
// run's exit status alone.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const std::string kScript = std::string(TESSERA_SOURCE_DIR) + "/tools/plots/tessera_plots.py";

using test::python;

bool have_matplotlib() {
  return test::run_command(python() + " -c 'import matplotlib, h5py, numpy'").status == 0;
}

test::CommandResult plot_script(const std::string& mode, const fs::path& dir,
                                const std::string& options = "") {
  return test::run_command(python() + " " + kScript + " " + mode + " " + dir.string() + options);
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

/// Every image report.html shows: it exists and is not empty, with its SVG.
std::set<std::string> check_images(const fs::path& dir) {
  const std::string html = test::read_text(dir / "report.html");
  EXPECT_FALSE(html.empty()) << dir / "report.html";
  std::set<std::string> pngs;
  const std::regex src("src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator();
       ++it) {
    const std::string png = (*it)[1];
    pngs.insert(png);
    EXPECT_EQ(png.rfind("plots/", 0), 0u) << png << ": not relative to the folder";
    EXPECT_TRUE(fs::exists(dir / png) && fs::file_size(dir / png) > 0) << png;
    const fs::path svg = dir / (png.substr(0, png.size() - 4) + ".svg");
    EXPECT_TRUE(fs::exists(svg) && fs::file_size(svg) > 0) << svg;
  }
  for (const auto& e : fs::directory_iterator(dir / "plots"))
    EXPECT_NE(e.path().filename().string()[0], '.') << "a temporary left: " << e.path();
  return pngs;
}

class Plots : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_matplotlib())
      GTEST_SKIP() << python()
                   << " has no matplotlib, h5py or numpy (install python3-matplotlib and "
                      "python3-h5py: scripts/setup)";
  }
  /// One `tessera run --plots` of the pn bar, made by the first test that
  /// asks (ctest runs each test in a process of its own).
  static const test::CommandResult& plotted_run() {
    if (!run_) {
      run_dir_ = new fs::path(test::fresh_dir("plots_run"));
      run_ = new test::CommandResult(test::run_tessera(
          "run " + std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/pn_bar.toml -o " +
          run_dir_->string() + " --set output.fields=false --plots"));
    }
    return *run_;
  }
  static void TearDownTestSuite() {
    if (run_dir_) fs::remove_all(*run_dir_);
    delete run_dir_;
    delete run_;
    run_dir_ = nullptr;
    run_ = nullptr;
  }
  static fs::path* run_dir_;
  static test::CommandResult* run_;
};
fs::path* Plots::run_dir_ = nullptr;
test::CommandResult* Plots::run_ = nullptr;

TEST_F(Plots, RunWritesAReportWhoseImagesExist) {
  const test::CommandResult& run = plotted_run();
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path& dir = *run_dir_;
  EXPECT_NE(run.output.find("report: " + (dir / "report.html").string()), std::string::npos)
      << run.output;
  const auto pngs = check_images(dir);
  EXPECT_TRUE(pngs.count("plots/iv_forward.png")) << test::read_text(dir / "report.html");
  EXPECT_TRUE(pngs.count("plots/mesh_cut.png")) << test::read_text(dir / "report.html");
  const std::string html = test::read_text(dir / "report.html");
  for (const char* text : {"pn_bar.toml", "I(anode)", "missing_boundary_faces", "tetrahedra"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
}

TEST_F(Plots, AFailingPlotStepKeepsTheResultsAndTheExitStatus) {
  const test::CommandResult& run = plotted_run();
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path& dir = *run_dir_;
  const std::string csv = test::read_text(dir / "forward.csv");
  const auto h5_time = fs::last_write_time(dir / "results.h5");
  const fs::path failing = dir.parent_path() / (dir.filename().string() + "_failing.py");
  write(failing, "import sys\nprint('plot script broke', file=sys.stderr)\nsys.exit(5)\n");
  for (const std::string& script : {failing.string(), std::string("/nonexistent/plots.py")}) {
    // --resume of a finished run exits 0 at once; then the plots run.
    const auto r = test::run_command(
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
        "TESSERA_PLOTS_SCRIPT=" +
        script + " " + TESSERA_BINARY + " run " + TESSERA_SOURCE_DIR +
        "/tests/app/data/pn_bar.toml -o " + dir.string() +
        " --set output.fields=false --resume --plots");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("--plots"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the results are unchanged"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("report: "), std::string::npos) << r.output;
  }
  fs::remove(failing);
  EXPECT_EQ(test::read_text(dir / "forward.csv"), csv);
  EXPECT_EQ(fs::last_write_time(dir / "results.h5"), h5_time);
}

/// A results.h5 holding a mesh alone: three tetrahedra in two regions.
void write_tiny_mesh(const fs::path& path) {
  const std::string script =
      "import h5py, sys\n"
      "f = h5py.File(sys.argv[1], 'w')\n"
      "f['mesh/points'] = [[0,0,0],[1,0,0],[0,1,0],[0,0,1],[1,1,1],[0,0,1.005]]\n"
      "f['mesh/tetrahedra'] = [[0,1,2,3],[1,2,3,4],[1,2,3,5]]\n"
      "f['mesh/tet_region'] = [0,0,1]\n"
      "f['mesh/region_names'] = [b'silicon', b'oxide']\n"
      "f['mesh/region_materials'] = [b'Si', b'SiO2']\n";
  const fs::path py = path.parent_path() / "make_mesh.py";
  write(py, script);
  ASSERT_EQ(test::run_command(python() + " " + py.string() + " " + path.string()).status, 0);
  fs::remove(py);
}

/// A study folder as `tessera study` leaves it: Na (numbers) by model
/// (words), a sweep of the anode; the first variant with a mesh.
fs::path fake_study(const std::string& name, bool mesh_error) {
  const fs::path dir = test::fresh_dir(name);
  const std::vector<std::string> nas{"1e+15", "1e+16", "1e+17"}, models{"masetti", "constant"};
  std::string study =
      "Na,model,variant,sweep,V(anode),V(cathode),I(anode),I(cathode),"
      "newton_iterations\n";
  std::string figures = "Na,model,variant,status,exit_status,I(anode)@V(anode)=0.3";
  figures += mesh_error ? ",I(anode)@V(anode)=0.3_refined,I(anode)@V(anode)=0.3_mesh_error" : "";
  figures += ",forward:i_max\n";
  std::string errors =
      "Na,model,variant,sweep,V(anode),V(cathode),I(anode),I(anode) refined,"
      "I(anode) mesh_error,I(anode) mesh_error_rel,I(cathode),I(cathode) refined,"
      "I(cathode) mesh_error,I(cathode) mesh_error_rel\n";
  int k = 0;
  for (const std::string& na : nas)
    for (const std::string& model : models) {
      const std::string variant = "Na-" + na + "_model-" + model;
      const double scale = std::stod(na) / 1e15 * (model == "masetti" ? 1.0 : 1.3);
      for (int p = 0; p < 4; ++p) {
        const double v = 0.2 * p, i = 1e-12 * scale * std::exp(v / 0.026);
        const std::string vs = std::to_string(v), is = std::to_string(i), ms = std::to_string(-i);
        study +=
            na + "," + model + "," + variant + ",forward," + vs + ",0," + is + "," + ms + ",3\n";
        errors += na + "," + model + "," + variant + ",forward," + vs + ",0," + is + "," +
                  std::to_string(1.05 * i) + "," + std::to_string(0.05 * i) + ",0.05," + ms + "," +
                  std::to_string(-1.05 * i) + "," + std::to_string(0.05 * i) + ",0.05\n";
      }
      const double q = 1e-12 * scale * std::exp(0.3 / 0.026);
      figures += na + "," + model + "," + variant + ",finished,0," + std::to_string(q);
      if (mesh_error) figures += "," + std::to_string(1.05 * q) + "," + std::to_string(0.05 * q);
      figures += "," + std::to_string(q * 10) + "\n";
      write(dir / variant / "run_report.json",
            R"({"format_version": 1, "tessera": {"version": "0.1.0", "commit": "fake"},
               "deck": "tests/app/data/fake_study.toml", "device": {"name": "fake"},
               "sweeps": [{"name": "forward", "contact": "anode", "seconds": 1.5}]})");
      write(dir / variant / "mesh_report.json", "{\"nodes\": " + std::to_string(100 + k) +
                                                    ", \"tetrahedra\": 400, "
                                                    "\"timings_s\": {\"tensor_mesh\": 0.1}}");
      if (k == 0) write_tiny_mesh(dir / variant / "results.h5");
      ++k;
    }
  write(dir / "study.csv", study);
  write(dir / "figures.csv", figures);
  if (mesh_error) {
    write(dir / "mesh_error.csv", errors);
    write(dir / "mesh_error_flags.csv",
          "parameter,variant_a,variant_b,q_a,q_b,difference,combined error\n"
          "model,Na-1e+15_model-masetti,Na-1e+15_model-constant,1e-9,1.01e-9,1e-11,1e-10\n");
  }
  return dir;
}

TEST_F(Plots, StudyWithoutMeshErrorDrawsCurvesQuantityAndMeshes) {
  const fs::path dir = fake_study("plots_study", false);
  const auto r = plot_script("study", dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto pngs = check_images(dir);
  for (const char* png :
       {"plots/study_iv_forward.png", "plots/quantity_vs_Na.png", "plots/quantity_vs_model.png"})
    EXPECT_TRUE(pngs.count(png)) << png;
  EXPECT_TRUE(pngs.count("plots/mesh_cut_Na-1e_15_model-masetti.png"));
  const std::string html = test::read_text(dir / "report.html");
  // The other variants have no mesh: said so, not drawn.
  EXPECT_NE(html.find("no cross-section"), std::string::npos);
  EXPECT_NE(html.find("Na-1e+17_model-constant"), std::string::npos);
  EXPECT_NE(html.find("fake_study.toml"), std::string::npos);
  EXPECT_EQ(html.find("± mesh error"), std::string::npos);
  EXPECT_EQ(html.find("Trends smaller"), std::string::npos);
  fs::remove_all(dir);
}

TEST_F(Plots, StudyWithMeshErrorShowsErrorsAndFlaggedTrends) {
  const fs::path dir = fake_study("plots_study_err", true);
  const auto r = plot_script("study", dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto pngs = check_images(dir);
  EXPECT_TRUE(pngs.count("plots/quantity_vs_Na.png"));
  const std::string html = test::read_text(dir / "report.html");
  EXPECT_NE(html.find("± mesh error"), std::string::npos);
  EXPECT_NE(html.find("Trends smaller than the mesh error"), std::string::npos);
  EXPECT_NE(html.find("combined error"), std::string::npos);
  EXPECT_NE(html.find("(shaded: mesh error)"), std::string::npos);
  EXPECT_NE(html.find("error bars: mesh error"), std::string::npos);
  fs::remove_all(dir);
}

/// A curve CSV of the fake study's sweep: Na-1e+15_model-masetti's anode
/// current times `factor` at each of its four points.
std::string reference_curve(double factor) {
  std::string csv = "V(anode),V(cathode),I(anode),I(cathode),newton_iterations\n";
  for (int p = 0; p < 4; ++p) {
    const double v = 0.2 * p, i = factor * 1e-12 * std::exp(v / 0.026);
    csv += std::to_string(v) + ",0," + std::to_string(i) + "," + std::to_string(-i) + ",3\n";
  }
  return csv;
}

// The main job's comparison (scripts/run): every variant against a finer
// run, with the reference's own error from a second fine run.
TEST_F(Plots, StudyAgainstAReferenceTabulatesEachVariantsDifference) {
  const fs::path dir = fake_study("plots_study_ref", false);
  write(dir / "ref.csv", reference_curve(1.1));
  write(dir / "check.csv", reference_curve(1.1 * 1.01));
  const auto r = plot_script("study", dir,
                             " --reference " + (dir / "ref.csv").string() + " --reference-check " +
                                 (dir / "check.csv").string() + " --reference-label fine");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto pngs = check_images(dir);
  EXPECT_TRUE(pngs.count("plots/reference_iv_forward.png"));
  EXPECT_TRUE(pngs.count("plots/reference_difference_forward.png"));
  const std::string html = test::read_text(dir / "report.html");
  EXPECT_NE(html.find("Against the fine"), std::string::npos);
  // 1/1.1 - 1 = -9.09% for the variant the reference was made from, at
  // every point; the check run is 1% off the reference.
  EXPECT_NE(html.find("<td>-9.09</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>1.00</td>"), std::string::npos);
  // A reference that is not a curve is refused.
  write(dir / "bad.csv", "a,b\n1,2\n");
  const auto bad = plot_script("study", dir, " --reference " + (dir / "bad.csv").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("not a tessera curve CSV"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

TEST_F(Plots, ABadFolderIsANonZeroExitWithAMessage) {
  const fs::path missing = test::fresh_dir("plots_missing");
  auto r = plot_script("run", missing);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no such folder"), std::string::npos) << r.output;

  const fs::path empty = test::fresh_dir("plots_empty");
  fs::create_directories(empty);
  r = plot_script("run", empty);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("run_report.json: missing"), std::string::npos) << r.output;
  r = plot_script("study", empty);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("study.csv: missing"), std::string::npos) << r.output;

  const fs::path bad = fake_study("plots_bad_csv", false);
  write(bad / "figures.csv", "Na,model,variant,status,exit_status\n1e+15,masetti\n");
  r = plot_script("study", bad);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("figures.csv:2: 2 cells, the header has 5"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(bad / "report.html"));
  for (const fs::path& d : {empty, bad}) fs::remove_all(d);
}

}  // namespace
}  // namespace tessera
