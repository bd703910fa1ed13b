// SPDX-License-Identifier: GPL-3.0-or-later
// The structure families of structures.hpp: each draws its parameters from
// a generator seeded by the case's seed, so a case is replayed by its
// family and seed alone.
#include "tests/common/structures.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>

#include "tests/common/prisms.hpp"

namespace tessera::test {
namespace {

constexpr double kDegree = M_PI / 180;
using Point2 = std::array<double, 2>;

class Draw {
 public:
  /// Each family draws its own sequence: the seed mixed with the name.
  Draw(const std::string& family, unsigned seed) {
    std::vector<unsigned> key(family.begin(), family.end());
    key.push_back(seed);
    std::seed_seq sequence(key.begin(), key.end());
    rng_.seed(sequence);
  }
  double operator()(double lo, double hi) {
    return lo + (hi - lo) * std::uniform_real_distribution<double>(0, 1)(rng_);
  }
  bool coin() { return (*this)(0, 1) < 0.5; }

 private:
  std::mt19937 rng_;
};

/// A film `thickness` thick on the left of the polyline `surface` (walked
/// in order), its joints mitred, its two ends on the lines through the
/// polyline's ends along `start_end` and `finish_end`.
struct Film {
  Polygon2 polygon;
  Polygon2 top;  ///< the film's other face, in the surface's order
};

Point2 along(const Point2& p, const Point2& d, double s) {
  return {p[0] + s * d[0], p[1] + s * d[1]};
}

/// Where the line through p along d meets the line through q along e.
Point2 meet(const Point2& p, const Point2& d, const Point2& q, const Point2& e) {
  const double det = d[0] * e[1] - d[1] * e[0];
  const double s = ((q[0] - p[0]) * e[1] - (q[1] - p[1]) * e[0]) / det;
  return along(p, d, s);
}

Film film_on(const Polygon2& surface, double thickness, Point2 start_end, Point2 finish_end) {
  const size_t n = surface.size();
  std::vector<Point2> direction(n - 1), shifted(n - 1);  // each segment's offset line
  for (size_t i = 0; i + 1 < n; ++i) {
    const double du = surface[i + 1][0] - surface[i][0], dv = surface[i + 1][1] - surface[i][1];
    const double len = std::hypot(du, dv);
    direction[i] = {du / len, dv / len};
    shifted[i] = along(surface[i], {-dv / len, du / len}, thickness);
  }
  Film f;
  f.top.push_back(meet(shifted[0], direction[0], surface[0], start_end));
  for (size_t i = 1; i + 1 < n; ++i)
    f.top.push_back(meet(shifted[i - 1], direction[i - 1], shifted[i], direction[i]));
  f.top.push_back(meet(shifted[n - 2], direction[n - 2], surface[n - 1], finish_end));
  f.polygon = surface;
  for (size_t i = n; i-- > 0;) f.polygon.push_back(f.top[i]);
  return f;
}

constexpr Point2 kVertical{0, 1}, kHorizontal{1, 0};

/// What every family shares: the extrusion axis and width, the cell sizes.
struct Frame {
  int axis = 0;
  double width = 0, h = 0;
};

Frame draw_frame(Draw& draw) {
  Frame f;
  f.axis = draw.coin() ? 0 : 1;
  f.width = draw(0.3, 0.5);
  f.h = draw(0.05, 0.1);
  return f;
}

/// Builds a Structure region by region (regions never overlap unless a
/// region is given with `inside`, whose area is then taken from it).
class Builder {
 public:
  Builder(std::string family, unsigned seed, Frame frame) : frame_(frame) {
    s_.family = std::move(family);
    s_.seed = seed;
    s_.options.max_size = {frame.h, frame.h, frame.h};
    s_.options.min_size = {0.002, 0.002, 0.002};
    s_.options.doping_step = 0;
  }
  void region(const std::string& name, const std::string& material, Polygon2 polygon,
              int priority = 0, int inside = -1) {
    const double area = polygon_area(polygon);
    s_.device.regions.push_back(
        prism_region(name, material, frame_.axis, std::move(polygon), 0, frame_.width, priority));
    s_.expected_volume.push_back(area * frame_.width);
    if (inside >= 0) s_.expected_volume[inside] -= area * frame_.width;
  }
  /// Layers 1.5^k times `first` deep, `count` of them, into the silicon.
  void layers(const std::string& film, double first, int count) {
    s_.options.layers.push_back(
        {{"silicon", film}, "silicon", geometric_layers(first, 1.5, count)});
  }
  Structure done(const std::string& what) {
    char frame[96];
    std::snprintf(frame, sizeof frame, "axis %c, width %.3f, cell %.3f", "xy"[frame_.axis],
                  frame_.width, frame_.h);
    s_.what = what + ", " + frame + (s_.options.layers.empty() ? ", no layers" : ", layers");
    s_.device.materials["Si"] = material_defaults("Si");
    s_.device.materials["SiO2"] = material_defaults("SiO2");
    return std::move(s_);
  }

