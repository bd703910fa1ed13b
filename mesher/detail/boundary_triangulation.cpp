// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary triangulator's pipeline (triangulator.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "mesher/detail/forbidden_region.hpp"
#include "mesher/detail/triangulator.hpp"
#include "mesher/detail/wedges.hpp"

namespace tessera::detail {

using namespace vec;

BoundaryTriangulation Triangulator::run() {
  collect_edges();
  lines_.emplace(plc_, frames(), cells_.quantum());
  extrude_thin_films();
  find_sliver_ends();
  split_edges();
  find_wedges();
  repair_budget_ =
      std::max<long>(kMinRepairBudget, 2 * static_cast<long>(registry_.points().size()));
  for (size_t p = 0; p < plc_.polygons.size(); ++p)
    if (!follower_[p])
      for (const Vec3& x :
           interior_points(plc_.polygons[p], work_[p].frame, cells_, grid_, options_.edge_clearance,
                           *lines_, lines_->of_polygon(static_cast<int>(p))))
        work_[p].interior.push_back(quantized(x, cells_.quantum()));
  add_wedge_bands();
  add_requested();
  make_conforming();
  // Splits of a tip edge bring chain points without rows.
  for (int round = 0; round < kMaxLayerRounds && add_wedge_bands(); ++round) make_conforming();
  add_layers();
  emit();
  finish_stacks();
  return std::move(result_);
}

void Triangulator::extrude_thin_films() {
  all_layers_ = layers_;
  far_faces_.assign(layers_.size(), {});
  follower_.assign(plc_.polygons.size(), 0);
  follower_edge_.assign(edges_.size(), 0);
  strip_edge_.assign(edges_.size(), 0);
  const double max_thickness =
      kThinFilm * std::min({options_.max_size[0], options_.max_size[1], options_.max_size[2]});
  films_ = find_thin_films(plc_, frames(), semiconductor_, max_thickness);
  for (const std::vector<int>& bend : film_bends(plc_, films_)) {
    all_layers_.push_back(film_layer(films_, bend, semiconductor_.size()));
    far_faces_.emplace_back();
    for (int i : bend) far_faces_.back().push_back(films_[i].follower);
  }
  // The edges of the followers and of the strips take no cell splits,
  // but a strip's edge with a leader whose points are its own (not a
  // stacked film's, on the far face of the film under it): a strip of
  // one pair of a bent film can be a strip of another pair too.
  std::vector<char> strip(plc_.polygons.size(), 0), leader(plc_.polygons.size(), 0);
  for (const ThinFilm& film : films_) {
    follower_[film.follower] = 1;
    for (int q : film.strips) follower_[q] = strip[q] = 1;
  }
  for (const ThinFilm& film : films_)
    if (!follower_[film.leader]) leader[film.leader] = 1;
  for (size_t e = 0; e < edges_.size(); ++e) {
    const auto& on = edges_[e].polygons;
    const auto any = [&](const std::vector<char>& mask) {
      return std::any_of(on.begin(), on.end(), [&](int q) { return mask[q] != 0; });
    };
    const bool of_follower =
        std::any_of(on.begin(), on.end(), [&](int q) { return follower_[q] && !strip[q]; });
    if (of_follower || (any(strip) && !any(leader))) follower_edge_[e] = 1;
    strip_edge_[e] = !of_follower && any(strip) && !any(leader);
  }
  result_.films.assign(all_layers_.begin() + static_cast<long>(layers_.size()), all_layers_.end());
}

void Triangulator::split_edges() {
  // At a film's end on a slope (find_sliver_ends), no cell splits on the
  // slope's other edges, nor, near their ends, on the edges that leave the
  // film's end edge along its top or the foot along the face across: their
  // faces' only points there are the film-end row and the tip's row at
  // the film's edge.
  std::map<int, std::pair<int, double>> keep_out;  // edge -> (end, distance)
  const auto leaving = [&](int polygon, int from_edge, double distance) {
    const std::vector<int>& from = edges_[from_edge].chain;
    for (const auto& loop : work_[polygon].loops)
      for (const LoopEdge& le : loop) {
        if (le.edge == from_edge) continue;
        const std::vector<int>& c = edges_[le.edge].chain;
        for (int end : {from.front(), from.back()})
          if (c.front() == end || c.back() == end) keep_out[le.edge] = {end, distance};
      }
  };
  for (const SliverEnd& s : slivers_) {
    leaving(s.slope, s.edge, 1e300);
    leaving(s.top, s.edge, norm(s.offset));
    for (int q : edges_[s.foot].polygons)
      if (q != s.slope &&
          (plc_.polygons[q].regions[0] == s.across || plc_.polygons[q].regions[1] == s.across))
        leaving(q, s.foot, s.slope_length);
  }
  // At a sharp wedge one of whose faces is partly a thin film's strip
  // (make_tip), no cell splits on the other face's edges leaving the tip,
  // nearer than the tip's forced row (the strip's far edge) and the band
  // within half of it where rows give way to it: a split there has no row
  // beside it, and the sloped face's triangle from it to the next row's
  // point is obtuse (recessed LOCOS at 60 degrees: a cell plane crossing
  // the sidewall's cap edge 5.8 nm from the tip under a 10 nm foot, the
  // foot's cap edge not recovered and 4 tetrahedra beside it outside).
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (follower_edge_[e]) continue;
    const std::vector<int> on = edges_[e].polygons;
    for (size_t i = 0; i < on.size(); ++i)
      for (size_t j = i + 1; j < on.size(); ++j) {
        const std::optional<Wedge> w = make_tip(static_cast<int>(e), on[i], on[j]);
        if (!w || w->forced_row <= 0) continue;
        for (int f = 0; f < 2; ++f)
          if (follower_[w->faces[1 - f]] && !follower_[w->faces[f]])
            leaving(w->faces[f], static_cast<int>(e), 1.5 * w->forced_row);
      }
  }
  // Where a film's end leans over its leader (lean_rows), no cell splits
  // on the leader's edges leaving that end nearer than its last lean row:
  // a split there would be a point whose stack leaves the films (a cell
  // plane through a stacked film's top corner crosses them there).
  std::map<std::pair<int, int>, double> lean_out;  // (edge, end) -> distance
  for (const ThinFilm& film : films_)
    for (int strip : film.strips)
      for (size_t e = 0; e < edges_.size(); ++e) {
        const auto& on = edges_[e].polygons;
        if (std::count(on.begin(), on.end(), film.leader) == 0 ||
            std::count(on.begin(), on.end(), strip) == 0)
          continue;
        std::vector<double> rows = lean_rows(film, static_cast<int>(e), work_[strip].frame.normal);
        // And its rows under other films' corners in the strip's plane
        // (add_film_end): a split nearer than them would lie in the
        // spheres of the face between the corners (films_side_by_side seed
        // 23: the face missing).
        const double lean =
            lean_over_leader(film, work_[strip].frame.normal, into_polygon(film.leader, e));
        if (lean > 0 && !follower_[film.leader])
          for (double h : strip_corners(film, static_cast<int>(e), strip))
            rows.push_back(kPastRightAngle * lean * h);
        if (rows.empty()) continue;
        const double last = *std::max_element(rows.begin(), rows.end());
        const std::vector<int>& from = edges_[e].chain;
        for (const auto& loop : work_[film.leader].loops)
          for (const LoopEdge& le : loop) {
            if (le.edge == static_cast<int>(e)) continue;
            const std::vector<int>& c = edges_[le.edge].chain;
            for (int end : {from.front(), from.back()})
              if (c.front() == end || c.back() == end) {
                double& d = lean_out[{le.edge, end}];
                d = std::max(d, last);
              }
          }
      }
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (follower_edge_[e]) continue;
    int a = edges_[e].chain.front(), b = edges_[e].chain.back();
    double out = 0;
    if (const auto k = keep_out.find(static_cast<int>(e)); k != keep_out.end()) {
      out = k->second.second;
      if (k->second.first == b) std::swap(a, b);
    }
    const auto lean_at = [&](int end) {
      const auto k = lean_out.find({static_cast<int>(e), end});
      return k == lean_out.end() ? 0.0 : k->second;
    };
    out = std::max(out, lean_at(a));
    std::vector<int> chain = split_edge(a, b, cells_, grid_, options_.edge_clearance, registry_,
                                        *lines_, out, lean_at(b));
    if (a != edges_[e].chain.front()) std::reverse(chain.begin(), chain.end());
    edges_[e].chain = std::move(chain);
  }
}

