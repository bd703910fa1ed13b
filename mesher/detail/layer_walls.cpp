// SPDX-License-Identifier: GPL-3.0-or-later
// Layer stacks placed on the walls and edges they run along, the walls'
// bands cleared for them, and the final stacks cut (triangulator.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mesher/detail/forbidden_region.hpp"
#include "mesher/detail/triangulator.hpp"

namespace tessera::detail {

using namespace vec;

void Triangulator::add_layers() {
  if (all_layers_.empty()) return;
  for (int round = 0; round < kMaxLayerRounds; ++round) {
    const Snapshot snap = snapshot();
    const auto at = polygons_at_points(snap.points.size(), snap.triangles, snap.polygon);
    std::vector<LayerStack> stacks =
        plan_stacks(plc_, frames(), snap.points, at, all_layers_, cells_.quantum());
    give_up_at_sliver_feet(stacks, registry_.points());
    give_up_leaning_stacks(stacks);
    add_wedge_shells(at, stacks);
    std::set<int> walls;
    bool added = false;
    for (const LayerStack& s : stacks) {
      if (runs_inside(s)) continue;  // placed after
      std::vector<int> targets = s.constraints;
      const std::vector<int>& far = far_faces_[s.interface];
      targets.insert(targets.end(), far.begin(), far.end());
      for (const Vec3& p : s.points) {
        if (placed_.count(p)) continue;
        const auto where = place_on_boundary(p, targets, walls);
        if (!where) break;
        placed_.emplace(p, *where);
        placed_at_.insert(*where);
        // A stacked film's end row, placed before the stacks that split
        // its far face's edges there: kept though it encroaches them yet.
        if (end_rows_.count(s.base)) {
          end_rows_.insert(*where);
          wedge_points_.insert(*where);
        }
        added = true;
      }
    }
    films_placed_ = true;
    if (std::getenv("TESSERA_MESH_DEBUG"))
      std::fprintf(stderr, "layers round %d: %zu stacks, %zu placed, %ld repair points so far\n",
                   round, stacks.size(), placed_.size(), result_.repair_points);
    if (!added && !refine_under_free_stacks(snap, stacks)) return;
    clear_layer_bands(stacks, walls);
    make_conforming();
  }
}

void Triangulator::add_wedge_shells(const std::vector<std::vector<int>>& polygons_at,
                                    std::vector<LayerStack>& stacks) const {
  const std::vector<char> layered = layered_polygons(layers_);
  std::vector<LayerStack> shells;
  for (const LayerStack& s : stacks) {
    if (s.constraints.empty() || s.constraints.size() > 2 || s.points.empty()) continue;
    if (s.interface >= static_cast<int>(layers_.size())) continue;  // a film's
    const int q = sliding_face(s);
    if (q < 0) continue;
    const Vec3 along = normalized(cross(s.normal, work_[q].frame.normal));
    const Vec3 down_q = normalized(s.direction);
    for (int r : polygons_at[s.vertex]) {
      if (r == q || layered[r] || bounds_growth_side(plc_.polygons[r], layers_[s.interface]))
        continue;
      if (!shares_region(plc_.polygons[q], plc_.polygons[r])) continue;
      const PlaneFrame& f = work_[r].frame;
      if (std::abs(dot(f.normal, along)) > 1e-9) continue;
      Vec3 down_r = normalized(cross(f.normal, along));
      if (dot(down_r, down_q) < 0) down_r = -1.0 * down_r;
      if (dot(down_r, down_q) < 1e-6) continue;  // 90° or more: no shells needed
      // At a cap's corner the shell runs along r's cap edge.
      const Vec3 first = s.base + 1e-6 * cells_.local_size(s.base) * down_r;
      if (s.constraints.size() == 1 ? !contains_point(r, first) : !lies_on(r, first)) continue;
      LayerStack shell{s.vertex, s.interface, s.base, down_r, s.normal, {r}, {}, {}};
      for (const Vec3& p : s.points) {
        Vec3 x = s.base + quantized(norm(p - s.base) * down_r, cells_.quantum());
        if (f.axis >= 0) x[f.axis] = s.base[f.axis];
        shell.points.push_back(x);
      }
      shells.push_back(std::move(shell));
    }
  }
  stacks.insert(stacks.end(), shells.begin(), shells.end());
}

int Triangulator::sliding_face(const LayerStack& s) const {
  if (s.constraints.size() == 1) return s.constraints[0];
  // At the end of the edge the stack slides down a wall and along a cap
  // across the edge: the wall is the face whose edge with the layered face
  // the cap crosses at right angles.
  for (int k = 0; k < 2; ++k) {
    const int q = s.constraints[k], cap = s.constraints[1 - k];
    const Vec3 along = cross(s.normal, work_[q].frame.normal);
    if (norm(along) < 1e-9) continue;
    if (norm(cross(normalized(along), work_[cap].frame.normal)) < 1e-9) return q;
  }
  return -1;
}

bool Triangulator::shares_region(const PlcPolygon& a, const PlcPolygon& b) {
  for (int r : a.regions)
    if (r >= 0 && (b.regions[0] == r || b.regions[1] == r)) return true;
  return false;
}

bool Triangulator::contains_point(int polygon, const Vec3& p) const {
  const PolygonWork& w = work_[polygon];
  return inside_with_clearance(w.frame.to_plane(p), loops_in_plane(plc_.polygons[polygon], w.frame),
                               0);
}

std::optional<Vec3> Triangulator::place_on_boundary(const Vec3& p, const std::vector<int>& targets,
                                                    std::set<int>& walls) {
  const double tol = 1e-9 * cells_.local_size(p);
  for (int q : targets) {
    PolygonWork& w = work_[q];
    if (std::abs(w.frame.height(p)) > tol) continue;
    const auto loops = loops_in_plane(plc_.polygons[q], w.frame);
    if (!inside_with_clearance(w.frame.to_plane(p), loops, tol)) continue;
    const Vec3 x = snap_onto_polygon(p, q);
    w.interior.push_back(x);
    w.dirty = true;
    walls.insert(q);
    return x;
  }
  for (PlcEdge& e : edges_) {
    if (!std::any_of(targets.begin(), targets.end(), [&](int q) {
          return std::find(e.polygons.begin(), e.polygons.end(), q) != e.polygons.end();
        }))
      continue;
    const Vec3 &a = registry_.at(e.chain.front()), &b = registry_.at(e.chain.back());
    // A point already on the chain there: nothing to add (a film's corner
    // stack on the follower's vertex, a row where a cell line crosses).
    for (size_t i = 0; i < e.chain.size(); ++i)
      if (norm2(registry_.at(e.chain[i]) - p) <= tol * tol)
        return take_chain_point(e, i, snap_onto_segment(p, a, b), walls);
    const double length2 = norm2(b - a), t = dot(p - a, b - a) / length2;
    if (!(t > 1e-12 && t < 1 - 1e-12)) continue;
    if (norm2(a + t * (b - a) - p) > tol * tol) continue;
    const Vec3 x = snap_onto_segment(p, a, b);
    const int index = registry_.add(x);
    if (std::find(e.chain.begin(), e.chain.end(), index) == e.chain.end()) {
      auto at = e.chain.begin() + 1;
      while (at + 1 < e.chain.end() && dot(registry_.at(*at) - a, b - a) / length2 < t) ++at;
      e.chain.insert(at, index);
      for (int q : e.polygons) work_[q].dirty = true;
    }
    walls.insert(e.polygons.begin(), e.polygons.end());
    return x;
  }
  return std::nullopt;
}

Vec3 Triangulator::take_chain_point(PlcEdge& e, size_t i, const Vec3& p, std::set<int>& walls) {
  const Vec3 there = registry_.at(e.chain[i]);
  walls.insert(e.polygons.begin(), e.polygons.end());
  if (there == p || i == 0 || i + 1 == e.chain.size() || placed_at_.count(there) ||
      wedge_points_.count(there))
    return there;
  // Moved, not replaced: the split is a registered boundary point, and a
  // second one a quantum away would be a point of the tetrahedralization.
  registry_.move(e.chain[i], p);
  for (int q : e.polygons) work_[q].dirty = true;
  return registry_.at(e.chain[i]);
}

Vec3 Triangulator::snap_onto_polygon(Vec3 p, int polygon) const {
  const PlaneFrame& f = work_[polygon].frame;
  if (f.axis >= 0) p[f.axis] = quantized(f.origin[f.axis], cells_.quantum());
  return p;
}

Vec3 Triangulator::snap_onto_segment(Vec3 p, const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k]) p[k] = a[k];
  return p;
}

