// SPDX-License-Identifier: GPL-3.0-or-later
// build_plc: the "2.5D" PLC. All regions share one extrusion axis, so the
// structure is a stack of slabs (between consecutive region bounds along the
// axis) over one exact arrangement of every cross-section edge. Each (slab,
// face) cell has one region after priorities; the PLC is the walls between
// cells of different regions within a slab and the caps between slabs. It
// is conforming because walls follow arrangement edges and slab bounds,
// and caps are unions of arrangement faces.
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mesher/detail/extrusion.hpp"
#include "mesher/detail/planar_graph.hpp"
#include "mesher/detail/plc_caps.hpp"
#include "mesher/detail/slab_labels.hpp"
#include "mesher/detail/snap.hpp"
#include "mesher/detail/vec.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

namespace {

using detail::Extrusion;
using detail::PlanarGraph;
using detail::SlabLabels;

/// Maps cross-section points to 3D points at a level along the axis.
struct Lift {
  const Extrusion& extrusion;
  const PlanarGraph& graph;
  Vec3 operator()(int vertex, double level) const {
    Vec3 p{};
    p[extrusion.axis] = level;
    p[extrusion.uv[0]] = graph.vertices[vertex][0];
    p[extrusion.uv[1]] = graph.vertices[vertex][1];
    return p;
  }
  std::vector<Vec3> ring(const std::vector<int>& vertices, double level) const {
    std::vector<Vec3> out;
    for (int v : vertices) out.push_back((*this)(v, level));
    return out;
  }
  /// +1 if (u, v, axis) is right-handed, -1 otherwise (axis y: (x, z, y)):
  /// whether a counterclockwise (u, v) ring's normal points along +axis.
  int handedness() const {
    Vec3 eu{}, ev{};
    eu[extrusion.uv[0]] = 1;
    ev[extrusion.uv[1]] = 1;
    return vec::cross(eu, ev)[extrusion.axis] > 0 ? 1 : -1;
  }
};

std::array<int, 2> oriented(int first, int second, int handedness) {
  return handedness > 0 ? std::array<int, 2>{first, second} : std::array<int, 2>{second, first};
}

/// Walls: an edge, extruded over a slab, between cells of different regions.
void add_walls(const Lift& lift, const SlabLabels& labels, Plc& plc) {
  const PlanarGraph& graph = lift.graph;
  for (int slab = 0; slab < labels.n_slabs(); ++slab) {
    const double lo = labels.levels[slab], hi = labels.levels[slab + 1];
    for (int e = 0; e < graph.n_edges(); ++e) {
      const PlanarGraph::Halfedge& h = graph.halfedges[2 * e];
      const int left = labels.at(slab, h.face);
      const int right = labels.at(slab, graph.halfedges[2 * e + 1].face);
      if (left == right) continue;
      PlcPolygon wall;
      wall.vertices = {lift(h.source, lo), lift(h.target, lo), lift(h.target, hi),
                       lift(h.source, hi)};
      // In a right-handed frame this quad's normal points to the right of h.
      wall.regions = oriented(left, right, lift.handedness());
      plc.polygons.push_back(std::move(wall));
    }
  }
}

/// Caps: at every slab bound, the faces whose region changes across it.
void add_caps(const Lift& lift, const SlabLabels& labels, Plc& plc) {
  for (int level = 0; level < static_cast<int>(labels.levels.size()); ++level) {
    const double at = labels.levels[level];
    for (const detail::CapRings& rings : caps_at_level(lift.graph, labels, level)) {
      PlcPolygon cap;
      cap.vertices = lift.ring(rings.outer, at);
      for (const auto& hole : rings.holes) cap.holes.push_back(lift.ring(hole, at));
      cap.regions = oriented(rings.below, rings.above, lift.handedness());
      plc.polygons.push_back(std::move(cap));
    }
  }
}

void check_every_region_kept(const DeviceSpec& device, const SlabLabels& labels) {
  std::vector<char> kept(device.regions.size(), 0);
  for (int label : labels.labels)
    if (label >= 0) kept[label] = 1;
  for (size_t r = 0; r < device.regions.size(); ++r)
    if (!kept[r])
      throw GeometryError("region '" + device.regions[r].name +
                          "' is entirely covered by regions of higher priority (or of equal "
                          "priority later in the deck)");
}

std::string format_um(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

/// The regions whose edges end at vertex a or b, quoted, for messages.
std::string regions_at(const DeviceSpec& device, const PlanarGraph& graph, int a, int b) {
  std::set<int> near;
  for (int e = 0; e < graph.n_edges(); ++e) {
    const auto& h = graph.halfedges[2 * e];
    if (h.source == a || h.source == b || h.target == a || h.target == b)
      near.insert(graph.edge_polygons[e].begin(), graph.edge_polygons[e].end());
  }
  std::string names;
  for (int r : near) names += (names.empty() ? "'" : ", '") + device.regions[r].name + "'";
  return names;
}

/// Snapping removes the near misses of vertices; what it cannot remove
/// (three edges meeting almost, not exactly, at one point) leaves edges too
/// short to mesh, which are better refused than meshed.
void check_no_tiny_edge(const DeviceSpec& device, const Extrusion& extrusion,
                        const PlanarGraph& graph, double tol) {
  for (int e = 0; e < graph.n_edges(); ++e) {
    const auto& h = graph.halfedges[2 * e];
    const auto& a = graph.vertices[h.source];
    const auto& b = graph.vertices[h.target];
    if (std::hypot(b[0] - a[0], b[1] - a[1]) > tol) continue;
    const char u = char('x' + extrusion.uv[0]), v = char('x' + extrusion.uv[1]);
    throw GeometryError("regions " + regions_at(device, graph, h.source, h.target) +
                        " nearly, but not exactly, meet near " + u + " = " + format_um(a[0]) +
                        ", " + v + " = " + format_um(a[1]) +
                        ": edges there would be shorter than " + format_um(tol) +
                        " µm; make the shapes meet exactly or move them apart");
  }
}

}  // namespace

Plc build_plc(const DeviceSpec& device) {
  device.validate();
  Extrusion extrusion = detail::extrusion_of(device);
  const double tol = detail::snap_tolerance(extrusion);
  detail::snap_sections(extrusion, tol);
  std::vector<std::vector<std::array<double, 2>>> polygons;
  for (const detail::Section& s : extrusion.sections) polygons.push_back(s.polygon);
  const PlanarGraph graph = detail::arrange_polygons(polygons);
  check_no_tiny_edge(device, extrusion, graph, tol);
  const SlabLabels labels = detail::label_slabs(extrusion, graph);
  check_every_region_kept(device, labels);
  const Lift lift{extrusion, graph};
  Plc plc;
  add_walls(lift, labels, plc);
  add_caps(lift, labels, plc);
  return plc;
}

}  // namespace tessera