void Triangulator::make_conforming() {
  make_gabriel();
  // Repair that cascades (a feature it cannot resolve) stops at a budget
  // of points instead of running on; verification then names the places.
  for (int pass = 0;
       pass < kMaxRepairPasses && result_.repair_points < repair_budget_ && repair_round(); ++pass)
    make_gabriel();
}

std::vector<PlaneFrame> Triangulator::frames() const {
  std::vector<PlaneFrame> out;
  for (const PolygonWork& w : work_) out.push_back(w.frame);
  return out;
}

double Triangulator::longest_subsegment(int edge) const {
  const std::vector<int>& chain = edges_[edge].chain;
  double longest = 0;
  for (size_t i = 0; i + 1 < chain.size(); ++i)
    longest = std::max(longest, norm(registry_.at(chain[i + 1]) - registry_.at(chain[i])));
  return longest;
}

double Triangulator::depth(int polygon, const Vec3& from, const Vec3& into) const {
  double d = 0;
  const PlcPolygon& p = plc_.polygons[polygon];
  for (const Vec3& v : p.vertices) d = std::max(d, dot(v - from, into));
  return d;
}

Vec3 Triangulator::into_polygon(int polygon, int edge) const {
  const std::vector<int>& chain = edges_[edge].chain;
  const Vec3 along = registry_.at(chain.back()) - registry_.at(chain.front());
  for (const auto& loop : work_[polygon].loops)
    for (const LoopEdge& le : loop)
      if (le.edge == edge)
        return normalized(cross(work_[polygon].frame.normal, le.reversed ? -1.0 * along : along));
  return {0, 0, 0};
}

