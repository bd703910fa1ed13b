// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/detail/linear_solver.hpp"

#include <petscksp.h>
#include <petscmat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "solver/detail/parallel.hpp"

namespace tessera::detail {

namespace {

/// How an Assembly's triplets map onto its CSR matrix: found once by a
/// sort, then reused while the assembly lists the same (row, col) pairs in
/// the same order, as every Newton iteration on one mesh does; only the
/// sort (a third of a Newton step's time on the short nMOS) is saved. The
/// values are summed into their slots in the assembly's order, reading the
/// triplets front to back (a gather in sorted order missed the cache on
/// every entry), and the plan keeps 4 bytes per triplet.
struct CsrPlan {
  std::vector<int> rows, cols;  ///< the triplets' positions the plan is for
  std::vector<int> slot;        ///< per triplet: its CSR value index
  std::vector<PetscInt> row_start, csr_cols;
  long generation = 0;  ///< counts the builds

  bool fits(const Assembly& a) const { return a.rows == rows && a.cols == cols; }

  /// The CSR rows are the distribution's local rows, its columns global
  /// (on one process both are the system's unknowns).
  void build(const Assembly& a, const Distribution& d) {
    ++generation;
    rows = a.rows;
    cols = a.cols;
    const std::vector<int>& global = d.global_of;
    std::vector<size_t> order(a.rows.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t i, size_t j) {
      const int ri = global[a.rows[i]], rj = global[a.rows[j]];
      return ri != rj ? ri < rj : global[a.cols[i]] < global[a.cols[j]];
    });
    const int n = d.local_rows;
    row_start.assign(n + 1, 0);
    csr_cols.clear();
    slot.assign(a.rows.size(), 0);
    int last_row = -1, last_col = -1;
    for (size_t k : order) {
      const int row = global[a.rows[k]] - d.row_begin, col = global[a.cols[k]];
      if (row < 0 || row >= n)
        throw std::logic_error("an assembly entry in a row another process owns");
      if (row != last_row || col != last_col) {
        last_row = row;
        last_col = col;
        csr_cols.push_back(last_col);
        ++row_start[last_row + 1];
      }
      slot[k] = static_cast<int>(csr_cols.size()) - 1;
    }
    for (int r = 0; r < n; ++r) row_start[r + 1] += row_start[r];
  }
};

/// Scales each column by its largest entry: the densities' columns of a
/// drift-diffusion Jacobian span hundreds of orders of magnitude (a density
/// of 1e-200 cm^-3 beside one of 1e20), which an incomplete factorization,
/// unlike a pivoting LU, does not survive. Unknown j of the system is then
/// col_scale[j] times unknown j of the matrix.
/// In a parallel run each column's largest entry is over every process's
/// rows (col_scale is indexed by global column).
void scale_columns(const CsrPlan& plan, PetscScalar* values, std::vector<PetscScalar>& col_scale,
                   int global_columns, bool parallel) {
  const size_t entries = plan.csr_cols.size();
  col_scale.assign(global_columns, 0.0);
  for (size_t k = 0; k < entries; ++k)
    col_scale[plan.csr_cols[k]] = std::max(col_scale[plan.csr_cols[k]], std::abs(values[k]));
  if (parallel)
    MPI_Allreduce(MPI_IN_PLACE, col_scale.data(), global_columns, MPI_DOUBLE, MPI_MAX,
                  PETSC_COMM_WORLD);
  for (PetscScalar& c : col_scale) c = c > 0 ? 1 / c : 1;
  for (size_t k = 0; k < entries; ++k) values[k] *= col_scale[plan.csr_cols[k]];
}

/// The Assembly's values in the plan's CSR order (duplicates summed), each
/// row scaled by its largest entry and the right-hand side -F with it, so
/// that Poisson and continuity rows, whose natural units differ by many
/// orders, weigh alike; written straight into the matrix's own array (one
/// process) or a copy of the local rows (parallel). Local row r holds
/// unknown row_unknown[r].
void fill_values(const Assembly& a, const CsrPlan& plan, const std::vector<int>& row_unknown,
                 PetscScalar* values, PetscScalar* rhs) {
  std::fill(values, values + plan.csr_cols.size(), 0.0);
  for (size_t k = 0; k < plan.slot.size(); ++k) values[plan.slot[k]] += a.values[k];
  const size_t n = plan.row_start.size() - 1;
  for (size_t r = 0; r < n; ++r) {
    double scale = 0;
    for (PetscInt k = plan.row_start[r]; k < plan.row_start[r + 1]; ++k)
      scale = std::max(scale, std::abs(values[k]));
    scale = scale > 0 ? 1.0 / scale : 1.0;
    for (PetscInt k = plan.row_start[r]; k < plan.row_start[r + 1]; ++k) values[k] *= scale;
    rhs[r] = -a.residual[row_unknown[r]] * scale;
  }
}

void check(PetscErrorCode code, const char* what) {
  if (code) throw std::runtime_error(std::string("PETSc failed in ") + what);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct LinearSolver::Impl {
  struct StallTest;
  int n = 0;
  NewtonOptions options;
  /// Which rows are this process's; parallel: more than one process
  /// shares the matrix (docs/design.md, "Parallel runs").
  Distribution dist;
  bool parallel = false;
  MPI_Comm comm = PETSC_COMM_SELF;
  /// Parallel: the solution gathered onto every process, which holds the
  /// whole state.
  VecScatter to_all = nullptr;
  Vec x_all = nullptr;
  std::vector<PetscScalar> local_values;  ///< parallel: the local rows' CSR values
  bool subdomain_ilu_set = false;         ///< parallel iterative: see use_subdomain_ilu
  bool factored = false;                  ///< the PC holds the LU of an earlier matrix
  bool analysed = false;                  ///< the PC has ordered and analysed A's pattern
  long analyses = 0;
  CsrPlan plan;
  LinearStats stats;
  Mat A = nullptr;
  KSP ksp = nullptr;
  /// The iterative path's LU for a solve GMRES did not finish; made on the
  /// first one.
  KSP fallback = nullptr;
  Vec b = nullptr, x = nullptr;
  std::vector<PetscInt> pattern_rows, pattern_cols;  ///< A's
  long pattern_generation = -1;                      ///< the plan's build A was made from
  std::vector<PetscScalar> col_scale;                ///< iterative: see scale_columns

  /// The iterative path: GMRES iterations on the last fresh ILU, the base
  /// of the budget of GMRES on that ILU reused (solve_on_old_ilu).
  long fresh_ilu_iterations = 0;
  /// The iterative KSP's early stop for a reused ILU (owned by the KSP).
  StallTest* ilu_stall = nullptr;

  bool iterative() const { return options.linear == LinearMethod::iterative; }
  bool reuse() const { return options.reuse_factorization; }
  bool reuse_lu() const { return !iterative() && reuse(); }
  bool carries() const { return reuse() && options.reuse_across_solves; }

  /// A fresh matrix of the plan's pattern (a new symbolic factorization),
  /// unless A has it already: a plan built again for triplets listed in
  /// another order can give the same pattern.
  /// In a parallel run the processes agree: a new matrix is collective.
  bool take_pattern() {
    bool same = A && (plan.generation == pattern_generation ||
                      (plan.row_start == pattern_rows && plan.csr_cols == pattern_cols));
    if (parallel) same = all_processes(same);
    pattern_generation = plan.generation;
    if (same) return true;
    if (A) MatDestroy(&A);
    analysed = false;
    check(MatCreate(comm, &A), "MatCreate");
    check(MatSetSizes(A, dist.local_rows, dist.local_rows, n, n), "MatSetSizes");
    if (parallel) {
      check(MatSetType(A, MATMPIAIJ), "MatSetType");
      check(MatMPIAIJSetPreallocationCSR(A, plan.row_start.data(), plan.csr_cols.data(), nullptr),
            "MatMPIAIJSetPreallocationCSR");
      // Every process sets only its own rows, so assembly sends nothing.
      check(MatSetOption(A, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE), "MatSetOption");
    } else {
      check(MatSetType(A, MATSEQAIJ), "MatSetType");
      check(MatSeqAIJSetPreallocationCSR(A, plan.row_start.data(), plan.csr_cols.data(), nullptr),
            "MatSeqAIJSetPreallocationCSR");
    }
    pattern_rows = plan.row_start;
    pattern_cols = plan.csr_cols;
    return false;
  }

  /// A and b from the assembly; whether A kept its pattern.
  bool load(const Assembly& assembly) {
    if (!plan.fits(assembly)) plan.build(assembly, dist);
    const bool same_pattern = take_pattern();
    PetscScalar *values = nullptr, *rhs = nullptr;
    if (parallel) {
      local_values.resize(plan.csr_cols.size());
      values = local_values.data();
    } else {
      check(MatSeqAIJGetArray(A, &values), "MatSeqAIJGetArray");
    }
    check(VecGetArray(b, &rhs), "VecGetArray");
    fill_values(assembly, plan, dist.local_unknown, values, rhs);
    if (iterative()) scale_columns(plan, values, col_scale, n, parallel);
    check(VecRestoreArray(b, &rhs), "VecRestoreArray");
    if (parallel)
      set_local_rows(values);
    else
      check(MatSeqAIJRestoreArray(A, &values), "MatSeqAIJRestoreArray");
    check(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    return same_pattern;
  }

  /// Parallel: the local rows' values into A, row by row (the pattern is
  /// A's already, so nothing is allocated).
  void set_local_rows(const PetscScalar* values) {
    for (int r = 0; r < dist.local_rows; ++r) {
      const PetscInt row = dist.row_begin + r, begin = plan.row_start[r];
      check(MatSetValues(A, 1, &row, plan.row_start[r + 1] - begin, &plan.csr_cols[begin],
                         &values[begin], INSERT_VALUES),
            "MatSetValues");
    }
  }

  /// The solution (in the system's unknowns, unscaled) into dx; parallel:
  /// gathered from every process.
  void take_solution(std::vector<double>& dx) {
    Vec from = x;
    if (parallel) {
      check(VecScatterBegin(to_all, x, x_all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
      check(VecScatterEnd(to_all, x, x_all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
      from = x_all;
    }
    const PetscScalar* values = nullptr;
    check(VecGetArrayRead(from, &values), "VecGetArrayRead");
    dx.resize(n);
    for (int u = 0; u < n; ++u) dx[u] = values[dist.global_of[u]];
    check(VecRestoreArrayRead(from, &values), "VecRestoreArrayRead");
    if (iterative())
      for (int u = 0; u < n; ++u) dx[u] *= col_scale[dist.global_of[u]];
  }

  /// Iterative refinement with the same factors: drift-diffusion Jacobians
  /// are so ill-conditioned that one LU solve can leave errors the Newton
  /// update test does not see, though they unbalance the terminal currents.
  bool refine(KSP with) {
    Vec r = nullptr, d = nullptr;
    if (VecDuplicate(b, &r) || VecDuplicate(b, &d)) return false;
    bool ok = true;
    for (int step = 0; step < kRefinementSteps && ok; ++step) {
      ok =
          !MatMult(A, x, r) && !VecAYPX(r, -1.0, b) && !KSPSolve(with, r, d) && !VecAXPY(x, 1.0, d);
    }
    VecDestroy(&r);
    VecDestroy(&d);
    return ok;
  }
  static constexpr int kRefinementSteps = 2;

  /// Sets up `with`'s preconditioner for A (an LU or ILU), timed apart
  /// and counted by kind.
  bool set_up_preconditioner(KSP with) {
    const auto t0 = std::chrono::steady_clock::now();
    if (KSPSetUp(with)) return false;
    PC pc;
    check(KSPGetPC(with, &pc), "KSPGetPC");
    const bool incomplete = with == ksp && iterative();
    if (parallel && incomplete && !subdomain_ilu_set) use_subdomain_ilu(pc);
    if (PCSetUp(pc)) return false;
    const double seconds = seconds_since(t0);
    stats.seconds_factorization += seconds;
    if (incomplete) {
      ++stats.incomplete_factorizations;
    } else {
      ++stats.factorizations;
    }
    note_mumps_ordering(pc);
    if (!analysed) ++analyses;
    analysed = true;
    return true;
  }

  /// The iterative path in a parallel run: PETSc's ILU is sequential, so
  /// each process's rows, overlapped by one layer of its neighbours' (an
  /// additive Schwarz preconditioner), get their own ILU with the settings
  /// of the one-process ILU; the "sub_" options reach them. Without the
  /// overlap (block Jacobi) GMRES did not converge in 300 iterations on 24
  /// of 41 solves of the short nMOS at CI size on 2 processes; with it, on
  /// none (63 iterations per solve against 26 on one process).
  void use_subdomain_ilu(PC pc) {
    PetscInt blocks = 0;
    KSP* sub = nullptr;
    if (PCASMGetSubKSP(pc, &blocks, nullptr, &sub)) return;
    subdomain_ilu_set = true;
    for (PetscInt k = 0; k < blocks; ++k) {
      PC sub_pc;
      check(KSPSetType(sub[k], KSPPREONLY), "KSPSetType");
      check(KSPGetPC(sub[k], &sub_pc), "KSPGetPC");
      set_ilu(sub_pc);
      check(KSPSetFromOptions(sub[k]), "KSPSetFromOptions");
    }
  }

  void set_ilu(PC pc) const {
    check(PCSetType(pc, PCILU), "PCSetType");
    check(PCFactorSetLevels(pc, options.ilu_levels), "PCFactorSetLevels");
    check(PCFactorSetMatOrderingType(pc, MATORDERINGRCM), "PCFactorSetMatOrderingType");
    check(PCFactorSetShiftType(pc, MAT_SHIFT_NONZERO), "PCFactorSetShiftType");
  }

  /// Which ordering MUMPS's analysis chose (INFOG(7)); its default,
  /// ICNTL(7) = 7, picks one by the matrix.
  void note_mumps_ordering(PC pc) {
    PCType type = nullptr;
    MatSolverType solver = nullptr;
    if (PCGetType(pc, &type) || !type || std::string(type) != PCLU) return;
    if (PCFactorGetMatSolverType(pc, &solver) || !solver || std::string(solver) != MATSOLVERMUMPS)
      return;
    Mat factor = nullptr;
    PetscInt ordering = -1;
    if (!PCFactorGetMatrix(pc, &factor) && !MatMumpsGetInfog(factor, 7, &ordering))
      stats.mumps_ordering = static_cast<int>(ordering);
  }

  /// One solve of A x = b on the direct path; `refactor`: a new LU of A
  /// first, else the last one preconditions GMRES.
  bool solve_direct(bool refactor) {
    check(KSPSetOperators(ksp, A, A), "KSPSetOperators");
    check(KSPSetReusePreconditioner(ksp, refactor ? PETSC_FALSE : PETSC_TRUE),
          "KSPSetReusePreconditioner");
    if (refactor) {
      factored = false;
      if (!set_up_preconditioner(ksp)) return false;
      factored = true;
    }
    return krylov_solve(ksp, /*refined=*/!reuse_lu());
  }

  /// One solve on the iterative path: GMRES with the ILU of an earlier A
  /// while that pays (reuse), else with a fresh ILU of A, and if that does
  /// not converge, an LU of A.
  bool solve_iterative(bool same_pattern) {
    check(KSPSetOperators(ksp, A, A), "KSPSetOperators");
    if (reuse() && factored && same_pattern && solve_on_old_ilu()) return true;
    check(KSPSetReusePreconditioner(ksp, PETSC_FALSE), "KSPSetReusePreconditioner");
    set_iteration_limit(options.iterative_max_iterations, /*stop_early=*/false);
    factored = false;
    if (set_up_preconditioner(ksp)) {
      factored = true;
      const long before = stats.krylov_iterations;
      if (krylov_solve(ksp, /*refined=*/false)) {
        fresh_ilu_iterations = stats.krylov_iterations - before;
        return true;
      }
    }
    factored = false;
    ++stats.direct_fallbacks;
    if (!fallback) fallback = create_direct_ksp("direct_");
    check(KSPSetOperators(fallback, A, A), "KSPSetOperators");
    if (!set_up_preconditioner(fallback)) return false;
    return krylov_solve(fallback, /*refined=*/true);
  }

  /// GMRES on the ILU of an earlier matrix, given up as soon as it would
  /// need more iterations than a fresh ILU did plus the iterations one ILU
  /// set-up costs: past that, a new ILU is cheaper. The budget is counted
  /// in iterations, not timed, so that a run's numbers do not depend on
  /// the machine's load.
  bool solve_on_old_ilu() {
    check(KSPSetReusePreconditioner(ksp, PETSC_TRUE), "KSPSetReusePreconditioner");
    const long budget = fresh_ilu_iterations + kIluSetupIterations;
    set_iteration_limit(static_cast<int>(std::min<long>(budget, options.iterative_max_iterations)),
                        /*stop_early=*/true);
    return krylov_solve(ksp, /*refined=*/false);
  }
  /// What an ILU(1) set-up costs in GMRES iterations on it, measured on the
  /// short nMOS: 0.22 s against 9.7 ms per iteration at 28,800 nodes, 0.8 s
  /// against 44 ms at 98,100.
  static constexpr long kIluSetupIterations = 20;

  /// The iterative KSP's iteration limit (its tolerances as set), and
  /// whether it stops as soon as its rate shows it would not make it.
  void set_iteration_limit(int limit, bool stop_early) {
    PetscReal rtol = 0, abstol = 0, dtol = 0;
    PetscInt its = 0;
    check(KSPGetTolerances(ksp, &rtol, &abstol, &dtol, &its), "KSPGetTolerances");
    check(KSPSetTolerances(ksp, rtol, abstol, dtol, limit), "KSPSetTolerances");
    ilu_stall->max_iterations = stop_early ? limit : 0;
  }

  /// Solves with `with`'s preconditioner as it is set up, timed.
  bool krylov_solve(KSP with, bool refined) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = krylov_solve_untimed(with, refined);
    stats.seconds_solve += seconds_since(t0);
    return ok;
  }

  bool krylov_solve_untimed(KSP with, bool refined) {
    if (KSPSolve(with, b, x)) return false;
    KSPConvergedReason reason;
    KSPGetConvergedReason(with, &reason);
    PetscInt its = 0;
    if (!refined) KSPGetIterationNumber(with, &its);
    if (reason < 0) {
      stats.krylov_iterations_discarded += its;
      return false;
    }
    if (refined) return refine(with);
    stats.krylov_iterations += its;
    return true;
  }

  /// Right preconditioning: GMRES minimizes the true residual, which an
  /// old or incomplete factorization alone would leave large.
  static void use_gmres(KSP with, double tolerance, int max_iterations, int restart) {
    check(KSPSetType(with, KSPGMRES), "KSPSetType");
    check(KSPSetPCSide(with, PC_RIGHT), "KSPSetPCSide");
    check(KSPSetTolerances(with, tolerance, 0.0, PETSC_DEFAULT, max_iterations),
          "KSPSetTolerances");
    check(KSPGMRESSetRestart(with, restart), "KSPGMRESSetRestart");
  }

  /// GMRES on an old LU that is converging too slowly to reach its
  /// tolerance within the limit: stopped as soon as that shows, since a
  /// fresh LU costs less than the iterations it would waste (on the oblique
  /// nMOS at 7k nodes one LU is about 30 GMRES iterations on the old one).
  struct StallTest {
    void* converged_default = nullptr;
    double tolerance = 0, first_norm = 0;
    int max_iterations = 0;  ///< 0: never stopped early
  };
  static constexpr int kStallCheckFrom = 4;  ///< iterations before a rate is judged

  static PetscErrorCode converged_or_stalled(KSP with, PetscInt it, PetscReal norm,
                                             KSPConvergedReason* reason, void* context) {
    auto* test = static_cast<StallTest*>(context);
    PetscErrorCode code = KSPConvergedDefault(with, it, norm, reason, test->converged_default);
    if (code) return code;
    if (it == 0) test->first_norm = norm;
    if (*reason != KSP_CONVERGED_ITERATING || it < kStallCheckFrom || !(test->first_norm > 0) ||
        test->max_iterations <= 0)
      return 0;
    // The mean rate so far, extrapolated: iterations to the tolerance.
    const double fallen = norm / test->first_norm;
    const double needed = fallen < 1 ? it * std::log(test->tolerance) / std::log(fallen) : 1e300;
    if (needed > test->max_iterations) *reason = KSP_DIVERGED_ITS;
    return 0;
  }

  /// `with` stops when it converges or stalls (converged_or_stalled).
  static StallTest* add_stall_test(KSP with, double tolerance, int max_iterations) {
    auto* test = new StallTest;
    test->tolerance = tolerance;
    test->max_iterations = max_iterations;
    check(KSPConvergedDefaultCreate(&test->converged_default), "KSPConvergedDefaultCreate");
    check(KSPSetConvergenceTest(with, converged_or_stalled, test, destroy_stall_test),
          "KSPSetConvergenceTest");
    return test;
  }

  static PetscErrorCode destroy_stall_test(void* context) {
    auto* test = static_cast<StallTest*>(context);
    KSPConvergedDefaultDestroy(test->converged_default);
    delete test;
    return 0;
  }

  /// An LU by MUMPS, as GMRES's preconditioner with reuse, else alone.
  KSP create_direct_ksp(const char* prefix) {
    KSP with = nullptr;
    check(KSPCreate(comm, &with), "KSPCreate");
    if (prefix) check(KSPSetOptionsPrefix(with, prefix), "KSPSetOptionsPrefix");
    if (reuse_lu() && prefix == nullptr) {
      use_gmres(with, kReuseTolerance, options.reuse_max_iterations, options.reuse_max_iterations);
      add_stall_test(with, kReuseTolerance, options.reuse_max_iterations);
      if (options.blr_tolerance > 0) use_block_low_rank(options.blr_tolerance);
    } else
      check(KSPSetType(with, KSPPREONLY), "KSPSetType");
    PC pc;
    check(KSPGetPC(with, &pc), "KSPGetPC");
    check(PCSetType(pc, PCLU), "PCSetType");
    check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
    apply_options(with);
    return with;
  }

  /// MUMPS's block low-rank LU (ICNTL(35) = 2: factors and solve in low
  /// rank) at the dropping parameter blr_tolerance, for the LU that only
  /// preconditions GMRES, which corrects what the compression drops. Set in
  /// the options database (unprefixed, as this LU's options are), since
  /// PETSc initializes MUMPS only at the analysis and there reads them;
  /// the deck's own -mat_mumps_icntl_35 or -mat_mumps_cntl_7 win.
  static void use_block_low_rank(double tolerance) {
    PetscBool set = PETSC_FALSE;
    check(PetscOptionsHasName(nullptr, nullptr, "-mat_mumps_icntl_35", &set),
          "PetscOptionsHasName");
    if (!set)
      check(PetscOptionsSetValue(nullptr, "-mat_mumps_icntl_35", "2"), "PetscOptionsSetValue");
    check(PetscOptionsHasName(nullptr, nullptr, "-mat_mumps_cntl_7", &set), "PetscOptionsHasName");
    if (!set)
      check(PetscOptionsSetValue(nullptr, "-mat_mumps_cntl_7", std::to_string(tolerance).c_str()),
            "PetscOptionsSetValue");
  }

  /// GMRES with ILU(ilu_levels) in reverse Cuthill-McKee order; a zero
  /// pivot is shifted rather than fatal (the LU fallback is exact).
  KSP create_iterative_ksp() {
    KSP with = nullptr;
    check(KSPCreate(comm, &with), "KSPCreate");
    use_gmres(with, kIterativeTolerance, options.iterative_max_iterations,
              std::min(options.iterative_max_iterations, kRestart));
    // At a relative tolerance of 1e-14 the Krylov basis loses orthogonality
    // before GMRES gets there: its residual estimate stalls near 1e-12 while
    // the true residual does not fall (the short nMOS at 121k nodes: 300
    // iterations unconverged at restart 300, 129 at restart 100, where a
    // restart recomputes the true residual). A second Gram-Schmidt pass per
    // step keeps the basis orthogonal: 91 iterations at restart 100.
    check(KSPGMRESSetCGSRefinementType(with, KSP_GMRES_CGS_REFINE_ALWAYS),
          "KSPGMRESSetCGSRefinementType");
    ilu_stall = add_stall_test(with, kIterativeTolerance, 0);
    PC pc;
    check(KSPGetPC(with, &pc), "KSPGetPC");
    if (parallel)
      use_additive_schwarz(pc);
    else
      set_ilu(pc);
    apply_options(with);
    return with;
  }
  static constexpr int kRestart = 100;

  /// One subdomain per process, overlapping its neighbours' by one layer:
  /// ILU on each, use_subdomain_ilu.
  static void use_additive_schwarz(PC pc) {
    check(PCSetType(pc, PCASM), "PCSetType");
    check(PCASMSetOverlap(pc, 1), "PCASMSetOverlap");
  }
  static constexpr double kReuseTolerance = 1e-10;
  /// As close to the LU's accuracy as GMRES gets: at 1e-10 the pn diode's
  /// currents below 1e-15 A end up to 7e-4 from the direct path's (the
  /// Newton iterates stop elsewhere inside the currents' rounding floor);
  /// at 1e-14 they are the same, and the short nMOS at CI size needs 36
  /// GMRES iterations per solve instead of 17, with no fallback.
  static constexpr double kIterativeTolerance = 1e-14;

  /// The deck's petsc_options and PETSC_OPTIONS override the defaults; an
  /// option PETSc rejects is the user's to fix, not a bug.
  static void apply_options(KSP with) {
    if (const PetscErrorCode code = KSPSetFromOptions(with)) {
      const char* text = nullptr;
      PetscErrorMessage(code, &text, nullptr);
      throw InputError(std::string("solver.petsc_options: PETSc cannot set up the linear solver "
                                   "from the options given (") +
                       (text ? text : "error " + std::to_string(code)) +
                       "); see the PETSc manual pages for KSP and PC");
    }
  }
};

LinearSolver::LinearSolver(int n, const NewtonOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->n = n;
  impl_->options = options;
  impl_->options.linear = choose_linear_method(options, n).method;
  impl_->dist.global_rows = impl_->dist.local_rows = n;
  impl_->dist.global_of.resize(n);
  std::iota(impl_->dist.global_of.begin(), impl_->dist.global_of.end(), 0);
  impl_->dist.local_unknown = impl_->dist.global_of;
  check(VecCreateSeq(PETSC_COMM_SELF, n, &impl_->b), "VecCreateSeq");
  check(VecDuplicate(impl_->b, &impl_->x), "VecDuplicate");
  impl_->ksp =
      impl_->iterative() ? impl_->create_iterative_ksp() : impl_->create_direct_ksp(nullptr);
}

LinearSolver::LinearSolver(const NonlinearSystem& system, const NewtonOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.n = system.n_unknowns();
  s.options = options;
  s.options.linear = choose_linear_method(options, s.n).method;
  s.dist = distribute(system);
  s.parallel = s.dist.local_rows != s.n;
  if (!s.parallel) {
    check(VecCreateSeq(PETSC_COMM_SELF, s.n, &s.b), "VecCreateSeq");
  } else {
    s.comm = PETSC_COMM_WORLD;
    check(VecCreateMPI(s.comm, s.dist.local_rows, s.n, &s.b), "VecCreateMPI");
    check(VecScatterCreateToAll(s.b, &s.to_all, &s.x_all), "VecScatterCreateToAll");
  }
  check(VecDuplicate(s.b, &s.x), "VecDuplicate");
  s.ksp = s.iterative() ? s.create_iterative_ksp() : s.create_direct_ksp(nullptr);
}

LinearSolver::~LinearSolver() {
  if (impl_->ksp) KSPDestroy(&impl_->ksp);
  if (impl_->fallback) KSPDestroy(&impl_->fallback);
  if (impl_->A) MatDestroy(&impl_->A);
  if (impl_->b) VecDestroy(&impl_->b);
  if (impl_->x) VecDestroy(&impl_->x);
  if (impl_->x_all) VecDestroy(&impl_->x_all);
  if (impl_->to_all) VecScatterDestroy(&impl_->to_all);
}

const LinearStats& LinearSolver::stats() const {
  return impl_->stats;
}

LinearStats LinearSolver::take_stats() {
  LinearStats taken = impl_->stats;
  impl_->stats = {};
  impl_->stats.mumps_ordering = taken.mumps_ordering;
  return taken;
}

bool LinearSolver::has_factors() const {
  return impl_->reuse() && impl_->factored;
}

long LinearSolver::analyses() const {
  return impl_->analyses;
}

bool LinearSolver::carries_factors() const {
  return impl_->carries();
}

bool LinearSolver::factor(const Assembly& assembly) {
  auto t0 = std::chrono::steady_clock::now();
  impl_->load(assembly);
  impl_->stats.seconds_matrix += seconds_since(t0);
  check(KSPSetOperators(impl_->ksp, impl_->A, impl_->A), "KSPSetOperators");
  check(KSPSetReusePreconditioner(impl_->ksp, PETSC_FALSE), "KSPSetReusePreconditioner");
  impl_->factored = false;
  if (!impl_->set_up_preconditioner(impl_->ksp)) return false;
  impl_->factored = true;
  return true;
}

bool LinearSolver::solve(const Assembly& assembly, std::vector<double>& dx) {
  auto t0 = std::chrono::steady_clock::now();
  const bool same_pattern = impl_->load(assembly);
  impl_->stats.seconds_matrix += seconds_since(t0);
  ++impl_->stats.solves;
  bool ok = false;
  if (impl_->iterative()) {
    ok = impl_->solve_iterative(same_pattern);
  } else {
    ok = impl_->reuse() && impl_->factored && same_pattern && impl_->solve_direct(false);
    if (!ok) ok = impl_->solve_direct(true);
  }
  // PETSc's failures are collective, but a process must never go on alone.
  if (impl_->parallel) ok = all_processes(ok);
  if (!ok) return false;
  impl_->take_solution(dx);
  return std::all_of(dx.begin(), dx.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace tessera::detail

namespace tessera {

LinearChoice choose_linear_method(const NewtonOptions& options, int unknowns) {
  const std::string size = std::to_string(unknowns) + " unknowns";
  if (options.linear == LinearMethod::direct)
    return {LinearMethod::direct, "solver.linear_solver = \"direct\""};
  if (options.linear == LinearMethod::iterative)
    return {LinearMethod::iterative, "solver.linear_solver = \"iterative\""};
  const std::string threshold = std::to_string(options.iterative_from_unknowns);
  if (unknowns >= options.iterative_from_unknowns)
    return {LinearMethod::iterative, size + ", at least solver.iterative_from_unknowns = " +
                                         threshold + " (solver.linear_solver = \"auto\")"};
  return {LinearMethod::direct, size + ", fewer than solver.iterative_from_unknowns = " +
                                    threshold + " (solver.linear_solver = \"auto\")"};
}

std::string linear_method_description(LinearMethod method, const NewtonOptions& options) {
  const std::string blr = options.blr_tolerance > 0
                              ? " (block low-rank, " + std::to_string(options.blr_tolerance) + ")"
                              : "";
  if (method == LinearMethod::iterative)
    return "iterative: GMRES with ILU(" + std::to_string(options.ilu_levels) + ")" +
           (options.reuse_factorization ? " reused while it pays" : " of every Jacobian") +
           ", LU when it does not converge";
  if (options.reuse_factorization)
    return "direct: GMRES with a MUMPS LU" + blr + " of an earlier Jacobian" +
           (options.reuse_across_solves ? ", carried across bias points" : "");
  return "direct: a MUMPS LU of every Jacobian";
}

}  // namespace tessera
