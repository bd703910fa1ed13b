// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/boundary_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "mesher/detail/cell_points.hpp"
#include "mesher/detail/films.hpp"
#include "mesher/detail/forbidden_region.hpp"
#include "mesher/detail/plane_frame.hpp"
#include "mesher/detail/polygon_cdt.hpp"
#include "mesher/detail/wall.hpp"
#include "mesher/detail/wedges.hpp"

namespace tessera::detail {

namespace {

using namespace vec;

/// A PLC edge and its chain of points from one end to the other.
struct PlcEdge {
  std::vector<int> chain;
  std::vector<int> polygons;
};

/// One loop of a polygon: its edges, each with the direction it is walked.
struct LoopEdge {
  int edge = -1;
  bool reversed = false;
};

struct PolygonWork {
  PlaneFrame frame;
  std::vector<std::vector<LoopEdge>> loops;
  std::vector<Vec3> interior;
  bool dirty = true;
  PolygonCdt cdt;
  std::vector<int> local_to_global;  ///< of the last CDT's points
};

class Triangulator {
 public:
  Triangulator(const Plc& plc, const CellTree& cells, const CellOptions& options,
               const std::vector<LayeredInterface>& layers, std::vector<bool> semiconductor,
               const std::vector<PolygonPoint>& requested)
      : plc_(plc),
        requested_(requested),
        cells_(cells),
        options_(options),
        layers_(layers),
        semiconductor_(std::move(semiconductor)),
        grid_(grid_coordinates(cells)),
        registry_(cells.quantum()) {}

