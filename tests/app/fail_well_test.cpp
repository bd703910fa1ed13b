// SPDX-License-Identifier: GPL-3.0-or-later
// Failing well at the command line: files that are no decks, decks `check`
// must refuse because `run` would (check = everything but the solve),
// warnings and --strict, and exit codes that say whose fault it is.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include "tests/common/deck_testing.hpp"
#include "tests/common/run_tessera.hpp"
#include "tests/common/time_limit.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

std::string pn_diode_text() {
  return test::read_text(test::deck_path("pn_diode.toml"));
}

TEST(FailWell, AFifoOrAFolderAsTheDeckIsRefusedAtOnce) {
  const fs::path dir = test::fresh_dir("fifo_deck");
  fs::create_directories(dir);
  const fs::path fifo = dir / "deck.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  for (const fs::path& path : {fifo, dir}) {
    const test::CommandResult r = test::run_tessera("check " + path.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  }
  // A FIFO as a mesh file, for inspect and for a deck's mesh.file, likewise.
  const fs::path mesh = dir / "mesh.msh";
  ASSERT_EQ(mkfifo(mesh.c_str(), 0600), 0);
  const test::CommandResult inspect = test::run_tessera("inspect " + mesh.string());
  EXPECT_EQ(inspect.status, 2) << inspect.output;
  EXPECT_NE(inspect.output.find("not a regular file"), std::string::npos) << inspect.output;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30);
  fs::remove_all(dir);
}

TEST(FailWell, ALongChainOfParametersResolves) {
  // Each parameter defined by the next: resolved without recursion.
  constexpr int kChain = 30000;
  std::string text = "[parameters]\n";
  for (int i = 0; i < kChain; ++i)
    text += "p" + std::to_string(i) + " = \"p" + std::to_string(i + 1) + " + 1\"\n";
  text += "p" + std::to_string(kChain) + " = 1\n";
  std::string deck = pn_diode_text();
  deck = test::with(deck, "[parameters]\n", text);
  deck = test::with(deck, "L = 20.0", "L = \"p0 - " + std::to_string(kChain) + " + 19\"");
  const Deck loaded = test::load(deck);
  EXPECT_DOUBLE_EQ(loaded.device.parameters.at("L"), 20.0);
  EXPECT_DOUBLE_EQ(loaded.device.parameters.at("p0"), kChain + 1.0);
}

TEST(FailWell, WarningsArePrintedAndStrictRefusesThem) {
  const std::string deck = test::write_deck(
      test::with(pn_diode_text(), "grading = [{ at = \"xj\"", "grading = [{ at = 35"));
  const test::CommandResult relaxed = test::run_tessera("check " + deck);
  EXPECT_EQ(relaxed.status, 0) << relaxed.output;
  EXPECT_NE(relaxed.output.find("warning: 'at' of a grading in [mesh.x] is 35, outside the device"),
            std::string::npos)
      << relaxed.output;
  const test::CommandResult strict = test::run_tessera("check --strict " + deck);
  EXPECT_EQ(strict.status, 2) << strict.output;
  EXPECT_NE(strict.output.find("--strict refuses a deck with warnings"), std::string::npos)
      << strict.output;
}

TEST(FailWell, AnUnusualTemperatureAndALargeBiasAreWarnedAbout) {
  // Legal, inside what the models support, but not what they were fitted to.
  const std::string deck = test::deck_path("pn_diode.toml");
  const std::string sets =
      " --set device.temperature=600 --set sweep.forward.stop=150 --set sweep.forward.step=50";
  const test::CommandResult r = test::run_tessera("check " + deck + sets);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: 'temperature' in [device] is 600 K; the default mobility and "
                          "lifetime parameters are calibrated near 300 K"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("warning: [[sweep]] 'forward' reaches 150 V"), std::string::npos)
      << r.output;
  const test::CommandResult strict = test::run_tessera("check --strict " + deck + sets);
  EXPECT_EQ(strict.status, 2) << strict.output;
  EXPECT_NE(strict.output.find("--strict refuses a deck with warnings"), std::string::npos)
      << strict.output;
  // Inside 200-500 K and 100 V: no warning.
  const test::CommandResult quiet =
      test::run_tessera("check " + deck + " --set device.temperature=400");
  EXPECT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("warning"), std::string::npos) << quiet.output;
}

