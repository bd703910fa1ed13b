// SPDX-License-Identifier: GPL-3.0-or-later
// Rows of points at wedge tips, at thin films' sheared ends and across
// layered walls (triangulator.hpp).
#include <algorithm>
#include <cmath>
#include <set>

#include "mesher/detail/triangulator.hpp"
#include "mesher/detail/wedges.hpp"

namespace tessera::detail {

using namespace vec;

void Triangulator::find_sliver_ends() {
  const double max_thickness =
      kThinFilm * std::min({options_.max_size[0], options_.max_size[1], options_.max_size[2]});
  const auto direction = [&](int e) {
    return normalized(registry_.at(edges_[e].chain.back()) - registry_.at(edges_[e].chain.front()));
  };
  const auto bounds_region = [&](int q, int r) {
    return plc_.polygons[q].regions[0] == r || plc_.polygons[q].regions[1] == r;
  };
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (follower_edge_[e]) continue;
    const std::vector<int>& on = edges_[e].polygons;
    for (int top : on)
      for (int slope : on) {
        if (top == slope || follower_[top] || follower_[slope]) continue;
        const int edge = static_cast<int>(e);
        const auto angle =
            sharp_wedge(plc_.polygons[top], work_[top].frame, into_polygon(top, edge),
                        plc_.polygons[slope], work_[slope].frame, into_polygon(slope, edge));
        if (!angle) continue;
        const int film = angle->region;
        const PlcPolygon& s = plc_.polygons[slope];
        const int across = s.regions[0] == film ? s.regions[1] : s.regions[0];
        if (across < 0) continue;
        // The slope's far edge, parallel to this one, and the film's
        // bottom face leaving it, parallel to the top and thin.
        for (const auto& loop : work_[slope].loops)
          for (const LoopEdge& le : loop) {
            if (le.edge == edge || norm(cross(direction(le.edge), direction(edge))) > 1e-9)
              continue;
            for (int bottom : edges_[le.edge].polygons) {
              if (bottom == slope || follower_[bottom] || !bounds_region(bottom, film)) continue;
              if (std::abs(dot(work_[bottom].frame.normal, work_[top].frame.normal)) < 1 - 1e-9)
                continue;
              const Vec3 from = registry_.at(edges_[edge].chain.front());
              const std::vector<int>& foot_chain = edges_[le.edge].chain;
              const Vec3 a = registry_.at(foot_chain.front()), b = registry_.at(foot_chain.back());
              const Vec3 foot = norm(a - from) < norm(b - from) ? a : b;
              const double thickness = std::abs(work_[top].frame.height(foot));
              if (!(thickness > 0 && thickness < max_thickness)) continue;
              SliverEnd end;
              end.edge = edge;
              end.top = top;
              end.slope = slope;
              end.bottom = bottom;
              end.foot = le.edge;
              end.film = film;
              end.across = across;
              end.slope_length =
                  distance_to_segment(foot, from, registry_.at(edges_[edge].chain.back()));
              const Vec3 dropped = quantized(
                  foot - work_[top].frame.height(foot) * work_[top].frame.normal, cells_.quantum());
              end.offset = dropped - from;
              for (int q : on)
                if (q != slope && q != top && bounds_region(q, across) &&
                    std::abs(dot(work_[q].frame.normal, work_[slope].frame.normal)) > 1 - 1e-9 &&
                    std::abs(work_[slope].frame.height(plc_.polygons[q].vertices.front())) <=
                        1e-9 * cells_.local_size(from))
                  end.beyond = q;
              slivers_.push_back(end);
            }
          }
      }
  }
  for (const SliverEnd& end : slivers_) {
    Wedge band = one_face_band(Wedge::Kind::film_end, end.edge, end.top, {norm(end.offset)});
    band.exact_offset = end.offset;
    wedges_.push_back(std::move(band));
  }
}

void Triangulator::find_wedges() {
  for (size_t e = 0; e < edges_.size(); ++e) {
    const PlcEdge& edge = edges_[e];
    if (follower_edge_[e]) continue;
    for (size_t i = 0; i < edge.polygons.size(); ++i)
      for (size_t j = i + 1; j < edge.polygons.size(); ++j)
        add_wedge(static_cast<int>(e), edge.polygons[i], edge.polygons[j]);
  }
  for (const ThinFilm& film : films_)
    for (int strip : film.strips)
      for (size_t e = 0; e < edges_.size(); ++e) {
        const auto& on = edges_[e].polygons;
        if (std::count(on.begin(), on.end(), film.leader) > 0 &&
            std::count(on.begin(), on.end(), strip) > 0)
          add_film_end(film, static_cast<int>(e), work_[strip].frame.normal, strip);
      }
  add_film_bends();
  for (const LayeredInterface& li : layers_) add_layer_edges(li);
  fit_wedge_rows();
}