 private:
  Frame frame_;
  Structure s_;
};

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char out[200];
  std::snprintf(out, sizeof out, fmt, a, b, c, d);
  return out;
}

// ---- LOCOS -----------------------------------------------------------------

/// A bird's beak: its tip at (tip_u, depth) on the silicon surface, its
/// lower face `below` radians under the surface, its upper face `above`
/// over it, `length` long; the field oxide then keeps its thickness to u = 0.
struct Beak {
  double tip_u, depth, length, above, below;
  double bottom() const { return depth - length * std::tan(below); }
  double top() const { return depth + length * std::tan(above); }
};

Beak draw_beak(Draw& draw, double span, double depth) {
  const double tip = draw(3, 60) * kDegree, into_silicon = draw(0.3, 0.7);
  const double length = draw(0.25, 0.4);
  return {draw(length + 0.1, span - 0.2), depth, length, tip * (1 - into_silicon),
          tip * into_silicon};
}

Polygon2 silicon_under(const Beak& b, double span) {
  return {{0, 0},
          {span, 0},
          {span, b.depth},
          {b.tip_u, b.depth},
          {b.tip_u - b.length, b.bottom()},
          {0, b.bottom()}};
}

std::string beak_what(const Beak& b, double span) {
  return format("tip %.2f deg (%.0f%% into Si), beak %.3f um, span %.3f um",
                (b.above + b.below) / kDegree, 100 * b.below / (b.above + b.below), b.length, span);
}

Structure locos_beak(unsigned seed) {
  Draw draw("locos_beak", seed);
  Builder s("locos_beak", seed, draw_frame(draw));
  const double span = draw(0.8, 1.2), depth = draw(0.5, 0.8);
  const Beak b = draw_beak(draw, span, depth);
  s.region("silicon", "Si", silicon_under(b, span));
  s.region("field_oxide", "SiO2",
           {{0, b.bottom()},
            {b.tip_u - b.length, b.bottom()},
            {b.tip_u, b.depth},
            {b.tip_u - b.length, b.top()},
            {0, b.top()}});
  return s.done(beak_what(b, span));
}

/// The beak with a gate oxide `tox` thick on the active silicon, ending on
/// the beak's upper face (a sliver of angle `above` at its end).
Structure locos_gate_oxide(unsigned seed) {
  Draw draw("locos_gate_oxide", seed);
  Builder s("locos_gate_oxide", seed, draw_frame(draw));
  const double span = draw(0.8, 1.2), depth = draw(0.5, 0.8);
  const Beak b = draw_beak(draw, span, depth);
  const double tox = draw(0.001, 0.003);
  const double end_u = b.tip_u - tox / std::tan(b.above);  // on the upper face
  s.region("silicon", "Si", silicon_under(b, span));
  s.region("field_oxide", "SiO2",
           {{0, b.bottom()},
            {b.tip_u - b.length, b.bottom()},
            {b.tip_u, b.depth},
            {end_u, b.depth + tox},
            {b.tip_u - b.length, b.top()},
            {0, b.top()}});
  s.region("gate_oxide", "SiO2",
           {{end_u, b.depth + tox}, {b.tip_u, b.depth}, {span, b.depth}, {span, b.depth + tox}});
  if (seed % 2 == 0) s.layers("gate_oxide", draw(0.0005, 0.001), 3 + seed % 3);
  return s.done(beak_what(b, span) + format(", gate oxide %.2f nm", tox * 1e3));
}

// ---- STI mesas ---------------------------------------------------------------

enum class FieldOxide { flush, raised, recessed };

/// A mesa between two trenches: u in [0, span], the mesa's top from
/// `left` to `right` at `depth`, trenches `trench` deep, the sidewalls
/// `slope` radians from the vertical (the mesa wider at its foot).
struct Mesa {
  double span, left, right, depth, trench, slope;
  double run(double down) const { return down * std::tan(slope); }
};

Structure sti_mesa(const std::string& family, unsigned seed, FieldOxide fill) {
  Draw draw(family, seed);
  Builder s(family, seed, draw_frame(draw));
  const double slope = draw(0, 60) * kDegree, trench = draw(0.15, 0.3);
  const double wall_run = trench * std::tan(slope);
  const double top_width = wall_run + draw(0.1, 0.2), mesa = draw(0.2, 0.4);
  const Mesa m{2 * top_width + mesa, top_width, top_width + mesa, draw(0.5, 0.7), trench, slope};
  const double tox = draw(0.0015, 0.003), step = draw(0.01, 0.03);
  const double floor = m.depth - m.trench;
  s.region("silicon", "Si",
           {{0, 0},
            {m.span, 0},
            {m.span, floor},
            {m.right + m.run(m.trench), floor},
            {m.right, m.depth},
            {m.left, m.depth},
            {m.left - m.run(m.trench), floor},
            {0, floor}});
  const double level = fill == FieldOxide::raised     ? m.depth + step
                       : fill == FieldOxide::recessed ? m.depth - step
                                                      : m.depth;
  const double down = std::max(0.0, m.depth - level);  // the sidewall left bare
  auto field = [&](double sign, double edge, double outer) {
    Polygon2 p{{outer, floor},
               {edge - sign * m.run(m.trench), floor},
               {edge - sign * m.run(down), m.depth - down}};
    if (fill == FieldOxide::raised) p.push_back({edge, level});
    p.push_back({outer, level});
    return p;
  };
  s.region("field_left", "SiO2", field(1, m.left, 0));
  s.region("field_right", "SiO2", field(-1, m.right, m.span));
  const bool wrap = fill == FieldOxide::recessed && seed % 2 == 0;
  if (wrap) {
    const Polygon2 surface{{m.left - m.run(down), level},
                           {m.left, m.depth},
                           {m.right, m.depth},
                           {m.right + m.run(down), level}};
    s.region("gate_oxide", "SiO2", film_on(surface, tox, kHorizontal, kHorizontal).polygon);
  } else {
    s.region(
        "gate_oxide", "SiO2",
        {{m.left, m.depth}, {m.right, m.depth}, {m.right, m.depth + tox}, {m.left, m.depth + tox}});
  }
  s.layers("gate_oxide", draw(0.0005, 0.001), 3 + seed % 3);
  std::string what = format("sidewall %.1f deg, trench %.3f um, mesa %.3f um, gate oxide %.2f nm",
                            slope / kDegree, trench, mesa, tox * 1e3);
  if (fill != FieldOxide::flush)
    what += format(", field oxide %.1f nm ", step * 1e3) +
            (fill == FieldOxide::raised ? "above" : "below") + (wrap ? " (oxide wraps)" : "");
  return s.done(what);
}

// ---- films on tilted and shaped surfaces -------------------------------------

/// Silicon from u = 0 to the surface's last point, down to v = 0, under
/// the polyline `surface` (walked towards +u).
Polygon2 silicon_below(const Polygon2& surface) {
  Polygon2 p{{surface.front()[0], 0}, {surface.back()[0], 0}};
  for (size_t i = surface.size(); i-- > 0;) p.push_back(surface[i]);
  return p;
}

/// A straight surface `length` long along itself, tilted by `tilt`,
/// starting at (0, depth).
Polygon2 tilted_surface(double length, double depth, double tilt) {
  return {{0, depth}, {length * std::cos(tilt), depth + length * std::sin(tilt)}};
}

Structure tilted_film(const std::string& family, unsigned seed, bool layered) {
  Draw draw(family, seed);
  Builder s(family, seed, draw_frame(draw));
  const double tilt = draw(0, 80) * kDegree, film = draw(0.0005, 0.003);
  const Polygon2 surface = tilted_surface(draw(0.6, 1.0), draw(0.4, 0.7), tilt);
  s.region("silicon", "Si", silicon_below(surface));
  s.region("film", "SiO2", film_on(surface, film, kVertical, kVertical).polygon);
  if (layered) s.layers("film", draw(0.0003, 0.001), 3 + seed % 3);
  return s.done(format("tilt %.2f deg, film %.2f nm", tilt / kDegree, film * 1e3));
}

/// A 0.3 nm film on silicon tilted up to 30 degrees, or a 1 nm film over
/// a 10 µm flat surface.
Structure thin_film(unsigned seed) {
  Draw draw("thin_film", seed);
  Builder s("thin_film", seed, draw_frame(draw));
  const bool long_film = seed % 2 == 0;
  const double tilt = long_film ? 0 : draw(0, 30) * kDegree, film = long_film ? 0.001 : 0.0003;
  const Polygon2 surface = tilted_surface(long_film ? 10 : draw(0.6, 1.0), draw(0.4, 0.7), tilt);
  s.region("silicon", "Si", silicon_below(surface));
  s.region("film", "SiO2", film_on(surface, film, kVertical, kVertical).polygon);
  if (seed % 4 == 1) s.layers("film", 0.0002, 3);
  return s.done(format("tilt %.2f deg, film %.2f nm over %.1f um", tilt / kDegree, film * 1e3,
                       surface.back()[0]));
}

/// A tilted film over silicon that holds a buried oxide wedge (a beak
/// seen end-on), at a random place and heading.
Structure wedge_film(unsigned seed) {
  Draw draw("wedge_film", seed);
  Builder s("wedge_film", seed, draw_frame(draw));
  const double tilt = draw(0, 60) * kDegree, film = draw(0.001, 0.005);
  const double angle = draw(10, 60) * kDegree, depth = draw(0.6, 0.9);
  const Polygon2 surface = tilted_surface(draw(0.6, 1.0), depth, tilt);
  const double length = surface.back()[0], margin = 0.1;
  Polygon2 wedge;
  auto inside = [&](const Point2& p) {
    return p[0] > margin && p[0] < length - margin && p[1] > margin && p[1] < depth - margin;
  };
  do {
    const Point2 tip{draw(margin, length - margin), draw(margin, depth - margin)};
    const double heading = draw(0, 2 * M_PI), side = draw(0.1, 0.25);
    wedge = {tip, along(tip, {std::cos(heading - angle / 2), std::sin(heading - angle / 2)}, side),
             along(tip, {std::cos(heading + angle / 2), std::sin(heading + angle / 2)}, side)};
  } while (!(inside(wedge[0]) && inside(wedge[1]) && inside(wedge[2])));
  s.region("silicon", "Si", silicon_below(surface));
  s.region("film", "SiO2", film_on(surface, film, kVertical, kVertical).polygon);
  s.region("wedge", "SiO2", wedge, 1, /*inside=*/0);
  if (seed % 2 == 0) s.layers("film", 0.0005, 3);
  return s.done(format("tilt %.2f deg, film %.2f nm, wedge %.1f deg", tilt / kDegree, film * 1e3,
                       angle / kDegree));
}

/// Two films of different thickness on one tilted surface, meeting on a
/// face normal to it or vertical: silicon and both films at one edge.
Structure films_side_by_side(unsigned seed) {
  Draw draw("films_side_by_side", seed);
  Builder s("films_side_by_side", seed, draw_frame(draw));
  const double tilt = draw(0, 60) * kDegree;
  const double thick_a = draw(0.0005, 0.005), thick_b = draw(0.0005, 0.005);
  const Polygon2 surface = tilted_surface(draw(0.6, 1.0), draw(0.4, 0.7), tilt);
  const double split = draw(0.3, 0.7);
  const Point2 joint = along(surface[0], {std::cos(tilt), std::sin(tilt)},
                             split * std::hypot(surface[1][0], surface[1][1] - surface[0][1]));
  const bool normal = seed % 2 == 0;
  const Point2 face = normal ? Point2{-std::sin(tilt), std::cos(tilt)} : kVertical;
  s.region("silicon", "Si", silicon_below({surface[0], joint, surface[1]}));
  s.region("film_a", "SiO2", film_on({surface[0], joint}, thick_a, kVertical, face).polygon);
  s.region("film_b", "SiO2", film_on({joint, surface[1]}, thick_b, face, kVertical).polygon);
  if (seed % 3 == 0) s.layers("film_a", 0.0005, 3);
  return s.done(format("tilt %.2f deg, films %.2f and %.2f nm meeting on a ", tilt / kDegree,
                       thick_a * 1e3, thick_b * 1e3) +
                (normal ? "normal" : "vertical") + " face");
}

/// A film over a surface whose slope changes at a kink (convex or concave).
Structure kinked_film(unsigned seed) {
  Draw draw("kinked_film", seed);
  Builder s("kinked_film", seed, draw_frame(draw));
  const double first = draw(-40, 40) * kDegree, second = draw(-40, 40) * kDegree;
  const double depth = draw(0.5, 0.7), a = draw(0.3, 0.5), b = draw(0.3, 0.5),
               film = draw(0.0005, 0.005);
  const Point2 start{0, depth};
  const Point2 kink = along(start, {std::cos(first), std::sin(first)}, a);
  const Point2 end = along(kink, {std::cos(second), std::sin(second)}, b);
  s.region("silicon", "Si", silicon_below({start, kink, end}));
  s.region("film", "SiO2", film_on({start, kink, end}, film, kVertical, kVertical).polygon);
  if (seed % 2 == 0) s.layers("film", 0.0005, 3);
  return s.done(format("slopes %.1f and %.1f deg, film %.2f nm", first / kDegree, second / kDegree,
                       film * 1e3));
}

/// A film over a silicon step up, its riser `slope` from the vertical: a
/// concave corner at its foot and a convex one at its top.
Structure step_film(unsigned seed) {
  Draw draw("step_film", seed);
  Builder s("step_film", seed, draw_frame(draw));
  const double slope = draw(0, 60) * kDegree, rise = draw(0.02, 0.1), depth = draw(0.5, 0.7);
  const double foot = draw(0.3, 0.5), film = draw(0.0005, 0.005);
  const Polygon2 surface{{0, depth},
                         {foot, depth},
                         {foot + rise * std::tan(slope), depth + rise},
                         {foot + rise * std::tan(slope) + draw(0.3, 0.5), depth + rise}};
  s.region("silicon", "Si", silicon_below(surface));
  s.region("film", "SiO2", film_on(surface, film, kVertical, kVertical).polygon);
  if (seed % 2 == 0) s.layers("film", 0.0005, 3);
  return s.done(
      format("riser %.1f nm at %.1f deg, film %.2f nm", rise * 1e3, slope / kDegree, film * 1e3));
}

/// Two films stacked on a tilted surface.
Structure stacked_films(unsigned seed) {
  Draw draw("stacked_films", seed);
  Builder s("stacked_films", seed, draw_frame(draw));
  const double tilt = draw(0, 60) * kDegree, lower = draw(0.001, 0.003), upper = draw(0.001, 0.005);
  const Polygon2 surface = tilted_surface(draw(0.6, 1.0), draw(0.4, 0.7), tilt);
  const Film first = film_on(surface, lower, kVertical, kVertical);
  s.region("silicon", "Si", silicon_below(surface));
  s.region("film", "SiO2", first.polygon);
  s.region("cap", "SiO2", film_on(first.top, upper, kVertical, kVertical).polygon);
  if (seed % 2 == 0) s.layers("film", 0.0005, 3);
  return s.done(format("tilt %.2f deg, films %.2f nm under %.2f nm", tilt / kDegree, lower * 1e3,
                       upper * 1e3));
}

const std::map<std::string, std::function<Structure(unsigned)>>& makers() {
  static const std::map<std::string, std::function<Structure(unsigned)>> m{
      {"locos_beak", locos_beak},
      {"locos_gate_oxide", locos_gate_oxide},
      {"sti_flush", [](unsigned k) { return sti_mesa("sti_flush", k, FieldOxide::flush); }},
      {"sti_raised", [](unsigned k) { return sti_mesa("sti_raised", k, FieldOxide::raised); }},
      {"sti_recessed",
       [](unsigned k) { return sti_mesa("sti_recessed", k, FieldOxide::recessed); }},
      {"tilted_film", [](unsigned k) { return tilted_film("tilted_film", k, false); }},
      {"tilted_film_layers", [](unsigned k) { return tilted_film("tilted_film_layers", k, true); }},
      {"thin_film", thin_film},
      {"wedge_film", wedge_film},
      {"films_side_by_side", films_side_by_side},
      {"kinked_film", kinked_film},
      {"step_film", step_film},
      {"stacked_films", stacked_films},
  };
  return m;
}

}  // namespace

