// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/snap.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tessera::detail {

namespace {

using Point2 = std::array<double, 2>;
using Ring = std::vector<Point2>;

double distance(const Point2& a, const Point2& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

/// Replaces every vertex by the first vertex seen within tol of it.
void merge_close_vertices(std::vector<Section>& sections, double tol) {
  std::vector<Point2> kept;
  for (Section& s : sections)
    for (Point2& p : s.polygon) {
      const auto near = std::find_if(kept.begin(), kept.end(),
                                     [&](const Point2& q) { return distance(p, q) <= tol; });
      if (near == kept.end()) {
        kept.push_back(p);
      } else {
        p = *near;
      }
    }
}

/// Parameter of p along segment ab if p lies within tol of its interior.
double interior_parameter(const Point2& a, const Point2& b, const Point2& p, double tol) {
  if (p == a || p == b || distance_to_segment(p, a, b) > tol) return -1;
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy);
  return t > 0 && t < 1 ? t : -1;
}

/// Section `self`'s ring with every other section's vertex that lies on one
/// of its edges inserted there. Returns whether anything was inserted.
bool split_edges_at(std::vector<Section>& sections, size_t self, double tol) {
  const Ring& ring = sections[self].polygon;
  Ring out;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
    std::vector<std::pair<double, Point2>> on_edge;
    for (size_t other = 0; other < sections.size(); ++other) {
      if (other == self) continue;
      for (const Point2& p : sections[other].polygon) {
        const double t = interior_parameter(a, b, p, tol);
        if (t > 0) on_edge.push_back({t, p});
      }
    }
    std::sort(on_edge.begin(), on_edge.end());
    out.push_back(a);
    for (const auto& [t, p] : on_edge)
      if (out.back() != p) out.push_back(p);
  }
  const bool changed = out.size() != ring.size();
  sections[self].polygon = std::move(out);
  return changed;
}

/// Bounds along the axis closer than tol (in a chain) become the lowest.
void snap_levels(std::vector<Section>& sections, double tol) {
  std::vector<double> levels;
  for (const Section& s : sections) levels.insert(levels.end(), {s.lo, s.hi});
  std::sort(levels.begin(), levels.end());
  std::vector<double> snapped(levels.size());
  for (size_t i = 0; i < levels.size(); ++i)
    snapped[i] = i > 0 && levels[i] - levels[i - 1] <= tol ? snapped[i - 1] : levels[i];
  auto snap = [&](double x) {
    return snapped[std::lower_bound(levels.begin(), levels.end(), x) - levels.begin()];
  };
  for (Section& s : sections) {
    s.lo = snap(s.lo);
    s.hi = snap(s.hi);
  }
}

/// Merging may join neighbours of one ring only for shapes far below the
/// tolerance; drop such repeats so that no edge has zero length.
void drop_repeated_neighbours(std::vector<Section>& sections) {
  for (Section& s : sections) {
    Ring& ring = s.polygon;
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  }
}

}  // namespace

double snap_tolerance(const Extrusion& extrusion) {
  double scale = 0;
  for (const Section& s : extrusion.sections) {
    scale = std::max({scale, std::fabs(s.lo), std::fabs(s.hi), s.hi - s.lo});
    for (const Point2& p : s.polygon) scale = std::max({scale, std::fabs(p[0]), std::fabs(p[1])});
  }
  return 1e-10 * (scale > 0 ? scale : 1.0);
}

void snap_sections(Extrusion& extrusion, double tol) {
  merge_close_vertices(extrusion.sections, tol);
  drop_repeated_neighbours(extrusion.sections);
  // An inserted vertex moves an edge, which may bring it near another
  // vertex; a few rounds settle it (each only adds vertices).
  for (int round = 0; round < 4; ++round) {
    bool changed = false;
    for (size_t s = 0; s < extrusion.sections.size(); ++s)
      changed = split_edges_at(extrusion.sections, s, tol) || changed;
    if (!changed) break;
  }
  snap_levels(extrusion.sections, tol);
}

}  // namespace tessera::detail