void Triangulator::add_film_bends() {
  for (const std::vector<int>& bend : film_bends(plc_, films_))
    for (int i : bend)
      for (int j : bend) {
        if (i == j) continue;
        const ThinFilm &film = films_[i], &other = films_[j];
        for (size_t e = 0; e < edges_.size(); ++e) {
          const auto& on = edges_[e].polygons;
          if (std::count(on.begin(), on.end(), film.leader) == 0 ||
              std::count(on.begin(), on.end(), other.leader) == 0)
            continue;
          // The mitre: the plane through the edge half way between the
          // two faces, in which the edge's stacks run.
          const std::vector<int>& chain = edges_[e].chain;
          const Vec3 along = registry_.at(chain.back()) - registry_.at(chain.front());
          const Vec3 mitre = normalized(cross(along, into_film(film) + into_film(other)));
          add_film_end(film, static_cast<int>(e), mitre, other.leader);
        }
      }
}

namespace {

/// The thinnest film of a stack, from the films' tops.
double thinnest(const std::vector<double>& tops) {
  double t = tops.front();
  for (size_t k = 1; k < tops.size(); ++k) t = std::min(t, tops[k] - tops[k - 1]);
  return t;
}

}  // namespace

std::vector<double> Triangulator::film_tops(const ThinFilm& film) const {
  std::vector<double> tops{film.thickness};
  for (int far = film.follower; tops.size() <= films_.size();) {
    const auto above = std::find_if(films_.begin(), films_.end(), [&](const ThinFilm& f) {
      return f.leader == far && f.region != film.region;
    });
    if (above == films_.end()) break;
    tops.push_back(tops.back() + above->thickness);
    far = above->follower;
  }
  return tops;
}

double Triangulator::end_tangent(const ThinFilm& film, const Vec3& n_strip) const {
  const double sine = std::abs(dot(work_[film.leader].frame.normal, n_strip));
  return sine / std::sqrt(std::max(1e-300, 1 - sine * sine));
}

std::vector<double> Triangulator::lean_rows(const ThinFilm& film, int e,
                                            const Vec3& n_strip) const {
  const double tangent = end_tangent(film, n_strip);
  if (follower_[film.leader] || tangent < 1e-9) return {};
  const std::vector<double> tops = film_tops(film);
  const double lean = lean_over_leader(film, n_strip, into_polygon(film.leader, e));
  const double first = std::exp2(std::floor(std::log2(thinnest(tops) / tangent)));
  if (!(first < lean * tops.back())) return {};
  std::vector<double> rows;
  for (double top : tops) rows.push_back(lean * top);
  return rows;
}