void Triangulator::clear_layer_bands(const std::vector<LayerStack>& stacks,
                                     const std::set<int>& walls) {
  for (int q : walls) {
    PolygonWork& w = work_[q];
    std::map<int, const LayerStack*> stack_of;  // the stacks that run in q
    for (const LayerStack& s : stacks)
      if (!s.points.empty() &&
          std::find(s.constraints.begin(), s.constraints.end(), q) != s.constraints.end())
        stack_of[s.vertex] = &s;
    std::vector<std::pair<std::vector<Point2>, double>> bands;
    for (const auto& loop : w.loops)
      for (const LoopEdge& le : loop) {
        const std::vector<int>& chain = edges_[le.edge].chain;
        for (size_t i = 0; i + 1 < chain.size(); ++i) {
          const auto a = stack_of.find(chain[i]), b = stack_of.find(chain[i + 1]);
          if (a == stack_of.end() || b == stack_of.end()) continue;
          const LayerStack &sa = *a->second, &sb = *b->second;
          const size_t n = std::min(sa.points.size(), sb.points.size());
          const double last = norm(sa.points[n - 1] - (n > 1 ? sa.points[n - 2] : sa.base));
          bands.push_back({{w.frame.to_plane(sa.base), w.frame.to_plane(sb.base),
                            w.frame.to_plane(sb.points[n - 1]), w.frame.to_plane(sa.points[n - 1])},
                           last / 3});
        }
      }
    drop_interior(w, [&](const Vec3& p) {
      const Point2 x = w.frame.to_plane(p);
      return !placed_at_.count(p) && std::any_of(bands.begin(), bands.end(), [&](const auto& b) {
        return near_loop(x, b.first, b.second);
      });
    });
  }
}

