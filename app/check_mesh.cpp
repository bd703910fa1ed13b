// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera check` and `tessera mesh`.
#include <algorithm>
#include <cstdio>

#include "app/commands.hpp"
#include "app/pipeline.hpp"
#include "io/mesh_files.hpp"
#include "io/paths.hpp"

namespace tessera::app {

int check_command(const CommonArgs& args, int argc, char** argv) {
  const Deck deck = load_deck_for(args.deck, args.sets, args.strict);
  deck.device.validate();
  // Everything `run` does before its first solve, so that a deck `check`
  // passes is one `run` accepts: the size limit, the mesh (a mesh file read
  // and matched to the deck), contacts on it, every sweep's plan and the
  // linear solver's PETSc options.
  const MeshedDevice meshed = mesh_device(deck);
  const BoxMesh box = build_box_mesh(meshed.mesh);
  const DeviceModel model(deck.device, box, deck.physics);
  for (const SweepSpec& sweep : deck.sweeps) check_sweep(model, sweep);
  PetscSession petsc(&argc, &argv, deck.solver.petsc_options);
  check_linear_solver_options(deck.solver.newton);
  std::printf("%s: ok (%zu regions, %zu contacts, %zu sweeps; mesh of %ld nodes, %ld violations)\n",
              args.deck.c_str(), deck.device.regions.size(), deck.device.contacts.size(),
              deck.sweeps.size(), meshed.report.nodes, meshed.report.quality.violations());
  return kDone;
}

namespace {

/// The mesh for another tool: DIR/mesh.msh or DIR/mesh.node/.ele/.face.
void export_mesh(const std::filesystem::path& dir, const Mesh& mesh, const std::string& format) {
  if (format == "msh") write_msh(path_under(dir, "mesh.msh"), mesh, MshVersion::v4_1);
  if (format == "msh2") write_msh(path_under(dir, "mesh.msh"), mesh, MshVersion::v2_2);
  if (format == "tetgen") write_tetgen(path_under(dir, "mesh"), mesh);
}

/// DIR/plc.poly and DIR/plc.geo; Gmsh's length is the deck's largest cell size.
void export_plc_files(const std::filesystem::path& dir, const Deck& deck) {
  deck.device.validate();
  const Plc plc = build_plc(deck.device);
  const Vec3& h = deck.mesh.cells.max_size;
  write_plc_poly(path_under(dir, "plc.poly"), plc, deck.device);
  write_plc_geo(path_under(dir, "plc.geo"), plc, deck.device, std::max({h[0], h[1], h[2]}));
  std::fprintf(stderr, "plc: %zu polygons -> %s, %s\n", plc.polygons.size(),
               (path_under(dir, "plc.poly")).c_str(), (path_under(dir, "plc.geo")).c_str());
}

}  // namespace

int mesh_command(const CommonArgs& args, const std::string& out_dir, const std::string& format,
                 bool export_plc, bool overwrite) {
  const Deck deck = load_deck_for(args.deck, args.sets, args.strict);
  const OutputLock lock(out_dir);
  // A mesh may replace an earlier mesh's files, never a run's results.
  if (holds_run_results(out_dir) && !overwrite)
    throw InputError(out_dir +
                     ": holds the results of a run; pass --overwrite to replace them with "
                     "this mesh, or choose another output directory");
  prepare_output_dir(out_dir, /*overwrite=*/true, /*resume=*/false);
  if (export_plc) export_plc_files(out_dir, deck);
  const MeshedDevice meshed = mesh_device(deck, /*for_solving=*/false);
  write_mesh_outputs(out_dir, meshed);
  export_mesh(out_dir, meshed.mesh, format);
  // A study tells a well-fitted mesh from one that is not by the status.
  if (const long n = meshed.report.quality.violations(); n > 0) {
    std::fprintf(stderr,
                 "mesh: %ld violations; %s lists every one (exit status 4: not well fitted)\n", n,
                 path_under(out_dir, "mesh_report.json").c_str());
    return kViolations;
  }
  return kDone;
}

}  // namespace tessera::app
