// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// solver/ — Newton's method, linear solves through PETSc, bias continuation
// and sweeps. The only folder that includes PETSc.
//
// Units: voltages in V, currents in A (positive into the device).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "physics/physics.hpp"
#include "solver/extract.hpp"

namespace tessera {

/// Where the linear solves' time goes, summed over solves.
struct LinearStats {
  long solves = 0;
  long factorizations = 0;     ///< numeric LU factorizations
  long krylov_iterations = 0;  ///< GMRES iterations (reuse, iterative); 0 when direct
  /// GMRES iterations of solves given up (too slow on an old LU, so it was
  /// refactored; or not converged on the iterative path, redone by LU).
  long krylov_iterations_discarded = 0;
  long direct_fallbacks = 0;  ///< iterative solves that did not converge and were redone by LU
  /// Incomplete LU set-ups on the iterative path (with reuse_factorization,
  /// fewer than its solves).
  long incomplete_factorizations = 0;
  /// Newton solves (continuation steps) whose first linear solve was
  /// preconditioned by the LU of an earlier solve's Jacobian, carried over
  /// (NewtonOptions::reuse_across_solves), without refactoring.
  long carried_across_solves = 0;
  /// The ordering MUMPS's analysis used (its INFOG(7): 0 AMD, 2 AMF,
  /// 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD); -1: no MUMPS analysis ran.
  int mumps_ordering = -1;
  double seconds_assembly = 0;       ///< residual and Jacobian entries (physics)
  double seconds_matrix = 0;         ///< entries to the solver's matrix (sort, scale, copy)
  double seconds_factorization = 0;  ///< symbolic and numeric LU and ILU
  double seconds_solve = 0;          ///< triangular solves, refinement, GMRES
  void add(const LinearStats& other);
};

/// How each Newton step's linear system is solved.
enum class LinearMethod {
  /// A sparse LU (MUMPS) of every Jacobian, or of some with
  /// reuse_factorization.
  direct,
  /// GMRES (right-preconditioned) with an incomplete LU, ILU(ilu_levels),
  /// in reverse Cuthill-McKee order, of the Jacobian scaled by rows and
  /// columns: the columns of the densities span hundreds of orders of
  /// magnitude, and ILU of the unscaled matrix does not converge. A solve
  /// that has not reached the tolerance in iterative_max_iterations is
  /// redone by LU (LinearStats::direct_fallbacks).
  iterative,
  /// One of the two by the system's size (choose_linear_method).
  automatic,
};

struct NewtonOptions {
  int max_iterations = 40;
  /// Currents converge when successive iterates differ by less than
  /// current_relative * max|I| + the system's rounding floor.
  double current_relative = 1e-7;
  bool verbose = false;
  /// A solve still iterating after this many seconds prints one line per
  /// iteration from then on (iteration, update, whether the currents have
  /// settled, seconds so far), so a long run never sits silent while a hard
  /// bias step fails; 0: never.
  double progress_after_seconds = 30;
  /// Precondition GMRES (right) with the LU of an earlier Jacobian,
  /// refactoring only when GMRES needs more than reuse_max_iterations or
  /// fails. Off: a fresh LU every iteration, solved alone. On the iterative
  /// path the same for its ILU, kept while GMRES on it costs less than a
  /// new ILU would save (the iterations one ILU set-up costs, measured as
  /// the solve goes); off: a fresh ILU every iteration.
  bool reuse_factorization = true;
  int reuse_max_iterations = 20;
  /// With reuse_factorization, a sweep carries the LU from one Newton solve
  /// (bias point, continuation step) to the next: the LU of the last point
  /// preconditions the first iterations of the next. Off: each Newton solve
  /// starts with a fresh LU. The sweep's cursor records the state whose
  /// Jacobian was factored, so a resumed run factors the same matrix again
  /// and stays exact.
  bool reuse_across_solves = true;
  LinearMethod linear = LinearMethod::automatic;
  /// LinearMethod::automatic: the iterative path for systems of at least
  /// this many unknowns, the direct path below.
  int iterative_from_unknowns = 30000;
  int ilu_levels = 1;                  ///< fill levels of the iterative path's ILU
  int iterative_max_iterations = 300;  ///< GMRES iterations before falling back to LU
  /// MUMPS's block low-rank factorization (ICNTL(35) = 2) with this
  /// dropping parameter (CNTL(7)) for the LU that preconditions GMRES on
  /// the direct path with reuse_factorization (GMRES corrects what the
  /// compression drops); 0: full rank.
  double blr_tolerance = 0;
};

/// The linear path a system of `unknowns` unknowns is solved by, and why:
/// `options.linear` unless it is automatic, which takes the iterative path
/// from options.iterative_from_unknowns up (docs/design.md, "Linear solves").
struct LinearChoice {
  LinearMethod method = LinearMethod::direct;
  std::string why;
};
LinearChoice choose_linear_method(const NewtonOptions& options, int unknowns);
/// The path in words for the terminal and run_report.json, e.g. "GMRES with
/// ILU(1), its ILU reused" or "GMRES with a reused MUMPS LU".
std::string linear_method_description(LinearMethod method, const NewtonOptions& options);

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double last_update = 0;  ///< in tolerance units
  std::vector<double> currents;
  double seconds = 0;
  LinearStats linear;
  /// When the LU is carried to the next solve (reuse_across_solves): the
  /// unknowns whose Jacobian the last LU of this solve was taken at, and
  /// those of the one the ordering and analysis were done on if this solve
  /// did them; empty if it did not.
  std::vector<double> factored_at, analysed_at;
};

