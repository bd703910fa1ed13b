// SPDX-License-Identifier: GPL-3.0-or-later
// Bias sweeps: continuation from one bias vector to the next with a
// predictor from the previous points and an adaptive step that halves on
// failure and doubles after easy steps.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "device/contracts.hpp"
#include "solver/detail/linear_solver.hpp"
#include "solver/detail/parallel.hpp"
#include "solver/solver.hpp"

namespace tessera {

std::vector<double> sweep_values(const SweepSpec& s) {
  if (s.step == 0 || !std::isfinite(s.step))
    throw InputError("sweep '" + s.name + "': step must be a non-zero number");
  if ((s.stop - s.start) * s.step < 0)
    throw InputError("sweep '" + s.name + "': step has the wrong sign to go from start to stop");
  std::vector<double> v;
  const double span = s.stop - s.start;
  const double count = std::floor(span / s.step + 1e-9);
  if (!(count + 1 <= kMaxSweepPoints))
    throw InputError("sweep '" + s.name + "': step " + std::to_string(s.step) +
                     " makes more than " + std::to_string(static_cast<long>(kMaxSweepPoints)) +
                     " points");
  const int n = static_cast<int>(count);
  for (int k = 0; k <= n; ++k) v.push_back(s.start + k * s.step);
  if (std::abs(v.back() - s.stop) > 1e-9 * std::max(1.0, std::abs(s.stop))) v.push_back(s.stop);
  return v;
}

namespace {

/// " V(a)=0.1 V(b)=0" for every contact.
std::string format_voltages(const DeviceModel& model, const std::vector<double>& v) {
  std::string out;
  char buf[96];
  for (size_t c = 0; c < model.contact_names.size(); ++c) {
    std::snprintf(buf, sizeof buf, " V(%s)=%.4g", model.contact_names[c].c_str(), v[c]);
    out += buf;
  }
  return out;
}

/// Linear extrapolation in ψ and in log n, log p from the last two
/// converged points to voltage v.
std::vector<double> predict(const DeviceModel& model, const std::vector<SweepAnchor>& history,
                            double v) {
  const SweepAnchor& last = history.back();
  if (history.size() < 2) return last.x;
  const SweepAnchor& prev = history[history.size() - 2];
  if (last.v == prev.v) return last.x;
  const double r = std::clamp((v - last.v) / (last.v - prev.v), -2.0, 2.0);
  const size_t N = model.mesh.n_nodes;
  std::vector<double> x(last.x.size());
  for (size_t i = 0; i < x.size(); ++i)
    x[i] = i < N ? last.x[i] + r * (last.x[i] - prev.x[i])
                 : last.x[i] * std::pow(last.x[i] / prev.x[i], r);
  return x;
}

class Continuation {
 public:
  Continuation(DeviceModel& model, const SolverOptions& options, double min_step, bool equilibrium)
      : model_(model),
        options_(options),
        min_step_(min_step),
        system_(equilibrium ? make_equilibrium_poisson(model) : make_drift_diffusion(model)),
        equilibrium_(equilibrium) {
    auto linear = std::make_unique<detail::LinearSolver>(*system_, options.newton);
    if (linear->carries_factors()) linear_ = std::move(linear);
  }

  /// A resumed sweep's carried LU: the Jacobians the interrupted run had
  /// analysed (MUMPS's ordering and scaling depend on the values) and
  /// factored, at the cursor's states and voltages, factored again in that
  /// order, so that the run goes on with the same factors and numbers.
  void take_factors_from(const SweepCursor& cursor) {
    if (!linear_ || !fits(cursor.analysed_voltages, cursor.analysed_state) ||
        !fits(cursor.factored_voltages, cursor.factored_state))
      return;
    const bool one_matrix = cursor.analysed_voltages == cursor.factored_voltages &&
                            cursor.analysed_state == cursor.factored_state;
    if (factor_at(cursor.analysed_voltages, cursor.analysed_state) &&
        (one_matrix || factor_at(cursor.factored_voltages, cursor.factored_state))) {
      analysed_voltages_ = cursor.analysed_voltages;
      analysed_state_ = cursor.analysed_state;
      factored_voltages_ = cursor.factored_voltages;
      factored_state_ = cursor.factored_state;
    }
  }

  /// Where the carried LU and its analysis were taken, for the cursor
  /// (empty: none).
  void put_factors_into(SweepCursor& cursor) const {
    cursor.analysed_voltages = analysed_voltages_;
    cursor.analysed_state = analysed_state_;
    cursor.factored_voltages = factored_voltages_;
    cursor.factored_state = factored_state_;
  }