bool Triangulator::lies_on(int polygon, const Vec3& p) const {
  const PolygonWork& w = work_[polygon];
  const double tol = 1e-9 * cells_.local_size(p);
  if (std::abs(w.frame.height(p)) > tol) return false;
  const auto loops = loops_in_plane(plc_.polygons[polygon], w.frame);
  const Point2 x = w.frame.to_plane(p);
  if (inside_with_clearance(x, loops, tol)) return true;
  for (const auto& loop : loops)
    for (size_t i = 0; i < loop.size(); ++i)
      if (tessera::distance_to_segment(x, loop[i], loop[(i + 1) % loop.size()]) <= tol) return true;
  return false;
}

double Triangulator::distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp(dot(p - a, b - a) / norm2(b - a), 0.0, 1.0);
  return norm(p - (a + t * (b - a)));
}

void Triangulator::make_gabriel() {
  for (int round = 0;; ++round) {
    if (round > kMaxRounds) {
      char where[96];
      std::snprintf(where, sizeof where, " (the last split near (%.6g, %.6g, %.6g) um)",
                    last_split_[0], last_split_[1], last_split_[2]);
      throw MeshError("the boundary triangulation did not become Gabriel after " +
                      std::to_string(kMaxRounds) + " rounds of edge splits" + where);
    }
    if (!refine_round()) break;
  }
}

Triangulator::Snapshot Triangulator::snapshot() const {
  Snapshot snap{registry_.points(), {}, {}};
  for (size_t p = 0; p < work_.size(); ++p) {
    const PolygonWork& w = work_[p];
    const int n_boundary = static_cast<int>(w.local_to_global.size() - w.interior.size());
    const int first = static_cast<int>(snap.points.size());
    snap.points.insert(snap.points.end(), w.interior.begin(), w.interior.end());
    auto global = [&](int local) {
      return local < n_boundary ? w.local_to_global[local] : first + local - n_boundary;
    };
    for (const auto& t : w.cdt.triangles) {
      snap.triangles.push_back({global(t[0]), global(t[1]), global(t[2])});
      snap.polygon.push_back(static_cast<int>(p));
    }
  }
  return snap;
}

bool Triangulator::repair_round() {
  const Snapshot snap = snapshot();
  const ForbiddenRegion spheres(snap.points, snap.triangles);
  std::set<int> encroached;
  for (const Vec3& p : snap.points)
    for (int t : spheres.triangles_containing(p)) encroached.insert(t);
  long unresolved = 0;
  const long refined = refine_triangles(snap, encroached, &unresolved);
  result_.repair_unresolved = unresolved;
  return refined > 0;
}

