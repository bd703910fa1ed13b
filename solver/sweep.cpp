// SPDX-License-Identifier: GPL-3.0-or-later
// Bias sweeps: continuation from one bias vector to the next with a
// predictor from the previous points and an adaptive step that halves on
// failure and doubles after easy steps.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "solver/solver.hpp"

namespace tessera {

std::vector<double> sweep_values(const SweepSpec& s) {
  if (s.step == 0 || !std::isfinite(s.step))
    throw InputError("sweep '" + s.name + "': step must be a non-zero number");
  if ((s.stop - s.start) * s.step < 0)
    throw InputError("sweep '" + s.name + "': step has the wrong sign to go from start to stop");
  std::vector<double> v;
  const double span = s.stop - s.start;
  const int n = static_cast<int>(std::floor(span / s.step + 1e-9));
  for (int k = 0; k <= n; ++k) v.push_back(s.start + k * s.step);
  if (std::abs(v.back() - s.stop) > 1e-9 * std::max(1.0, std::abs(s.stop))) v.push_back(s.stop);
  return v;
}

namespace {

/// A converged state and the swept voltage it belongs to.
struct Anchor {
  double v;
  std::vector<double> x;
};

/// Linear extrapolation in ψ and in log n, log p from the last two
/// converged points to voltage v.
std::vector<double> predict(const DeviceModel& model, const std::vector<Anchor>& history,
                            double v) {
  const Anchor& last = history.back();
  if (history.size() < 2) return last.x;
  const Anchor& prev = history[history.size() - 2];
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
  Continuation(DeviceModel& model, const SolverOptions& options, double min_step)
      : model_(model), options_(options), min_step_(min_step), system_(make_drift_diffusion(model)) {}

  /// Moves every contact from its present voltage to `target`. On success
  /// `history` ends with the converged state at the target.
  bool reach(const std::vector<double>& target, int swept, std::vector<Anchor>& history,
             BiasPoint& point) {
    const std::vector<double> from = model_.contact_voltage;
    double span = 0;
    for (size_t c = 0; c < target.size(); ++c) span = std::max(span, std::abs(target[c] - from[c]));
    double t = 0, h = 1;
    point.continuation_steps = 0;
    while (t < 1) {
      const double t_try = std::min(1.0, t + h);
      for (size_t c = 0; c < target.size(); ++c)
        model_.contact_voltage[c] = from[c] + t_try * (target[c] - from[c]);
      const double v = swept >= 0 ? model_.contact_voltage[swept] : 0.0;
      std::vector<double> x = swept >= 0 ? predict(model_, history, v) : history.back().x;
      const NewtonResult r = newton_solve(*system_, x, options_.newton);
      ++point.continuation_steps;
      total_iterations += r.iterations;
      if (r.converged) {
        t = t_try;
        history.push_back({v, std::move(x)});
        if (history.size() > 2) history.erase(history.begin());
        point.newton_iterations = r.iterations;
        point.currents = r.currents;
        if (r.iterations <= 4) h *= 2;
        continue;
      }
      h *= 0.5;
      std::fprintf(stderr, "  step to %.6g V failed after %d iterations; halving\n", v,
                   r.iterations);
      if (h * span < min_step_) {
        for (size_t c = 0; c < target.size(); ++c)
          model_.contact_voltage[c] = from[c] + t * (target[c] - from[c]);
        return false;
      }
    }
    point.voltages = model_.contact_voltage;
    return true;
  }

  long total_iterations = 0;

 private:
  DeviceModel& model_;
  const SolverOptions& options_;
  double min_step_;
  std::unique_ptr<NonlinearSystem> system_;
};

std::vector<double> target_voltages(const DeviceModel& model, const SweepSpec& sweep, int swept,
                                    double v) {
  std::vector<double> target(model.contact_names.size(), 0.0);
  for (const auto& [name, value] : sweep.hold) {
    const int c = model.contact_index(name);
    if (c < 0) throw InputError("sweep '" + sweep.name + "': hold names unknown contact '" + name + "'");
    target[c] = value;
  }
  target[swept] = v;
  return target;
}

}  // namespace

SweepResult run_sweep(DeviceModel& model, const SweepSpec& sweep, std::vector<double>& state,
                      const SolverOptions& options, const PointCallback& on_point) {
  const auto t0 = std::chrono::steady_clock::now();
  const int swept = model.contact_index(sweep.contact);
  if (swept < 0) throw InputError("sweep '" + sweep.name + "': unknown contact '" + sweep.contact + "'");
  const std::vector<double> values = sweep_values(sweep);
  SweepResult result;
  result.name = sweep.name;
  result.points_requested = static_cast<int>(values.size());
  Continuation continuation(model, options, sweep.min_step);
  std::vector<Anchor> history{{model.contact_voltage[swept], state}};
  for (size_t k = 0; k < values.size(); ++k) {
    const auto tp = std::chrono::steady_clock::now();
    BiasPoint point;
    point.index = static_cast<int>(k);
    if (!continuation.reach(target_voltages(model, sweep, swept, values[k]), swept, history, point)) {
      result.points_failed = static_cast<int>(values.size() - k);
      std::fprintf(stderr, "sweep '%s': no convergence toward %s = %.6g V; stopping (%d points kept)\n",
                   sweep.name.c_str(), sweep.contact.c_str(), values[k],
                   static_cast<int>(result.points.size()));
      break;
    }
    state = history.back().x;
    point.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
    std::fprintf(stderr, "sweep '%s' point %zu/%zu: V(%s) = %.6g V, I(%s) = %.6e A, %d Newton, %.2f s\n",
                 sweep.name.c_str(), k + 1, values.size(), sweep.contact.c_str(), values[k],
                 sweep.contact.c_str(), point.currents[swept], point.newton_iterations, point.seconds);
    result.points.push_back(point);
    if (on_point) on_point(point, state);
  }
  result.newton_iterations_total = continuation.total_iterations;
  result.completed = result.points_failed == 0;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tessera
