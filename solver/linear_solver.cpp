// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/detail/linear_solver.hpp"

#include <petscksp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace tessera::detail {

namespace {

/// Compressed rows of an Assembly, duplicates summed, each row scaled by
/// its largest entry (the residual with it) so that Poisson and continuity
/// rows, whose natural units differ by many orders, weigh alike.
struct Csr {
  std::vector<PetscInt> row_start, cols;
  std::vector<PetscScalar> values, rhs;
};

/// How an Assembly's triplets map onto its CSR matrix: found once by a
/// sort, then reused while the assembly lists the same (row, col) pairs in
/// the same order, as every Newton iteration on one mesh does. The values
/// are summed in the same order either way, so the matrix is the same to
/// the bit; only the sort (a third of a Newton step's time on the short
/// nMOS) is saved.
struct CsrPlan {
  std::vector<int> rows, cols;  ///< the triplets' positions the plan is for
  std::vector<size_t> order;    ///< triplets sorted by (row, col)
  std::vector<PetscInt> slot;   ///< per entry of `order`: its CSR value index
  std::vector<PetscInt> row_start, csr_cols;

  bool fits(const Assembly& a) const { return a.rows == rows && a.cols == cols; }

  void build(const Assembly& a, int n) {
    rows = a.rows;
    cols = a.cols;
    order.resize(a.rows.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t i, size_t j) {
      return a.rows[i] != a.rows[j] ? a.rows[i] < a.rows[j] : a.cols[i] < a.cols[j];
    });
    row_start.assign(n + 1, 0);
    csr_cols.clear();
    slot.clear();
    int last_row = -1, last_col = -1;
    for (size_t k : order) {
      if (a.rows[k] != last_row || a.cols[k] != last_col) {
        last_row = a.rows[k];
        last_col = a.cols[k];
        csr_cols.push_back(last_col);
        ++row_start[last_row + 1];
      }
      slot.push_back(static_cast<PetscInt>(csr_cols.size()) - 1);
    }
    for (int r = 0; r < n; ++r) row_start[r + 1] += row_start[r];
  }
};

Csr compress(const Assembly& a, int n, CsrPlan& plan) {
  if (!plan.fits(a)) plan.build(a, n);
  Csr m;
  m.row_start = plan.row_start;
  m.cols = plan.csr_cols;
  m.values.resize(m.cols.size());
  // The first triplet of a slot sets it and the others add, as a sort would.
  for (size_t i = 0; i < plan.order.size(); ++i) {
    const double v = a.values[plan.order[i]];
    double& entry = m.values[plan.slot[i]];
    entry = i > 0 && plan.slot[i] == plan.slot[i - 1] ? entry + v : v;
  }
  m.rhs.resize(n);
  for (int r = 0; r < n; ++r) {
    double scale = 0;
    for (PetscInt k = m.row_start[r]; k < m.row_start[r + 1]; ++k)
      scale = std::max(scale, std::abs(m.values[k]));
    scale = scale > 0 ? 1.0 / scale : 1.0;
    for (PetscInt k = m.row_start[r]; k < m.row_start[r + 1]; ++k) m.values[k] *= scale;
    m.rhs[r] = -a.residual[r] * scale;
  }
  return m;
}