void Triangulator::add_film_end(const ThinFilm& film, int e, const Vec3& n_strip, int strip) {
  // A film stacked on another has its leader's points from the stacks of
  // the film below (its rows too): rows of its own would be points the
  // film below does not have, and its prisms would not be prisms. The
  // film below takes rows for the whole stack (film_tops).
  if (follower_[film.leader]) return;
  const double tangent = end_tangent(film, n_strip);
  if (tangent < 1e-9) return;  // at right angles: no shear
  const auto& on = edges_[e].polygons;
  const Vec3& end = registry_.at(edges_[e].chain.front());
  const Vec3 into = into_polygon(film.leader, e);
  // Up to the spacing of the leader's points along the edge (its cells
  // are as thin as the film across it).
  const double spacing = longest_subsegment(e);
  const std::vector<double> tops = film_tops(film);
  double first = std::exp2(std::floor(std::log2(thinnest(tops) / tangent)));
  // Where the strip overhangs the leader, the films' top corners lie
  // beyond the edge, each by its top times the overhang: the prisms of a
  // film stacked on others, from that corner to the first row, are wider
  // by the overhang of the films below, and sheared by their own
  // thickness. The first row comes nearer, so that they are no wider than
  // that film's thickness over the tangent.
  const double overhang = -lean_over_leader(film, n_strip, into);
  for (size_t k = 1; k < tops.size() && overhang > 0; ++k) {
    const double room = (tops[k] - tops[k - 1]) / tangent - tops[k - 1] * overhang;
    if (room > 0) first = std::min(first, std::exp2(std::floor(std::log2(room))));
  }
  const bool at_strip = std::count(film.strips.begin(), film.strips.end(), strip) > 0;
  const std::vector<double> corners =
      at_strip ? strip_corners(film, e, strip) : std::vector<double>{};
  if (overhang > 0 && at_strip) add_overhang_rows(film, e, strip, into, tops, corners, first);
  std::vector<double> rows = lean_rows(film, e, n_strip);
  size_t kept = 1;
  if (!rows.empty()) {
    // The strip leans over the leader so far (above 35 degrees) that
    // the stacks of rows nearer the edge than `lean` would leave the
    // film. The first row goes where its stack meets the strip at the
    // film's top corner, which makes the end a prism over a right
    // triangle. (Below, a row there would be a sliver of the film.)
    // Under stacked films, a row where each film's stacks meet the strip
    // at its top corner: nearer, a row's stack would leave the films
    // above.
    kept = rows.size();
    for (double r = 2 * rows.back(); r < spacing; r *= 2) rows.push_back(r);
  } else {
    for (double r = first; r < spacing; r *= 2) rows.push_back(r);
  }
  if (overhang < 0) kept = add_corner_rows(rows, kept, corners, -overhang, film.thickness);
  if (rows.empty()) return;
  // A face meeting the leader at an acute angle across it (the
  // silicon's end face under a film that rises towards it) takes the
  // same rows, else its triangles hold them in their spheres.
  Wedge band = one_face_band(Wedge::Kind::film_end, e, film.leader, std::move(rows));
  band.kept_rows = kept;
  for (int q : on) {
    if (q == film.leader || q == strip || follower_[q]) continue;
    const Vec3 into_q = into_polygon(q, e);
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

std::vector<double> Triangulator::strip_corners(const ThinFilm& film, int e, int strip) const {
  const Vec3 n_strip = work_[strip].frame.normal, n_film = into_film(film);
  const Vec3 from = registry_.at(edges_[e].chain.front());
  const Vec3 along = normalized(registry_.at(edges_[e].chain.back()) - from);
  const auto coplanar = [&](int q) {
    return std::abs(dot(work_[q].frame.normal, n_strip)) > 1 - 1e-9 &&
           std::abs(work_[strip].frame.height(plc_.polygons[q].vertices.front())) <=
               1e-9 * film.thickness;
  };
  // The film's strips in the plane, and the polygons in it that share an
  // edge with them (the face from the film's corner to a thicker film's).
  std::set<int> in_plane;
  for (int q : film.strips)
    if (coplanar(q)) in_plane.insert(q);
  for (int q : std::set<int>(in_plane))
    for (const auto& loop : work_[q].loops)
      for (const LoopEdge& le : loop)
        for (int r : edges_[le.edge].polygons)
          if (coplanar(r)) in_plane.insert(r);
  // The films' own top corners (stacked films') have rows of their own
  // (lean_rows).
  const std::vector<double> tops = film_tops(film);
  std::vector<double> out;
  for (int q : in_plane) {
    for (const auto& loop : work_[q].loops)
      for (const LoopEdge& le : loop) {
        const std::vector<int>& chain = edges_[le.edge].chain;
        const Vec3 a = registry_.at(chain.front()), b = registry_.at(chain.back());
        if (norm(cross(normalized(b - a), along)) > 1e-9) continue;
        const double h = dot(a - from, n_film);
        const auto near = [&](double x) { return std::abs(x - h) <= 1e-6 * film.thickness; };
        if (h > 1e-6 * film.thickness && std::none_of(tops.begin(), tops.end(), near) &&
            std::none_of(out.begin(), out.end(), near))
          out.push_back(h);
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Triangulator::add_overhang_rows(const ThinFilm& film, int e, int strip, const Vec3& into,
                                     const std::vector<double>& tops,
                                     const std::vector<double>& corners, double first) {
  const Vec3 n_strip = work_[strip].frame.normal;
  const double tangent = end_tangent(film, n_strip);
  const double overhang = -lean_over_leader(film, n_strip, into);
  // Up the strip from the edge, rising by 1 along the film's normal: the
  // way the edge's stacks run, through every film's top corner.
  const Vec3 up = into_film(film) - overhang * into;
  // Another film's corner on the strip (two films meeting on a face, the
  // thinner one's top corner below this one's): a row on the far face
  // over it along the normal (kPastRightAngle beyond), so that the
  // triangle from that corner to the top corner is not obtuse; else its
  // circumcentre lies above the film (films_side_by_side seeds 1, 5:
  // 0.4-0.5 nm between the corners).
  for (double h : corners) {
    // Nothing over the top corner, nor where the first row's lifted point
    // makes a triangle with the two corners that is not obtuse.
    const double t = film.thickness;
    if (h > t || t - h >= (first + h * overhang) * overhang) continue;
    Wedge band;
    band.kind = Wedge::Kind::stacked_end;
    band.edge = e;
    band.faces = {film.follower, -1};
    const Vec3 over = h * up + (film.thickness - h) * into_film(film) +
                      (kPastRightAngle - 1) * (film.thickness - h) * tangent * into;
    band.rows = {norm(over)};
    band.offsets = {{quantized(over, cells_.quantum()), Vec3{0, 0, 0}}};
    wedges_.push_back(std::move(band));
  }
  const ThinFilm* below = &film;
  int below_strip = strip;
  for (size_t k = 1; k < tops.size() && below; ++k) {
    const double t = tops[k] - tops[k - 1], under = tops[k - 1] - (k > 1 ? tops[k - 2] : 0);
    const ThinFilm* above = nullptr;
    for (const ThinFilm& f : films_)
      if (f.leader == below->follower && f.region != below->region) above = &f;
    if (!above) break;
    // Within the width the upper film's sheared prisms may have, and so
    // that the row's foot lies on the strip of the film below.
    const double w = std::exp2(std::floor(std::log2(t / tangent)));
    const double room = t / tangent - tops[k - 1] * overhang;
    if (room <= 0 && w / tangent < (1 - 1e-6) * under && below_strip >= 0) {
      Wedge band;
      band.kind = Wedge::Kind::stacked_end;
      band.edge = e;
      band.faces = {below_strip, below->follower};
      const Vec3 on_top = tops[k - 1] * up + w * into;
      const Vec3 foot = (tops[k - 1] - w / tangent / kPastRightAngle) * up;
      band.rows = {norm(on_top)};
      band.offsets = {{quantized(foot, cells_.quantum()), quantized(on_top, cells_.quantum())}};
      wedges_.push_back(std::move(band));
    }
    // The next film's strip in the same plane, for the film above it.
    const Vec3 corner = registry_.at(edges_[e].chain.front()) + tops[k] * up;
    below_strip = -1;
    for (int q : above->strips)
      if (std::abs(dot(work_[q].frame.normal, n_strip)) > 1 - 1e-9 && lies_on(q, corner))
        below_strip = q;
    below = above;
  }
}

size_t Triangulator::add_corner_rows(std::vector<double>& rows, size_t kept,
                                     const std::vector<double>& corners, double lean,
                                     double thickness) {
  const auto first_beyond = [&](double d) {
    return std::upper_bound(rows.begin(), rows.end(), d * (1 + 1e-9));
  };
  const double kept_to = kept > 0 && kept <= rows.size() ? rows[kept - 1] : 0.0;
  std::vector<double> forced;
  for (double h : corners) {
    const double foot = lean * h;
    if (h < thickness) {
      // Below this film's top corner: a row under the corner where the
      // row beyond the corner's foot makes an obtuse triangle with it and
      // the edge (its circumcentre below the leader).
      const auto next = first_beyond(foot);
      if (next != rows.end() && *next > h * (lean + 1 / lean))
        forced.push_back(kPastRightAngle * foot);
    } else if (first_beyond(lean * thickness) != rows.end() &&
               *first_beyond(lean * thickness) < kPastRightAngle * foot) {
      // Above it: the rows between this film's corner and the corner's
      // foot lie in the spheres of the face between the corners; they
      // give way to a row at each corner.
      rows.erase(first_beyond(lean * thickness),
                 std::lower_bound(rows.begin(), rows.end(), kPastRightAngle * foot));
      forced.push_back(lean * thickness);
      forced.push_back(kPastRightAngle * foot);
    }
  }
  if (forced.empty()) return kept;
  const double last_kept = std::max(kept_to, *std::max_element(forced.begin(), forced.end()));
  rows.insert(rows.end(), forced.begin(), forced.end());
  std::sort(rows.begin(), rows.end());
  rows.erase(
      std::unique(rows.begin(), rows.end(), [](double a, double b) { return b <= a * (1 + 1e-9); }),
      rows.end());
  return static_cast<size_t>(first_beyond(last_kept) - rows.begin());
}

void Triangulator::add_layer_edges(const LayeredInterface& li) {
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
          if (!wall_at_right_angles(li, face, wall, le.edge)) continue;
          for (int across : on)
            if (faces_across_wall(li, wall, across) && !layered(across))
              add_layer_edge(li, le.edge, across);
        }
      }
}

bool Triangulator::wall_at_right_angles(const LayeredInterface& li, int face, int wall,
                                        int edge) const {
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
  return rise > 1 - 1e-6;
}

bool Triangulator::faces_across_wall(const LayeredInterface& li, int wall, int across) const {
  if (across == wall || bounds_growth_side(plc_.polygons[across], li)) return false;
  if (std::abs(dot(work_[across].frame.normal, work_[wall].frame.normal)) > 1 - 1e-6) return false;
  for (int r : plc_.polygons[wall].regions)
    if (r >= 0 && !li.grows_into[r] &&
        (plc_.polygons[across].regions[0] == r || plc_.polygons[across].regions[1] == r))
      return true;
  return false;
}

void Triangulator::add_layer_edge(const LayeredInterface& li, int edge, int across) {
  wedges_.push_back(one_face_band(Wedge::Kind::layered_wall, edge, across, li.distances));
}

Triangulator::Wedge Triangulator::one_face_band(Wedge::Kind kind, int edge, int face,
                                                std::vector<double> rows) const {
  Wedge w;
  w.kind = kind;
  w.edge = edge;
  w.faces = {face, -1};
  w.into = {into_polygon(face, edge), Vec3{0, 0, 0}};
  w.rows = std::move(rows);
  w.depth = {depth(face, registry_.at(edges_[edge].chain.front()), w.into[0]), 0};
  return w;
}

Vec3 Triangulator::into_film(const ThinFilm& film) const {
  const Vec3& n = work_[film.leader].frame.normal;
  return dot(plc_.polygons[film.follower].vertices[0] - plc_.polygons[film.leader].vertices[0], n) <
                 0
             ? -1.0 * n
             : n;
}

double Triangulator::lean_over_leader(const ThinFilm& film, const Vec3& n_strip,
                                      const Vec3& into) const {
  const Vec3 n_film = into_film(film);
  const double across = dot(into, n_strip);
  return std::abs(across) < 1e-12 ? 0 : -dot(n_film, n_strip) / across;
}

int Triangulator::strip_continued(int strip, int region) const {
  if (!follower_[strip]) return -1;
  const bool is_strip = std::any_of(films_.begin(), films_.end(), [&](const ThinFilm& f) {
    return std::find(f.strips.begin(), f.strips.end(), strip) != f.strips.end();
  });
  if (!is_strip) return -1;
  const PlaneFrame& fs = work_[strip].frame;
  for (const auto& loop : work_[strip].loops)
    for (const LoopEdge& le : loop)
      for (int q : edges_[le.edge].polygons) {
        if (q == strip || follower_[q]) continue;
        const PlcPolygon& p = plc_.polygons[q];
        if (p.regions[0] != region && p.regions[1] != region) continue;
        if (std::abs(dot(work_[q].frame.normal, fs.normal)) < 1 - 1e-9 ||
            std::abs(fs.height(p.vertices.front())) > 1e-9 * cells_.local_size(p.vertices.front()))
          continue;
        return q;
      }
  return -1;
}

void Triangulator::add_wedge(int e, int a, int b) {
  if (std::optional<Wedge> w = make_tip(e, a, b)) wedges_.push_back(std::move(*w));
}

std::optional<Triangulator::Wedge> Triangulator::make_tip(int e, int a, int b) const {
  // A film's strip lying on a face of the wedge's region (a gate oxide's
  // foot on the field oxide's top, at the field oxide's sharp corner
  // against a sloped sidewall) is that face: its rows go on the coplanar
  // face that continues the strip.
  std::array<int, 2> beyond{-1, -1};
  if (follower_[a] || follower_[b]) {
    if (follower_[a] && follower_[b]) return std::nullopt;
    const int f = follower_[a] ? 0 : 1;
    const int strip = f == 0 ? a : b;
    for (int region : plc_.polygons[strip].regions)
      if (region >= 0 && beyond[f] < 0) beyond[f] = strip_continued(strip, region);
    if (beyond[f] < 0) return std::nullopt;
  }
  const PlcEdge& edge = edges_[e];
  const Vec3 into_a = into_polygon(a, e), into_b = into_polygon(b, e);
  const auto angle = sharp_wedge(plc_.polygons[a], work_[a].frame, into_a, plc_.polygons[b],
                                 work_[b].frame, into_b);
  if (!angle) return std::nullopt;
  for (int f = 0; f < 2; ++f)
    if (beyond[f] >= 0) {
      const PlcPolygon& p = plc_.polygons[beyond[f]];
      if (p.regions[0] != angle->region && p.regions[1] != angle->region) return std::nullopt;
    }
  const SliverEnd* sliver = nullptr;
  for (const SliverEnd& s : slivers_)
    if (s.slope == a || s.slope == b) sliver = &s;
  // The film's own wedge at its end is the film-end row; the wedge across
  // the slope runs on past the film's edge.
  if (sliver && (angle->region == sliver->film || e != sliver->foot)) return std::nullopt;
  const double longest = longest_subsegment(e);
  const Vec3& end = registry_.at(edge.chain.front());
  const Vec3 mid = midpoint(end, registry_.at(edge.chain.back()));
  Wedge w;
  w.kind = Wedge::Kind::tip;
  w.edge = e;
  w.region = angle->region;
  w.faces = {a, b};
  w.into = {into_a, into_b};
  w.depth = {depth(a, end, into_a), depth(b, end, into_b)};
  for (int f = 0; f < 2; ++f)
    if (beyond[f] >= 0) {
      // The strip's points are the film's stacks, landing on its far edge:
      // the tip's first row is that edge, whose points those are, and rows
      // nearer the tip give way. A row on the strip itself (a first row
      // below the strip's width, where cells split finely along the tip,
      // as at a source's junction) is a point inside the film's prism over
      // its end: the wrapped gate oxide's foot on recessed LOCOS at 60
      // degrees, 5 nm thick, had a row 5.8 nm along its 10 nm strip, and
      // every tetrahedron between it and the far face had its circumcentre
      // 5 nm outside (216 tetrahedra, 432 faces).
      w.forced_row = depth(w.faces[f], end, w.into[f]);
      w.beyond[f] = beyond[f];
      w.depth[f] = std::max(w.depth[f], depth(beyond[f], end, w.into[f]));
    }
  if (sliver) {
    const int f = sliver->slope == a ? 0 : 1;
    w.beyond[f] = sliver->beyond;
    if (sliver->beyond >= 0)
      w.depth[f] = std::max(w.depth[f], depth(sliver->beyond, end, w.into[f]));
    w.forced_row = sliver->slope_length;
  }
  w.longest = longest;
  w.radians = angle->radians;
  w.cell = cells_.local_size(mid);
  return w;
}

void Triangulator::fit_wedge_rows() {
  std::map<int, int> wedges_on;
  for (const Wedge& w : wedges_)
    for (int f : w.faces)
      if (f >= 0 && w.kind != Wedge::Kind::stacked_end) ++wedges_on[f];
  std::vector<Wedge> kept;
  for (Wedge& w : wedges_) {
    if (w.kind == Wedge::Kind::stacked_end) {  // its offsets are given
      kept.push_back(std::move(w));
      continue;
    }
    double reach = w.depth[0] + w.depth[1];
    for (int f = 0; f < 2; ++f)
      if (w.faces[f] >= 0)
        reach = std::min(reach,
                         wedges_on[w.faces[f]] > 1 ? 0.45 * w.depth[f] : w.depth[f] - 0.5 * w.cell);
    if (w.kind == Wedge::Kind::tip) w.rows = wedge_rows(w.longest, w.radians, w.cell, reach);
    while (!w.rows.empty() && w.rows.back() > reach) w.rows.pop_back();
    if (w.forced_row > 0) {
      // The film's edge is the first row (a row nearer the tip would be a
      // point on the slope inside the film's right prism); rows within half
      // of it give way.
      std::vector<double> rows{w.forced_row};
      for (double r : w.rows)
        if (r > 1.5 * w.forced_row) rows.push_back(r);
      std::sort(rows.begin(), rows.end());
      w.rows = std::move(rows);
      w.kept_rows = 1;
    }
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
    const bool alone = wedges_on[w.faces[0]] == 1 && (w.faces[1] < 0 || wedges_on[w.faces[1]] == 1);
    std::vector<CapSplit> splits = !w.exact_offset ? cap_splits(w) : std::vector<CapSplit>{};
    const bool own = w.kind == Wedge::Kind::tip && !alone;
    const std::vector<CapSplit> all = splits;
    if (own) splits = own_cap_splits(w, splits);
    if (!splits.empty()) add_cap_splits_as_rows(w, splits);
    if (own && !splits.empty()) end_band_before_next_split(w, all);
    // Every split, not only those taken as rows: a row that one face took
    // from its split meets the other face's split at the same distance,
    // which was not its own (nearer another band on that face).
    set_row_offsets(w, all);
    if (w.exact_offset) w.offsets = {{*w.exact_offset, Vec3{0, 0, 0}}};
    kept.push_back(std::move(w));
    if (kept.back().faces[1] >= 0) mirror_end_chains(kept.back());
  }
  wedges_ = std::move(kept);
}

void Triangulator::split_chain_finer(int edge, double longest) {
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

void Triangulator::mirror_end_chains(const Wedge& w) {
  const std::vector<int> tip = edges_[w.edge].chain;
  const double reach = band_reach(w);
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
        if (d < 1.5 * w.forced_row) continue;  // nothing nearer than a forced row
        const auto& mine = distances[f];
        if (std::any_of(mine.begin(), mine.end(),
                        [&](double m) { return std::abs(m - d) <= std::max(tol, 0.05 * d); }))
          continue;
        place_on_boundary(from + quantized(d * w.into[f], cells_.quantum()), {w.faces[f]}, walls);
      }
  }
}

int Triangulator::end_edge(const Wedge& w, int f, int end) const {
  for (const auto& loop : work_[w.faces[f]].loops)
    for (const LoopEdge& le : loop) {
      const std::vector<int>& chain = edges_[le.edge].chain;
      if (le.edge == w.edge || (chain.front() != end && chain.back() != end)) continue;
      const Vec3 other = registry_.at(chain.front() == end ? chain.back() : chain.front());
      if (dot(normalized(other - registry_.at(end)), w.into[f]) > 1 - 1e-9) return le.edge;
    }
  return -1;
}

bool Triangulator::add_wedge_bands() {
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
        std::vector<int> beyond;
        for (int f = 0; f < 2; ++f)
          if (w.faces[f] >= 0) {
            row.push_back({base + offset[f], w.faces[f]});
            beyond.push_back(w.beyond[f]);
          }
        bool on_faces = true;
        for (size_t i = 0; i < row.size(); ++i)
          on_faces = on_faces && (lies_on(row[i].second, row[i].first) ||
                                  (beyond[i] >= 0 && lies_on(beyond[i], row[i].first)));
        if (!on_faces) break;  // a face ends
        for (size_t i = 0; i < row.size(); ++i) {
          std::vector<int> targets{row[i].second};
          if (beyond[i] >= 0) targets.push_back(beyond[i]);
          if (const auto where = place_on_boundary(row[i].first, targets, walls)) {
            wedge_points_.insert(*where);
            // On a strip and a film's far face, among the stacks' points:
            // kept when the stacks' bands are cleared.
            if (w.kind == Wedge::Kind::stacked_end) {
              placed_at_.insert(*where);
              end_rows_.insert(*where);
            }
          }
        }
        added = true;
      }
    }
  }
  if (added) clear_wedge_bands();
  return added;
}