  /// Moves every contact from its present voltage to `target`. On success
  /// `history` ends with the converged state at the target.
  bool reach(const std::vector<double>& target, int swept, std::vector<SweepAnchor>& history,
             BiasPoint& point) {
    const std::vector<double> from = model_.contact_voltage;
    double span = 0;
    for (size_t c = 0; c < target.size(); ++c) span = std::max(span, std::abs(target[c] - from[c]));
    double t = 0, h = 1;
    bool failed_last = false;
    point.continuation_steps = 0;
    const auto started = std::chrono::steady_clock::now();
    while (t < 1) {
      if (out_of_time(started)) {
        give_up(from, target, t);
        return false;
      }
      const double t_try = std::min(1.0, t + h);
      for (size_t c = 0; c < target.size(); ++c)
        model_.contact_voltage[c] = from[c] + t_try * (target[c] - from[c]);
      const double v = swept >= 0 ? model_.contact_voltage[swept] : 0.0;
      std::vector<double> x = swept >= 0 ? predict(model_, history, v) : history.back().x;
      const NewtonResult r = solve(x);
      ++point.continuation_steps;
      total_iterations += r.iterations;
      linear.add(r.linear);
      if (r.converged) {
        t = t_try;
        history.push_back({v, std::move(x)});
        if (history.size() > 2) history.erase(history.begin());
        point.newton_iterations = r.iterations;
        point.currents = r.currents;
        // Grow after easy steps, but not right after a failure: the step
        // that just worked is near the largest that works.
        if (r.iterations <= 4 && !failed_last) h *= 2;
        failed_last = false;
        continue;
      }
      h *= 0.5;
      failed_last = true;
      std::fprintf(stderr, "  step to%s failed after %d Newton iterations; halving the step\n",
                   format_voltages(model_, model_.contact_voltage).c_str(), r.iterations);
      if (h * span < min_step_) {
        give_up(from, target, t);
        return false;
      }
    }
    point.voltages = model_.contact_voltage;
    return true;
  }

  long total_iterations = 0;
  LinearStats linear;

 private:
  bool out_of_time(std::chrono::steady_clock::time_point started) const {
    const double limit = options_.max_seconds_per_point;
    if (limit <= 0) return false;
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    // The clocks of the processes differ: they give up together or not at all.
    if (!on_any_process(spent > limit)) return false;
    std::fprintf(stderr,
                 "  giving up this point after %.0f s (solver.max_seconds_per_point = %g s)\n",
                 spent, limit);
    return true;
  }

  bool fits(const std::vector<double>& voltages, const std::vector<double>& state) const {
    return voltages.size() == model_.contact_voltage.size() &&
           state.size() == static_cast<size_t>(system_->n_unknowns());
  }

  /// Factors the Jacobian at `state` and `voltages` (the model's voltages
  /// stay as they are).
  bool factor_at(const std::vector<double>& voltages, const std::vector<double>& state) {
    const std::vector<double> now = model_.contact_voltage;
    model_.contact_voltage = voltages;
    Assembly assembly;
    system_->assemble(state, assembly);
    model_.contact_voltage = now;
    return linear_->factor(assembly);
  }

  /// Leaves the contacts at the last converged step toward `target`.
  void give_up(const std::vector<double>& from, const std::vector<double>& target, double t) {
    for (size_t c = 0; c < target.size(); ++c)
      model_.contact_voltage[c] = from[c] + t * (target[c] - from[c]);
  }

  /// One Newton solve from x (a full drift-diffusion state). An equilibrium
  /// sweep solves Poisson with Boltzmann carriers at the common Fermi
  /// level, and rebuilds the densities from ψ; no current flows.
  NewtonResult solve(std::vector<double>& x) {
    if (!equilibrium_) return newton(x);
    std::vector<double> psi(x.begin(), x.begin() + model_.mesh.n_nodes);
    NewtonResult r = newton(psi);
    if (r.converged) {
      x = drift_diffusion_state_from_potential(model_, psi);
      r.currents.assign(model_.contact_names.size(), 0.0);
    }
    return r;
  }

