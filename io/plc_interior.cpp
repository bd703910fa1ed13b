// SPDX-License-Identifier: GPL-3.0-or-later
// Points strictly inside a PLC's polygons and regions (TetGen's hole and
// region points). A region point is found from the region's own faces: a
// point p inside one of its polygons P, the distance d from p to every
// other polygon, and the point d/2 from p along P's normal into the region.
// The ball of radius d around p meets no polygon but P, so that point lies
// in the region however thin it is; no grid, no size threshold.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "io/detail/plc_interior.hpp"
#include "io/mesh_files.hpp"

namespace tessera {

namespace {

using Ring = std::vector<Vec3>;

Vec3 minus(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Newell normal of a ring (not normalized; its length is twice the area).
Vec3 newell_normal(const Ring& ring) {
  Vec3 n{0, 0, 0};
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % ring.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

/// A planar polygon (outer ring, then holes) with its plane: unit normal
/// by the right-hand rule on the outer ring, and the two axes (u, v) of
/// the coordinate plane it is projected on (the normal's largest
/// component is dropped, so the projection keeps the polygon simple).
struct Flat {
  std::vector<Ring> rings;
  Vec3 normal{};
  double offset = 0;  ///< normal . x for x on the plane
  int u = 0, v = 1, drop = 2;
  Box bounds;
};

Flat flat_of(const Ring& outer, const std::vector<Ring>& holes) {
  Flat f;
  f.rings.push_back(outer);
  f.rings.insert(f.rings.end(), holes.begin(), holes.end());
  const Vec3 n = newell_normal(outer);
  const double length = std::sqrt(dot(n, n));
  if (!(length > 0)) throw GeometryError("a PLC polygon has zero area");
  for (int a = 0; a < 3; ++a) f.normal[a] = n[a] / length;
  f.drop = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) > std::abs(n[f.drop])) f.drop = a;
  f.u = (f.drop + 1) % 3;
  f.v = (f.drop + 2) % 3;
  f.offset = dot(f.normal, outer[0]);
  f.bounds = {outer[0], outer[0]};
  for (const Vec3& p : outer)
    for (int a = 0; a < 3; ++a) {
      f.bounds.lo[a] = std::min(f.bounds.lo[a], p[a]);
      f.bounds.hi[a] = std::max(f.bounds.hi[a], p[a]);
    }
  return f;
}

/// Whether (pu, pv) lies inside the polygon's projection (even-odd over
/// all rings, so holes are outside).
bool projection_inside(const Flat& f, double pu, double pv) {
  bool inside = false;
  for (const Ring& ring : f.rings)
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const double au = ring[i][f.u], av = ring[i][f.v], bu = ring[j][f.u], bv = ring[j][f.v];
      if ((av > pv) != (bv > pv) && pu < au + (pv - av) * (bu - au) / (bv - av)) inside = !inside;
    }
  return inside;
}

double segment_distance2(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = minus(b, a), ap = minus(p, a);
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  const Vec3 d{ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
  return dot(d, d);
}

/// Distance from p to the polygon's rings (its boundary).
double rings_distance(const Vec3& p, const Flat& f) {
  double best2 = INFINITY;
  for (const Ring& ring : f.rings)
    for (std::size_t i = 0; i < ring.size(); ++i)
      best2 = std::min(best2, segment_distance2(p, ring[i], ring[(i + 1) % ring.size()]));
  return std::sqrt(best2);
}

/// Distance from p to the box (0 inside it): no point of the polygon is nearer.
double box_distance(const Vec3& p, const Box& b) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({b.lo[a] - p[a], 0.0, p[a] - b.hi[a]});
    d2 += d * d;
  }
  return std::sqrt(d2);
}

/// Distance from p to the polygon (its area, holes excluded).
double polygon_distance(const Vec3& p, const Flat& f) {
  const double h = dot(f.normal, p) - f.offset;
  const double pu = p[f.u] - h * f.normal[f.u], pv = p[f.v] - h * f.normal[f.v];
  if (projection_inside(f, pu, pv)) return std::abs(h);
  return rings_distance(p, f);
}

/// Candidate points inside the polygon: on each line v = const halfway
/// between two consecutive vertex heights (so no vertex lies on it), the
/// middle of its widest span inside the polygon, lifted onto the plane.
std::vector<Vec3> span_middles(const Flat& f) {
  std::vector<double> heights;
  for (const Ring& ring : f.rings)
    for (const Vec3& p : ring) heights.push_back(p[f.v]);
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  std::vector<Vec3> out;
  for (std::size_t k = 1; k < heights.size(); ++k) {
    const double cut = 0.5 * (heights[k - 1] + heights[k]);
    if (!(cut > heights[k - 1] && cut < heights[k])) continue;  // adjacent doubles
    std::vector<double> crossings;
    for (const Ring& ring : f.rings)
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec3& a = ring[i];
        const Vec3& b = ring[(i + 1) % ring.size()];
        if ((a[f.v] < cut) == (b[f.v] < cut)) continue;
        const double t = (cut - a[f.v]) / (b[f.v] - a[f.v]);
        crossings.push_back(a[f.u] + t * (b[f.u] - a[f.u]));
      }
    std::sort(crossings.begin(), crossings.end());
    double at = 0, width = 0;
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2)
      if (crossings[i + 1] - crossings[i] > width) {
        width = crossings[i + 1] - crossings[i];
        at = 0.5 * (crossings[i] + crossings[i + 1]);
      }
    if (!(width > 0)) continue;
    Vec3 p{};
    p[f.u] = at;
    p[f.v] = cut;
    p[f.drop] = (f.offset - f.normal[f.u] * at - f.normal[f.v] * cut) / f.normal[f.drop];
    out.push_back(p);
  }
  return out;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// The region's polygons, grouped into shells: connected through shared vertices.
