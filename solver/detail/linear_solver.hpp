// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Sparse linear solves through PETSc: an Assembly's triplets become a
// row-equilibrated AIJ matrix, solved by a direct LU factorization unless
// the PETSc options say otherwise. The symbolic factorization is reused
// while the sparsity pattern stays the same; with reuse, GMRES is
// preconditioned by the last LU until it needs too many iterations.
#include <memory>
#include <vector>

#include "physics/physics.hpp"
#include "solver/solver.hpp"

namespace tessera::detail {

class LinearSolver {
 public:
  /// `reuse`: GMRES preconditioned by the last LU while it converges within
  /// `max_krylov` iterations (NewtonOptions::reuse_factorization).
  explicit LinearSolver(int n, bool reuse = false, int max_krylov = 20);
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