struct SolverOptions {
  NewtonOptions newton;
  /// Passed to PETSc (e.g. "-pc_factor_mat_solver_type umfpack"). The
  /// default linear solver is a direct LU factorization by MUMPS in one
  /// process: on the short nMOS (5678 nodes) about 2.5x faster per Newton
  /// step than UMFPACK, and 3x at 49640 nodes.
  std::string petsc_options;
  /// A bias point whose continuation has run this long (s) is given up
  /// like one whose step fell below min_step; 0: no limit.
  double max_seconds_per_point = 3600;
};

/// PETSc's lifetime: PetscInitialize on construction, finalize on
/// destruction. Create exactly one, before any solve.
class PetscSession {
 public:
  PetscSession(int* argc, char*** argv, const std::string& options);
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;
};

/// The processes of a parallel run (`mpirun -np N tessera run`,
/// docs/design.md, "Parallel runs"): this one's rank and how many there
/// are; 0 and 1 without MPI or before the PetscSession.
int process_rank();
int process_count();
/// Whether `flag` holds on any process: a collective call in a parallel
/// run, so every process must make it at the same point.
bool on_any_process(bool flag);
/// Ends every process of a parallel run at once with `status`
/// (MPI_Abort): an error on one process must not leave the others waiting
/// in a collective solve.
[[noreturn]] void abort_all_processes(int status);

/// Sets up one linear solver of the method `options` chooses from the
/// session's options (the deck's petsc_options), so that options PETSc
/// rejects are an InputError up front rather than a failure in the middle
/// of a run.
void check_linear_solver_options(const NewtonOptions& options);

/// The linear-algebra libraries this build solves with, for the record of
/// a run: "PETSc 3.18.5, MUMPS 5.5.1" (the versions of the headers built
/// against).
std::string solver_libraries();

/// Solves F(x) = 0 from the initial guess x (updated in place).
NewtonResult newton_solve(const NonlinearSystem& system, std::vector<double>& x,
                          const NewtonOptions& options);

struct SweepSpec {
  std::string name;
  std::string contact;                   ///< swept contact
  double start = 0, stop = 0, step = 0;  ///< V; requested points start, start+step, ..., stop
  double min_step = 1e-4;                ///< V, smallest continuation step before giving up
  std::map<std::string, double> hold;    ///< other contacts' voltages (default 0)
  /// Nested sweeps: for each outer value (V) of outer_contact, the inner
  /// sweep above runs in full. Empty: a single sweep.
  std::string outer_contact;
  std::vector<double> outer_values;
  /// Constant-current threshold criterion (A) for the extracted figures; 0: none.
  double threshold_current = 0;
  /// Solve each point at thermal equilibrium (nonlinear Poisson, Boltzmann
  /// carriers at the Fermi level of the ohmic contacts, all at 0 V): exact
  /// for a MOS capacitor's gate sweep, where no current flows.
  bool equilibrium = false;
};

