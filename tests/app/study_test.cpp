// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera study`: a folder per variant named from its values, study.csv and
// figures.csv gathering them, re-runs that skip finished variants and resume
// an interrupted one, --list commands that run alone and --collect that
// gathers what they made; a hostile value makes no folder outside -o.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kVariants{"Na-1e+15", "Na-1e+16", "Na-1e+17"};

std::string study_deck() {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/pn_study.toml";
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::istringstream in(test::read_text(path));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

int run_shell(const std::string& command) {
  const int raw = std::system(
      ("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + command + " >/dev/null 2>&1")
          .c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// One study, run once for the tests that only read it.
class StudyRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::fresh_dir("study"));
    result_ = new test::CommandResult(
        test::run_tessera("study " + study_deck() + " -o " + dir_->string() + " --jobs 2"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete result_;
  }
  static fs::path* dir_;
  static test::CommandResult* result_;
};
fs::path* StudyRun::dir_ = nullptr;
test::CommandResult* StudyRun::result_ = nullptr;

TEST_F(StudyRun, RunsEachVariantIntoAFolderNamedFromItsValues) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  // --jobs 2: the second variant starts before the first one ends.
  EXPECT_LT(result_->output.find(kVariants[1] + " started"),
            result_->output.find(kVariants[0] + " finished"))
      << result_->output;
  for (const std::string& v : kVariants) {
    EXPECT_TRUE(fs::exists(*dir_ / v / "forward.csv")) << v;
    EXPECT_TRUE(fs::exists(*dir_ / v / "run_report.json")) << v;
    EXPECT_NE(test::read_text(*dir_ / "logs" / (v + ".log")).find("results in"), std::string::npos)
        << v;
    EXPECT_NE(result_->output.find(v + " started"), std::string::npos) << result_->output;
    EXPECT_NE(result_->output.find(v + " finished (exit 0"), std::string::npos) << result_->output;
  }
  // Without [study.mesh_error], no twins and none of their tables.
  EXPECT_FALSE(fs::exists(*dir_ / "refined"));
  EXPECT_FALSE(fs::exists(*dir_ / "mesh_error.csv"));
  EXPECT_FALSE(fs::exists(*dir_ / "mesh_error_flags.csv"));
}

TEST_F(StudyRun, StudyCsvHoldsEveryVariantsRowsParameterFirst) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  const auto rows = csv_rows(*dir_ / "study.csv");
  ASSERT_EQ(rows.size(), 1 + 3 * 3u);  // header, 3 variants x 3 points
  EXPECT_EQ(rows[0][0], "Na");
  EXPECT_EQ(rows[0][1], "variant");
  EXPECT_EQ(rows[0][2], "sweep");
  for (std::size_t v = 0; v < kVariants.size(); ++v) {
    const auto own = csv_rows(*dir_ / kVariants[v] / "forward.csv");
    ASSERT_EQ(own.size(), 4u);
    EXPECT_EQ(std::vector<std::string>(rows[0].begin() + 3, rows[0].end()), own[0]);
    for (std::size_t k = 1; k < own.size(); ++k) {
      const auto& row = rows[v * 3 + k];
      EXPECT_EQ(row[0], kVariants[v].substr(3));
      EXPECT_EQ(row[1], kVariants[v]);
      EXPECT_EQ(row[2], "forward");
      EXPECT_EQ(std::vector<std::string>(row.begin() + 3, row.end()), own[k]) << v << " " << k;
    }
  }
  // The variants differ: the doping changes the current.
  EXPECT_NE(rows[3][6], rows[9][6]);
}

TEST_F(StudyRun, FiguresCsvHasARowPerVariantWithTheQuantity) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  const auto rows = csv_rows(*dir_ / "figures.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0][0], "Na");
  EXPECT_EQ(rows[0][1], "variant");
  EXPECT_EQ(rows[0][2], "status");
  EXPECT_EQ(rows[0][3], "exit_status");
  EXPECT_EQ(rows[0][4], "I(anode)@V(anode)=0.3");
  for (std::size_t v = 0; v < kVariants.size(); ++v) {
    const auto& row = rows[v + 1];
    EXPECT_EQ(row[1], kVariants[v]);
    EXPECT_EQ(row[2], "finished");
    EXPECT_EQ(row[3], "0");
    // Halfway between the points at 0.2 and 0.4 V, linearly.
    const auto own = csv_rows(*dir_ / kVariants[v] / "forward.csv");
    const double expected = (std::stod(own[2][2]) + std::stod(own[3][2])) / 2;
    EXPECT_NEAR(std::stod(row[4]), expected, 1e-9 * std::abs(expected)) << v;
  }
}

TEST_F(StudyRun, ARerunSkipsFinishedVariants) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  const auto csv = *dir_ / kVariants[1] / "forward.csv";
  const auto written = fs::last_write_time(csv);
  const auto again = test::run_tessera("study " + study_deck() + " -o " + dir_->string());
  EXPECT_EQ(again.status, 0) << again.output;
  for (const std::string& v : kVariants)
    EXPECT_NE(again.output.find(v + " already finished (finished); skipped"), std::string::npos)
        << again.output;
  EXPECT_EQ(again.output.find("started"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(csv), written);
  EXPECT_EQ(csv_rows(*dir_ / "figures.csv").size(), 4u);
  // A changed value is another variant; a changed deck (--set) is not
  // skipped but refused by the variant's own --resume.
  const auto changed =
      test::run_tessera("study " + study_deck() + " -o " + dir_->string() + " --set L=5");
  EXPECT_EQ(changed.status, 2) << changed.output;
  EXPECT_NE(changed.output.find("bad_input (exit 2"), std::string::npos) << changed.output;
  const auto collected =
      test::run_tessera("study " + study_deck() + " -o " + dir_->string() + " --set L=5 --collect");
  EXPECT_EQ(collected.status, 3) << collected.output;
  EXPECT_NE(collected.output.find("3 outdated"), std::string::npos) << collected.output;
  EXPECT_EQ(csv_rows(*dir_ / "figures.csv")[1][2], "outdated");
}

TEST(Study, ListPrintsRunnableCommandsAndCollectGathersThem) {
  const auto dir = test::fresh_dir("study_list");
  const auto list = test::run_tessera("study " + study_deck() + " -o " + dir.string() + " --list");
  ASSERT_EQ(list.status, 0) << list.output;
  const auto commands = lines_of(list.output);
  ASSERT_EQ(commands.size(), 3u) << list.output;
  EXPECT_FALSE(fs::exists(dir / kVariants[0])) << "--list runs nothing";
  for (std::size_t v = 0; v < commands.size(); ++v) {
    EXPECT_NE(commands[v].find(" run "), std::string::npos) << commands[v];
    EXPECT_NE(commands[v].find((dir / kVariants[v]).string()), std::string::npos) << commands[v];
    EXPECT_NE(commands[v].find("--set Na=" + kVariants[v].substr(3)), std::string::npos);
  }
  // Two of the three, as a scheduler would, each on its own.
  EXPECT_EQ(run_shell(commands[0]), 0);
  EXPECT_EQ(run_shell(commands[2]), 0);
  const auto collected =
      test::run_tessera("study " + study_deck() + " -o " + dir.string() + " --collect");
  EXPECT_EQ(collected.status, 3) << collected.output;  // one variant is not run
  auto rows = csv_rows(dir / "figures.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][2], "finished");
  EXPECT_EQ(rows[2][2], "not_run");
  EXPECT_EQ(rows[3][2], "finished");
  EXPECT_EQ(csv_rows(dir / "study.csv").size(), 1 + 2 * 3u);
  EXPECT_EQ(run_shell(commands[1]), 0);
  EXPECT_EQ(
      test::run_tessera("study " + study_deck() + " -o " + dir.string() + " --collect").status, 0);
  rows = csv_rows(dir / "figures.csv");
  EXPECT_EQ(rows[2][2], "finished");
  // The command's variant equals the study's own run of it.
  const auto own = test::fresh_dir("study_list_own");
  ASSERT_EQ(test::run_tessera("study " + study_deck() + " -o " + own.string()).status, 0);
  EXPECT_EQ(test::read_text(dir / kVariants[1] / "forward.csv"),
            test::read_text(own / kVariants[1] / "forward.csv"));
  EXPECT_EQ(test::read_text(dir / "study.csv"), test::read_text(own / "study.csv"));
  fs::remove_all(dir);
  fs::remove_all(own);
}

TEST(Study, AnInterruptedStudyResumes) {
  const auto dir = test::fresh_dir("study_interrupt");
  // Longer sweeps, so that the signal lands inside the second variant.
  const std::string args =
      "study " + study_deck() + " -o " + dir.string() + " --set sweep.forward.step=0.005";
  const std::string csv = (dir / kVariants[1] / "forward.csv").string();
  const std::string script = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                             std::string(TESSERA_BINARY) + " " + args +
                             " >/dev/null 2>&1 & pid=$!; for i in $(seq 1 1200); do [ -f " + csv +
                             " ] && [ $(wc -l < " + csv +
                             ") -ge 6 ] && break; sleep 0.05; done; kill -INT $pid; wait "
                             "$pid; exit $?";
  const int raw = std::system(("bash -c '" + script + "'").c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  if (WEXITSTATUS(raw) == 0) GTEST_SKIP() << "the study finished before it could be interrupted";
  ASSERT_EQ(WEXITSTATUS(raw), 130);
  auto rows = csv_rows(dir / "figures.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][2], "finished");
  EXPECT_EQ(rows[2][2], "interrupted");
  EXPECT_EQ(rows[3][2], "not_run");
  const auto before = csv_rows(csv);
  ASSERT_GE(before.size(), 6u);
  ASSERT_LT(before.size(), 82u);
  const auto resumed = test::run_tessera(args);
  EXPECT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(kVariants[0] + " already finished"), std::string::npos);
  EXPECT_NE(resumed.output.find(kVariants[1] + " started"), std::string::npos);
  const auto after = csv_rows(csv);
  ASSERT_EQ(after.size(), 82u);  // header and 81 points, each once
  for (std::size_t k = 0; k + 1 < before.size(); ++k) EXPECT_EQ(after[k], before[k]) << k;
  rows = csv_rows(dir / "figures.csv");
  for (std::size_t v = 1; v < rows.size(); ++v) EXPECT_EQ(rows[v][2], "finished") << v;
  fs::remove_all(dir);
}

TEST(Study, AHostileValueMakesNoFolderOutside) {
  const auto dir = test::fresh_dir("study_hostile");
  const auto outside = dir.parent_path() / "escape";
  fs::remove_all(outside);
  for (const char* value : {"'[\"../escape\"]'", "'[\"/tmp/escape\"]'"}) {
    const auto r = test::run_tessera("study " + study_deck() + " -o " + dir.string() +
                                     " --set study.parameter.0.values=" + value);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("must be made of the characters"), std::string::npos) << r.output;
  }
  const auto label = test::run_tessera("study " + study_deck() + " -o " + dir.string() +
                                       " --set study.parameter.0.label=../escape");
  EXPECT_EQ(label.status, 2) << label.output;
  EXPECT_FALSE(fs::exists(outside));
  EXPECT_FALSE(fs::exists(dir / "study.csv"));
  // `check` validates the study too, and `run` refuses the same deck.
  EXPECT_EQ(test::run_tessera("check " + study_deck() +
                              " --set study.parameter.0.values=" + "'[\"../escape\"]'")
                .status,
            2);
  fs::remove_all(dir);
}

TEST(Study, AVariantThatDoesNotConvergeIsReportedAndTheOthersRun) {
  // One Newton iteration cannot reach the equilibrium: that variant exits 3.
  const auto dir = test::fresh_dir("study_failing");
  const auto r = test::run_tessera(
      "study " + study_deck() + " -o " + dir.string() +
      " --set study.parameter.0.name=solver.max_newton_iterations"
      " --set study.parameter.0.label=newton --set study.parameter.0.values=[1,40]");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("newton-1 not_converged (exit 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("newton-40 finished (exit 0"), std::string::npos) << r.output;
  const auto rows = csv_rows(dir / "figures.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][0], "solver.max_newton_iterations");
  EXPECT_EQ(rows[1][2], "not_converged");
  EXPECT_EQ(rows[1][3], "3");
  EXPECT_EQ(rows[1][4], "");  // no quantity without the sweep
  EXPECT_EQ(rows[2][2], "finished");
  fs::remove_all(dir);
}

TEST(Study, AVariantWhoseDeckIsBadStopsTheStudyBeforeAnyRuns) {
  const auto dir = test::fresh_dir("study_bad_variant");
  const auto r = test::run_tessera("study " + study_deck() + " -o " + dir.string() +
                                   " --set study.parameter.0.values=[1e16,-1]");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("variant Na--1: "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "Na-1e+16")) << "nothing runs when a variant's deck is bad";
  fs::remove_all(dir);
}

TEST(Study, ADeckWithoutAStudyIsRefused) {
  const auto r = test::run_tessera("study " + test::deck_path("pn_diode.toml") + " -o " +
                                   test::fresh_dir("study_none").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("has no [study] section"), std::string::npos) << r.output;
}

std::string mesh_error_deck() {
  return std::string(TESSERA_SOURCE_DIR) + "/tests/app/data/pn_study_mesh_error.toml";
}

std::size_t column_of(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

std::size_t count_of(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(Study, MeshErrorRunsARefinedTwinPerVariantAndComparesTheirCurves) {
  const auto dir = test::fresh_dir("study_mesh_error");
  const auto r =
      test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> variants{"Na-1e+15", "Na-1e+16"};
  for (const std::string& v : variants) {
    EXPECT_TRUE(fs::exists(dir / "refined" / v / "forward.csv")) << v;
    EXPECT_TRUE(fs::exists(dir / "logs" / "refined" / (v + ".log"))) << v;
    EXPECT_NE(r.output.find("refined/" + v + " finished (exit 0"), std::string::npos) << r.output;
  }
  // mesh_error.csv: the variant's currents, the twin's and the estimate.
  const auto rows = csv_rows(dir / "mesh_error.csv");
  ASSERT_EQ(rows.size(), 1 + 2 * 3u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"Na", "variant", "sweep", "V(anode)", "V(cathode)",
                                      "I(anode)", "I(anode) refined", "I(anode) mesh_error",
                                      "I(anode) mesh_error_rel", "I(cathode)", "I(cathode) refined",
                                      "I(cathode) mesh_error", "I(cathode) mesh_error_rel"}));
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto own = csv_rows(dir / variants[v] / "forward.csv");
    const auto twin = csv_rows(dir / "refined" / variants[v] / "forward.csv");
    ASSERT_EQ(own.size(), 4u);
    ASSERT_EQ(twin.size(), 4u);
    const std::size_t current = column_of(own[0], "I(anode)");
    for (std::size_t k = 1; k < own.size(); ++k) {
      const auto& row = rows[v * 3 + k];
      EXPECT_EQ(row[1], variants[v]);
      EXPECT_EQ(row[5], own[k][current]) << v << " " << k;
      EXPECT_EQ(row[6], twin[k][current]) << v << " " << k;
      // factor 2, order 1: e = |I_h - I_h/2| 2 / (2 - 1).
      const double coarse = std::stod(own[k][current]), fine = std::stod(twin[k][current]);
      const double e = 2 * std::abs(coarse - fine);
      EXPECT_NEAR(std::stod(row[7]), e, 1e-9 * e) << v << " " << k;
      EXPECT_NEAR(std::stod(row[8]), e / std::abs(coarse), 1e-9 * e / std::abs(coarse));
    }
    // The twin's finer mesh changes the forward current.
    EXPECT_GT(std::stod(rows[v * 3 + 3][7]), 1e-6 * std::abs(std::stod(rows[v * 3 + 3][5])));
  }
  // figures.csv: the twin's status, its quantity and the quantity's error.
  const auto figures = csv_rows(dir / "figures.csv");
  ASSERT_EQ(figures.size(), 3u);
  const std::string q = "I(anode)@V(anode)=0.3";
  EXPECT_EQ(std::vector<std::string>(figures[0].begin(), figures[0].begin() + 8),
            (std::vector<std::string>{"Na", "variant", "status", "exit_status", "refined_status", q,
                                      q + "_refined", q + "_mesh_error"}));
  for (std::size_t v = 1; v < figures.size(); ++v) {
    EXPECT_EQ(figures[v][2], "finished");
    EXPECT_EQ(figures[v][4], "finished");
    const double e = 2 * std::abs(std::stod(figures[v][5]) - std::stod(figures[v][6]));
    EXPECT_GT(e, 0);
    EXPECT_NEAR(std::stod(figures[v][7]), e, 1e-9 * e);
  }
  // A flag per trend within the error, and a warning each.
  const auto flags = csv_rows(dir / "mesh_error_flags.csv");
  ASSERT_GE(flags.size(), 1u);
  EXPECT_EQ(flags[0], (std::vector<std::string>{"parameter", "variant_a", "variant_b", "q_a", "q_b",
                                                "difference", "combined_error"}));
  EXPECT_EQ(count_of(r.output, "is within the mesh error"), flags.size() - 1) << r.output;
  // Twins are skipped and collected like the variants.
  const auto again = test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string());
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(count_of(again.output, "already finished (finished); skipped"), 4u) << again.output;
  const std::string table = test::read_text(dir / "mesh_error.csv");
  const auto collected =
      test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string() + " --collect");
  EXPECT_EQ(collected.status, 0) << collected.output;
  EXPECT_EQ(test::read_text(dir / "mesh_error.csv"), table);
  fs::remove_all(dir);
}

TEST(Study, MeshErrorListsEachTwinWithItsVariantsValueTimesTheFactor) {
  const auto dir = test::fresh_dir("study_mesh_error_list");
  const auto list =
      test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string() + " --list");
  ASSERT_EQ(list.status, 0) << list.output;
  auto commands = lines_of(list.output);
  ASSERT_EQ(commands.size(), 4u) << list.output;
  EXPECT_NE(commands[1].find((dir / "refined" / "Na-1e+15").string()), std::string::npos);
  EXPECT_NE(commands[1].find("--set Na=1e+15 --set mc=2"), std::string::npos) << commands[1];
  EXPECT_EQ(commands[0].find("mc="), std::string::npos) << commands[0];
  // A study that varies the refinement parameter refines each variant's own value.
  const auto varied = test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string() +
                                        " --list --set study.parameter.0.name=mc"
                                        " --set study.parameter.0.values=[1,1.5]");
  ASSERT_EQ(varied.status, 0) << varied.output;
  commands = lines_of(varied.output);
  ASSERT_EQ(commands.size(), 4u) << varied.output;
  EXPECT_NE(commands[3].find("--set mc=1.5 --set mc=3"), std::string::npos) << commands[3];
  EXPECT_FALSE(fs::exists(dir / "refined")) << "--list runs nothing";
  // A factor of 1 refines nothing: refused at its place.
  const auto bad = test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string() +
                                     " --list --set study.mesh_error.factor=1");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("'factor' in [study.mesh_error] must be greater than 1"),
            std::string::npos)
      << bad.output;
  fs::remove_all(dir);
}

TEST(Study, MeshErrorFlagsATrendSmallerThanTheMeshError) {
  // A 0.1 % change of the doping moves the current far less than the
  // coarse mesh's error of a few per cent.
  const auto dir = test::fresh_dir("study_mesh_error_flags");
  const auto r = test::run_tessera("study " + mesh_error_deck() + " -o " + dir.string() +
                                   " --jobs 2 --set study.parameter.0.values=[1e15,1.001e15]");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto flags = csv_rows(dir / "mesh_error_flags.csv");
  ASSERT_EQ(flags.size(), 2u) << test::read_text(dir / "mesh_error_flags.csv");
  EXPECT_EQ(flags[1][0], "Na");
  EXPECT_EQ(flags[1][1], "Na-1e+15");
  EXPECT_EQ(flags[1][2], "Na-1.001e+15");
  const auto figures = csv_rows(dir / "figures.csv");
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(flags[1][3], figures[1][5]);
  EXPECT_EQ(flags[1][4], figures[2][5]);
  EXPECT_LT(std::abs(std::stod(flags[1][5])), std::stod(flags[1][6]));
  EXPECT_NEAR(std::stod(flags[1][6]), std::stod(figures[1][7]) + std::stod(figures[2][7]),
              1e-9 * std::stod(flags[1][6]));
  EXPECT_EQ(count_of(r.output,
                     "study: warning: I(anode)@V(anode)=0.3: trend from Na-1e+15 to "
                     "Na-1.001e+15 ("),
            1u)
      << r.output;
  EXPECT_EQ(count_of(r.output, "is within the mesh error"), 1u) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera
