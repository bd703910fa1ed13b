// SPDX-License-Identifier: GPL-3.0-or-later
// One round of [mesh.adapt]: solve at the adapt points, collect the
// indicator, ask for refinement (docs/design.md, "Solution-adaptive
// refinement").
#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "app/adapt.hpp"

namespace tessera::app {

namespace {

/// The sweep reduced to its adapt points: its first and last voltage (the
/// continuation takes the steps it needs between them), and of a nested
/// sweep the first and last row.
SweepSpec adapt_sweep(const SweepSpec& sweep, bool all_points) {
  if (all_points) return sweep;
  SweepSpec out = sweep;
  if (sweep.stop != sweep.start) out.step = sweep.stop - sweep.start;
  if (out.outer_values.size() > 2)
    out.outer_values = {sweep.outer_values.front(), sweep.outer_values.back()};
  return out;
}

void keep_largest(std::vector<Vec3>& worst, const std::vector<Vec3>& indicator) {
  for (std::size_t k = 0; k < worst.size(); ++k)
    for (int a = 0; a < 3; ++a) worst[k][a] = std::max(worst[k][a], indicator[k][a]);
}

using BoxKey = std::array<double, 9>;

BoxKey key_of(const RefinementBox& r) {
  return {r.box.lo[0], r.box.lo[1],   r.box.lo[2],   r.box.hi[0],  r.box.hi[1],
          r.box.hi[2], r.max_size[0], r.max_size[1], r.max_size[2]};
}

}  // namespace

std::vector<RefinementBox> refinement_boxes(const DeviceModel& model,
                                            const std::vector<Vec3>& indicator,
                                            const CellOptions& cells, const Box& bounds,
                                            double threshold, long& flagged) {
  std::vector<RefinementBox> out;
  std::set<BoxKey> seen;
  auto add = [&](const RefinementBox& r) {
    if (seen.insert(key_of(r)).second) out.push_back(r);
  };
  flagged = 0;
  for (std::size_t k = 0; k < model.semi_edges.size(); ++k) {
    const Vec3& pa = model.mesh.points[model.semi_edges[k].a];
    const Vec3& pb = model.mesh.points[model.semi_edges[k].b];
    bool any = false;
    for (int a = 0; a < 3; ++a) {
      const double lo = std::min(pa[a], pb[a]), hi = std::max(pa[a], pb[a]), extent = hi - lo;
      if (indicator[k][a] <= threshold || extent / 2 < cells.min_size[a] * (1 - 1e-9)) continue;
      // A slab across the whole device, as a grid line of a tensor mesh:
      // cells split alike on both faces of every film they cross, which
      // local boxes did not give (a gate oxide's cells split on one face
      // only left circumcentres outside it). The other axes keep the
      // global limit, which asks for nothing more.
      RefinementBox slab{bounds, cells.max_size};
      slab.box.lo[a] = lo;
      slab.box.hi[a] = hi;
      slab.max_size[a] = extent / 2;
      add(slab);
      // Two extents on either side at the present size: a cell beside the
      // halved ones still twice as coarse as they were (an earlier
      // round's grading) is split too.
      RefinementBox halo = slab;
      halo.box.lo[a] = std::max(bounds.lo[a], lo - 2 * extent);
      halo.box.hi[a] = std::min(bounds.hi[a], hi + 2 * extent);
      halo.max_size[a] = extent;
      add(halo);
      any = true;
    }
    flagged += any;
  }
  return out;
}

RoundSolve solve_round(const Deck& deck, const Mesh& mesh) {
  const BoxMesh box = build_box_mesh(mesh);
  DeviceModel model(deck.device, box, deck.physics);
  RoundSolve out;
  std::vector<double> equilibrium;
  if (!solve_equilibrium(model, equilibrium, deck.solver)) return out;
  const std::size_t n_state = box.n_nodes + 2 * model.semi_nodes.size();
  std::vector<Vec3> worst(model.semi_edges.size(), Vec3{0, 0, 0});
  out.converged = true;
  for (const SweepSpec& sweep : deck.sweeps) {
    const SweepSpec spec = adapt_sweep(sweep, deck.adapt->all_points);
    std::fill(model.contact_voltage.begin(), model.contact_voltage.end(), 0.0);
    SweepCursor cursor = start_cursor(model, spec, equilibrium);
    const SweepResult result =
        run_sweep(model, spec, cursor, deck.solver, [&](const BiasPoint& p, const SweepCursor& c) {
          out.points.push_back({sweep.name, p.voltages, p.currents});
          // An equilibrium sweep's state is ψ alone: no carriers to judge.
          if (c.state().size() == n_state)
            keep_largest(worst, refinement_indicators(model, c.state()));
        });
    out.converged = out.converged && result.completed;
  }
  for (const Vec3& w : worst) out.max_indicator = std::max({out.max_indicator, w[0], w[1], w[2]});
  const double threshold =
      std::max(deck.adapt->threshold, deck.adapt->fraction * out.max_indicator);
  out.boxes = refinement_boxes(model, worst, deck.mesh.cells, deck.device.bounds(), threshold,
                               out.flagged_edges);
  return out;
}

std::optional<double> relative_change(const std::vector<AdaptPoint>& before,
                                      const std::vector<AdaptPoint>& after, int contact) {
  if (before.empty() || before.size() != after.size()) return std::nullopt;
  auto compared = [contact](std::size_t c) {
    return contact < 0 || static_cast<int>(c) == contact;
  };
  double scale = 0;
  for (const auto* points : {&before, &after})
    for (const AdaptPoint& p : *points)
      for (std::size_t c = 0; c < p.currents.size(); ++c)
        if (compared(c)) scale = std::max(scale, std::abs(p.currents[c]));
  double worst = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    const AdaptPoint &a = before[i], &b = after[i];
    if (a.sweep != b.sweep || a.voltages != b.voltages) return std::nullopt;
    // At zero bias every terminal current is zero but for rounding.
    if (std::all_of(b.voltages.begin(), b.voltages.end(), [](double v) { return v == 0; }))
      continue;
    for (std::size_t c = 0; c < b.currents.size(); ++c) {
      const double big = std::max(std::abs(a.currents[c]), std::abs(b.currents[c]));
      if (!compared(c) || big <= 1e-9 * scale) continue;
      worst = std::max(worst, std::abs(b.currents[c] - a.currents[c]) / big);
    }
  }
  return worst;
}

}  // namespace tessera::app