  BoundaryTriangulation run() {
    collect_edges();
    lines_.emplace(plc_, frames(), cells_.quantum());
    extrude_thin_films();
    split_edges();
    find_wedges();
    repair_budget_ =
        std::max<long>(kMinRepairBudget, 2 * static_cast<long>(registry_.points().size()));
    for (size_t p = 0; p < plc_.polygons.size(); ++p)
      if (!follower_[p])
        for (const Vec3& x : interior_points(plc_.polygons[p], work_[p].frame, cells_, grid_,
                                             options_.edge_clearance, *lines_,
                                             lines_->of_polygon(static_cast<int>(p))))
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

 private:
  static constexpr int kMaxRounds = 60;
  static constexpr int kMaxRepairPasses = 40;
  static constexpr int kMaxLayerRounds = 6;
  /// Splits in a row a point verification asked for may make.
  static constexpr int kMaxRequestCascade = 8;
  /// Points this many coordinate quanta apart (about 1e-9 of the device's
  /// extent) are one point.
  static constexpr double kSamePoint = 1 << 20;
  static constexpr long kMinRepairBudget = 2000;
  /// A film thinner than this fraction of the smallest maximum cell size
  /// is extruded from one face to the other.
  static constexpr double kThinFilm = 0.5;

  /// Thin oblique films become one-layer interfaces after the user's
  /// layers; their followers and strips take no cell points, and the
  /// follower's edges no cell splits (films.hpp).
  void extrude_thin_films() {
    all_layers_ = layers_;
    far_face_.assign(layers_.size(), -1);
    follower_.assign(plc_.polygons.size(), 0);
    follower_edge_.assign(edges_.size(), 0);
    const double max_thickness =
        kThinFilm * std::min({options_.max_size[0], options_.max_size[1], options_.max_size[2]});
    films_ = find_thin_films(plc_, frames(), semiconductor_, max_thickness);
    for (const ThinFilm& film : films_) {
      all_layers_.push_back(film_layer(film, semiconductor_.size()));
      far_face_.push_back(film.follower);
      follower_[film.follower] = 1;
      for (int strip : film.strips) follower_[strip] = 1;
      for (size_t e = 0; e < edges_.size(); ++e) {
        const auto& on = edges_[e].polygons;
        const bool of_follower = std::count(on.begin(), on.end(), film.follower) > 0;
        const bool of_leader = std::count(on.begin(), on.end(), film.leader) > 0;
        const bool of_strip = std::any_of(film.strips.begin(), film.strips.end(), [&](int q) {
          return std::count(on.begin(), on.end(), q) > 0;
        });
        if (of_follower || (of_strip && !of_leader)) follower_edge_[e] = 1;
      }
    }
    result_.films.assign(all_layers_.begin() + static_cast<long>(layers_.size()),
                         all_layers_.end());
  }

  void split_edges() {
    for (size_t e = 0; e < edges_.size(); ++e)
      if (!follower_edge_[e])
        edges_[e].chain = split_edge(edges_[e].chain.front(), edges_[e].chain.back(), cells_, grid_,
                                     options_.edge_clearance, registry_, *lines_);
  }

  void make_conforming() {
    make_gabriel();
    // Repair that cascades (a feature it cannot resolve) stops at a budget
    // of points instead of running on; verification then names the places.
    for (int pass = 0;
         pass < kMaxRepairPasses && result_.repair_points < repair_budget_ && repair_round();
         ++pass)
      make_gabriel();
  }

  std::vector<PlaneFrame> frames() const {
    std::vector<PlaneFrame> out;
    for (const PolygonWork& w : work_) out.push_back(w.frame);
    return out;
  }

  /// A tip edge and its rows (wedges.hpp), or a thin film's sheared end
  /// (one face: the second is -1).
  struct Wedge {
    int edge = -1;
    int region = -1;  ///< the wedge's; -1 for a film's end
    std::array<int, 2> faces{};
    std::array<Vec3, 2> into{};
    std::vector<double> rows;
    std::array<double, 2> depth{};  ///< how far each face reaches from the edge
    /// A wedge's longest tip subsegment, angle (radians) and cell size, from
    /// which its rows follow (wedge_rows); zero for a film's end.
    std::array<double, 3> spacing{};
    /// Per row and face, the offset of its points from their tip point
    /// (set_row_offsets).
    std::vector<std::array<Vec3, 2>> offsets;
  };

  /// A point of a face's cap edge (an edge that leaves the tip's end along
  /// the rows): its distance from that end and its offset from it, exact on
  /// the lattice.
  struct CapSplit {
    int face = 0;  ///< 0 or 1, as in Wedge::faces
    double distance = 0;
    Vec3 offset{};
  };

  /// The edges where two faces of one region meet at a sharp angle (any
  /// pair of the edge's faces: a wedge tip that ends on a third face too).
  void find_wedges() {
    for (size_t e = 0; e < edges_.size(); ++e) {
      const PlcEdge& edge = edges_[e];
      if (follower_edge_[e]) continue;
      for (size_t i = 0; i < edge.polygons.size(); ++i)
        for (size_t j = i + 1; j < edge.polygons.size(); ++j)
          add_wedge(static_cast<int>(e), edge.polygons[i], edge.polygons[j]);
    }
    for (const ThinFilm& film : films_)
      for (int strip : film.strips) add_film_end(film, strip);
    for (const LayeredInterface& li : layers_) add_layer_edges(li);
    fit_wedge_rows();
  }

  /// Where a thin film's side face (strip) is not at right angles to the
  /// film, the stacks at the leader's edge against it slide along the strip
  /// by thickness x tan(tilt), which shears the prisms of the leader's
  /// triangles at that edge, and their circumcentres leave the film unless
  /// those triangles are narrow. Measured on a 1.75 nm film whose end is
  /// tilted by 10 and 30 degrees: cells of 10 and 2.5 nm there, about
  /// thickness / tan(tilt), were the widest with all six checks zero. So
  /// the leader gets rows at power-of-two distances from that edge, from
  /// that width up to its cells.
  void add_film_end(const ThinFilm& film, int strip) {
    const Vec3 &n_leader = work_[film.leader].frame.normal, &n_strip = work_[strip].frame.normal;
    const double sine = std::abs(dot(n_leader, n_strip));
    if (sine < 1e-9) return;  // at right angles: no shear
    const double tangent = sine / std::sqrt(std::max(1e-300, 1 - sine * sine));
    for (size_t e = 0; e < edges_.size(); ++e) {
      const auto& on = edges_[e].polygons;
      if (std::count(on.begin(), on.end(), film.leader) == 0 ||
          std::count(on.begin(), on.end(), strip) == 0)
        continue;
      const Vec3& end = registry_.at(edges_[e].chain.front());
      const Vec3 into = into_polygon(film.leader, static_cast<int>(e));
      // Up to the spacing of the leader's points along the edge (its cells
      // are as thin as the film across it).
      const double spacing = longest_subsegment(static_cast<int>(e));
      const double lean = film.thickness * lean_over_leader(film, strip, into);
      const double first = std::exp2(std::floor(std::log2(film.thickness / tangent)));
      std::vector<double> rows;
      if (first < lean) {
        // The strip leans over the leader so far (above 35 degrees) that
        // the stacks of rows nearer the edge than `lean` would leave the
        // film. The first row goes where its stack meets the strip at the
        // film's top corner, which makes the end a prism over a right
        // triangle. (Below, a row there would be a sliver of the film.)
        for (double r = lean; r < spacing || rows.empty(); r *= 2) rows.push_back(r);
      } else {
        for (double r = first; r < spacing; r *= 2) rows.push_back(r);
      }
      if (rows.empty()) continue;
      // A face meeting the leader at an acute angle across it (the
      // silicon's end face under a film that rises towards it) takes the
      // same rows, else its triangles hold them in their spheres.
      Wedge band{static_cast<int>(e),
                 -1,
                 {film.leader, -1},
                 {into, Vec3{0, 0, 0}},
                 std::move(rows),
                 {depth(film.leader, end, into), 0},
                 {},
                 {}};
      for (int q : on) {
        if (q == film.leader || q == strip || follower_[q]) continue;
        const Vec3 into_q = into_polygon(q, static_cast<int>(e));
        const auto angle = sharp_wedge(plc_.polygons[film.leader], work_[film.leader].frame, into,
                                       plc_.polygons[q], work_[q].frame, into_q, 90 - 1e-6);
        if (!angle || angle->region == film.region) continue;
        band.region = angle->region;
        band.faces[1] = q;
        band.into[1] = into_q;
        band.depth[1] = depth(q, end, into_q);
      }
      wedges_.push_back(std::move(band));
    }
  }

  /// Where a layered face ends on a wall of its growth side (the channel's
  /// edge against the isolation beside it), the wall takes the stacks'
  /// points in rows a layer apart, while the face of the region across the
  /// wall that leaves the same edge (the isolation's top) has only its
  /// cells: its tetrahedra on the wall's thin rows then have faces whose
  /// circumcentres leave the region. That face gets the same rows, at the
  /// distances from the edge at which the stacks meet the wall.
  void add_layer_edges(const LayeredInterface& li) {
    const auto layered = [&](int q) {
      return std::find(li.polygons.begin(), li.polygons.end(), q) != li.polygons.end();
    };
    for (int face : li.polygons)
      for (const auto& loop : work_[face].loops)
        for (const LoopEdge& le : loop) {
          const std::vector<int>& on = edges_[le.edge].polygons;
          for (int wall : on) {
            if (wall == face || layered(wall) || !bounds_growth_side(plc_.polygons[wall], li))
              continue;
            const double slide = stack_slide(li, face, wall, le.edge);
            if (slide <= 0) continue;
            for (int across : on)
              if (faces_across_wall(li, wall, across) && !layered(across))
                add_layer_edge(li, le.edge, across, slide);
          }
        }
  }

  /// How far along the wall, from the edge, a stack rises by 1 along the
  /// layered face's normal: 1 for a wall at right angles to the face, else
  /// 0 (no rows).
  double stack_slide(const LayeredInterface& li, int face, int wall, int edge) const {
    const Vec3 into_face = into_polygon(face, edge), into_wall = into_polygon(wall, edge);
    const Vec3 mid =
        midpoint(registry_.at(edges_[edge].chain.front()), registry_.at(edges_[edge].chain.back()));
    const double h = 1e-3 * cells_.local_size(mid);
    Vec3 normal = work_[face].frame.normal;
    if (!li.in_growth_side(mid + h * into_face + h * normal)) normal = -1.0 * normal;
    const double rise = dot(into_wall, normal);
    // Only a wall at right angles to the face: beside a sloped wall the
    // stacks are sheared along it, and the rows across made the sloped
    // isolation's mesh worse (149 faces and tetrahedra outside, from 0).
    return rise > 1 - 1e-6 ? 1 : 0;
  }

  /// Whether `across` is a face, not in the wall's plane, of a region on
  /// the wall's far side from the growth side.
  bool faces_across_wall(const LayeredInterface& li, int wall, int across) const {
    if (across == wall || bounds_growth_side(plc_.polygons[across], li)) return false;
    if (std::abs(dot(work_[across].frame.normal, work_[wall].frame.normal)) > 1 - 1e-6)
      return false;
    for (int r : plc_.polygons[wall].regions)
      if (r >= 0 && !li.grows_into[r] &&
          (plc_.polygons[across].regions[0] == r || plc_.polygons[across].regions[1] == r))
        return true;
    return false;
  }

  void add_layer_edge(const LayeredInterface& li, int edge, int across, double slide) {
    std::vector<double> rows;
    for (double d : li.distances) rows.push_back(d * slide);
    const Vec3 into = into_polygon(across, edge);
    const Vec3& end = registry_.at(edges_[edge].chain.front());
    wedges_.push_back({edge,
                       -1,
                       {across, -1},
                       {into, Vec3{0, 0, 0}},
                       std::move(rows),
                       {depth(across, end, into), 0},
                       {},
                       {}});
  }

  /// Along the leader, from its edge with the strip, how far per unit
  /// thickness the stack of that edge sits when it slides along the strip:
  /// positive where the strip leans over the leader (the top corner lies
  /// over the leader's inside), negative where it overhangs.
  double lean_over_leader(const ThinFilm& film, int strip, const Vec3& into) const {
    const Vec3& n_strip = work_[strip].frame.normal;
    Vec3 n_film = work_[film.leader].frame.normal;
    if (dot(plc_.polygons[film.follower].vertices[0] - plc_.polygons[film.leader].vertices[0],
            n_film) < 0)
      n_film = -1.0 * n_film;
    const double across = dot(into, n_strip);
    return std::abs(across) < 1e-12 ? 0 : -dot(n_film, n_strip) / across;
  }

  void add_wedge(int e, int a, int b) {
    if (follower_[a] || follower_[b]) return;
    const PlcEdge& edge = edges_[e];
    const Vec3 into_a = into_polygon(a, e), into_b = into_polygon(b, e);
    const auto angle = sharp_wedge(plc_.polygons[a], work_[a].frame, into_a, plc_.polygons[b],
                                   work_[b].frame, into_b);
    if (!angle) return;
    const double longest = longest_subsegment(e);
    const Vec3& end = registry_.at(edge.chain.front());
    const Vec3 mid = midpoint(end, registry_.at(edge.chain.back()));
    wedges_.push_back({e,
                       angle->region,
                       {a, b},
                       {into_a, into_b},
                       {},
                       {depth(a, end, into_a), depth(b, end, into_b)},
                       {longest, angle->radians, cells_.local_size(mid)},
                       {}});
  }

  /// Rows run to half a cell short of a face's far side, or to 0.45 of its
  /// depth where a wedge at the far side has rows on it too. Measured on
  /// the stress set (37 of 50 well fitted) against rows within a third of
  /// the depth (35 of 50), which left the faces' unmirrored cell points
  /// where a short wedge is thinner than its cells.
  void fit_wedge_rows() {
    std::map<int, int> wedges_on;
    for (const Wedge& w : wedges_)
      for (int f : w.faces)
        if (f >= 0) ++wedges_on[f];
    std::vector<Wedge> kept;
    for (Wedge& w : wedges_) {
      const double cell = w.spacing[2];
      double reach = w.depth[0] + w.depth[1];
      for (int f = 0; f < 2; ++f)
        if (w.faces[f] >= 0)
          reach = std::min(reach,
                           wedges_on[w.faces[f]] > 1 ? 0.45 * w.depth[f] : w.depth[f] - 0.5 * cell);
      if (w.spacing[1] > 0) w.rows = wedge_rows(w.spacing[0], w.spacing[1], cell, reach);
      while (!w.rows.empty() && w.rows.back() > reach) w.rows.pop_back();
      // Faces too short for a row beyond the tip chain's spacing: the
      // chain is split as finely as a first row at a quarter of the reach,
      // and two rows go in (a film's end keeps its own rows).
      if (w.rows.empty() && w.region >= 0 && w.faces[1] >= 0) {
        const double first = std::exp2(std::floor(std::log2(reach / 2)));
        split_chain_finer(w.edge, first);
        w.rows = {first, 2 * first};
      }
      if (w.rows.empty()) continue;
      // A film's end, a layered wall, or a wedge alone on both its faces
      // (where two wedges share a face, their rows already meet there).
      const bool alone =
          wedges_on[w.faces[0]] == 1 && (w.faces[1] < 0 || wedges_on[w.faces[1]] == 1);
      const std::vector<CapSplit> splits =
          w.spacing[1] == 0 || alone ? cap_splits(w) : std::vector<CapSplit>{};
      if (!splits.empty()) add_cap_splits_as_rows(w, splits);
      set_row_offsets(w, splits);
      kept.push_back(std::move(w));
      if (kept.back().faces[1] >= 0) mirror_end_chains(kept.back());
    }
    wedges_ = std::move(kept);
  }

  /// Splits each subsegment of the edge's chain longer than `longest` into
  /// equal parts no longer than it.
  void split_chain_finer(int edge, double longest) {
    std::vector<int>& chain = edges_[edge].chain;
    std::vector<int> refined{chain.front()};
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      const Vec3 a = registry_.at(chain[i]), b = registry_.at(chain[i + 1]);
      const int parts = static_cast<int>(std::ceil(norm(b - a) / longest * (1 - 1e-9)));
      for (int k = 1; k < parts; ++k)
        refined.push_back(
            registry_.add(quantized(a + (double(k) / parts) * (b - a), cells_.quantum())));
      refined.push_back(chain[i + 1]);
    }
    if (refined.size() == chain.size()) return;
    chain = std::move(refined);
    for (int p : edges_[edge].polygons) work_[p].dirty = true;
  }

