// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// [mesh.adapt]: solution-adaptive refinement of the boundary-first mesh
// (docs/design.md, "Solution-adaptive refinement"). The rounds run before
// the run proper: each meshes the deck (verified, refused if not well
// fitted), solves it from scratch at the adapt points, compares the
// currents with the previous round's, and turns the edges that the
// indicator (refinement_indicators, physics/) flags into refinement boxes
// of the boundary-first mesher. The run writes its outputs from the final
// round's mesh.
#include <optional>
#include <vector>

#include "app/pipeline.hpp"
#include "io/deck.hpp"
#include "io/writers.hpp"

namespace tessera::app {

/// The rounds' history and the mesh of the last round solved, which the
/// run's outputs use (none if no round was solved).
struct Adapted {
  AdaptHistory history;
  std::optional<MeshedDevice> meshed;
};

/// Runs the rounds and leaves in deck.mesh.cells.refine the refinement of
/// the last round solved. history.reached_target() is false when the
/// rounds stopped before the currents settled (node budget, max_rounds,
/// nothing left to refine, a solve that failed): `tessera run` then exits
/// kNotConverged, with the last round's results kept.
Adapted adapt_mesh(Deck& deck);

/// What one round's solves found.
struct RoundSolve {
  bool converged = false;          ///< the equilibrium and every adapt sweep
  std::vector<AdaptPoint> points;  ///< the adapt points, in order
  std::vector<RefinementBox> boxes;
  long flagged_edges = 0;
  double max_indicator = 0;  ///< kT/q
};

/// Solves the deck on `mesh` from scratch (equilibrium, then each sweep's
/// adapt points by continuation) and turns the largest indicator of each
/// edge over those points into refinement boxes.
RoundSolve solve_round(const Deck& deck, const Mesh& mesh);

/// The boxes that halve, along each axis where an edge's indicator
/// exceeds `threshold`, the cells over the edge's extent along it, in a
/// slab across the device (`bounds`), each with a halo that keeps
/// neighbouring cells within a factor 2 (the mesher does not balance its
/// cell tree). Axes already at cells.min_size are left alone. `flagged`
/// counts the edges refined.
std::vector<RefinementBox> refinement_boxes(const DeviceModel& model,
                                            const std::vector<Vec3>& indicator,
                                            const CellOptions& cells, const Box& bounds,
                                            double threshold, long& flagged);

/// The largest relative change of the compared currents (every contact's,
/// or `contact`'s only, -1 for all) from `before` to `after`; none unless
/// both hold the same points. Points at zero bias (no current but
/// rounding) and currents below 1e-9 of the largest compared are left out.
std::optional<double> relative_change(const std::vector<AdaptPoint>& before,
                                      const std::vector<AdaptPoint>& after, int contact);

}  // namespace tessera::app
