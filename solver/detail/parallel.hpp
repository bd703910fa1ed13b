// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Parallel runs (docs/design.md, "Parallel runs"): the node partition and
// the few collective decisions the solver makes, over PETSC_COMM_WORLD.
#include "physics/physics.hpp"

namespace tessera::detail {

/// Records this process's rank and the number of processes, for
/// process_rank() and process_count(); PetscSession calls it.
void note_processes();

/// Whether `flag` holds on every process; `flag` itself on one process.
/// Every decision that changes control flow in Newton or continuation and
/// could differ between processes goes through it (or on_any_process), so
/// that the processes never part ways in the middle of a collective solve.
bool all_processes(bool flag);

/// Partitions the model's nodes among the processes with PETSc's
/// MatPartitioning (PT-Scotch when available) on the node adjacency graph,
/// each node weighted by its unknowns (1 for ψ, 3 with n and p), so that
/// each process assembles and factors about the same share. Leaves the
/// model alone on one process, or when it is partitioned already.
void partition_nodes(DeviceModel& model);

/// How a system's unknowns map onto the rows of a distributed matrix:
/// each process owns the unknowns of its nodes, a contiguous block of
/// global rows [row_begin, row_begin + local_rows), in the order of the
/// system's own numbering.
struct Distribution {
  int global_rows = 0, row_begin = 0, local_rows = 0;
  std::vector<int> global_of;      ///< per unknown: its global row (and column)
  std::vector<int> local_unknown;  ///< per local row: the unknown it holds
};
/// The distribution of `system`'s unknowns by its partition.
Distribution distribute(const NonlinearSystem& system);

}  // namespace tessera::detail