void Triangulator::give_up_at_sliver_feet(std::vector<LayerStack>& stacks,
                                          const std::vector<Vec3>& points) const {
  if (slivers_.empty()) return;
  std::set<Vec3> feet;
  for (const SliverEnd& end : slivers_)
    for (int c : edges_[end.foot].chain) feet.insert(points[c]);
  for (LayerStack& s : stacks)
    if (feet.count(s.base)) {
      s.points.clear();
      s.cut = StackCutCause::sliver_foot;
    }
}

void Triangulator::finish_stacks() {
  if (all_layers_.empty()) return;
  std::vector<LayerStack> stacks = plan_stacks(
      plc_, frames(), result_.points,
      polygons_at_points(result_.points.size(), result_.triangles, result_.triangle_polygon),
      all_layers_, cells_.quantum());
  give_up_at_sliver_feet(stacks, result_.points);
  give_up_leaning_stacks(stacks);
  const std::set<Vec3> on_boundary(result_.points.begin(), result_.points.end());
  const ForbiddenRegion spheres(result_.points, result_.triangles);
  const std::vector<char> layered = layered_polygons(all_layers_);
  // What stopped a stack at p: a sphere held only by layered faces'
  // triangles is another face's stacks (where layered faces meet); any
  // other is a neighbouring unlayered face's.
  const auto cut_by_sphere = [&](const Vec3& p) {
    const std::vector<int> held = spheres.triangles_encroached(p);
    return !held.empty() && std::all_of(held.begin(), held.end(),
                                        [&](int t) { return layered[result_.triangle_polygon[t]]; })
               ? StackCutCause::meets_layers
               : StackCutCause::neighbour_sphere;
  };
  std::set<Vec3> inside;
  for (LayerStack& s : stacks) {
    const bool free = runs_inside(s);
    size_t fit = 0;
    for (; fit < s.points.size(); ++fit) {
      Vec3& p = s.points[fit];
      const auto placed = placed_.find(p);
      if (placed != placed_.end()) p = placed->second;
      if (on_boundary.count(p)) {
        ++result_.layer_points_on_boundary;
        continue;
      }
      if (!free)
        s.cut =
            placed != placed_.end() ? StackCutCause::dropped_from_wall : StackCutCause::leaves_wall;
      else if (!all_layers_[s.interface].in_growth_side(p))
        s.cut = StackCutCause::leaves_region;
      else if (spheres.contains(p))
        s.cut = cut_by_sphere(p);
      if (s.cut) break;
      inside.insert(p);
    }
    s.points.resize(fit);
  }
  result_.layer_points.assign(inside.begin(), inside.end());
  result_.stacks = std::move(stacks);
}