void Triangulator::add_cap_splits_as_rows(Wedge& w, const std::vector<CapSplit>& cap) const {
  std::vector<double> all;
  for (const CapSplit& c : cap) all.push_back(c.distance);
  std::sort(all.begin(), all.end());
  // As far as the band is cleared (1.5 times the last row), which grows
  // with the splits taken.
  double last = w.rows.back();
  std::vector<double> splits;
  for (double d : all) {
    if (d >= 1.5 * last) break;
    // A tip's forced row (a film's edge) is its first: a split nearer, as
    // a row, would be a point inside the film's prism over its end (a cell
    // plane crossing the cap edge 5.8 nm from the tip, under a gate
    // oxide's 10 nm foot).
    if (d < 1.5 * w.forced_row) continue;
    splits.push_back(d);
    last = std::max(last, d);
  }
  // The splits stay (other faces share the cap edges); a row within a
  // quarter of its distance of one gives way to it. But a film end's first
  // row, the widest its sheared prisms may be, and its rows where stacks
  // meet the strip's top corners, never give way to a split farther out: a
  // cell plane through the film's top corner crosses the leader's cap edge
  // just beyond the first row (a step's riser below the mitre, 4.56 against
  // 4.04 nm: tetrahedra 0.18 nm outside the film).
  std::vector<double> rows = splits;
  for (size_t k = 0; k < w.rows.size(); ++k) {
    const double r = w.rows[k];
    if (std::none_of(splits.begin(), splits.end(), [&](double d) {
          return std::abs(d - r) < 0.25 * r && !(k < w.kept_rows && d > r);
        }))
      rows.push_back(r);
  }
  std::sort(rows.begin(), rows.end());
  w.rows.clear();
  for (double r : rows)
    if (w.rows.empty() || r > w.rows.back() * (1 + 1e-9)) w.rows.push_back(r);
}

