// SPDX-License-Identifier: GPL-3.0-or-later
// tessera — 3D device simulation on boundary-first, well-fitted meshes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "app/commands.hpp"
#include "app/plots.hpp"
#include "device/build_info.hpp"
#include "device/errors.hpp"
#include "solver/solver.hpp"

int tessera::app::report_current_exception() {
  try {
    throw;
  } catch (const tessera::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  } catch (const std::bad_alloc&) {
    // Too big for this machine is the input's size, not a bug.
    std::fprintf(stderr,
                 "tessera: out of memory: the problem is too large for this machine; coarsen the "
                 "mesh (mesh.max_nodes and the size limits) or use a machine with more memory\n");
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tessera: internal error: %s\n", e.what());
    return kInternal;
  } catch (...) {
    std::fprintf(stderr, "tessera: internal error: an unknown exception\n");
    return kInternal;
  }
}

int main(int argc, char** argv) {
  using namespace tessera::app;
  CLI::App cli{"tessera: 3D semiconductor device simulation with well-fitted meshes"};
  const tessera::BuildInfo& build = tessera::build_info();
  cli.set_version_flag("--version", "tessera " + build.version + " (commit " + build.commit + ", " +
                                        build.build_type + " build; " +
                                        tessera::solver_libraries() + ")");
  cli.require_subcommand(1);
  CommonArgs common;
  std::string out_dir;
  bool overwrite = false, resume = false, plots = false;
  const char* plots_help =
      "when done, draw the results into DIR/plots/ and DIR/report.html (Python 3, matplotlib, "
      "h5py); a failure there is reported and leaves the results and the exit status alone";

  auto add_common = [&](CLI::App* sub) {
    sub->add_option("deck", common.deck, "input deck (TOML)")->required();
    sub->add_option("--set", common.sets, "override a deck value or parameter: KEY=VALUE")
        ->allow_extra_args(false);
    sub->add_flag("--strict", common.strict, "refuse the deck for its warnings too");
  };
  CLI::App* check = cli.add_subcommand("check", "validate a deck");
  add_common(check);
  CLI::App* mesh = cli.add_subcommand("mesh", "mesh a deck's device and report its quality");
  add_common(mesh);
  mesh->add_option("-o,--output", out_dir, "output directory")->required();
  std::string mesh_format;
  mesh->add_option("--format", mesh_format,
                   "also write the mesh for other tools: msh (Gmsh 4.1), "
                   "msh2 (Gmsh 2.2) or tetgen (.node/.ele/.face)")
      ->check(CLI::IsMember({"msh", "msh2", "tetgen"}));
  mesh->add_flag("--overwrite", overwrite, "replace a run's results in the output directory");
  bool export_plc = false;
  mesh->add_flag("--export-plc", export_plc,
                 "also write the structure's PLC: DIR/plc.poly (TetGen), DIR/plc.geo (Gmsh)");
  InspectArgs inspect_args;
  CLI::App* inspect =
      cli.add_subcommand("inspect", "report the admissibility of a mesh file (.msh or TetGen)");
  inspect
      ->add_option("mesh", inspect_args.mesh_file, "Gmsh .msh, or TetGen base name / .node / .ele")
      ->required();
  inspect->add_option("-o,--output", inspect_args.out_dir,
                      "write DIR/mesh_report.json and DIR/mesh.vtu (with the violation flags)");
  inspect->add_option("--scale", inspect_args.scale, "micrometres per length unit of the file")
      ->check(CLI::PositiveNumber);
  CLI::App* run = cli.add_subcommand("run", "mesh, solve and sweep a deck");
  add_common(run);
  run->add_option("-o,--output", out_dir, "output directory")->required();
  run->add_flag("--overwrite", overwrite, "replace results already in the output directory");
  run->add_flag("--resume", resume, "continue the sweeps of an interrupted run");
  run->add_flag("--plots", plots, plots_help);
  std::string accuracy;
  run->add_option("--accuracy", accuracy,
                  "adapt the boundary-first mesh until the terminal currents change by less "
                  "than this fraction between rounds: --set mesh.adapt.accuracy=VALUE")
      ->check(CLI::PositiveNumber);
  StudyArgs study_args;
  CLI::App* study =
      cli.add_subcommand("study", "run the deck's [study]: one `tessera run` per variant");
  add_common(study);
  study->add_option("-o,--output", study_args.out_dir, "output directory of the study")->required();
  study->add_option("--jobs,-j", study_args.jobs, "variants run at once (default 1)")
      ->check(CLI::Range(1, 1024));
  study->add_flag("--overwrite", study_args.overwrite,
                  "rerun every variant from the start instead of skipping finished ones");
  CLI::Option* list =
      study->add_flag("--list", study_args.list,
                      "print one command per variant (for Slurm arrays, GNU parallel), run none");
  study
      ->add_flag("--collect", study_args.collect,
                 "gather the variant folders into study.csv and figures.csv, run none")
      ->excludes(list);
  study->add_flag("--plots", plots, plots_help)->excludes(list);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kDone : kBadInput;
  }
  try {
    if (*check) return check_command(common, argc, argv);
    if (*mesh) return mesh_command(common, out_dir, mesh_format, export_plc, overwrite);
    if (*inspect) return inspect_command(inspect_args);
    // The plots come after the command has returned: its results are
    // complete, its lock released and PETSc finalized.
    if (*run) {
      // An override like any other: it creates [mesh.adapt] if the deck has
      // none, and is part of the run's fingerprint.
      if (!accuracy.empty()) common.sets.push_back("mesh.adapt.accuracy=" + accuracy);
      const int status = run_command(common, out_dir, overwrite, resume, argc, argv);
      // A parallel run's first process alone draws, as it alone wrote.
      return with_plots(plots && tessera::process_rank() == 0, PlotsMode::run, out_dir, status);
    }
    if (*study)
      return with_plots(plots, PlotsMode::study, study_args.out_dir,
                        study_command(common, study_args));
  } catch (...) {
    return report_current_exception();
  }
  return kInternal;
}