bool Triangulator::refine_under_free_stacks(const Snapshot& snap,
                                            const std::vector<LayerStack>& stacks) {
  const std::vector<char> layered = layered_polygons(all_layers_);
  // Only a triangle of a face without layers, away from the stack's own
  // vertex: where layered faces meet at an edge, the stacks that cross
  // their neighbours' are cut by design (layers stopped or merged).
  // Nor a triangle in a band of rows (a wedge's tip, a film's end): its
  // points encroach the band's faces, whose repair then puts points
  // between the rows, and the film's prisms over them leave the film (a
  // 22.7-degree tilt, 2.1 nm film: the fourth layer's stacks 3.9 nm from
  // the end, 1.8 nm from the silicon's end face, had 8 triangles of that
  // face refined; 56 tetrahedra and 176 faces outside, all in the film).
  // The stack is cut there instead.
  const auto refinable = [&](int t, const LayerStack& s) {
    const Tri& tri = snap.triangles[t];
    return !layered[snap.polygon[t]] && std::count(tri.begin(), tri.end(), s.vertex) == 0 &&
           std::none_of(tri.begin(), tri.end(), [&](int v) { return in_a_band(snap.points[v]); });
  };
  const ForbiddenRegion spheres(snap.points, snap.triangles);
  std::set<int> encroached;
  for (const LayerStack& s : stacks) {
    if (!runs_inside(s)) continue;
    for (const Vec3& p : s.points) {
      if (!all_layers_[s.interface].in_growth_side(p)) break;
      const std::vector<int> t = spheres.triangles_encroached(p);
      if (t.empty()) continue;
      if (std::all_of(t.begin(), t.end(), [&](int k) { return refinable(k, s); }))
        encroached.insert(t.begin(), t.end());
      break;
    }
  }
  return refine_triangles(snap, encroached) > 0;
}

void Triangulator::give_up_leaning_stacks(std::vector<LayerStack>& stacks) const {
  for (LayerStack& s : stacks) {
    if (s.constraints.empty() || s.points.empty()) continue;
    if (s.interface >= static_cast<int>(layers_.size())) continue;  // a film's
    const Vec3 lean = s.direction - dot(s.direction, s.normal) * s.normal;
    if (norm(lean) < 1e-6 * norm(s.direction)) continue;  // along the normal
    const Vec3 over = s.base + 1e-3 * cells_.local_size(s.base) * normalized(lean);
    // On the face or on its edges (a corner vertex's lean runs along the
    // face's edge with the side wall).
    for (int p : layers_[s.interface].polygons)
      if (lies_on(p, s.base) && lies_on(p, over)) {
        s.points.clear();
        s.cut = StackCutCause::leans_over_face;
        break;
      }
  }
}

bool Triangulator::runs_inside(const LayerStack& s) const {
  return s.constraints.empty() && far_faces_[s.interface].empty();
}

std::vector<char> Triangulator::layered_polygons(
    const std::vector<LayeredInterface>& interfaces) const {
  std::vector<char> out(plc_.polygons.size(), 0);
  for (const LayeredInterface& li : interfaces)
    for (int p : li.polygons) out[p] = 1;
  return out;
}

}  // namespace tessera::detail
