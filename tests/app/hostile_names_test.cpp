// SPDX-License-Identifier: GPL-3.0-or-later
// Names from a deck become file names; none may put a file outside -o.
// Each hostile sweep name is refused (exit 2, located), and after every
// attempt the sandbox holds nothing but the output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "io/paths.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

/// Every path under `root`, relative to it.
std::set<std::string> tree(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    out.insert(fs::relative(e.path(), root).string());
  return out;
}

TEST(HostileNames, NoSweepNameWritesOutsideTheOutputFolder) {
  const fs::path sandbox = test::fresh_dir("hostile_names");
  const fs::path out = sandbox / "deep" / "out";
  fs::create_directories(out);
  const fs::path absolute_target = sandbox / "absolute";
  const std::vector<std::string> names = {"../escape",
                                          "../../escape",
                                          "fields/../../escape",
                                          absolute_target.string(),
                                          "a/b",
                                          "..",
                                          ".",
                                          ".hidden",
                                          "-rf",
                                          "with space",
                                          "semi;colon",
                                          "back\\\\slash",
                                          "tab\\tname",
                                          "new\\nline",
                                          std::string(65, 'x'),
                                          ""};
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const test::CommandResult r =
        test::run_tessera("run " + test::deck_path("pn_diode.toml") + " -o " + out.string() +
                          " --overwrite --set output.fields=true --set sweep.forward.stop=0.1 "
                          "--set \"sweep.forward.name=\\\"" +
                          name + "\\\"\"");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("names the output files"), std::string::npos) << r.output;
    EXPECT_EQ(tree(sandbox), (std::set<std::string>{"deep", "deep/out"})) << r.output;
  }
  EXPECT_FALSE(fs::exists(absolute_target.string() + ".csv"));
}

TEST(HostileNames, SafeNamesAreAccepted) {
  for (const char* name : {"iv", "Id-Vg_0.05V", "sweep+1", "a.b", "X9"})
    EXPECT_TRUE(is_safe_file_name(name)) << name;
  for (const char* name : {"", "..", "../x", "/x", "a/b", ".x", "-x", "a b", "a\\b", "a:b"})
    EXPECT_FALSE(is_safe_file_name(name)) << name;
}

TEST(HostileNames, OutputPathsStayUnderTheFolder) {
  const fs::path dir = test::fresh_dir("path_under");
  fs::create_directories(dir / "fields");
  EXPECT_EQ(path_under(dir, "fields/iv_0.vtu"), dir / "fields/iv_0.vtu");
  EXPECT_THROW(path_under(dir, "../x.csv"), IoError);
  EXPECT_THROW(path_under(dir, "fields/../../x.csv"), IoError);
  EXPECT_THROW(path_under(dir, "/tmp/x.csv"), IoError);
  EXPECT_THROW(path_under(dir, "."), IoError);
  // A symbolic link in the folder that leads out of it is refused too.
  const fs::path elsewhere = test::fresh_dir("path_under_elsewhere");
  fs::create_directories(elsewhere);
  fs::create_directory_symlink(elsewhere, dir / "link");
  EXPECT_THROW(path_under(dir, "link/x.csv"), IoError);
  // So is an output that is itself a link, wherever it points.
  fs::create_symlink(elsewhere / "x.csv", dir / "iv.csv");
  EXPECT_THROW(path_under(dir, "iv.csv"), IoError);
  fs::create_symlink(dir / "fields" / "y.csv", dir / "inside.csv");
  EXPECT_THROW(path_under(dir, "inside.csv"), IoError);
  fs::remove_all(elsewhere);
  fs::remove_all(dir);
}

// The folder's lock is opened without following a symbolic link: one
// planted as DIR/.lock cannot make tessera create or truncate a file
// elsewhere.
TEST(HostileNames, ALockThatIsASymbolicLinkIsRefused) {
  const fs::path dir = test::fresh_dir("lock_link");
  const fs::path elsewhere = test::fresh_dir("lock_link_target");
  fs::create_directories(dir);
  fs::create_directories(elsewhere);
  const fs::path victim = elsewhere / "victim.txt";
  std::ofstream(victim) << "keep me\n";
  fs::create_symlink(victim, dir / ".lock");
  const auto r =
      test::run_tessera("mesh " + test::deck_path("pn_diode.toml") + " -o " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(".lock"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(victim), "keep me\n");
  fs::remove_all(dir);
  fs::remove_all(elsewhere);
}

// A resumed run appends to its CSV: one replaced by a symbolic link to a
// file elsewhere is refused, and the file it points to is left alone.
TEST(HostileNames, AResultFileThatIsASymbolicLinkIsNotWrittenThrough) {
  const fs::path dir = test::fresh_dir("csv_link");
  const fs::path elsewhere = test::fresh_dir("csv_link_target");
  fs::create_directories(elsewhere);
  const std::string args = "run " + test::deck_path("pn_diode.toml") + " -o " + dir.string() +
                           " --set sweep.forward.step=0.002 --set output.fields=false";
  // Interrupted after a few rows, as Ctrl-C would.
  const fs::path csv = dir / "forward.csv";
  const int status = test::signal_after_rows(args, csv, 4, "INT");
  if (status == 0) GTEST_SKIP() << "the run finished before it could be interrupted";
  ASSERT_EQ(status, 130);
  const fs::path victim = elsewhere / "victim.csv";
  fs::copy_file(csv, victim);
  const std::string before = test::read_text(victim);
  fs::remove(csv);
  fs::create_symlink(victim, csv);
  const auto resumed = test::run_tessera(args + " --resume");
  EXPECT_EQ(resumed.status, 2) << resumed.output;
  EXPECT_NE(resumed.output.find("forward.csv: it is a symbolic link"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(test::read_text(victim), before);
  fs::remove_all(dir);
  fs::remove_all(elsewhere);
}

}  // namespace
}  // namespace tessera
