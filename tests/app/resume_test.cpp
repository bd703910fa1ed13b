// SPDX-License-Identifier: GPL-3.0-or-later
// Interrupting a run keeps what converged (exit 130); --resume continues
// where it stopped and the curve ends up whole, each point once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <set>
#include <sstream>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::vector<double> first_column(const fs::path& csv) {
  std::istringstream in(test::read_text(csv));
  std::string line;
  std::getline(in, line);
  std::vector<double> v;
  while (std::getline(in, line)) v.push_back(std::stod(line.substr(0, line.find(','))));
  return v;
}

TEST(Resume, InterruptedRunContinuesWhereItStopped) {
  const auto dir = test::fresh_dir("resume");
  const std::string args = "run " + test::deck_path("pn_diode.toml") + " -o " + dir.string() +
                           " --set sweep.forward.step=0.002 --set output.fields=false";
  // Start the run, wait for a few rows, interrupt it as a user would with Ctrl-C.
  const int status = test::signal_after_rows(args, dir / "forward.csv", 6, "INT");
  if (status == 0) GTEST_SKIP() << "the run finished before it could be interrupted";
  EXPECT_EQ(status, 130);
  const auto before = first_column(dir / "forward.csv");
  ASSERT_GE(before.size(), 5u);
  ASSERT_LT(before.size(), 351u);
  // Without --resume or --overwrite the directory is refused.
  EXPECT_EQ(test::run_tessera(args).status, 2);
  // A changed deck cannot resume.
  EXPECT_EQ(test::run_tessera(args + " --resume --set tau=2e-5").status, 2);
  const auto resumed = test::run_tessera(args + " --resume");
  EXPECT_EQ(resumed.status, 0) << resumed.output;
  const auto after = first_column(dir / "forward.csv");
  ASSERT_EQ(after.size(), 351u);
  for (size_t k = 0; k < after.size(); ++k) EXPECT_NEAR(after[k], 0.002 * k, 1e-9) << k;
  for (size_t k = 0; k < before.size(); ++k) EXPECT_EQ(after[k], before[k]);
  // The log holds both invocations: the interrupted one to its last line.
  const std::string log = test::read_text(dir / "run.log");
  std::size_t headers = 0;
  for (std::size_t at = log.find("==== "); at != std::string::npos; at = log.find("==== ", at + 1))
    ++headers;
  EXPECT_EQ(headers, 2u) << log;
  EXPECT_NE(log.find("interrupted; converged points saved, continue with --resume\n\n==== "),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("sweep 'forward' point 351/351"), std::string::npos);
}

TEST(Resume, ALogKeepsEveryLineBeforeASigkill) {
  const auto dir = test::fresh_dir("run_log_kill");
  const std::string args = "run " + test::deck_path("pn_diode.toml") + " -o " + dir.string() +
                           " --set sweep.forward.step=0.002 --set output.fields=false";
  const fs::path csv = dir / "forward.csv";
  const int status = test::signal_after_rows(args, csv, 6, "KILL");
  if (status == 0) GTEST_SKIP() << "the run finished before it could be killed";
  ASSERT_EQ(status, 128 + SIGKILL);
  ::usleep(500000);  // the log's copier drains what was printed
  const auto rows = first_column(csv);
  ASSERT_GE(rows.size(), 5u);
  // A point's line is printed before its row is written: each row has one.
  const std::string log = test::read_text(dir / "run.log");
  const std::string last = "sweep 'forward' point " + std::to_string(rows.size()) + "/351";
  EXPECT_NE(log.find(last), std::string::npos) << last << "\n" << log;
  fs::remove_all(dir);
}

TEST(Resume, ARunKilledBeforeItsFirstPointStartsOver) {
  // Killed while meshing: the folder has the mesh's outputs but no state.
  const auto dir = test::fresh_dir("resume_nothing_saved");
  const std::string args = "run " + test::deck_path("pn_diode.toml") + " -o " + dir.string() +
                           " --set sweep.forward.stop=0.1 --set output.fields=false";
  ASSERT_EQ(
      test::run_tessera("mesh " + test::deck_path("pn_diode.toml") + " -o " + dir.string()).status,
      0);
  ASSERT_FALSE(fs::exists(dir / "state"));
  const auto r = test::run_tessera(args + " --resume");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no point was saved yet; starting from the first point"),
            std::string::npos)
      << r.output;
  const auto v = first_column(dir / "forward.csv");
  ASSERT_EQ(v.size(), 3u);
  for (size_t k = 0; k < v.size(); ++k) EXPECT_NEAR(v[k], 0.05 * k, 1e-12) << k;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera
