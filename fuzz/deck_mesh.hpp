// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The deck-to-mesh path of fuzz/deck_to_mesh.cpp, shared with the default
// build's replay of its kept regressions (tests/io/fuzz_regressions_test.cpp),
// so both mesh exactly the same bounded deck.
//
// Sizes are bounded so that no input can legitimately take minutes: every
// spacing limit of the deck is scaled up by one common factor until a
// conservative estimate of the cell count fits kCellBudget (one factor, so
// the deck's relations between its limits survive), and the boundary-first
// min_size is raised to at least 1/kMaxSplits of the device per axis,
// which bounds how deep doping and features can split cells; layered
// interfaces keep their first kMaxLayers layers. The seed decks (decks/*.toml
// at their real sizes) thereby mesh in seconds under ASan.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "io/deck.hpp"
#include "mesher/mesher.hpp"

namespace tessera::fuzz {

inline constexpr double kCellBudget = 1500;  // cells (boxes) of the estimate
inline constexpr double kMaxSplits = 24;     // per axis: device extent / min_size
inline constexpr std::size_t kMaxLayers = 3;

/// The smallest spacing an axis' options ask for anywhere (µm).
inline double smallest_spacing(const AxisOptions& axis) {
  double h = axis.max_spacing;
  for (const AxisZone& z : axis.zones) h = std::min(h, z.max_spacing);
  for (const AxisGrading& g : axis.grading) h = std::min(h, g.h);
  return h;
}

inline void scale_axis(AxisOptions& axis, double f) {
  axis.max_spacing *= f;
  for (AxisZone& z : axis.zones) z.max_spacing *= f;
  for (AxisGrading& g : axis.grading) g.h *= f;
}

/// Smallest cell size the boundary-first options allow along `a` (µm).
inline double smallest_cell(const CellOptions& cells, int a) {
  double h = cells.max_size[a];
  for (const auto& [name, size] : cells.region_max_size) h = std::min(h, size[a]);
  for (const RefinementBox& r : cells.refine) h = std::min(h, r.max_size[a]);
  if (cells.grid[a]) h = std::min(h, smallest_spacing(*cells.grid[a]));
  return h;
}

inline void scale_cells(CellOptions& cells, double f) {
  for (int a = 0; a < 3; ++a) cells.max_size[a] *= f;
  for (auto& [name, size] : cells.region_max_size)
    for (int a = 0; a < 3; ++a) size[a] *= f;
  for (RefinementBox& r : cells.refine)
    for (int a = 0; a < 3; ++a) r.max_size[a] *= f;
  for (auto& grid : cells.grid)
    if (grid) scale_axis(*grid, f);
}

/// Cells if the smallest limit applied everywhere: an overestimate. The
/// explicit lines of a tensor axis count once each. Infinite for a limit
/// that is not a positive number, which scaling cannot mend.
inline double estimate(const MesherOptions& mesh, const Vec3& extent) {
  double n = 1;
  for (int a = 0; a < 3; ++a) {
    double h = 0, lines = 0;
    if (mesh.type == MeshType::tensor) {
      h = smallest_spacing(mesh.axes[a]);
      lines = static_cast<double>(mesh.axes[a].lines.size());
    } else {
      h = smallest_cell(mesh.cells, a);
      if (mesh.cells.grid[a]) lines = static_cast<double>(mesh.cells.grid[a]->lines.size());
    }
    if (!(h > 0) || !std::isfinite(h)) return std::numeric_limits<double>::infinity();
    n *= extent[a] / h + lines + 1;
  }
  return n;
}

/// Bounds the deck's sizes in place. A limit that is not a positive finite
/// number cannot be scaled; the reader should have refused it, so such a
/// deck goes to the mesher as it is: a hang there is a finding, not noise.
inline void bound_sizes(MesherOptions& mesh, const Box& bounds) {
  Vec3 extent;
  for (int a = 0; a < 3; ++a) {
    extent[a] = bounds.hi[a] - bounds.lo[a];
    if (!std::isfinite(extent[a]) || !(extent[a] > 0)) return;  // validate()'s business
  }
  if (!std::isfinite(estimate(mesh, extent))) return;
  // Doubling (at most ~1100 rounds from the smallest double), until the
  // estimate fits or stops shrinking: explicit lines do not scale, and a
  // deck may hold more of them than the budget (bounded by its length).
  for (double n = estimate(mesh, extent); n > kCellBudget;) {
    MesherOptions coarser = mesh;
    if (coarser.type == MeshType::tensor)
      for (AxisOptions& axis : coarser.axes) scale_axis(axis, 2);
    else
      scale_cells(coarser.cells, 2);
    const double n_coarser = estimate(coarser, extent);
    if (!(n_coarser < 0.99 * n)) break;
    mesh = std::move(coarser);
    n = n_coarser;
  }
  // Layers multiply the interface's points by their count: a few suffice
  // to reach every code path of the layered mesher.
  for (LayerOptions& layer : mesh.cells.layers)
    if (layer.distances.size() > kMaxLayers) layer.distances.resize(kMaxLayers);
  if (mesh.type == MeshType::boundary_first)
    for (int a = 0; a < 3; ++a) {
      const double floor = std::min(extent[a] / kMaxSplits, smallest_cell(mesh.cells, a));
      mesh.cells.min_size[a] = std::max(mesh.cells.min_size[a], floor);
    }
}

/// load_deck, validate, mesh (as app/pipeline.cpp's mesh_device does) and
/// verify, with the sizes bounded. Throws what those throw.
inline void deck_to_mesh(const std::string& path) {
  Deck deck = load_deck(path);
  deck.device.validate();
  // A file mesh reads another file the deck names: not this input's business.
  if (deck.mesh.type == MeshType::file) return;
  bound_sizes(deck.mesh, deck.device.bounds());
  if (deck.mesh.type == MeshType::boundary_first) {
    BoundaryFirstLog log;  // the boundary-first mesher verifies its own mesh
    build_boundary_first_mesh(deck.device, deck.mesh.cells, &log);
  } else {
    const Mesh mesh = build_tensor_mesh(deck.device, deck.mesh);
    MeshFlags flags;
    verify_mesh(mesh, &flags);
  }
}

}  // namespace tessera::fuzz