std::vector<std::vector<int>> region_shells(const Plc& plc, int region) {
  std::vector<int> members;
  for (std::size_t k = 0; k < plc.polygons.size(); ++k) {
    const auto& sides = plc.polygons[k].regions;
    if ((sides[0] == region) != (sides[1] == region)) members.push_back(static_cast<int>(k));
  }
  std::vector<int> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::map<Vec3, int> owner;  // vertex -> first member through it
  for (std::size_t m = 0; m < members.size(); ++m) {
    const PlcPolygon& polygon = plc.polygons[members[m]];
    auto visit = [&](const Ring& ring) {
      for (const Vec3& p : ring) {
        const auto [it, inserted] = owner.try_emplace(p, static_cast<int>(m));
        if (!inserted)
          parent[find_root(parent, static_cast<int>(m))] = find_root(parent, it->second);
      }
    };
    visit(polygon.vertices);
    for (const Ring& hole : polygon.holes) visit(hole);
  }
  std::map<int, std::vector<int>> by_root;
  for (std::size_t m = 0; m < members.size(); ++m)
    by_root[find_root(parent, static_cast<int>(m))].push_back(members[m]);
  std::vector<std::vector<int>> shells;
  for (auto& [root, shell] : by_root) shells.push_back(std::move(shell));
  return shells;
}

struct Candidate {
  Vec3 point;
  int polygon;
  double clearance;  ///< distance to every polygon but its own, and to its own rings
};

/// The distance from p (inside polygon `own`) to every other polygon and
/// to its own boundary.
double clearance(const Vec3& p, int own, const std::vector<Flat>& flats) {
  double d = rings_distance(p, flats[own]);
  for (std::size_t j = 0; j < flats.size(); ++j) {
    if (static_cast<int>(j) == own || box_distance(p, flats[j].bounds) >= d) continue;
    d = std::min(d, polygon_distance(p, flats[j]));
  }
  return d;
}

std::vector<Flat> plc_flats(const Plc& plc) {
  std::vector<Flat> flats;
  flats.reserve(plc.polygons.size());
  for (const PlcPolygon& polygon : plc.polygons)
    flats.push_back(flat_of(polygon.vertices, polygon.holes));
  return flats;
}

}  // namespace

namespace io_detail {

Vec3 polygon_interior_point(const std::vector<Vec3>& outer,
                            const std::vector<std::vector<Vec3>>& holes) {
  const Flat f = flat_of(outer, holes);
  Vec3 best{};
  double best_clearance = -1;
  for (const Vec3& p : span_middles(f))
    if (const double d = rings_distance(p, f); d > best_clearance) {
      best_clearance = d;
      best = p;
    }
  if (!(best_clearance > 0)) throw GeometryError("a PLC polygon has no interior point");
  return best;
}

}  // namespace io_detail

std::vector<Vec3> region_interior_points(const Plc& plc, const DeviceSpec& device, int region) {
  const std::string& name = device.regions.at(region).name;
  const std::vector<Flat> flats = plc_flats(plc);
  const std::vector<std::vector<int>> shells = region_shells(plc, region);
  if (shells.empty())
    throw GeometryError("region '" + name +
                        "' has no face in the PLC (it is empty, or covered by regions of "
                        "higher priority)");
  std::vector<Vec3> points;
  for (const std::vector<int>& shell : shells) {
    std::vector<Candidate> candidates;
    for (int k : shell)
      for (const Vec3& p : span_middles(flats[k]))
        candidates.push_back({p, k, clearance(p, k, flats)});
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.clearance > b.clearance; });
    bool found = false;
    for (const Candidate& c : candidates) {
      if (!(c.clearance > 0)) break;
      // Off the polygon into the region: its normal points into regions[1].
      const double step = (plc.polygons[c.polygon].regions[1] == region ? 0.5 : -0.5) * c.clearance;
      const Vec3& n = flats[c.polygon].normal;
      const Vec3 q{c.point[0] + step * n[0], c.point[1] + step * n[1], c.point[2] + step * n[2]};
      if (device.region_at(q) == region) {
        points.push_back(q);
        found = true;
        break;
      }
    }
    if (!found)
      throw GeometryError("region '" + name +
                          "': no interior point found to label it in the exported PLC (a "
                          "region of zero volume?)");
  }
  return points;
}

}  // namespace tessera