/// One converged, requested bias point.
struct BiasPoint {
  int index = 0;                 ///< position in the requested list
  std::vector<double> voltages;  ///< per contact, V
  std::vector<double> currents;  ///< per contact, A
  int newton_iterations = 0;     ///< at the requested bias
  int continuation_steps = 0;    ///< solves needed to reach it, >= 1
  double seconds = 0;
};

/// A duration for a person: "8.3 s", "4 min 12 s", "2 h 05 min".
std::string format_duration(double seconds);

struct SweepResult {
  std::string name;
  std::vector<BiasPoint> points;
  int points_requested = 0;
  int points_failed = 0;
  long newton_iterations_total = 0;
  double seconds = 0;
  bool completed = false;
  LinearStats linear;  ///< over every Newton solve of the sweep
};

/// A converged state and the swept voltage (V) it belongs to.
struct SweepAnchor {
  double v = 0;
  std::vector<double> x;
};

/// Where a sweep stands after a converged point: everything run_sweep needs
/// to continue from there exactly as it would have without stopping, so a
/// run resumed from a saved cursor computes the same numbers bit for bit.
struct SweepCursor {
  int next_point = 0;            ///< first requested point not yet done
  int failed_row = -1;           ///< nested sweeps: the outer row given up; -1 none
  int points_failed = 0;         ///< requested points given up so far
  std::vector<double> voltages;  ///< contact voltages (V) of history.back()
  /// The first converged point of the current outer row: the next row
  /// starts from it, so the outer contact moves alone.
  std::vector<double> row_start_voltages;
  std::vector<double> row_start_state;
  /// The last (at most two) converged states, continuation steps included:
  /// the predictor extrapolates from them. history.back().x is the state.
  std::vector<SweepAnchor> history;
  /// With a factorization carried across solves: the contact voltages and
  /// the solved system's unknowns whose Jacobian the ordering and analysis
  /// were done on, and those whose Jacobian the carried LU is of, so that a
  /// resumed run factors the same matrices first and holds the same
  /// factors. Empty: none.
  std::vector<double> analysed_voltages, analysed_state;
  std::vector<double> factored_voltages, factored_state;
  const std::vector<double>& state() const { return history.back().x; }
};

/// The cursor of a sweep not yet started, from the converged `state` at the
/// model's present contact voltages.
SweepCursor start_cursor(const DeviceModel& model, const SweepSpec& sweep,
                         std::vector<double> state);

/// Called after each converged requested point with the state there.
using PointCallback = std::function<void(const BiasPoint&, const std::vector<double>& state)>;
/// Called after each converged requested point with the cursor after it.
using CursorCallback = std::function<void(const BiasPoint&, const SweepCursor&)>;

/// The most requested points one sweep may have (nested: in all), so that
/// a mistyped step cannot ask for billions of points.
inline constexpr double kMaxSweepPoints = 100000;

/// The requested bias values of a sweep; throws InputError if malformed or
/// longer than kMaxSweepPoints.
std::vector<double> sweep_values(const SweepSpec& sweep);

/// Runs a sweep from `cursor` (from start_cursor, or a saved one to
/// resume), which it leaves after the last converged point; the model's
/// contact voltages follow. Nested sweeps run row by row; a row that does
/// not converge is skipped, the others still run. Never throws on
/// non-convergence: the result says what converged.
SweepResult run_sweep(DeviceModel& model, const SweepSpec& sweep, SweepCursor& cursor,
                      const SolverOptions& options, const CursorCallback& on_point);

/// Throws InputError if run_sweep would refuse the sweep on this model
/// (unknown contacts, biases an equilibrium sweep cannot take, too many
/// points), without solving anything.
void check_sweep(const DeviceModel& model, const SweepSpec& sweep);

/// As above from the converged `state` at the model's present biases, which
/// it leaves at the last converged point.
SweepResult run_sweep(DeviceModel& model, const SweepSpec& sweep, std::vector<double>& state,
                      const SolverOptions& options, const PointCallback& on_point);

/// Equilibrium: Poisson with Boltzmann carriers, then the coupled system.
/// Returns false if either did not converge.
bool solve_equilibrium(DeviceModel& model, std::vector<double>& state, const SolverOptions& options,
                       NewtonResult* coupled = nullptr);

}  // namespace tessera