  /// Where the tip edge ends on an end cap, the two faces' edges that leave
  /// it along the rows (the cap's edges) get the same cell splits inside
  /// the band: each takes the other's distances from the end, but for one
  /// within 5% of a split of its own (a cell plane crossing both edges near
  /// one distance), which would leave a subsegment far shorter than its
  /// neighbours, held in the spheres of the cap's triangles (4 faces
  /// outside on the oxide wedge at 24 degrees).
  void mirror_end_chains(const Wedge& w) {
    const std::vector<int> tip = edges_[w.edge].chain;
    const double reach = 1.5 * w.rows.back();
    for (int end : {tip.front(), tip.back()}) {
      const Vec3 from = registry_.at(end);
      const std::array<int, 2> edge{end_edge(w, 0, end), end_edge(w, 1, end)};
      if (edge[0] < 0 || edge[1] < 0) continue;
      std::array<std::vector<double>, 2> distances;
      for (int f = 0; f < 2; ++f)
        for (int c : edges_[edge[f]].chain)
          if (const double d = norm(registry_.at(c) - from); d > 0 && d < reach)
            distances[f].push_back(d);
      const double tol = 1e-9 * cells_.local_size(from);
      std::set<int> walls;
      for (int f = 0; f < 2; ++f)
        for (double d : distances[1 - f]) {
          const auto& mine = distances[f];
          if (std::any_of(mine.begin(), mine.end(),
                          [&](double m) { return std::abs(m - d) <= std::max(tol, 0.05 * d); }))
            continue;
          place_on_boundary(from + quantized(d * w.into[f], cells_.quantum()), {w.faces[f]}, walls);
        }
    }
  }

