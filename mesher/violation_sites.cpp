// SPDX-License-Identifier: GPL-3.0-or-later
// Where a mesh breaks the six guarantees: every violation located
// (locate_violations), and in words for the terminal (describe_violations).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "mesher/detail/checks.hpp"
#include "mesher/detail/point_locator.hpp"
#include "mesher/detail/vec.hpp"
#include "mesher/detail/verify_topology.hpp"

namespace tessera {

namespace {

using namespace vec;

/// The point of triangle abc closest to p (Ericson, Real-Time Collision
/// Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

/// The triangles that bound each region (faces between two regions, or on
/// the hull), filed in a uniform grid of bins, for the distance from a
/// point outside a region to it.
class RegionSurfaces {
 public:
  explicit RegionSurfaces(const Mesh& mesh) : mesh_(mesh) {
    const detail::FaceTable faces = detail::build_face_table(mesh.tets);
    for (size_t f = 0; f < faces.faces.size(); ++f) {
      const int r0 = mesh.tet_region[faces.tets[f][0]];
      const int r1 = faces.tets[f][1] < 0 ? -1 : mesh.tet_region[faces.tets[f][1]];
      if (r0 == r1) continue;
      for (int r : {r0, r1})
        if (r >= 0) triangles_.push_back({faces.faces[f], r});
    }
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Vec3& p : mesh.points)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    lo_ = lo;
    double extent = 0;
    for (int a = 0; a < 3; ++a) extent = std::max(extent, hi[a] - lo[a]);
    // Bins as large as a triangle's box on average (most triangles meet a
    // few), at most 512 along the extent.
    double size = 0;
    for (const Surface& s : triangles_)
      for (int a = 0; a < 3; ++a) {
        const double x0 = mesh.points[s.nodes[0]][a], x1 = mesh.points[s.nodes[1]][a],
                     x2 = mesh.points[s.nodes[2]][a];
        size += (std::max({x0, x1, x2}) - std::min({x0, x1, x2})) / 3;
      }
    bin_ = std::max({size / std::max<size_t>(1, triangles_.size()), extent / 512, 1e-12});
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const auto [b0, b1] = box_of(t);
      for (long i = b0[0]; i <= b1[0]; ++i)
        for (long j = b0[1]; j <= b1[1]; ++j)
          for (long k = b0[2]; k <= b1[2]; ++k) bins_[key(i, j, k)].push_back(static_cast<int>(t));
    }
  }

  /// The distance from p to the nearest triangle bounding `region` within
  /// `reach` of p; `reach` when none is that near.
  double distance(const Vec3& p, int region, double reach) const {
    double best = reach;
    std::array<long, 3> b0{}, b1{};
    for (int a = 0; a < 3; ++a) {
      b0[a] = bin_of(p[a] - reach, a);
      b1[a] = bin_of(p[a] + reach, a);
    }
    // A far centre (a sliver's) spans many bins: look at every triangle.
    const double n_bins = static_cast<double>(b1[0] - b0[0] + 1) * (b1[1] - b0[1] + 1) *
                          static_cast<double>(b1[2] - b0[2] + 1);
    if (n_bins > static_cast<double>(triangles_.size())) {
      for (size_t t = 0; t < triangles_.size(); ++t) best = nearer(p, region, t, best);
      return best;
    }
    for (long i = b0[0]; i <= b1[0]; ++i)
      for (long j = b0[1]; j <= b1[1]; ++j)
        for (long k = b0[2]; k <= b1[2]; ++k) {
          const auto it = bins_.find(key(i, j, k));
          if (it == bins_.end()) continue;
          for (int t : it->second) best = nearer(p, region, t, best);
        }
    return best;
  }

 private:
  struct Surface {
    Tri nodes;
    int region;
  };
  double nearer(const Vec3& p, int region, size_t t, double best) const {
    const Surface& s = triangles_[t];
    if (s.region != region) return best;
    const Vec3 q = closest_on_triangle(p, mesh_.points[s.nodes[0]], mesh_.points[s.nodes[1]],
                                       mesh_.points[s.nodes[2]]);
    return std::min(best, norm(p - q));
  }
  long bin_of(double x, int axis) const {
    return static_cast<long>(std::floor((x - lo_[axis]) / bin_));
  }
  std::pair<std::array<long, 3>, std::array<long, 3>> box_of(size_t t) const {
    std::array<long, 3> b0{}, b1{};
    for (int a = 0; a < 3; ++a) {
      double mn = 1e300, mx = -1e300;
      for (int v : triangles_[t].nodes) {
        mn = std::min(mn, mesh_.points[v][a]);
        mx = std::max(mx, mesh_.points[v][a]);
      }
      b0[a] = bin_of(mn, a);
      b1[a] = bin_of(mx, a);
    }
    return {b0, b1};
  }
  static long long key(long i, long j, long k) {
    return (static_cast<long long>(i) * 1000003 + j) * 1000033 + k;
  }
  const Mesh& mesh_;
  std::vector<Surface> triangles_;
  std::unordered_map<long long, std::vector<int>> bins_;
  Vec3 lo_{};
  double bin_ = 1;
};

/// The region holding p, or -1 outside the device.
int region_holding(const detail::PointLocator& locator, const Mesh& mesh, const Vec3& p) {
  for (int r = 0; r < static_cast<int>(mesh.regions.size()); ++r)
    if (locator.in_region(p, r, 1e-9)) return r;
  return -1;
}