const std::vector<std::string>& structure_families() {
  static const std::vector<std::string> names{
      "locos_beak",  "locos_gate_oxide",   "sti_flush",    "sti_raised", "sti_recessed",
      "tilted_film", "tilted_film_layers", "thin_film",    "wedge_film", "films_side_by_side",
      "kinked_film", "step_film",          "stacked_films"};
  return names;
}

Structure make_structure(const std::string& family, unsigned seed) {
  const auto it = makers().find(family);
  if (it == makers().end()) throw std::invalid_argument("no structure family '" + family + "'");
  return it->second(seed);
}

bool StructureResult::well_fitted() const {
  return quality.violations() == 0 && quality.missing_boundary_faces.value_or(1) == 0 &&
         quality.isolated_boundary_nodes.value_or(1) == 0 && worst_volume_error <= 1e-9;
}

StructureResult mesh_structure(const Structure& s) {
  const auto t0 = std::chrono::steady_clock::now();
  BoundaryFirstLog log;
  const Mesh mesh = build_boundary_first_mesh(s.device, s.options, &log);
  StructureResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.quality = log.quality ? *log.quality : verify_mesh(mesh);
  r.nodes = static_cast<long>(mesh.points.size());
  r.layers = log.layers;
  for (size_t k = 0; k < s.expected_volume.size(); ++k) {
    double v = 0;
    for (size_t t = 0; t < mesh.tets.size(); ++t)
      if (mesh.tet_region[t] == static_cast<int>(k)) {
        const Tet& q = mesh.tets[t];
        v += signed_volume(mesh.points[q[0]], mesh.points[q[1]], mesh.points[q[2]],
                           mesh.points[q[3]]);
      }
    r.worst_volume_error = std::max(r.worst_volume_error, std::abs(v - s.expected_volume[k]));
  }
  return r;
}