bool Triangulator::in_a_band(const Vec3& p) const {
  return std::any_of(wedges_.begin(), wedges_.end(), [&](const Wedge& w) {
    const std::vector<int>& chain = edges_[w.edge].chain;
    return !w.rows.empty() && distance_to_segment(p, registry_.at(chain.front()),
                                                  registry_.at(chain.back())) < band_reach(w);
  });
}

long Triangulator::refine_triangles(const Snapshot& snap, const std::set<int>& triangles,
                                    long* unresolved) {
  std::map<int, std::set<int>> splits;
  long refined = 0;
  for (int t : triangles) {
    const Tri& tri = snap.triangles[t];
    const Vec3 c = circumcenter(snap.points[tri[0]], snap.points[tri[1]], snap.points[tri[2]]);
    if (norm(snap.points[tri[0]] - c) < kSmallestRepair * cells_.local_size(c)) {
      if (unresolved) ++*unresolved;
      continue;
    }
    if (follower_[snap.polygon[t]]) continue;
    if (place_repair_point(work_[snap.polygon[t]], c, splits) != Placed::nothing) ++refined;
  }
  apply_splits(splits, result_.repair_points);
  return refined;
}

void Triangulator::add_requested() {
  std::vector<PolygonPoint> pending;
  for (const PolygonPoint& r : requested_)
    if (const auto on = onto_leader(r))
      pending.push_back({on->polygon, quantized(on->point, cells_.quantum())});
  for (int cascade = 0; cascade < kMaxRequestCascade && !pending.empty(); ++cascade) {
    std::map<int, std::set<int>> splits;
    std::vector<PolygonPoint> split_for;
    for (const PolygonPoint& r : pending)
      if (place_repair_point(work_[r.polygon], r.point, splits) == Placed::split)
        split_for.push_back(r);
    apply_splits(splits, result_.repair_points);
    pending = std::move(split_for);
  }
}

std::optional<PolygonPoint> Triangulator::onto_leader(PolygonPoint r) const {
  for (size_t n = 0; n <= films_.size() && follower_[r.polygon]; ++n) {
    const auto film = std::find_if(films_.begin(), films_.end(),
                                   [&](const ThinFilm& f) { return f.follower == r.polygon; });
    if (film == films_.end()) return std::nullopt;  // a strip: its points are the stacks'
    const PlaneFrame& leader = work_[film->leader].frame;
    r = {film->leader, r.point - leader.height(r.point) * leader.normal};
  }
  if (follower_[r.polygon] || !lies_on(r.polygon, r.point)) return std::nullopt;
  return r;
}

Triangulator::Placed Triangulator::place_repair_point(PolygonWork& w, const Vec3& p,
                                                      std::map<int, std::set<int>>& splits) {
  if (const auto segment = encroached_segment(w, p)) {
    if (strip_edge_[segment->first]) return Placed::nothing;
    splits[segment->first].insert(segment->second);
    return Placed::split;
  }
  w.interior.push_back(p);
  w.dirty = true;
  ++result_.repair_points;
  return Placed::point;
}

std::optional<std::pair<int, int>> Triangulator::encroached_segment(const PolygonWork& w,
                                                                    const Vec3& p) const {
  for (const auto& loop : w.loops)
    for (const LoopEdge& le : loop) {
      const std::vector<int>& chain = edges_[le.edge].chain;
      for (size_t i = 0; i + 1 < chain.size(); ++i) {
        const Vec3 &a = registry_.at(chain[i]), &b = registry_.at(chain[i + 1]);
        if (norm2(p - midpoint(a, b)) < 0.25 * norm2(b - a) * (1 - 1e-9))
          return std::make_pair(le.edge, static_cast<int>(i));
      }
    }
  return std::nullopt;
}

void Triangulator::apply_splits(const std::map<int, std::set<int>>& splits, long& counter) {
  for (const auto& [edge, positions] : splits) {
    std::vector<int>& chain = edges_[edge].chain;
    std::vector<int> refined;
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      refined.push_back(chain[i]);
      if (positions.count(static_cast<int>(i))) {
        last_split_ = split_point(edge, chain, i);
        refined.push_back(registry_.add(last_split_));
        ++counter;
      }
    }
    refined.push_back(chain.back());
    chain = std::move(refined);
    for (int p : edges_[edge].polygons) work_[p].dirty = true;
  }
}

