// SPDX-License-Identifier: GPL-3.0-or-later
// The node partition of a parallel run and the processes' agreements
// (docs/design.md, "Parallel runs").
#include <petscmat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "solver/detail/parallel.hpp"
#include "solver/solver.hpp"

namespace tessera {

namespace {

/// This process's place in the run, set when the session starts and kept
/// after it ends (the command's last steps still need it).
int g_rank = 0, g_size = 1;

bool petsc_running() {
  PetscBool up = PETSC_FALSE;
  PetscInitialized(&up);
  return up == PETSC_TRUE;
}

void check(PetscErrorCode code, const char* what) {
  if (code) throw std::runtime_error(std::string("PETSc failed in ") + what);
}

}  // namespace

int process_rank() {
  return g_rank;
}

int process_count() {
  return g_size;
}

bool on_any_process(bool flag) {
  if (g_size == 1 || !petsc_running()) return flag;
  int local = flag ? 1 : 0, any = 0;
  MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_LOR, PETSC_COMM_WORLD);
  return any != 0;
}

void abort_all_processes(int status) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (g_size > 1 && petsc_running()) MPI_Abort(PETSC_COMM_WORLD, status);
  std::exit(status);
}

namespace detail {

void note_processes() {
  PetscMPIInt rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  g_rank = rank;
  g_size = size;
}

bool all_processes(bool flag) {
  return !on_any_process(!flag);
}

namespace {

/// Each node's neighbours over every region's edges, sorted, without
/// duplicates (a node pair on an interface is an edge of both regions).
std::vector<std::vector<int>> node_neighbours(const DeviceModel& model) {
  std::vector<std::vector<int>> adjacent(model.mesh.n_nodes);
  for (const auto& e : model.poisson_edges) {
    adjacent[e.a].push_back(e.b);
    adjacent[e.b].push_back(e.a);
  }
  for (auto& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adjacent;
}

/// The adjacency rows of nodes [begin, end) as a MATMPIADJ, which takes the
/// arrays (PetscMalloc'd) as its own; weights: unknowns per node.
Mat adjacency_block(const DeviceModel& model, int begin, int end) {
  const auto adjacent = node_neighbours(model);
  const int rows = end - begin;
  PetscInt *ia = nullptr, *ja = nullptr;
  size_t entries = 0;
  for (int v = begin; v < end; ++v) entries += adjacent[v].size();
  check(PetscMalloc1(rows + 1, &ia), "PetscMalloc1");
  check(PetscMalloc1(std::max<size_t>(entries, 1), &ja), "PetscMalloc1");
  ia[0] = 0;
  for (int v = begin, k = 0; v < end; ++v) {
    for (int w : adjacent[v]) ja[k++] = w;
    ia[v - begin + 1] = k;
  }
  Mat adj = nullptr;
  check(MatCreateMPIAdj(PETSC_COMM_WORLD, rows, model.mesh.n_nodes, ia, ja, nullptr, &adj),
        "MatCreateMPIAdj");
  return adj;
}

/// "parallel run: 2 processes, nodes 14400 + 14400", for the log: a
/// badly balanced partition is the first thing to look at when a
/// parallel run is slow.
void report_partition(const NodePartition& partition, int size) {
  std::vector<long> nodes(size, 0);
  for (int p : partition.owner) ++nodes[p];
  std::string counts;
  for (long n : nodes) counts += (counts.empty() ? "" : " + ") + std::to_string(n);
  std::fprintf(stderr, "parallel run: %d processes, nodes %s\n", size, counts.c_str());
}

}  // namespace

void partition_nodes(DeviceModel& model) {
  const int size = process_count();
  if (size == 1 || !model.partition.owner.empty()) return;
  const int n = model.mesh.n_nodes, rank = process_rank();
  // The graph handed over in contiguous blocks; the partitioner moves nodes.
  const int begin = static_cast<int>(static_cast<long>(n) * rank / size);
  const int end = static_cast<int>(static_cast<long>(n) * (rank + 1) / size);
  Mat adj = adjacency_block(model, begin, end);
  PetscInt* weights = nullptr;
  check(PetscMalloc1(std::max(end - begin, 1), &weights), "PetscMalloc1");
  for (int v = begin; v < end; ++v) weights[v - begin] = model.semi_index[v] >= 0 ? 3 : 1;
  MatPartitioning part = nullptr;
  check(MatPartitioningCreate(PETSC_COMM_WORLD, &part), "MatPartitioningCreate");
  check(MatPartitioningSetAdjacency(part, adj), "MatPartitioningSetAdjacency");
  check(MatPartitioningSetVertexWeights(part, weights), "MatPartitioningSetVertexWeights");
#if defined(PETSC_HAVE_PTSCOTCH)
  check(MatPartitioningSetType(part, MATPARTITIONINGPTSCOTCH), "MatPartitioningSetType");
#endif
  // -mat_partitioning_type in solver.petsc_options picks another.
  check(MatPartitioningSetFromOptions(part), "MatPartitioningSetFromOptions");
  IS owners = nullptr, all = nullptr;
  check(MatPartitioningApply(part, &owners), "MatPartitioningApply");
  check(ISAllGather(owners, &all), "ISAllGather");
  const PetscInt* owner = nullptr;
  check(ISGetIndices(all, &owner), "ISGetIndices");
  model.partition.owner.assign(owner, owner + n);
  model.partition.process = rank;
  check(ISRestoreIndices(all, &owner), "ISRestoreIndices");
  ISDestroy(&all);
  ISDestroy(&owners);
  MatPartitioningDestroy(&part);
  MatDestroy(&adj);
  report_partition(model.partition, size);
}

Distribution distribute(const NonlinearSystem& system) {
  const NodePartition* part = system.partition();
  const int n = system.n_unknowns(), size = process_count();
  Distribution d;
  d.global_rows = n;
  if (!part || part->owner.empty()) {
    d.local_rows = n;
    d.global_of.resize(n);
    for (int u = 0; u < n; ++u) d.global_of[u] = u;
    d.local_unknown = d.global_of;
    return d;
  }
  std::vector<int> count(size + 1, 0);
  for (int u = 0; u < n; ++u) ++count[part->owner[system.node_of(u)] + 1];
  for (int p = 1; p <= size; ++p) count[p] += count[p - 1];
  // next[p]: the first global row of process p, then its next free one.
  std::vector<int> next(count.begin(), count.end() - 1);
  d.row_begin = count[part->process];
  d.local_rows = count[part->process + 1] - d.row_begin;
  d.global_of.resize(n);
  d.local_unknown.resize(d.local_rows);
  for (int u = 0; u < n; ++u) {
    const int p = part->owner[system.node_of(u)];
    d.global_of[u] = next[p]++;
    if (p == part->process) d.local_unknown[d.global_of[u] - d.row_begin] = u;
  }
  return d;
}

}  // namespace detail
}  // namespace tessera