  /// The edge of face f that leaves tip point `end` along the rows, or -1.
  int end_edge(const Wedge& w, int f, int end) const {
    for (const auto& loop : work_[w.faces[f]].loops)
      for (const LoopEdge& le : loop) {
        const std::vector<int>& chain = edges_[le.edge].chain;
        if (le.edge == w.edge || (chain.front() != end && chain.back() != end)) continue;
        const Vec3 other = registry_.at(chain.front() == end ? chain.back() : chain.front());
        if (dot(normalized(other - registry_.at(end)), w.into[f]) > 1 - 1e-9) return le.edge;
      }
    return -1;
  }

  double longest_subsegment(int edge) const {
    const std::vector<int>& chain = edges_[edge].chain;
    double longest = 0;
    for (size_t i = 0; i + 1 < chain.size(); ++i)
      longest = std::max(longest, norm(registry_.at(chain[i + 1]) - registry_.at(chain[i])));
    return longest;
  }

  /// How far the polygon reaches from a line through `from` along `into`.
  double depth(int polygon, const Vec3& from, const Vec3& into) const {
    double d = 0;
    const PlcPolygon& p = plc_.polygons[polygon];
    for (const Vec3& v : p.vertices) d = std::max(d, dot(v - from, into));
    return d;
  }

  /// The unit vector in the polygon's plane, at right angles to its edge,
  /// pointing into it: left of the edge as its loop walks it, the loops
  /// running counterclockwise about the frame's normal (holes clockwise).
  Vec3 into_polygon(int polygon, int edge) const {
    const std::vector<int>& chain = edges_[edge].chain;
    const Vec3 along = registry_.at(chain.back()) - registry_.at(chain.front());
    for (const auto& loop : work_[polygon].loops)
      for (const LoopEdge& le : loop)
        if (le.edge == edge)
          return normalized(cross(work_[polygon].frame.normal, le.reversed ? -1.0 * along : along));
    return {0, 0, 0};
  }

