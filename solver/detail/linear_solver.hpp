// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Sparse linear solves through PETSc: an Assembly's triplets become a
// row-equilibrated AIJ matrix, solved by a direct LU factorization unless
// the PETSc options say otherwise. The symbolic factorization is reused
// while the sparsity pattern stays the same; with reuse, GMRES is
// preconditioned by the last LU until it needs too many iterations. The
// iterative path (LinearMethod::iterative) also scales the columns and
// solves by GMRES with ILU, redoing a solve that does not converge by LU.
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
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Solves J dx = -F for the assembled J and F. Returns false if PETSc
  /// reports a failure (e.g. a zero pivot).
  bool solve(const Assembly& assembly, std::vector<double>& dx);
  /// Solves, factorizations and where their time went (assembly excluded).
  const LinearStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tessera::detail
