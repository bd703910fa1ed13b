// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the layer stacks achieved, per layered interface (LayerReport), from
// the boundary triangulation's final stacks.
#include <vector>

#include "mesher/detail/boundary_triangulation.hpp"
#include "mesher/detail/layers.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Per user interface (films' stacks are not layers): layers requested and
/// achieved, the interface triangles on their full stack, cut short and
/// given up, where and why, and the first layer's distance along the
/// normal, measured on the points placed.
std::vector<LayerReport> layer_reports(const std::vector<LayeredInterface>& layers,
                                       const BoundaryTriangulation& boundary);

/// Throws MeshError for the first interface that requires full stacks and
/// has a triangle short of one, naming it, the counts and where.
void require_full_stacks(const std::vector<LayerOptions>& options,
                         const std::vector<LayerReport>& reports);

}  // namespace tessera::detail
