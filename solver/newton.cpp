// SPDX-License-Identifier: GPL-3.0-or-later
// Damped Newton iteration. Converged when the update is within tolerance
// and the terminal currents have settled (relative change, with the
// rounding floor of the contact fluxes as an absolute floor).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "solver/detail/linear_solver.hpp"
#include "solver/detail/parallel.hpp"
#include "solver/solver.hpp"

namespace tessera {

namespace {

bool currents_settled(const std::vector<double>& now, const std::vector<double>& before,
                      double relative, double floor) {
  if (now.empty()) return true;
  double largest = 0;
  for (double i : now) largest = std::max(largest, std::abs(i));
  for (size_t k = 0; k < now.size(); ++k)
    if (std::abs(now[k] - before[k]) > relative * largest + floor) return false;
  return true;
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

void LinearStats::add(const LinearStats& o) {
  solves += o.solves;
  factorizations += o.factorizations;
  krylov_iterations += o.krylov_iterations;
  krylov_iterations_discarded += o.krylov_iterations_discarded;
  direct_fallbacks += o.direct_fallbacks;
  incomplete_factorizations += o.incomplete_factorizations;
  carried_across_solves += o.carried_across_solves;
  if (o.mumps_ordering >= 0) mumps_ordering = o.mumps_ordering;
  seconds_assembly += o.seconds_assembly;
  seconds_matrix += o.seconds_matrix;
  seconds_factorization += o.seconds_factorization;
  seconds_solve += o.seconds_solve;
}

NewtonResult newton_solve(const NonlinearSystem& system, std::vector<double>& x,
                          const NewtonOptions& options) {
  detail::LinearSolver linear(system, options);
  return detail::newton_solve(system, x, options, linear);
}

NewtonResult detail::newton_solve(const NonlinearSystem& system, std::vector<double>& x,
                                  const NewtonOptions& options, LinearSolver& linear) {
  const auto t0 = std::chrono::steady_clock::now();
  NewtonResult result;
  const bool carried = linear.has_factors();
  const bool record_factored = linear.carries_factors();
  Assembly assembly;
  std::vector<double> dx, trial = x;
  std::vector<double> currents = system.terminal_currents(trial).amperes;
  for (int it = 1; it <= options.max_iterations; ++it) {
    result.iterations = it;
    const auto ta = std::chrono::steady_clock::now();
    system.assemble(trial, assembly);
    const auto tb = std::chrono::steady_clock::now();
    result.linear.seconds_assembly += std::chrono::duration<double>(tb - ta).count();
    // Each process holds its own rows' residual (the others are zero).
    if (!detail::all_processes(all_finite(assembly.residual))) {
      if (options.verbose) std::fprintf(stderr, "    newton %2d  residual not finite\n", it);
      break;
    }
    const long factorizations = linear.stats().factorizations, analyses = linear.analyses();
    const bool solved = linear.solve(assembly, dx);
    const bool refactored = linear.stats().factorizations > factorizations;
    if (refactored && record_factored) result.factored_at = trial;
    if (linear.analyses() > analyses && record_factored) result.analysed_at = trial;
    if (it == 1 && carried && !refactored && solved) ++result.linear.carried_across_solves;
    if (!solved) {
      if (options.verbose) std::fprintf(stderr, "    newton %2d  linear solve failed\n", it);
      break;
    }
    const auto tc = std::chrono::steady_clock::now();
    result.last_update = system.update_measure(trial, dx);
    trial = system.apply_update(trial, dx);
    if (!all_finite(trial)) {
      if (options.verbose) std::fprintf(stderr, "    newton %2d  update not finite\n", it);
      break;
    }
    const TerminalCurrents terminal = system.terminal_currents(trial);
    const std::vector<double>& now = terminal.amperes;
    const bool settled =
        currents_settled(now, currents, options.current_relative, terminal.rounding_floor);
    currents = now;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!options.verbose && options.progress_after_seconds > 0 &&
        elapsed > options.progress_after_seconds)
      std::fprintf(stderr, "    newton %2d  update %.3e (tolerance units)  currents %s  (%.0f s)\n",
                   it, result.last_update, settled ? "settled" : "moving", elapsed);
    if (options.verbose) {
      double largest = 0;
      for (double i : now) largest = std::max(largest, std::abs(i));
      double sum = 0;
      for (double i : now) sum += i;
      std::fprintf(
          stderr,
          "    newton %2d  update %.3e (tolerance units)  currents %s  max|I| %.4e A  sum(I) %.2e A"
          "  (assembly %.3f s, linear solve %.3f s)\n",
          it, result.last_update, settled ? "settled" : "moving", largest, sum,
          std::chrono::duration<double>(tb - ta).count(),
          std::chrono::duration<double>(tc - tb).count());
    }
    if (result.last_update <= 1.0 && settled) {
      result.converged = true;
      break;
    }
  }
  const LinearStats own = result.linear;
  result.linear = linear.take_stats();
  result.linear.seconds_assembly = own.seconds_assembly;
  result.linear.carried_across_solves = own.carried_across_solves;
  if (result.converged) {
    x = trial;
    result.currents = currents;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tessera