  /// Rows on both faces of every wedge beside each tip chain point that has
  /// none yet, as far as both faces reach; the faces' own points in the
  /// band are dropped. Returns whether any row was added.
  bool add_wedge_bands() {
    bool added = false;
    std::set<int> walls;  // not used: the bands are cleared below
    for (size_t k = 0; k < wedges_.size(); ++k) {
      const Wedge& w = wedges_[k];
      const std::vector<int> chain = edges_[w.edge].chain;
      for (int v : chain) {
        if (!banded_.insert({static_cast<int>(k), v}).second) continue;
        const Vec3& base = registry_.at(v);
        for (const auto& offset : w.offsets) {
          std::vector<std::pair<Vec3, int>> row;
          for (int f = 0; f < 2; ++f)
            if (w.faces[f] >= 0) row.push_back({base + offset[f], w.faces[f]});
          if (!std::all_of(row.begin(), row.end(),
                           [&](const auto& x) { return lies_on(x.second, x.first); }))
            break;  // a face ends
          for (const auto& [p, face] : row)
            if (const auto where = place_on_boundary(p, {face}, walls))
              wedge_points_.insert(*where);
          added = true;
        }
      }
    }
    if (added) clear_wedge_bands();
    return added;
  }

  /// A band of a film's end or of a face across a layered wall has rows
  /// that ignore the cell splits of its faces' cap edges (the edges that
  /// leave the band's edge at its ends). A split between two rows makes an
  /// obtuse triangle with the next row's point inside the face, and in a
  /// film's prism over it the diagonal face from the obtuse corner has its
  /// circumcentre outside the film. So the splits become rows, as far as
  /// the band is cleared; a row near a split gives way to it. Measured on
  /// the stress set: 49 of 50 well fitted, against 37 of 50 without (45
  /// with film ends alone; on the oxide wedge in silicon, wedges sharing a
  /// face with the silicon sliver's failed at 20-41 degrees with it).
  void add_cap_splits_as_rows(Wedge& w, const std::vector<CapSplit>& cap) const {
    std::vector<double> all;
    for (const CapSplit& c : cap) all.push_back(c.distance);
    std::sort(all.begin(), all.end());
    // As far as the band is cleared (1.5 times the last row), which grows
    // with the splits taken.
    double last = w.rows.back();
    std::vector<double> splits;
    for (double d : all) {
      if (d >= 1.5 * last) break;
      splits.push_back(d);
      last = std::max(last, d);
    }
    // The splits stay (other faces share the cap edges); a row within a
    // quarter of its distance of one gives way to it.
    std::vector<double> rows = splits;
    for (double r : w.rows)
      if (std::none_of(splits.begin(), splits.end(),
                       [&](double d) { return std::abs(d - r) < 0.25 * r; }))
        rows.push_back(r);
    std::sort(rows.begin(), rows.end());
    w.rows.clear();
    for (double r : rows)
      if (w.rows.empty() || r > w.rows.back() * (1 + 1e-9)) w.rows.push_back(r);
  }

  /// The chain points of the faces' cap edges at both ends of the tip (the
  /// far end first), but the tip's own ends.
  std::vector<CapSplit> cap_splits(const Wedge& w) const {
    const std::vector<int>& tip = edges_[w.edge].chain;
    std::vector<CapSplit> out;
    for (int f = 0; f < 2; ++f)
      for (int end : {tip.back(), tip.front()}) {
        const int edge = w.faces[f] >= 0 ? end_edge(w, f, end) : -1;
        if (edge < 0) continue;
        const Vec3 from = registry_.at(end);
        for (int c : edges_[edge].chain)
          if (const Vec3 offset = registry_.at(c) - from; norm(offset) > 0)
            out.push_back({f, norm(offset), offset});
      }
    return out;
  }

  /// Each row's offsets along the faces: a row through a cap split takes
  /// the split's own offset, exact on the lattice, else the rounded row
  /// distance along `into`. Rounded from the distance, a split's offset
  /// would miss it by a rounding, so the row's points would not be on one
  /// line, and the four points of two rows beside the cap not on one plane:
  /// a sliver on the face, dropped as flat, leaves a hole in the film.
  void set_row_offsets(Wedge& w, const std::vector<CapSplit>& splits) const {
    w.offsets.assign(w.rows.size(), {});
    for (size_t k = 0; k < w.rows.size(); ++k)
      for (int f = 0; f < 2; ++f) {
        w.offsets[k][f] = quantized(w.rows[k] * w.into[f], cells_.quantum());
        for (const CapSplit& c : splits)
          if (c.face == f && std::abs(c.distance - w.rows[k]) <= 1e-9 * w.rows[k])
            w.offsets[k][f] = c.offset;
      }
  }

  /// Whether p lies on the polygon: in its plane, inside it or on its edges.
  bool lies_on(int polygon, const Vec3& p) const {
    const PolygonWork& w = work_[polygon];
    const double tol = 1e-9 * cells_.local_size(p);
    if (std::abs(w.frame.height(p)) > tol) return false;
    const auto loops = loops_in_plane(plc_.polygons[polygon], w.frame);
    const Point2 x = w.frame.to_plane(p);
    if (inside_with_clearance(x, loops, tol)) return true;
    for (const auto& loop : loops)
      for (size_t i = 0; i < loop.size(); ++i)
        if (tessera::distance_to_segment(x, loop[i], loop[(i + 1) % loop.size()]) <= tol)
          return true;
    return false;
  }

  /// Drops the cell points within 1.5 times the last row's distance of a
  /// tip edge from its two faces and from the faces of its region at the
  /// edge's ends (the wedge's end caps).
  void clear_wedge_bands() {
    for (const Wedge& w : wedges_) {
      const Vec3 &a = registry_.at(edges_[w.edge].chain.front()),
                 &b = registry_.at(edges_[w.edge].chain.back());
      const double reach = 1.5 * w.rows.back();
      for (size_t p = 0; p < work_.size(); ++p) {
        const PlcPolygon& poly = plc_.polygons[p];
        const bool face = static_cast<int>(p) == w.faces[0] || static_cast<int>(p) == w.faces[1];
        const bool cap = w.region >= 0 &&
                         (poly.regions[0] == w.region || poly.regions[1] == w.region) &&
                         std::any_of(poly.vertices.begin(), poly.vertices.end(),
                                     [&](const Vec3& v) { return v == a || v == b; });
        if (!face && !cap) continue;
        drop_interior(work_[p], [&](const Vec3& x) {
          return !wedge_points_.count(x) && !placed_at_.count(x) &&
                 distance_to_segment(x, a, b) < reach;
        });
      }
    }
  }