TEST(FailWell, RunningOutOfMemoryIsTheUsersErrorNotABug) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit allows";
#else
  // 5e7 nodes, under the max_nodes raised for it, in 1.5 GB of address space.
  const fs::path out = test::fresh_dir("out_of_memory");
  fs::create_directories(out);
  const std::string command =
      "bash -c 'ulimit -v 1500000; OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
      std::string(TESSERA_BINARY) + " check " + test::deck_path("pn_diode.toml") +
      " --set mesh.max_nodes=1e9 --set mesh.x.max_spacing=1e-3 --set mesh.y.max_spacing=0.02"
      " --set mesh.z.max_spacing=0.02 >" +
      (out / "output").string() + " 2>&1'";
  const int raw = std::system(command.c_str());
  const std::string output = test::read_text(out / "output");
  ASSERT_TRUE(WIFEXITED(raw)) << output;
  EXPECT_EQ(WEXITSTATUS(raw), 2) << output;
  EXPECT_NE(output.find("tessera: out of memory: the problem is too large for this machine"),
            std::string::npos)
      << output;
  EXPECT_EQ(output.find("internal error"), std::string::npos) << output;
  fs::remove_all(out);
#endif
}

TEST(FailWell, ADopingWindowOutsideEveryRegionIsWarnedAbout) {
  const std::string deck = test::write_deck(test::with(
      pn_diode_text(), "box = { x = [\"xj\", \"L\"], y = [0, \"A\"], z = [0, \"A\"] }",
      "box = { x = [\"xj\", \"L\"], y = [0, \"A\"], z = [0, \"A\"] }\n\n[[doping]]\nspecies = "
      "\"donor\"\npeak = 1e18\nbox = { x = [50, 60], y = [0, 1], z = [0, 1] }"));
  const test::CommandResult r = test::run_tessera("check " + deck);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: the box of this [[doping]] touches no region"),
            std::string::npos)
      << r.output;
}

TEST(FailWell, CheckRefusesWhatRunWouldRefuseAfterMeshing) {
  // A contact face inside the bulk, away from every region's boundary: the
  // deck reads fine, but no mesh node lies on it.
  const std::string inside = test::write_deck(
      test::with(pn_diode_text(), "box = { x = [\"L\", \"L\"], y = [0, \"A\"], z = [0, \"A\"] }",
                 "box = { x = [5.03, 5.03], y = [0.3, 0.6], z = [0.3, 0.6] }"));
  const test::CommandResult r = test::run_tessera("check " + inside);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cathode"), std::string::npos) << r.output;
}

TEST(FailWell, ABadPetscOptionIsTheUsersErrorNotABug) {
  const std::string deck = test::deck_path("pn_diode.toml");
  const fs::path dir = test::fresh_dir("bad_petsc");
  const test::CommandResult r =
      test::run_tessera("run " + deck + " -o " + dir.string() +
                        " --set 'solver.petsc_options=\"-pc_type nonsense\"'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("PETSc cannot set up the linear solver"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(FailWell, ASweepThatCannotReachItsBiasGivesUpWithinItsBudget) {
  // A contact at 5e5 V in one step: continuation halves its step some twenty
  // times and needs about 70 steps (3 s here, 2.9 s on CI) to get there. A
  // budget of 0.3 s per point, ten times shorter, stops it with what
  // converged kept (exit 3). A budget of 3 s was too close: CI's machine made
  // it in time.
  const fs::path dir = test::fresh_dir("budget");
  const auto t0 = std::chrono::steady_clock::now();
  const test::CommandResult r = test::run_tessera(
      "run " + test::deck_path("pn_diode.toml") + " -o " + dir.string() +
      " --set sweep.forward.start=0 --set sweep.forward.stop=1e6 --set sweep.forward.step=5e5 "
      "--set solver.max_seconds_per_point=0.3 --set output.fields=false");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("giving up this point after"), std::string::npos) << r.output;
  EXPECT_LT(seconds, test::time_limit(60));
  EXPECT_EQ(test::read_text(dir / "forward.csv").find("\n0,0,") != std::string::npos, true)
      << "the converged first point is kept";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera
