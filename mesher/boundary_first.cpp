// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary-first mesher (docs/design.md, "The mesher"; Tanaka, Notsu
// and Furukawa): PLC, cells, boundary triangulation first, forbidden region,
// Delaunay of all points without adding any, labelling by region.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "device/contracts.hpp"
#include "mesher/contracts.hpp"
#include "mesher/detail/boundary_triangulation.hpp"
#include "mesher/detail/cells.hpp"
#include "mesher/detail/centre_repair.hpp"
#include "mesher/detail/delaunay_3.hpp"
#include "mesher/detail/forbidden_region.hpp"
#include "mesher/detail/layer_report.hpp"
#include "mesher/detail/layers.hpp"
#include "mesher/detail/plane_frame.hpp"
#include "mesher/detail/topology.hpp"
#include "mesher/detail/vec.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

namespace {

class StageClock {
 public:
  explicit StageClock(MeshTimings* timings) : timings_(timings) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    // Stages that run once per repair round add up.
    if (timings_) (*timings_)[stage] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  MeshTimings* timings_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// Cell apexes that become interior points: inside the device, not on the
/// boundary or a layer, outside the forbidden region.
std::vector<Vec3> interior_points(const DeviceSpec& device, const detail::CellTree& cells,
                                  const detail::BoundaryTriangulation& boundary,
                                  const detail::ForbiddenRegion& forbidden) {
  std::set<Vec3> taken(boundary.points.begin(), boundary.points.end());
  taken.insert(boundary.layer_points.begin(), boundary.layer_points.end());
  std::vector<Vec3> out;
  for (const Vec3& p : cells.apexes()) {
    if (taken.count(p) || forbidden.contains(p)) continue;
    if (device.region_at(p) < 0) continue;
    out.push_back(p);
  }
  return out;
}

/// Whether all four vertices lie on one plane of the PLC (`planes_at`:
/// per boundary point, the planes of its polygons): a tetrahedron that is
/// flat in exact arithmetic, which rounding can leave in a dent of the
/// convex hull along an oblique outer face (its points are on the plane
/// only to the last bit).
bool on_one_plane(const Tet& t, const std::vector<std::vector<int>>& polygons_at) {
  if (static_cast<size_t>(*std::max_element(t.begin(), t.end())) >= polygons_at.size())
    return false;  // a vertex off the boundary
  for (int p : polygons_at[t[0]]) {
    bool all = true;
    for (int k = 1; k < 4 && all; ++k)
      all = std::binary_search(polygons_at[t[k]].begin(), polygons_at[t[k]].end(), p);
    if (all) return true;
  }
  return false;
}

/// Each tetrahedron takes the region at its centroid; those outside the
/// device (its convex hull may be larger) and those flat on a polygon are
/// dropped.
void label_tetrahedra(const DeviceSpec& device, const std::vector<Tet>& tets,
                      const std::vector<std::vector<int>>& polygons_at, Mesh& mesh) {
  using namespace vec;
  for (Tet t : tets) {
    if (on_one_plane(t, polygons_at)) continue;
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]],
               &d = mesh.points[t[3]];
    const int region = device.region_at(0.25 * (a + b + c + d));
    if (region < 0) continue;
    // Positive as the Mesh promises, decided exactly: a sliver's volume in
    // floating point may have either sign.
    if (exact_orientation(a, b, c, d) < 0) std::swap(t[1], t[2]);
    mesh.tets.push_back(t);
    mesh.tet_region.push_back(region);
  }
}

/// Tie-breaking weights for the tetrahedralization (delaunay_3.hpp): 0 for
/// interior points, w on axis-aligned boundary faces, 2w on oblique ones,
/// with w far below any squared spacing (1e-20 of the squared extent).
std::vector<double> tie_weights(const DeviceSpec& device, const Plc& plc,
                                const detail::BoundaryTriangulation& boundary, size_t n_points) {
  const Box extent = device.bounds();
  const double w = 1e-20 * vec::norm2(vec::operator-(extent.hi, extent.lo));
  std::vector<double> oblique(plc.polygons.size());
  for (size_t p = 0; p < plc.polygons.size(); ++p) {
    oblique[p] = detail::PlaneFrame(plc.polygons[p]).axis >= 0 ? 1 : 2;
  }
  std::vector<double> weights(n_points, 0.0);
  for (size_t t = 0; t < boundary.triangles.size(); ++t)
    for (int v : boundary.triangles[t])
      weights[v] = std::max(weights[v], w * oblique[boundary.triangle_polygon[t]]);
  return weights;
}

/// The structure's planes, and the deck's per-axis lines where given (one
/// within rounding of a structure plane is that plane).
std::array<std::vector<double>, 3> root_lines(const DeviceSpec& device,
                                              const CellOptions& options) {
  std::array<std::vector<double>, 3> lines = detail::structure_lines(device);
  for (int a = 0; a < 3; ++a) {
    if (!options.grid[a]) continue;
    const double lo = lines[a].front(), hi = lines[a].back(), tol = 1e-9 * (hi - lo);
    std::vector<double> merged = lines[a];
    for (double x : axis_lines(lo, hi, lines[a], *options.grid[a])) {
      const auto it = std::lower_bound(lines[a].begin(), lines[a].end(), x - tol);
      if (it == lines[a].end() || *it > x + tol) merged.push_back(x);
    }
    std::sort(merged.begin(), merged.end());
    lines[a] = std::move(merged);
  }
  return lines;
}

/// Per point, the layer of the user's stacks it is in (films' stacks are
/// not layers); empty without layers.
std::vector<int> node_layers(const std::vector<Vec3>& points,
                             const detail::BoundaryTriangulation& boundary, size_t n_layered) {
  if (n_layered == 0) return {};
  std::map<Vec3, int> layer;
  for (const detail::LayerStack& s : boundary.stacks)
    if (s.interface < static_cast<int>(n_layered))
      for (size_t k = 0; k < s.points.size(); ++k)
        layer.emplace(s.points[k], static_cast<int>(k) + 1);
  std::vector<int> out(points.size(), 0);
  for (size_t v = 0; v < points.size(); ++v)
    if (const auto it = layer.find(points[v]); it != layer.end()) out[v] = it->second;
  return out;
}

// The coordinate lattice (vec::coordinate_quantum, a shift below 1e-15 of
// the extent): with the shapes, refinement boxes and PLC on it, every face
// lies exactly in its cell planes, and boundary points, layer offsets and
// their sums are all exact.

Box on_lattice(const Box& b, double q) {
  return {vec::quantized(b.lo, q), vec::quantized(b.hi, q)};
}

DeviceSpec on_lattice(DeviceSpec device, double q) {
  for (Region& r : device.regions) {
    r.box = on_lattice(r.box, q);
    if (!r.prism) continue;
    for (auto& v : r.prism->polygon) v = {vec::quantized(v[0], q), vec::quantized(v[1], q)};
    r.prism->from = vec::quantized(r.prism->from, q);
    r.prism->to = vec::quantized(r.prism->to, q);
  }
  return device;
}

/// So that a cell next to a refinement box does not overlap it by a rounding.
CellOptions on_lattice(CellOptions options, double q) {
  for (RefinementBox& r : options.refine) r.box = on_lattice(r.box, q);
  return options;
}

/// The PLC's own vertices (overlaps cut by priority make new ones).
void put_on_lattice(Plc& plc, double q) {
  for (PlcPolygon& p : plc.polygons) {
    for (Vec3& v : p.vertices) v = vec::quantized(v, q);
    for (auto& hole : p.holes)
      for (Vec3& v : hole) v = vec::quantized(v, q);
  }
}

/// What the stages after the cells make of one boundary triangulation.
struct Attempt {
  Mesh mesh;
  detail::BoundaryTriangulation boundary;
  MeshQuality quality;
  MeshFlags flags;
  long violations() const { return quality.violations(); }
};

/// The counts of one attempt, for CellOptions::debug_log.
std::string describe_attempt(const detail::CellTree& cells,
                             const detail::BoundaryTriangulation& boundary, size_t interior) {
  char text[400];
  std::snprintf(text, sizeof text,
                "boundary-first: %zu cells, %zu boundary points, %zu boundary triangles, %ld "
                "Gabriel splits, %ld polygon points dropped, %ld repair points (%ld triangles "
                "left encroached), %zu layer points inside + %ld on walls, %zu interior points",
                cells.leaves().size(), boundary.points.size(), boundary.triangles.size(),
                boundary.gabriel_splits, boundary.interior_points_dropped, boundary.repair_points,
                boundary.repair_unresolved, boundary.layer_points.size(),
                boundary.layer_points_on_boundary, interior);
  return text;
}

/// Boundary triangulation (with the points verification asked for), the
/// forbidden region, interior points, Delaunay and labelling.
Attempt mesh_from_boundary(const DeviceSpec& device, const Plc& plc, const detail::CellTree& cells,
                           const CellOptions& options,
                           const std::vector<detail::LayeredInterface>& layers,
                           const std::vector<bool>& semiconductor,
                           const std::vector<detail::PolygonPoint>& requested, StageClock& clock) {
  Attempt a;
  const detail::BoundaryTriangulation& boundary = a.boundary =
      detail::triangulate_boundary(plc, cells, options, layers, semiconductor, requested);
  clock.lap("boundary_triangulation");
  std::vector<detail::LayeredInterface> layered = layers;
  layered.insert(layered.end(), boundary.films.begin(), boundary.films.end());
  const detail::ForbiddenRegion forbidden(
      boundary.points, boundary.triangles,
      detail::layer_keep_out(boundary.points, boundary.triangles, boundary.triangle_polygon,
                             boundary.stacks, layered));
  const std::vector<Vec3> interior = interior_points(device, cells, boundary, forbidden);
  clock.lap("forbidden_region");
  if (options.debug_log) options.debug_log(describe_attempt(cells, boundary, interior.size()));
  Mesh& mesh = a.mesh;
  mesh.plc = plc;
  mesh.points = boundary.points;
  mesh.points.insert(mesh.points.end(), boundary.layer_points.begin(), boundary.layer_points.end());
  mesh.points.insert(mesh.points.end(), interior.begin(), interior.end());
  mesh.node_layer = node_layers(mesh.points, boundary, layers.size());
  const std::vector<Tet> tets = detail::delaunay_tetrahedra(
      mesh.points, tie_weights(device, plc, boundary, mesh.points.size()));
  clock.lap("delaunay");
  std::vector<int> triangle_plane;
  for (int p : boundary.triangle_polygon) triangle_plane.push_back(boundary.polygon_plane[p]);
  label_tetrahedra(
      device, tets,
      detail::polygons_at_points(boundary.points.size(), boundary.triangles, triangle_plane), mesh);
  detail::drop_unused_nodes(mesh);
  for (const Region& r : device.regions) mesh.regions.push_back({r.name, r.material});
  assign_contacts(device, mesh);
  clock.lap("labelling");
  a.quality = verify_mesh(mesh, &a.flags);
  clock.lap("self_check");
  return a;
}

/// Rounds of verification-driven repair (centre_repair.hpp) at most; the
/// attempt with the fewest violations is kept, so a round never makes the
/// mesh worse.
constexpr int kCentreRepairRounds = 6;

}  // namespace

Mesh build_boundary_first_mesh(const DeviceSpec& spec, const CellOptions& cell_options,
                               BoundaryFirstLog* log) {
  spec.validate();
  const double quantum = vec::coordinate_quantum(spec.bounds());
  const DeviceSpec device = on_lattice(spec, quantum);
  const CellOptions options = on_lattice(cell_options, quantum);
  StageClock clock(log ? &log->timings : nullptr);
  Plc plc = build_plc(device);
  put_on_lattice(plc, quantum);
  TESSERA_ASSERT(is_valid(plc), "step 1, the PLC: " + describe_problems(plc_problems(plc)));
  clock.lap("plc");
  const detail::CellTree cells(device, options, root_lines(device, options));
  TESSERA_ASSERT(is_valid(cells),
                 "step 2, the cells: " + describe_problems(cell_tree_problems(cells)));
  clock.lap("cells");
  const std::vector<detail::LayeredInterface> layers =
      detail::resolve_layers(device, plc, options.layers);
  std::vector<bool> semiconductor;
  for (size_t r = 0; r < device.regions.size(); ++r)
    semiconductor.push_back(device.material_of(static_cast<int>(r)).kind ==
                            MaterialKind::semiconductor);
  std::vector<detail::PolygonPoint> requested;
  std::optional<Attempt> best;
  for (int round = 0; round < kCentreRepairRounds; ++round) {
    Attempt a =
        mesh_from_boundary(device, plc, cells, options, layers, semiconductor, requested, clock);
    const std::vector<detail::PolygonPoint> more =
        a.violations() > 0 ? detail::centre_repair_points(a.mesh, a.boundary)
                           : std::vector<detail::PolygonPoint>{};
    if (options.debug_log)
      options.debug_log("centre repair round " + std::to_string(round) + ": " +
                        std::to_string(a.violations()) + " violations, " +
                        std::to_string(more.size()) + " points asked for");
    if (!best || a.violations() < best->violations()) best = std::move(a);
    // Points asked for before and asked for again did not change the mesh
    // (the triangulator dropped or could not place them: a point between
    // a film's end rows); another round would make the same mesh again.
    // Tilted layered films with 4 faces left outside took 20-30 s of six
    // identical rounds.
    const bool repeated = std::all_of(more.begin(), more.end(), [&](const auto& m) {
      return std::any_of(requested.begin(), requested.end(), [&](const auto& r) {
        return r.polygon == m.polygon && r.point == m.point;
      });
    });
    if (more.empty() || repeated) break;
    requested.insert(requested.end(), more.begin(), more.end());
  }
  std::vector<LayerReport> reports = detail::layer_reports(layers, best->boundary);
  detail::require_full_stacks(options.layers, reports);
  if (log) {
    log->layers = std::move(reports);
    log->repair_points = best->boundary.repair_points;
    log->repair_unresolved = best->boundary.repair_unresolved;
    log->quality = best->quality;
    log->flags = std::move(best->flags);
  }
  TESSERA_ASSERT(is_valid(best->mesh),
                 "the mesh handed on: " + describe_problems(mesh_problems(best->mesh)));
  return std::move(best->mesh);
}

}  // namespace tessera
