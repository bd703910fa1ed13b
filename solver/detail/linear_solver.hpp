// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Sparse linear solves through PETSc: an Assembly's triplets become a
// row-equilibrated AIJ matrix, solved by a direct LU factorization unless
// the PETSc options say otherwise. The symbolic factorization is reused
// while the sparsity pattern stays the same.
#include <memory>
#include <vector>

#include "physics/physics.hpp"

namespace tessera::detail {

class LinearSolver {
 public:
  explicit LinearSolver(int n);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Solves J dx = -F for the assembled J and F. Returns false if PETSc
  /// reports a failure (e.g. a zero pivot).
  bool solve(const Assembly& assembly, std::vector<double>& dx);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tessera::detail