Vec3 Triangulator::split_point(int edge, const std::vector<int>& chain, size_t i) const {
  const Vec3 &a = registry_.at(chain[i]), &b = registry_.at(chain[i + 1]);
  const bool at_front = i == 0 && acute_corner(edge, chain.front());
  const bool at_back = i + 2 == chain.size() && acute_corner(edge, chain.back());
  if (at_front == at_back) return midpoint(a, b);
  const Vec3& corner = at_front ? a : b;
  const Vec3& far = at_front ? b : a;
  const double length = norm(far - corner);
  const double shell = std::exp2(std::round(std::log2(0.5 * length)));
  return corner + (shell / length) * (far - corner);
}

bool Triangulator::acute_corner(int edge, int v) const {
  const auto direction = [&](int e) {
    const std::vector<int>& c = edges_[e].chain;
    const int other = c.front() == v ? c[1] : c[c.size() - 2];
    return normalized(registry_.at(other) - registry_.at(v));
  };
  const Vec3 mine = direction(edge);
  for (int q : edges_[edge].polygons)
    for (const auto& loop : work_[q].loops)
      for (const LoopEdge& le : loop) {
        const std::vector<int>& c = edges_[le.edge].chain;
        if (le.edge == edge || (c.front() != v && c.back() != v)) continue;
        if (dot(mine, direction(le.edge)) > 0.5) return true;
      }
  return false;
}

int Triangulator::edge_id(int a, int b) {
  const auto key = std::make_pair(std::min(a, b), std::max(a, b));
  const auto [it, added] = edge_index_.emplace(key, static_cast<int>(edges_.size()));
  if (added) edges_.push_back({{key.first, key.second}, {}});
  return it->second;
}

void Triangulator::collect_edges() {
  for (size_t p = 0; p < plc_.polygons.size(); ++p) {
    const PlcPolygon& poly = plc_.polygons[p];
    work_.push_back({PlaneFrame(poly), {}, {}, true, {}, {}});
    std::vector<const std::vector<Vec3>*> loops{&poly.vertices};
    for (const auto& h : poly.holes) loops.push_back(&h);
    for (const auto* loop : loops) {
      std::vector<LoopEdge> edges;
      for (size_t i = 0; i < loop->size(); ++i) {
        const int a = registry_.add((*loop)[i]), b = registry_.add((*loop)[(i + 1) % loop->size()]);
        const int e = edge_id(a, b);
        edges.push_back({e, a > b});
        edges_[e].polygons.push_back(static_cast<int>(p));
      }
      work_.back().loops.push_back(std::move(edges));
    }
  }
}

bool Triangulator::refine_round() {
  std::map<int, std::set<int>> splits;  // edge -> chain positions to split after
  bool changed = false;
  for (size_t p = 0; p < work_.size(); ++p) {
    PolygonWork& w = work_[p];
    if (!w.dirty) continue;
    w.dirty = false;
    drop_repeated_interior(w);
    std::vector<std::pair<int, int>> segment_edge;  // (edge, chain position)
    PolygonCdtInput input = cdt_input(w, segment_edge);
    w.cdt = triangulate_polygon(input);
    if (!w.cdt.crossings.empty()) {
      const Vec3 at = w.frame.from_plane(w.cdt.crossings.front());
      char where[160];
      std::snprintf(where, sizeof where,
                    "the boundary triangulation of PLC polygon %zu failed: its boundary "
                    "segments cross near (%.6g, %.6g, %.6g) um",
                    p, at[0], at[1], at[2]);
      throw MeshError(where);
    }
    std::set<Vec3> drop;
    const int n_boundary = static_cast<int>(w.local_to_global.size() - w.interior.size());
    for (const Encroachment& e : w.cdt.encroachments) {
      const auto [edge, position] = segment_edge[e.segment];
      if (e.point >= n_boundary && !wedge_points_.count(w.interior[e.point - n_boundary])) {
        drop.insert(w.interior[e.point - n_boundary]);
        if (follower_edge_[edge]) drop_inside_circle(w, edge, position, drop);
      } else if (!follower_edge_[edge]) {  // a film's follows its leader
        splits[edge].insert(position);
      }
    }
    drop_interior(w, [&](const Vec3& x) { return drop.count(x) > 0; });
    changed = changed || !drop.empty();
  }
  if (!splits.empty()) changed = true;
  apply_splits(splits, result_.gabriel_splits);
  return changed;
}

