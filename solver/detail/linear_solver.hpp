// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Sparse linear solves through PETSc: an Assembly's triplets become a
// row-equilibrated AIJ matrix, solved by a direct LU factorization unless
// the PETSc options say otherwise. The symbolic factorization is reused
// while the sparsity pattern stays the same; with reuse, GMRES is
// preconditioned by the last LU until it needs too many iterations, and a
// solver kept across Newton solves carries that LU to the next one. The
// iterative path (LinearMethod::iterative) also scales the columns and
// solves by GMRES with ILU, reused like the LU while GMRES on it stays
// within a budget of iterations, and redoes a solve that does not converge
// by LU. LinearMethod::automatic is resolved by the system's size
// (choose_linear_method).
#include <memory>
#include <vector>

#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera::detail {

class LinearSolver {
 public:
  /// The method and its settings from `options` (linear,
  /// reuse_factorization, reuse_max_iterations, ilu_levels,
  /// iterative_max_iterations).
  LinearSolver(int n, const NewtonOptions& options);
  /// For `system`'s unknowns; in a parallel run (a partitioned system) a
  /// distributed matrix of which this process holds its nodes' rows, the
  /// solution gathered onto every process (docs/design.md, "Parallel runs").
  LinearSolver(const NonlinearSystem& system, const NewtonOptions& options);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Solves J dx = -F for the assembled J and F. Returns false if PETSc
  /// reports a failure (e.g. a zero pivot).
  bool solve(const Assembly& assembly, std::vector<double>& dx);
  /// Factors the assembled J alone (no solve), so that the next solve is
  /// preconditioned by it: a resumed sweep's carried LU. False if PETSc
  /// fails.
  bool factor(const Assembly& assembly);
  /// Whether the next solve may use an LU of an earlier matrix.
  bool has_factors() const;
  /// How many orderings and analyses (symbolic factorizations) have run:
  /// one per sparsity pattern, on the first matrix factored with it.
  long analyses() const;
  /// Whether this solver keeps its LU from one Newton solve to the next
  /// (reuse_factorization and reuse_across_solves on the direct path).
  bool carries_factors() const;
  /// Solves, factorizations and where their time went (assembly excluded).
  const LinearStats& stats() const;
  /// The stats so far, which start again from zero.
  LinearStats take_stats();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// newton_solve with a linear solver that outlives it: with
/// carries_factors(), the LU of an earlier solve preconditions this one's
/// first iterations, and NewtonResult::factored_at says where the LU this
/// solve leaves behind was taken. NewtonResult::linear: this solve's share.
NewtonResult newton_solve(const NonlinearSystem& system, std::vector<double>& x,
                          const NewtonOptions& options, LinearSolver& linear);

}  // namespace tessera::detail