std::vector<Triangulator::CapSplit> Triangulator::cap_splits(const Wedge& w) const {
  const std::vector<int>& tip = edges_[w.edge].chain;
  std::vector<CapSplit> out;
  for (int f = 0; f < 2; ++f)
    for (int end : {tip.back(), tip.front()}) {
      const int edge = w.faces[f] >= 0 ? end_edge(w, f, end) : -1;
      if (edge < 0) continue;
      const Vec3 from = registry_.at(end);
      for (int c : edges_[edge].chain)
        if (const Vec3 offset = registry_.at(c) - from; norm(offset) > 0)
          out.push_back({f, norm(offset), offset, registry_.at(c)});
    }
  return out;
}

std::vector<Triangulator::CapSplit> Triangulator::own_cap_splits(
    const Wedge& w, const std::vector<CapSplit>& splits) const {
  std::vector<CapSplit> out;
  for (const CapSplit& c : splits) {
    if (c.distance >= 1.5 * w.rows.back()) continue;
    const bool nearer_another = std::any_of(wedges_.begin(), wedges_.end(), [&](const Wedge& v) {
      if (v.edge == w.edge || v.kind == Wedge::Kind::stacked_end) return false;
      if (v.faces[0] != w.faces[c.face] && v.faces[1] != w.faces[c.face]) return false;
      const std::vector<int>& chain = edges_[v.edge].chain;
      return distance_to_segment(c.point, registry_.at(chain.front()), registry_.at(chain.back())) <
             c.distance;
    });
    if (!nearer_another) out.push_back(c);
  }
  return out;
}

