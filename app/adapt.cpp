// SPDX-License-Identifier: GPL-3.0-or-later
// The rounds of [mesh.adapt] (docs/design.md, "Solution-adaptive
// refinement"): mesh, solve, compare, refine, until the currents settle.
#include "app/adapt.hpp"

#include <chrono>
#include <cstdio>

#include "app/pipeline.hpp"

namespace tessera::app {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_round(const AdaptRound& r, const AdaptOptions& o) {
  std::fprintf(stderr, "adapt: round %d: %ld nodes, ", r.round, r.nodes);
  if (r.change)
    std::fprintf(stderr, "currents changed by %.3g%% (target %.3g%%), ", 100 * *r.change,
                 100 * o.accuracy);
  std::fprintf(stderr, "largest indicator %.3g kT/q, %ld edges to refine (%.1f s)\n",
               r.max_indicator, r.refined_edges, r.seconds);
}

/// Why the rounds stopped, in words for the terminal.
void print_stop(const AdaptHistory& h, long over_budget_nodes) {
  const AdaptOptions& o = h.options;
  if (h.stopped == "converged") {
    std::fprintf(stderr, "adapt: converged: the currents changed by less than %.3g%% in round %d\n",
                 100 * o.accuracy, h.final_round);
  } else if (h.stopped == "node_budget") {
    std::fprintf(stderr,
                 "adapt: node budget reached before the target: the next mesh has %ld nodes, "
                 "more than mesh.adapt.node_budget = %.6g; the results are those of round %d's "
                 "mesh (exit status 3); raise node_budget or relax accuracy\n",
                 over_budget_nodes, o.node_budget, h.final_round);
  } else if (h.stopped == "max_rounds") {
    std::fprintf(stderr,
                 "adapt: %d rounds (mesh.adapt.max_rounds) without reaching the target %.3g%%; "
                 "the results are those of round %d's mesh (exit status 3)\n",
                 o.max_rounds, 100 * o.accuracy, h.final_round);
  } else if (h.stopped == "no_refinement") {
    std::fprintf(stderr,
                 "adapt: no edge's indicator exceeds mesh.adapt.threshold = %.3g kT/q (or its "
                 "cells are at min_size), but the target %.3g%% was not shown; the results are "
                 "those of round %d's mesh (exit status 3); lower the threshold\n",
                 o.threshold, 100 * o.accuracy, h.final_round);
  } else {
    std::fprintf(stderr,
                 "adapt: round %zu did not converge; the results are those of round %d's mesh\n",
                 h.rounds.size(), h.final_round);
  }
}

/// The contact's position among the currents (the deck's order, which is
/// a built mesh's); -1 for every contact.
int quantity_index(const Deck& deck) {
  const auto& contacts = deck.device.contacts;
  for (std::size_t c = 0; c < contacts.size(); ++c)
    if (contacts[c].name == deck.adapt->quantity) return static_cast<int>(c);
  return -1;
}

}  // namespace

Adapted adapt_mesh(Deck& deck) {
  Adapted out;
  AdaptHistory& h = out.history;
  h.options = *deck.adapt;
  const AdaptOptions& o = h.options;
  std::vector<RefinementBox> solved = deck.mesh.cells.refine;
  long over_budget_nodes = 0;
  for (int round = 0;; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "adapt: round %d: meshing with %zu refinement boxes\n", round,
                 deck.mesh.cells.refine.size());
    // Refuses a mesh that is not well fitted (exit 2): every round's mesh
    // keeps the six checks at zero, or the run stops.
    MeshedDevice meshed = mesh_device(deck);
    if (meshed.report.nodes > o.node_budget) {
      over_budget_nodes = meshed.report.nodes;
      h.stopped = "node_budget";
      break;
    }
    const RoundSolve solve = solve_round(deck, meshed.mesh);
    if (!solve.converged) {
      h.stopped = "not_converged";
      break;
    }
    AdaptRound r;
    r.round = round;
    r.nodes = meshed.report.nodes;
    r.tetrahedra = meshed.report.tetrahedra;
    r.violations = meshed.report.quality.violations();
    r.points = solve.points;
    if (!h.rounds.empty())
      r.change = relative_change(h.rounds.back().points, r.points, quantity_index(deck));
    r.max_indicator = solve.max_indicator;
    r.refined_edges = solve.flagged_edges;
    r.seconds = seconds_since(t0);
    h.rounds.push_back(r);
    h.final_round = round;
    solved = deck.mesh.cells.refine;
    out.meshed = std::move(meshed);
    print_round(r, o);
    if (r.change && *r.change <= o.accuracy) {
      h.stopped = "converged";
      break;
    }
    if (round == o.max_rounds) {
      h.stopped = "max_rounds";
      break;
    }
    if (solve.boxes.empty()) {
      h.stopped = "no_refinement";
      break;
    }
    // A later round keeps every earlier refinement: the meshes are nested.
    auto& refine = deck.mesh.cells.refine;
    refine.insert(refine.end(), solve.boxes.begin(), solve.boxes.end());
  }
  print_stop(h, over_budget_nodes);
  deck.mesh.cells.refine = solved;
  return out;
}

}  // namespace tessera::app