void check(PetscErrorCode code, const char* what) {
  if (code) throw std::runtime_error(std::string("PETSc failed in ") + what);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct LinearSolver::Impl {
  int n = 0;
  bool reuse = false;
  int max_krylov = 20;
  bool factored = false;  ///< the PC holds the LU of an earlier matrix
  CsrPlan plan;
  LinearStats stats;
  Mat A = nullptr;
  KSP ksp = nullptr;
  Vec b = nullptr, x = nullptr;
  std::vector<PetscInt> pattern_rows, pattern_cols;

  void create_matrix(const Csr& m) {
    if (A) MatDestroy(&A);
    check(MatCreate(PETSC_COMM_SELF, &A), "MatCreate");
    check(MatSetSizes(A, n, n, n, n), "MatSetSizes");
    check(MatSetType(A, MATSEQAIJ), "MatSetType");
    check(MatSeqAIJSetPreallocationCSR(A, m.row_start.data(), m.cols.data(), m.values.data()),
          "MatSeqAIJSetPreallocationCSR");
    pattern_rows = m.row_start;
    pattern_cols = m.cols;
  }

  void update_values(const Csr& m) {
    PetscScalar* values = nullptr;
    check(MatSeqAIJGetArray(A, &values), "MatSeqAIJGetArray");
    std::copy(m.values.begin(), m.values.end(), values);
    check(MatSeqAIJRestoreArray(A, &values), "MatSeqAIJRestoreArray");
  }

  /// Iterative refinement with the same factors: drift-diffusion Jacobians
  /// are so ill-conditioned that one LU solve can leave errors the Newton
  /// update test does not see, though they unbalance the terminal currents.
  bool refine() {
    Vec r = nullptr, d = nullptr;
    if (VecDuplicate(b, &r) || VecDuplicate(b, &d)) return false;
    bool ok = true;
    for (int step = 0; step < kRefinementSteps && ok; ++step) {
      ok = !MatMult(A, x, r) && !VecAYPX(r, -1.0, b) && !KSPSolve(ksp, r, d) && !VecAXPY(x, 1.0, d);
    }
    VecDestroy(&r);
    VecDestroy(&d);
    return ok;
  }
  static constexpr int kRefinementSteps = 2;

  /// One solve of A x = b; `refactor`: a new LU of A first, else the
  /// last one preconditions GMRES. Times the factorization apart.
  bool solve_with(bool refactor) {
    check(KSPSetOperators(ksp, A, A), "KSPSetOperators");
    check(KSPSetReusePreconditioner(ksp, refactor ? PETSC_FALSE : PETSC_TRUE),
          "KSPSetReusePreconditioner");
    auto t0 = std::chrono::steady_clock::now();
    if (refactor) {
      if (KSPSetUp(ksp)) return false;
      PC pc;
      check(KSPGetPC(ksp, &pc), "KSPGetPC");
      if (PCSetUp(pc)) return false;  // the factorization, timed on its own
      ++stats.factorizations;
      factored = true;
      stats.seconds_factorization += seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
    }
    const bool ok = krylov_solve();
    stats.seconds_solve += seconds_since(t0);
    return ok;
  }

  bool krylov_solve() {
    if (KSPSolve(ksp, b, x)) return false;
    KSPConvergedReason reason;
    KSPGetConvergedReason(ksp, &reason);
    if (reason < 0) return false;
    if (!reuse) return refine();
    PetscInt its = 0;
    KSPGetIterationNumber(ksp, &its);
    stats.krylov_iterations += its;
    return true;
  }

  void create_ksp() {
    check(KSPCreate(PETSC_COMM_SELF, &ksp), "KSPCreate");
    check(KSPSetType(ksp, reuse ? KSPGMRES : KSPPREONLY), "KSPSetType");
    if (reuse) {
      // Right preconditioning: GMRES minimizes the true residual, which an
      // old factorization alone would leave as large as the Jacobian's change.
      check(KSPSetPCSide(ksp, PC_RIGHT), "KSPSetPCSide");
      check(KSPSetTolerances(ksp, 1e-10, 0.0, PETSC_DEFAULT, max_krylov), "KSPSetTolerances");
      check(KSPGMRESSetRestart(ksp, max_krylov), "KSPGMRESSetRestart");
    }
    PC pc;
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    check(PCSetType(pc, PCLU), "PCSetType");
    check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
    // The deck's petsc_options and PETSC_OPTIONS override the defaults; an
    // option PETSc rejects is the user's to fix, not a bug.
    if (const PetscErrorCode code = KSPSetFromOptions(ksp)) {
      const char* text = nullptr;
      PetscErrorMessage(code, &text, nullptr);
      throw InputError(std::string("solver.petsc_options: PETSc cannot set up the linear solver "
                                   "from the options given (") +
                       (text ? text : "error " + std::to_string(code)) +
                       "); see the PETSc manual pages for KSP and PC");
    }
  }
};

LinearSolver::LinearSolver(int n, bool reuse, int max_krylov) : impl_(std::make_unique<Impl>()) {
  impl_->n = n;
  impl_->reuse = reuse;
  impl_->max_krylov = max_krylov;
  check(VecCreateSeq(PETSC_COMM_SELF, n, &impl_->b), "VecCreateSeq");
  check(VecDuplicate(impl_->b, &impl_->x), "VecDuplicate");
  impl_->create_ksp();
}

LinearSolver::~LinearSolver() {
  if (impl_->ksp) KSPDestroy(&impl_->ksp);
  if (impl_->A) MatDestroy(&impl_->A);
  if (impl_->b) VecDestroy(&impl_->b);
  if (impl_->x) VecDestroy(&impl_->x);
}

const LinearStats& LinearSolver::stats() const {
  return impl_->stats;
}

bool LinearSolver::solve(const Assembly& assembly, std::vector<double>& dx) {
  auto t0 = std::chrono::steady_clock::now();
  const Csr m = compress(assembly, impl_->n, impl_->plan);
  const bool same_pattern =
      impl_->A && m.row_start == impl_->pattern_rows && m.cols == impl_->pattern_cols;
  if (same_pattern)
    impl_->update_values(m);
  else
    impl_->create_matrix(m);
  check(MatAssemblyBegin(impl_->A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(impl_->A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  PetscScalar* b = nullptr;
  check(VecGetArray(impl_->b, &b), "VecGetArray");
  std::copy(m.rhs.begin(), m.rhs.end(), b);
  check(VecRestoreArray(impl_->b, &b), "VecRestoreArray");
  impl_->stats.seconds_matrix += seconds_since(t0);
  ++impl_->stats.solves;
  bool ok = impl_->reuse && impl_->factored && same_pattern && impl_->solve_with(false);
  if (!ok) ok = impl_->solve_with(true);
  if (!ok) return false;
  const PetscScalar* x = nullptr;
  check(VecGetArrayRead(impl_->x, &x), "VecGetArrayRead");
  dx.assign(x, x + impl_->n);
  check(VecRestoreArrayRead(impl_->x, &x), "VecRestoreArrayRead");
  return std::all_of(dx.begin(), dx.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace tessera::detail