void Triangulator::drop_inside_circle(const PolygonWork& w, int edge, int position,
                                      std::set<Vec3>& drop) const {
  const std::vector<int>& chain = edges_[edge].chain;
  const Vec3 a = registry_.at(chain[position]), b = registry_.at(chain[position + 1]);
  const Vec3 centre = midpoint(a, b);
  const double r2 = 0.25 * norm2(b - a) * (1 - 1e-9);
  for (const Vec3& x : w.interior)
    if (!wedge_points_.count(x) && norm2(x - centre) < r2) drop.insert(x);
}

void Triangulator::drop_repeated_interior(PolygonWork& w) const {
  const double tol = kSamePoint * cells_.quantum();
  std::multimap<long long, Vec3> seen;  // by x in steps of tol
  const auto repeats = [&](const Vec3& x) {
    const long long key = std::llround(x[0] / tol);
    for (long long k = key - 1; k <= key + 1; ++k)
      for (auto [it, end] = seen.equal_range(k); it != end; ++it)
        if (norm2(it->second - x) <= tol * tol) return true;
    seen.emplace(key, x);
    return false;
  };
  for (const auto& loop : w.loops)
    for (const LoopEdge& le : loop)
      for (int v : edges_[le.edge].chain) repeats(registry_.at(v));
  std::vector<Vec3> kept;
  for (const Vec3& x : w.interior)
    if (!repeats(x)) kept.push_back(x);
  w.interior = std::move(kept);
}

PolygonCdtInput Triangulator::cdt_input(PolygonWork& w,
                                        std::vector<std::pair<int, int>>& segment_edge) {
  PolygonCdtInput input;
  std::map<int, int> local;
  w.local_to_global.clear();
  auto local_index = [&](int global) {
    const auto [it, added] = local.emplace(global, static_cast<int>(w.local_to_global.size()));
    if (added) {
      w.local_to_global.push_back(global);
      input.points.push_back(w.frame.to_plane(registry_.at(global)));
    }
    return it->second;
  };
  for (const auto& loop : w.loops)
    for (const LoopEdge& le : loop) {
      const std::vector<int>& chain = edges_[le.edge].chain;
      for (size_t i = 0; i + 1 < chain.size(); ++i) {
        input.segments.push_back({local_index(chain[i]), local_index(chain[i + 1])});
        segment_edge.push_back({le.edge, static_cast<int>(i)});
      }
    }
  for (const Vec3& p : w.interior) {
    w.local_to_global.push_back(-1);
    input.points.push_back(w.frame.to_plane(p));
  }
  return input;
}

void Triangulator::emit() {
  for (size_t p = 0; p < work_.size(); ++p) {
    PolygonWork& w = work_[p];
    const size_t n_boundary = w.local_to_global.size() - w.interior.size();
    for (size_t i = 0; i < w.interior.size(); ++i)
      w.local_to_global[n_boundary + i] = registry_.add(w.interior[i]);
    for (const auto& t : w.cdt.triangles) {
      result_.triangles.push_back(
          {w.local_to_global[t[0]], w.local_to_global[t[1]], w.local_to_global[t[2]]});
      result_.triangle_polygon.push_back(static_cast<int>(p));
    }
  }
  result_.points = registry_.take();
  for (size_t p = 0; p < work_.size(); ++p) {
    const int line = lines_->of_polygon(static_cast<int>(p));
    result_.polygon_plane.push_back(line >= 0 ? line : static_cast<int>(work_.size() + p));
  }
}

BoundaryTriangulation triangulate_boundary(const Plc& plc, const CellTree& cells,
                                           const CellOptions& options,
                                           const std::vector<LayeredInterface>& layers,
                                           const std::vector<bool>& semiconductor_region,
                                           const std::vector<PolygonPoint>& requested) {
  return Triangulator(plc, cells, options, layers, semiconductor_region, requested).run();
}

}  // namespace tessera::detail