void Triangulator::end_band_before_next_split(Wedge& w, const std::vector<CapSplit>& splits) const {
  const double last = w.rows.back();
  double next = 1.5 * last;
  for (const CapSplit& c : splits)
    if (c.distance > last * (1 + 1e-9)) next = std::min(next, c.distance);
  w.band = std::min(1.5 * last, last + 0.5 * (next - last));
}

void Triangulator::set_row_offsets(Wedge& w, const std::vector<CapSplit>& splits) const {
  w.offsets.assign(w.rows.size(), {});
  for (size_t k = 0; k < w.rows.size(); ++k)
    for (int f = 0; f < 2; ++f) {
      w.offsets[k][f] = quantized(w.rows[k] * w.into[f], cells_.quantum());
      for (const CapSplit& c : splits)
        if (c.face == f && std::abs(c.distance - w.rows[k]) <= 1e-9 * w.rows[k])
          w.offsets[k][f] = c.offset;
    }
}

void Triangulator::clear_wedge_bands() {
  for (const Wedge& w : wedges_) {
    const Vec3 &a = registry_.at(edges_[w.edge].chain.front()),
               &b = registry_.at(edges_[w.edge].chain.back());
    const double reach = band_reach(w);
    for (size_t p = 0; p < work_.size(); ++p) {
      const PlcPolygon& poly = plc_.polygons[p];
      const bool face = static_cast<int>(p) == w.faces[0] || static_cast<int>(p) == w.faces[1] ||
                        static_cast<int>(p) == w.beyond[0] || static_cast<int>(p) == w.beyond[1];
      const bool cap = w.region >= 0 &&
                       (poly.regions[0] == w.region || poly.regions[1] == w.region) &&
                       std::any_of(poly.vertices.begin(), poly.vertices.end(),
                                   [&](const Vec3& v) { return v == a || v == b; });
      if (!face && !cap) continue;
      drop_interior(work_[p], [&](const Vec3& x) {
        // A film's end on a slope: its top keeps no cell point that its
        // bottom drops as too close to the foot (the film's prisms pair them).
        const double band =
            w.exact_offset ? norm(*w.exact_offset) + options_.edge_clearance * cells_.local_size(x)
                           : reach;
        return !wedge_points_.count(x) && !placed_at_.count(x) &&
               distance_to_segment(x, a, b) < band;
      });
    }
  }
}

}  // namespace tessera::detail
