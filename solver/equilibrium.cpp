// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>

#include "solver/detail/parallel.hpp"
#include "solver/solver.hpp"

namespace tessera {

bool solve_equilibrium(DeviceModel& model, std::vector<double>& state, const SolverOptions& options,
                       NewtonResult* coupled) {
  std::fill(model.contact_voltage.begin(), model.contact_voltage.end(), 0.0);
  detail::partition_nodes(model);
  // Start from local charge neutrality; insulator nodes start at 0 V.
  std::vector<double> psi(model.mesh.n_nodes, 0.0);
  for (int v : model.semi_nodes) psi[v] = model.psi_builtin(v);
  NewtonOptions poisson_options = options.newton;
  poisson_options.max_iterations = std::max(100, options.newton.max_iterations);
  const auto poisson = make_equilibrium_poisson(model);
  const NewtonResult p = newton_solve(*poisson, psi, poisson_options);
  std::fprintf(stderr, "equilibrium Poisson: %s in %d iterations (%.2f s)\n",
               p.converged ? "converged" : "did not converge", p.iterations, p.seconds);
  if (!p.converged) return false;
  state = drift_diffusion_state_from_potential(model, psi);
  const auto dd = make_drift_diffusion(model);
  // Said once, before the first drift-diffusion solve, since every later
  // solve of this mesh takes the same path.
  const LinearChoice path = choose_linear_method(options.newton, dd->n_unknowns());
  std::fprintf(stderr, "linear solver: %s, for %s\n",
               linear_method_description(path.method, options.newton).c_str(), path.why.c_str());
  const NewtonResult r = newton_solve(*dd, state, options.newton);
  std::fprintf(stderr, "equilibrium drift-diffusion: %s in %d iterations (%.2f s)\n",
               r.converged ? "converged" : "did not converge", r.iterations, r.seconds);
  if (coupled) *coupled = r;
  return r.converged;
}

}  // namespace tessera