std::string structure_deck(const Structure& s) {
  std::string out = "# " + s.family + " seed " + std::to_string(s.seed) + ": " + s.what + "\n";
  out += "[device]\nname = \"" + s.family + "_" + std::to_string(s.seed) + "\"\n";
  auto num = [](double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  for (const Region& r : s.device.regions) {
    const Prism& p = *r.prism;
    out += "\n[[region]]\nname = \"" + r.name + "\"\nmaterial = \"" + r.material + "\"\n";
    if (r.priority != 0) out += "priority = " + std::to_string(r.priority) + "\n";
    out += std::string("prism = { axis = \"") + "xyz"[p.axis] + "\", polygon = [";
    for (size_t i = 0; i < p.polygon.size(); ++i)
      out += (i ? ", [" : "[") + num(p.polygon[i][0]) + ", " + num(p.polygon[i][1]) + "]";
    out += "], range = [" + num(p.from) + ", " + num(p.to) + "] }\n";
  }
  // A deck needs a contact: the silicon's bottom face, v = 0.
  const Box b = s.device.regions.front().box;
  const int axis = s.device.regions.front().prism->axis, v = polygon_axes(axis)[1];
  out += "\n[[contact]]\nname = \"substrate\"\nbox = {";
  for (int k = 0; k < 3; ++k)
    out += std::string(k ? ", " : " ") + "xyz"[k] + " = [" + num(k == v ? 0 : b.lo[k]) + ", " +
           num(k == v ? 0 : b.hi[k]) + "]";
  out += " }\n";
  const CellOptions& o = s.options;
  out += "\n[mesh]\ntype = \"boundary_first\"\n";
  out += "max_size = [" + num(o.max_size[0]) + ", " + num(o.max_size[1]) + ", " +
         num(o.max_size[2]) + "]\n";
  out += "min_size = [" + num(o.min_size[0]) + ", " + num(o.min_size[1]) + ", " +
         num(o.min_size[2]) + "]\n";
  out += "doping_step = " + num(o.doping_step) + "\n";
  if (!o.layers.empty()) out += "layers = true\n";
  for (const LayerOptions& l : o.layers) {
    out += "[[mesh.layer]]\nbetween = [\"" + l.between[0] + "\", \"" + l.between[1] +
           "\"]\nside = \"" + l.side + "\"\ndistances = [";
    for (size_t i = 0; i < l.distances.size(); ++i) out += (i ? ", " : "") + num(l.distances[i]);
    out += "]\n";
  }
  return out;
}

}  // namespace tessera::test