  /// A Newton solve on the sweep's own linear solver when it carries its
  /// LU from solve to solve, else on a fresh one.
  NewtonResult newton(std::vector<double>& x) {
    if (!linear_) return newton_solve(*system_, x, options_.newton);
    NewtonResult r = detail::newton_solve(*system_, x, options_.newton, *linear_);
    if (!r.analysed_at.empty()) {
      analysed_voltages_ = model_.contact_voltage;
      analysed_state_ = std::move(r.analysed_at);
    }
    if (!linear_->has_factors()) {
      factored_voltages_.clear();
      factored_state_.clear();
    } else if (!r.factored_at.empty()) {
      factored_voltages_ = model_.contact_voltage;
      factored_state_ = std::move(r.factored_at);
    }
    return r;
  }

  DeviceModel& model_;
  const SolverOptions& options_;
  double min_step_;
  std::unique_ptr<NonlinearSystem> system_;
  bool equilibrium_;
  /// With reuse_across_solves: the linear solver every Newton solve of the
  /// sweep shares, and where its LU was taken.
  std::unique_ptr<detail::LinearSolver> linear_;
  std::vector<double> analysed_voltages_, analysed_state_, factored_voltages_, factored_state_;
};

/// The requested bias points of a (possibly nested) sweep, row by row:
/// each row is one outer value with the full inner sweep.
struct PlannedPoint {
  int row;
  std::vector<double> voltages;
};

std::vector<PlannedPoint> plan_points(const DeviceModel& model, const SweepSpec& sweep, int swept) {
  std::vector<double> base(model.contact_names.size(), 0.0);
  for (const auto& [name, value] : sweep.hold) {
    const int c = model.contact_index(name);
    TESSERA_ASSERT(c >= 0, "sweep '" + sweep.name + "': hold names unknown contact '" + name +
                               "' (load_deck checks every contact a sweep names)");
    base[c] = value;
  }
  const int outer = sweep.outer_contact.empty() ? -1 : model.contact_index(sweep.outer_contact);
  TESSERA_ASSERT(sweep.outer_contact.empty() || outer >= 0,
                 "sweep '" + sweep.name + "': unknown outer contact '" + sweep.outer_contact +
                     "' (load_deck checks every contact a sweep names)");
  const std::vector<double> rows = outer < 0 ? std::vector<double>{0.0} : sweep.outer_values;
  std::vector<PlannedPoint> plan;
  for (size_t r = 0; r < rows.size(); ++r)
    for (double v : sweep_values(sweep)) {
      PlannedPoint p{static_cast<int>(r), base};
      if (outer >= 0) p.voltages[outer] = rows[r];
      p.voltages[swept] = v;
      plan.push_back(std::move(p));
    }
  return plan;
}

/// The time the sweep's remaining points will take at the pace of those
/// done in this session: ", about 4 min 12 s to go", or "" for the last.
std::string time_to_go(double elapsed, int done, size_t remaining) {
  if (remaining == 0 || done <= 0) return "";
  return ", about " + format_duration(elapsed / done * static_cast<double>(remaining)) + " to go";
}

void print_point(const SweepSpec& sweep, const DeviceModel& model, const BiasPoint& point,
                 size_t total, const std::string& to_go) {
  std::string currents;
  char buf[96];
  for (size_t c = 0; c < model.contact_names.size(); ++c) {
    std::snprintf(buf, sizeof buf, " I(%s)=%.4e", model.contact_names[c].c_str(),
                  point.currents[c]);
    currents += buf;
  }
  const std::string biases = format_voltages(model, point.voltages);
  std::fprintf(stderr, "sweep '%s' point %d/%zu:%s |%s A | %d Newton, %d steps, %.2f s%s\n",
               sweep.name.c_str(), point.index + 1, total, biases.c_str(), currents.c_str(),
               point.newton_iterations, point.continuation_steps, point.seconds, to_go.c_str());
}

}  // namespace

std::string format_duration(double seconds) {
  char text[64];
  if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 3600) {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld min %ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

SweepCursor start_cursor(const DeviceModel& model, const SweepSpec& sweep,
                         std::vector<double> state) {
  const int swept = model.contact_index(sweep.contact);
  TESSERA_ASSERT(swept >= 0, "sweep '" + sweep.name + "': unknown contact '" + sweep.contact +
                                 "' (load_deck checks every contact a sweep names)");
  SweepCursor cursor;
  cursor.voltages = model.contact_voltage;
  cursor.row_start_voltages = model.contact_voltage;
  cursor.row_start_state = state;
  cursor.history = {{model.contact_voltage[swept], std::move(state)}};
  return cursor;
}

namespace {

void check_equilibrium_biases(const DeviceModel& model, const SweepSpec& sweep,
                              const std::vector<PlannedPoint>& plan) {
  if (!sweep.equilibrium) return;
  for (const PlannedPoint& p : plan)
    for (size_t c = 0; c < p.voltages.size(); ++c)
      if (model.contact_kind[c] == ContactKind::ohmic && p.voltages[c] != 0.0)
        throw InputError("sweep '" + sweep.name +
                         "': an equilibrium sweep needs every ohmic contact "
                         "at 0 V, but '" +
                         model.contact_names[c] + "' is at " + std::to_string(p.voltages[c]) +
                         " V");
}

}  // namespace

void check_sweep(const DeviceModel& model, const SweepSpec& sweep) {
  const int swept = model.contact_index(sweep.contact);
  TESSERA_ASSERT(swept >= 0, "sweep '" + sweep.name + "': unknown contact '" + sweep.contact +
                                 "' (load_deck checks every contact a sweep names)");
  check_equilibrium_biases(model, sweep, plan_points(model, sweep, swept));
}

SweepResult run_sweep(DeviceModel& model, const SweepSpec& sweep, SweepCursor& cursor,
                      const SolverOptions& options, const CursorCallback& on_point) {
  const auto t0 = std::chrono::steady_clock::now();
  const int swept = model.contact_index(sweep.contact);
  TESSERA_ASSERT(swept >= 0, "sweep '" + sweep.name + "': unknown contact '" + sweep.contact +
                                 "' (load_deck checks every contact a sweep names)");
  const std::vector<PlannedPoint> plan = plan_points(model, sweep, swept);
  check_equilibrium_biases(model, sweep, plan);
  detail::partition_nodes(model);
  SweepResult result;
  result.name = sweep.name;
  result.points_requested = static_cast<int>(plan.size());
  result.points_failed = cursor.points_failed;
  Continuation continuation(model, options, sweep.min_step, sweep.equilibrium);
  model.contact_voltage = cursor.voltages;
  continuation.take_factors_from(cursor);
  int done_here = 0;  // points reached in this session, for the time to go
  // Each row starts from the first point of the row before, so the outer
  // contact moves alone; a row that fails does not stop the next one.
  for (size_t k = static_cast<size_t>(std::max(cursor.next_point, 0)); k < plan.size(); ++k) {
    const PlannedPoint& planned = plan[k];
    const bool new_row = k > 0 && plan[k - 1].row != planned.row;
    cursor.next_point = static_cast<int>(k) + 1;
    if (planned.row == cursor.failed_row) {
      ++result.points_failed;
      continue;
    }
    if (new_row) {
      model.contact_voltage = cursor.row_start_voltages;
      cursor.history = {{model.contact_voltage[swept], cursor.row_start_state}};
    }
    const auto tp = std::chrono::steady_clock::now();
    BiasPoint point;
    point.index = static_cast<int>(k);
    if (!continuation.reach(planned.voltages, swept, cursor.history, point)) {
      ++result.points_failed;
      cursor.failed_row = planned.row;
      std::fprintf(stderr,
                   "sweep '%s': no convergence toward %s = %.6g V; rest of this curve skipped\n",
                   sweep.name.c_str(), sweep.contact.c_str(), planned.voltages[swept]);
      if (sweep.outer_contact.empty()) {
        result.points_failed += static_cast<int>(plan.size() - k - 1);
        break;
      }
      continue;
    }
    cursor.voltages = model.contact_voltage;
    continuation.put_factors_into(cursor);
    if (k == 0 || new_row) {
      cursor.row_start_state = cursor.state();
      cursor.row_start_voltages = model.contact_voltage;
    }
    cursor.points_failed = result.points_failed;
    point.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
    ++done_here;
    print_point(
        sweep, model, point, plan.size(),
        time_to_go(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                   done_here, plan.size() - k - 1));
    result.points.push_back(point);
    if (on_point) on_point(point, cursor);
  }
  result.newton_iterations_total = continuation.total_iterations;
  result.linear = continuation.linear;
  result.completed = result.points_failed == 0;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

SweepResult run_sweep(DeviceModel& model, const SweepSpec& sweep, std::vector<double>& state,
                      const SolverOptions& options, const PointCallback& on_point) {
  SweepCursor cursor = start_cursor(model, sweep, state);
  SweepResult result =
      run_sweep(model, sweep, cursor, options, [&](const BiasPoint& p, const SweepCursor& c) {
        if (on_point) on_point(p, c.state());
      });
  state = cursor.state();
  return result;
}

}  // namespace tessera