/// Every violation of the six guarantees on a mesh whose topology lets them
/// be defined, in the order of MeshQuality's fields.
std::vector<ViolationSite> sites_of(const Mesh& mesh, const MeshQuality& q) {
  using namespace detail;
  Sites sites;
  const FaceTable faces = build_face_table(mesh.tets);
  const bool needs_couplings = q.negative_couplings > 0 ||
                               q.missing_boundary_faces.value_or(0) > 0 ||
                               q.isolated_boundary_nodes.value_or(0) > 0;
  const RegionCouplings couplings = needs_couplings ? region_couplings(mesh) : RegionCouplings{};
  if (mesh.plc && q.missing_boundary_faces.value_or(0) > 0)
    count_missing_boundary_faces(mesh, *mesh.plc, faces, couplings.edges, &sites);
  if (q.non_delaunay_faces > 0) count_non_delaunay(mesh, faces, nullptr, &sites);
  if (q.circumcenters_outside_region > 0) count_circumcenters_outside(mesh, nullptr, &sites);
  if (q.face_circumcenters_outside_region > 0)
    count_face_circumcenters_outside(mesh, nullptr, &sites);
  if (q.negative_couplings > 0) count_negative_couplings(mesh, couplings, nullptr, &sites);
  if (mesh.plc && q.isolated_boundary_nodes.value_or(0) > 0)
    count_isolated_boundary_nodes(mesh, *mesh.plc, couplings, &sites);
  // Where each centre outside its region is, and how far out.
  bool any_centre = false;
  for (const ViolationSite& s : sites) any_centre |= s.centre.has_value();
  if (!any_centre) return sites;
  const detail::PointLocator locator(mesh);
  const RegionSurfaces surfaces(mesh);
  for (ViolationSite& s : sites) {
    if (!s.centre) continue;
    const Vec3& c = *s.centre;
    s.centre_region = region_label(mesh, region_holding(locator, mesh, c));
    // The object's centroid lies in its region, so the region is no
    // farther than that.
    s.outside_um = surfaces.distance(c, mesh.tet_region[s.tetrahedron], norm(c - s.centroid));
  }
  return sites;
}

std::string point_text(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g) um", p[0], p[1], p[2]);
  return text;
}

std::string quoted(const std::string& region) {
  return region == "outside" ? "outside the device" : "'" + region + "'";
}

/// The site to name for a check: a centre farthest out, the most negative
/// coupling, a vertex deepest inside a sphere, or the first.
const ViolationSite* worst_site(const std::vector<ViolationSite>& sites, const std::string& check) {
  const ViolationSite* worst = nullptr;
  for (const ViolationSite& s : sites) {
    if (s.check != check) continue;
    const bool worse = !worst || (s.centre && s.outside_um > worst->outside_um) ||
                       (check == "negative_couplings" && s.value < worst->value) ||
                       (check == "non_delaunay_faces" && s.value > worst->value);
    if (worse) worst = &s;
  }
  return worst;
}

std::string site_words(const ViolationSite& s) {
  char text[160];
  if (s.centre) {
    std::snprintf(text, sizeof text, "%.3g nm outside ", s.outside_um * 1e3);
    return std::string(text) + quoted(s.region) + " (the " + s.object + " at " +
           point_text(s.centroid) + "), its centre at " + point_text(*s.centre) +
           (s.centre_region == "outside" ? " outside the device"
                                         : " in " + quoted(s.centre_region));
  }
  if (s.check == "negative_couplings") {
    std::snprintf(text, sizeof text, "coupling %.3g um", s.value);
    return std::string(text) + " of the edge at " + point_text(s.centroid) + " in " +
           quoted(s.region);
  }
  if (s.check == "non_delaunay_faces") {
    std::snprintf(text, sizeof text, "a vertex %.3g nm inside the sphere", s.value * 1e3);
    return std::string(text) + " of the face at " + point_text(s.centroid) + " between " +
           quoted(s.region) + " and " + quoted(s.other_regions.front());
  }
  if (s.object == "polygon")
    return "the polygon between " + quoted(s.region) + " and " + quoted(s.other_regions.front()) +
           " around " + point_text(s.centroid);
  if (s.object == "plc_edge") return "the structure's edge at " + point_text(s.centroid);
  return "the " + s.object + " at " + point_text(s.centroid) + " in " + quoted(s.region);
}

}  // namespace

std::vector<ViolationSite> locate_violations(const Mesh& mesh, const MeshQuality& quality) {
  if (quality.violations() - quality.topology.violations() == 0) return {};
  const std::vector<int> kept = detail::checkable_tetrahedra(mesh, quality.topology);
  if (kept.size() == mesh.tets.size()) return sites_of(mesh, quality);
  // As verify_mesh: on the tetrahedra the guarantees are defined for,
  // numbered back to the mesh's.
  std::vector<ViolationSite> sites = sites_of(detail::restricted_to(mesh, kept), quality);
  for (ViolationSite& s : sites)
    if (s.tetrahedron >= 0) s.tetrahedron = kept[s.tetrahedron];
  return sites;
}

std::string describe_violations(const MeshQuality& q, const std::vector<ViolationSite>& sites) {
  std::string out;
  for (const GuaranteeCount& g : guarantee_counts(q)) {
    if (g.count.value_or(0) == 0) continue;
    out += (out.empty() ? "" : "\n") + std::string("  ") + std::to_string(*g.count) + " " + g.name;
    if (const ViolationSite* s = worst_site(sites, g.name))
      out += std::string(s->centre ? ", worst " : ", e.g. ") + site_words(*s);
  }
  for (const std::string& problem : q.topology.first_problems)
    out += (out.empty() ? "" : "\n") + std::string("  ") + problem;
  return out;
}

}  // namespace tessera
