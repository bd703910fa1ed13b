// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The subcommands of `tessera`. Each returns the process exit status
// (docs/design.md, "Exit status").
#include <string>
#include <vector>

namespace tessera::app {

enum ExitStatus { kDone = 0, kInternal = 1, kBadInput = 2, kNotConverged = 3, kViolations = 4 };

/// Inside a catch block: prints the exception being handled as main does
/// and returns its exit status (kBadInput for an input error or too little
/// memory, kInternal for anything else).
int report_current_exception();

struct CommonArgs {
  std::string deck;
  std::vector<std::string> sets;
  bool strict = false;  ///< the deck's warnings refuse it
};

struct InspectArgs {
  std::string mesh_file;
  std::string out_dir;  ///< empty: write nothing
  double scale = 1;     ///< µm per length unit of the file
};

/// Everything `run` does but the solves; `argc`, `argv` go to PETSc.
int check_command(const CommonArgs& args, int argc, char** argv);
/// `format`: "" (none), "msh" (4.1), "msh2" (2.2) or "tetgen": DIR/mesh.*.
/// `export_plc`: also DIR/plc.poly and DIR/plc.geo, the structure's PLC for
/// TetGen and Gmsh, written before meshing. A folder holding a run's
/// results is refused unless `overwrite`.
int mesh_command(const CommonArgs& args, const std::string& out_dir, const std::string& format,
                 bool export_plc = false, bool overwrite = false);
int inspect_command(const InspectArgs& args);
int run_command(const CommonArgs& args, const std::string& out_dir, bool overwrite, bool resume,
                int argc, char** argv);

struct StudyArgs {
  std::string out_dir;
  int jobs = 1;            ///< variants run at once
  bool list = false;       ///< print each variant's command instead of running it
  bool collect = false;    ///< only gather the variant folders into the tables
  bool overwrite = false;  ///< rerun every variant from scratch (else skip or resume)
};

/// The deck's [study]: a `tessera run` per variant into DIR/<variant>, with
/// DIR/study.csv and DIR/figures.csv as variants end. 0 when every variant
/// finished; see docs/design.md, "study.csv and figures.csv".
int study_command(const CommonArgs& args, const StudyArgs& study);

}  // namespace tessera::app
