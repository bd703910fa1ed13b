// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 4 of the boundary-first mesher: layered mesh along interfaces.
//
// Each vertex of a layered interface's boundary triangulation gets a stack
// of points, v + d_k m, one per layer distance d_k. m is the shortest
// vector that rises by 1 along the normal of every layered polygon at v
// (blended normals where layered faces meet: at a 90° edge the stack runs
// along the bisector, at distance d_k from both faces) and that stays in
// the plane of every other face of the growth side at v (the stack of an
// edge vertex slides down the side wall, whatever its slope). A stack
// point on such a wall is a boundary point of that wall, and one on an
// edge of two walls a point of that edge's chain: the triangulation of the
// wall is what the layers join.
//
// Why the prisms survive the tetrahedralization: over a 2D-Delaunay
// triangle, the lifted copies of its vertices form a right prism whose six
// vertices lie on one sphere, and every other lifted point is farther from
// its centre (its footprint lies outside the triangle's circumcircle). So
// the stack over a Delaunay triangulation is Delaunay, the interface
// triangles' spheres stay empty, and only interior points must keep out of
// the prisms' spheres and of the last layer's diametral spheres (the
// forbidden region moves to the last layer).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesher/detail/forbidden_region.hpp"
#include "mesher/detail/plane_frame.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// One LayerOptions, resolved against the device and its PLC.
struct LayeredInterface {
  std::string name;  ///< "a/b" as the deck named its sides
  std::string side;
  std::vector<double> distances;
  std::vector<char> grows_into;  ///< per region: on the growth side
  std::vector<int> polygons;     ///< PLC polygons of the interface
  /// Whether a point lies inside a region of the growth side.
  std::function<bool(const Vec3&)> in_growth_side;
};

/// Throws MeshError naming the option for a side that matches no region or
/// an interface with no polygon.
std::vector<LayeredInterface> resolve_layers(const DeviceSpec& device, const Plc& plc,
                                             const std::vector<LayerOptions>& layers);

/// Whether a region of the growth side lies on either side of the polygon.
bool bounds_growth_side(const PlcPolygon& polygon, const LayeredInterface& li);

/// A vertex's stack, before it is checked against the boundary.
struct LayerStack {
  int vertex = -1;     ///< boundary point index
  int interface = -1;  ///< index into the LayeredInterface list
  Vec3 base{};
  Vec3 direction{};              ///< m: a layer at distance d lies at base + d m
  Vec3 normal{};                 ///< a layered face's unit normal into the growth side
  std::vector<int> constraints;  ///< polygons the stack runs in; empty: inside the region
  std::vector<Vec3> points;      ///< layer 1, 2, ...; exactly on the constraint planes
  /// Why it has fewer points than layers, where it was cut or given up
  /// (finish_stacks); never no_direction, which is a vertex without a stack.
  std::optional<StackCutCause> cut;
};

/// The polygons each boundary point lies on (from the triangles).
std::vector<std::vector<int>> polygons_at_points(size_t n_points, const std::vector<Tri>& triangles,
                                                 const std::vector<int>& triangle_polygon);

/// Stacks for every vertex of the layered polygons' triangles. A vertex
/// whose faces leave no direction (more than three independent planes, or
/// planes that the normals contradict) gets no stack. Offsets are rounded
/// to `quantum` (vec::coordinate_quantum), so with the base on that lattice
/// too every stack point is an exact translate of its base.
std::vector<LayerStack> plan_stacks(const Plc& plc, const std::vector<PlaneFrame>& frames,
                                    const std::vector<Vec3>& points,
                                    const std::vector<std::vector<int>>& polygons_at,
                                    const std::vector<LayeredInterface>& interfaces,
                                    double quantum);

/// The prisms' spheres and the last layer's diametral spheres over every
/// layered triangle whose three vertices have stacks (as deep as the
/// shallowest of the three).
std::vector<KeepOut> layer_keep_out(const std::vector<Vec3>& points,
                                    const std::vector<Tri>& triangles,
                                    const std::vector<int>& triangle_polygon,
                                    const std::vector<LayerStack>& stacks,
                                    const std::vector<LayeredInterface>& interfaces);

}  // namespace tessera::detail