  static double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const double t = std::clamp(dot(p - a, b - a) / norm2(b - a), 0.0, 1.0);
    return norm(p - (a + t * (b - a)));
  }

  /// Places the stack points that lie on walls and wall edges, then makes
  /// the triangulation conforming again; repeated while new edge vertices
  /// (from Gabriel splits or repair) bring new stacks.
  void add_layers() {
    if (all_layers_.empty()) return;
    for (int round = 0; round < kMaxLayerRounds; ++round) {
      const Snapshot snap = snapshot();
      const auto at = polygons_at_points(snap.points.size(), snap.triangles, snap.polygon);
      std::vector<LayerStack> stacks =
          plan_stacks(plc_, frames(), snap.points, at, all_layers_, cells_.quantum());
      add_wedge_shells(at, stacks);
      std::set<int> walls;
      bool added = false;
      for (const LayerStack& s : stacks) {
        std::vector<int> targets = s.constraints;
        if (far_face_[s.interface] >= 0) targets.push_back(far_face_[s.interface]);
        if (targets.empty()) continue;  // a stack inside its region: placed after
        for (const Vec3& p : s.points) {
          if (placed_.count(p)) continue;
          const auto where = place_on_boundary(p, targets, walls);
          if (!where) break;
          placed_.emplace(p, *where);
          placed_at_.insert(*where);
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

  /// Where a stack runs down a wall Q and, across Q, another face R of the
  /// same region meets Q at an acute angle (the isolation oxide's top
  /// corner beside a sloped wall), R gets the stack's points mirrored at
  /// the same distances from the edge: concentric shells, so that the
  /// wedge's triangles pair a row of Q with a row of R and keep their
  /// circumcentres inside the wedge.
  void add_wedge_shells(const std::vector<std::vector<int>>& polygons_at,
                        std::vector<LayerStack>& stacks) const {
    std::vector<char> layered(plc_.polygons.size(), 0);
    for (const LayeredInterface& li : layers_)
      for (int p : li.polygons) layered[p] = 1;
    std::vector<LayerStack> shells;
    for (const LayerStack& s : stacks) {
      if (s.constraints.size() != 1 || s.points.empty()) continue;
      if (s.interface >= static_cast<int>(layers_.size())) continue;  // a film's
      const int q = s.constraints[0];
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
        if (!contains_point(r, s.base + 1e-6 * cells_.local_size(s.base) * down_r)) continue;
        LayerStack shell{s.vertex, s.interface, s.base, down_r, s.normal, {r}, {}};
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

  static bool shares_region(const PlcPolygon& a, const PlcPolygon& b) {
    for (int r : a.regions)
      if (r >= 0 && (b.regions[0] == r || b.regions[1] == r)) return true;
    return false;
  }

  bool contains_point(int polygon, const Vec3& p) const {
    const PolygonWork& w = work_[polygon];
    return inside_with_clearance(w.frame.to_plane(p),
                                 loops_in_plane(plc_.polygons[polygon], w.frame), 0);
  }

  /// Adds a stack point to the target polygon whose plane it lies in
  /// (strictly inside it), or to the chain of a target's edge it lies on,
  /// snapped exactly onto that plane or edge; where it went, or nothing if
  /// it is on neither (the stack has left its walls).
  std::optional<Vec3> place_on_boundary(const Vec3& p, const std::vector<int>& targets,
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
      for (int c : e.chain)
        if (norm2(registry_.at(c) - p) <= tol * tol) return registry_.at(c);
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

  /// p exactly on an axis-aligned polygon's plane (its quantized
  /// coordinate); on an oblique one p stays where the stack put it, an
  /// exact translate of its base.
  Vec3 snap_onto_polygon(Vec3 p, int polygon) const {
    const PlaneFrame& f = work_[polygon].frame;
    if (f.axis >= 0) p[f.axis] = quantized(f.origin[f.axis], cells_.quantum());
    return p;
  }

  /// p exactly on the coordinates that segment ab keeps fixed.
  static Vec3 snap_onto_segment(Vec3 p, const Vec3& a, const Vec3& b) {
    for (int k = 0; k < 3; ++k)
      if (a[k] == b[k]) p[k] = a[k];
    return p;
  }

  /// Drops a wall's own (cell) points inside the band that its stacks
  /// sweep: the quadrilaterals between neighbouring stacks along each
  /// chain, widened by a third of the last layer's thickness.
  void clear_layer_bands(const std::vector<LayerStack>& stacks, const std::set<int>& walls) {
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
            bands.push_back(
                {{w.frame.to_plane(sa.base), w.frame.to_plane(sb.base),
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

  /// Drops the polygon's interior points for which `drop` holds, counted
  /// in the result; the polygon is triangulated again if any went.
  template <class Drop>
  void drop_interior(PolygonWork& w, Drop drop) {
    std::vector<Vec3> kept;
    for (const Vec3& x : w.interior)
      if (!drop(x)) kept.push_back(x);
    if (kept.size() == w.interior.size()) return;
    result_.interior_points_dropped += static_cast<long>(w.interior.size() - kept.size());
    w.interior = std::move(kept);
    w.dirty = true;
  }

  /// The final stacks, each cut at its first point that is not in the
  /// boundary triangulation (for a wall point) or that lies outside the
  /// growth side or inside a boundary triangle's diametral sphere (for an
  /// interior point).
  void finish_stacks() {
    if (all_layers_.empty()) return;
    std::vector<LayerStack> stacks = plan_stacks(
        plc_, frames(), result_.points,
        polygons_at_points(result_.points.size(), result_.triangles, result_.triangle_polygon),
        all_layers_, cells_.quantum());
    const std::set<Vec3> on_boundary(result_.points.begin(), result_.points.end());
    const ForbiddenRegion spheres(result_.points, result_.triangles);
    std::set<Vec3> inside;
    for (LayerStack& s : stacks) {
      const bool free = s.constraints.empty() && far_face_[s.interface] < 0;
      size_t fit = 0;
      for (; fit < s.points.size(); ++fit) {
        Vec3& p = s.points[fit];
        if (const auto it = placed_.find(p); it != placed_.end()) p = it->second;
        if (on_boundary.count(p)) {
          ++result_.layer_points_on_boundary;
          continue;
        }
        if (!free || !all_layers_[s.interface].in_growth_side(p) || spheres.contains(p)) break;
        inside.insert(p);
      }
      s.points.resize(fit);
    }
    result_.layer_points.assign(inside.begin(), inside.end());
    result_.stacks = std::move(stacks);
  }
  /// Repair stops refining a triangle whose circumradius is below this
  /// fraction of the local cell size; what is left is reported.
  static constexpr double kSmallestRepair = 1.0 / 64;

  void make_gabriel() {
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

  /// The current triangles over the registry's points followed by every
  /// polygon's interior points, and the polygon of each triangle.
  struct Snapshot {
    std::vector<Vec3> points;
    std::vector<Tri> triangles;
    std::vector<int> polygon;
  };

  Snapshot snapshot() const {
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

  /// Boundary repair (DESIGN.md, step 7): a boundary point strictly inside
  /// the diametral sphere of another polygon's triangle (faces meeting at an
  /// edge, an oblique wall beside an axis-aligned cap) can keep that
  /// triangle out of the Delaunay tetrahedralization. The triangle's
  /// circumcentre joins its polygon, or, where the centre would encroach a
  /// subsegment, that subsegment is split (Ruppert's rule). Returns whether
  /// anything was added.
  bool repair_round() {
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

  /// Places each triangle's circumcentre in its polygon (or splits the
  /// subsegment it encroaches), except in a follower (which follows its
  /// leader) and for a triangle already below the smallest repair size
  /// (counted in `unresolved`). Returns how many were refined.
  long refine_triangles(const Snapshot& snap, const std::set<int>& triangles,
                        long* unresolved = nullptr) {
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
      place_repair_point(work_[snap.polygon[t]], c, splits);
      ++refined;
    }
    apply_splits(splits, result_.repair_points);
    return refined;
  }

  /// A stack inside its region is cut at its first point in the forbidden
  /// region (finish_stacks). Where that point lies in the sphere of a
  /// boundary triangle, or of an edge opposite its obtuse angle (a coarse
  /// triangle of an end face just below the rows at which the stacks meet
  /// it), the triangle is refined instead, as repair refines a triangle
  /// that a boundary point encroaches. Returns whether anything was added.
  bool refine_under_free_stacks(const Snapshot& snap, const std::vector<LayerStack>& stacks) {
    std::vector<char> layered(plc_.polygons.size(), 0);
    for (const LayeredInterface& li : all_layers_)
      for (int q : li.polygons) layered[q] = 1;
    // Only a triangle of a face without layers, away from the stack's own
    // vertex: where layered faces meet at an edge, the stacks that cross
    // their neighbours' are cut by design (layers stopped or merged).
    const auto refinable = [&](int t, const LayerStack& s) {
      const Tri& tri = snap.triangles[t];
      return !layered[snap.polygon[t]] && std::count(tri.begin(), tri.end(), s.vertex) == 0;
    };
    const ForbiddenRegion spheres(snap.points, snap.triangles);
    std::set<int> encroached;
    for (const LayerStack& s : stacks) {
      if (!s.constraints.empty() || far_face_[s.interface] >= 0) continue;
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

  /// The points verification asked for, placed as repair places a
  /// triangle's circumcentre. A point that splits a subsegment instead is
  /// tried again on the split chain, until it is placed or splits no more:
  /// points asked for in later rounds of centre repair near one subsegment
  /// all split it once, so without this they add nothing and the repair
  /// stalls (the beak's 64-degree base corners of stress seed 29).
  void add_requested() {
    std::vector<PolygonPoint> pending;
    for (const PolygonPoint& r : requested_)
      if (!follower_[r.polygon])
        pending.push_back({r.polygon, quantized(r.point, cells_.quantum())});
    for (int cascade = 0; cascade < kMaxRequestCascade && !pending.empty(); ++cascade) {
      std::map<int, std::set<int>> splits;
      std::vector<PolygonPoint> split_for;
      for (const PolygonPoint& r : pending)
        if (!place_repair_point(work_[r.polygon], r.point, splits)) split_for.push_back(r);
      apply_splits(splits, result_.repair_points);
      pending = std::move(split_for);
    }
  }

  /// A repair point joins its polygon, or, where it lies in a subsegment's
  /// diametral circle, that subsegment is marked for splitting instead
  /// (Ruppert's rule). Returns whether the point joined.
  bool place_repair_point(PolygonWork& w, const Vec3& p, std::map<int, std::set<int>>& splits) {
    if (const auto segment = encroached_segment(w, p)) {
      splits[segment->first].insert(segment->second);
      return false;
    }
    w.interior.push_back(p);
    w.dirty = true;
    ++result_.repair_points;
    return true;
  }

  /// A subsegment of the polygon (edge, chain position) whose diametral
  /// circle holds p, if any.
  std::optional<std::pair<int, int>> encroached_segment(const PolygonWork& w, const Vec3& p) const {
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

  /// Splits the given subsegments (edge -> chain positions), in every
  /// polygon that shares them: at their midpoints, or on concentric shells
  /// where they touch an acute corner (split_point).
  void apply_splits(const std::map<int, std::set<int>>& splits, long& counter) {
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

  /// Where subsegment i of an edge's chain is split. Midpoint splitting
  /// of two segments that meet at an angle below 60 degrees never ends:
  /// each split leaves the neighbour's subsegment encroached. A subsegment
  /// that starts at such a corner is split at a power-of-two distance from
  /// the corner instead (Ruppert's concentric shells), so the subsegments
  /// on both sides of the corner come to equal lengths, and segments of
  /// equal length at any angle do not encroach each other.
  Vec3 split_point(int edge, const std::vector<int>& chain, size_t i) const {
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

  /// Whether the edge meets another edge of one of its polygons at PLC
  /// vertex v at an angle below 60 degrees.
  bool acute_corner(int edge, int v) const {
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

  int edge_id(int a, int b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    const auto [it, added] = edge_index_.emplace(key, static_cast<int>(edges_.size()));
    if (added) edges_.push_back({{key.first, key.second}, {}});
    return it->second;
  }

  void collect_edges() {
    for (size_t p = 0; p < plc_.polygons.size(); ++p) {
      const PlcPolygon& poly = plc_.polygons[p];
      work_.push_back({PlaneFrame(poly), {}, {}, true, {}, {}});
      std::vector<const std::vector<Vec3>*> loops{&poly.vertices};
      for (const auto& h : poly.holes) loops.push_back(&h);
      for (const auto* loop : loops) {
        std::vector<LoopEdge> edges;
        for (size_t i = 0; i < loop->size(); ++i) {
          const int a = registry_.add((*loop)[i]),
                    b = registry_.add((*loop)[(i + 1) % loop->size()]);
          const int e = edge_id(a, b);
          edges.push_back({e, a > b});
          edges_[e].polygons.push_back(static_cast<int>(p));
        }
        work_.back().loops.push_back(std::move(edges));
      }
    }
  }

  /// Triangulates every dirty polygon and applies the fixes it asks for.
  /// Returns whether anything changed.
  bool refine_round() {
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
        if (e.point >= n_boundary && !wedge_points_.count(w.interior[e.point - n_boundary]))
          drop.insert(w.interior[e.point - n_boundary]);
        else if (!follower_edge_[segment_edge[e.segment].first])  // a film's follows its leader
          splits[segment_edge[e.segment].first].insert(segment_edge[e.segment].second);
      }
      drop_interior(w, [&](const Vec3& x) { return drop.count(x) > 0; });
      changed = changed || !drop.empty();
    }
    if (!splits.empty()) changed = true;
    apply_splits(splits, result_.gabriel_splits);
    return changed;
  }

  /// Drops interior points within a rounding (a millionth of a cell at
  /// the finest) of an earlier one or of a chain point. Two triangles of a
  /// cocircular pair share their circumcentre, so repair can ask for one
  /// point twice; the CDT would keep both and make a triangle of zero area,
  /// whose circumcentre, asked for in the next round, can lie anywhere, off
  /// the polygon's plane too.
  void drop_repeated_interior(PolygonWork& w) const {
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

  /// The polygon's boundary chain points first, then its interior points.
  PolygonCdtInput cdt_input(PolygonWork& w, std::vector<std::pair<int, int>>& segment_edge) {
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

  void emit() {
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

  const Plc& plc_;
  const std::vector<PolygonPoint>& requested_;
  const CellTree& cells_;
  const CellOptions& options_;
  const std::vector<LayeredInterface>& layers_;
  const std::vector<bool> semiconductor_;  ///< per region
  const GridCoordinates grid_;
  std::map<Vec3, Vec3> placed_;  ///< stack points given to walls and edges: where they went
  std::set<Vec3> placed_at_;     ///< the places
  std::vector<LayeredInterface> all_layers_;  ///< the user's, then thin films'
  std::vector<int> far_face_;                 ///< per layer: a film's follower, else -1
  std::vector<char> follower_;                ///< per polygon: a film's follower or strip
  std::vector<char> follower_edge_;           ///< per edge: not split by cells (a film's)
  bool films_placed_ = false;
  std::vector<ThinFilm> films_;
  std::vector<Wedge> wedges_;
  std::set<std::pair<int, int>> banded_;   ///< (wedge, tip chain point) with rows
  std::set<Vec3> wedge_points_;            ///< the rows' points: never dropped
  std::optional<WallLines> lines_;         ///< once the polygons' frames exist
  long repair_budget_ = kMinRepairBudget;  ///< repair points allowed in all
  PointRegistry registry_;
  std::map<std::pair<int, int>, int> edge_index_;
  std::vector<PlcEdge> edges_;
  std::vector<PolygonWork> work_;
  Vec3 last_split_{};  ///< named when splitting does not end
  BoundaryTriangulation result_;
};

}  // namespace

BoundaryTriangulation triangulate_boundary(const Plc& plc, const CellTree& cells,
                                           const CellOptions& options,
                                           const std::vector<LayeredInterface>& layers,
                                           const std::vector<bool>& semiconductor_region,
                                           const std::vector<PolygonPoint>& requested) {
  return Triangulator(plc, cells, options, layers, semiconductor_region, requested).run();
}

}  // namespace tessera::detail
