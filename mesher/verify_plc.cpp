// SPDX-License-Identifier: GPL-3.0-or-later
// The checks that need the PLC: boundary recovery and isolated boundary nodes.
#include <algorithm>
#include <cmath>
#include <map>

#include "mesher/detail/checks.hpp"
#include "mesher/detail/polygon.hpp"

namespace tessera::detail {

namespace {

/// For each node, the sorted indices of the PLC polygons it lies on.
std::vector<std::vector<int>> polygon_membership(const Mesh& mesh, const Plc& plc, double tol) {
  std::vector<std::vector<int>> member(mesh.points.size());
  for (size_t p = 0; p < plc.polygons.size(); ++p) {
    const PolygonGeometry g = polygon_geometry(plc.polygons[p]);
    for (size_t v = 0; v < mesh.points.size(); ++v)
      if (on_polygon(plc.polygons[p], g, mesh.points[v], tol))
        member[v].push_back(static_cast<int>(p));
  }
  return member;
}

std::vector<int> common(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

int region_of(const Mesh& mesh, int tet) {
  return tet < 0 ? -1 : mesh.tet_region[tet];
}

/// Polygons whose area is not covered exactly by mesh faces that separate
/// the polygon's two regions.
long count_uncovered_polygons(const Mesh& mesh, const Plc& plc, const FaceTable& faces,
                              const std::vector<std::vector<int>>& member, double tol,
                              Sites* sites) {
  std::vector<double> covered(plc.polygons.size(), 0.0);
  std::vector<char> wrong_sides(plc.polygons.size(), 0);
  std::vector<PolygonGeometry> geometry;
  for (const PlcPolygon& poly : plc.polygons) geometry.push_back(polygon_geometry(poly));
  for (size_t f = 0; f < faces.faces.size(); ++f) {
    const Tri& tri = faces.faces[f];
    const auto shared = common(common(member[tri[0]], member[tri[1]]), member[tri[2]]);
    if (shared.empty()) continue;
    const Vec3 &a = mesh.points[tri[0]], &b = mesh.points[tri[1]], &c = mesh.points[tri[2]];
    const Vec3 centroid{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3,
                        (a[2] + b[2] + c[2]) / 3};
    std::array<int, 2> sides{region_of(mesh, faces.tets[f][0]), region_of(mesh, faces.tets[f][1])};
    std::sort(sides.begin(), sides.end());
    for (int p : shared) {
      if (!on_polygon(plc.polygons[p], geometry[p], centroid, tol)) continue;
      covered[p] += triangle_area(a, b, c);
      auto want = plc.polygons[p].regions;
      std::sort(want.begin(), want.end());
      if (want != sides) wrong_sides[p] = 1;
    }
  }
  long count = 0;
  for (size_t p = 0; p < plc.polygons.size(); ++p)
    if (wrong_sides[p] || std::abs(covered[p] - geometry[p].area) > 1e-8 * geometry[p].area) {
      ++count;
      if (!sites) continue;
      const PlcPolygon& poly = plc.polygons[p];
      ViolationSite v;
      v.check = "missing_boundary_faces";
      v.object = "polygon";
      v.tetrahedron = -1;
      v.region = region_label(mesh, poly.regions[0]);
      v.other_regions = {region_label(mesh, poly.regions[1])};
      Vec3 c{0, 0, 0};
      for (const Vec3& x : poly.vertices)
        for (int a = 0; a < 3; ++a) c[a] += x[a] / static_cast<double>(poly.vertices.size());
      v.centroid = c;
      // Faces with the wrong regions on their sides do not count as covering.
      v.value = wrong_sides[p] ? 0 : covered[p] / geometry[p].area;
      sites->push_back(std::move(v));
    }
  return count;
}

/// PLC edges (deduplicated) that are not chains of mesh edges.
long count_broken_plc_edges(const Mesh& mesh, const Plc& plc, const EdgeTable& edges, double tol,
                            Sites* sites) {
  std::map<std::pair<Vec3, Vec3>, char> segments;
  auto add_ring = [&segments](const std::vector<Vec3>& ring) {
    for (size_t i = 0; i < ring.size(); ++i) {
      Vec3 a = ring[i], b = ring[(i + 1) % ring.size()];
      if (b < a) std::swap(a, b);
      segments[{a, b}] = 1;
    }
  };
  // Hole boundaries are PLC edges too.
  for (const PlcPolygon& poly : plc.polygons) {
    add_ring(poly.vertices);
    for (const auto& hole : poly.holes) add_ring(hole);
  }
  long count = 0;
  for (const auto& [segment, unused] : segments) {
    std::vector<std::pair<double, int>> along;
    for (size_t v = 0; v < mesh.points.size(); ++v) {
      const double t = on_segment(segment.first, segment.second, mesh.points[v], tol);
      if (t >= 0) along.push_back({t, static_cast<int>(v)});
    }
    std::sort(along.begin(), along.end());
    bool ok = along.size() >= 2 && along.front().first < 1e-9 && along.back().first > 1 - 1e-9;
    for (size_t k = 0; ok && k + 1 < along.size(); ++k) {
      const std::array<int, 2> key{std::min(along[k].second, along[k + 1].second),
                                   std::max(along[k].second, along[k + 1].second)};
      ok = std::binary_search(edges.edges.begin(), edges.edges.end(), key);
    }
    if (!ok) {
      ++count;
      if (!sites) continue;
      ViolationSite v;
      v.check = "missing_boundary_faces";
      v.object = "plc_edge";
      for (int a = 0; a < 3; ++a) v.centroid[a] = 0.5 * (segment.first[a] + segment.second[a]);
      sites->push_back(std::move(v));
    }
  }
  return count;
}

}  // namespace

long count_missing_boundary_faces(const Mesh& mesh, const Plc& plc, const FaceTable& faces,
                                  const EdgeTable& edges, Sites* sites) {
  const double tol = length_tolerance(mesh);
  const auto member = polygon_membership(mesh, plc, tol);
  return count_uncovered_polygons(mesh, plc, faces, member, tol, sites) +
         count_broken_plc_edges(mesh, plc, edges, tol, sites);
}

long count_isolated_boundary_nodes(const Mesh& mesh, const Plc& plc, const RegionCouplings& c,
                                   Sites* sites) {
  const double tol = length_tolerance(mesh);
  const auto member = polygon_membership(mesh, plc, tol);
  std::vector<char> isolated(mesh.points.size(), 0);
  for (size_t r = 0; r < c.area.size(); ++r) {
    if (c.area[r].empty()) continue;
    // Polygons bounding region r that each node lies on.
    auto in_r = [&](int node) {
      std::vector<int> out;
      for (int p : member[node]) {
        const auto& sides = plc.polygons[p].regions;
        if (sides[0] == static_cast<int>(r) || sides[1] == static_cast<int>(r)) out.push_back(p);
      }
      return out;
    };
    std::vector<char> in_region(mesh.points.size(), 0), connected(mesh.points.size(), 0);
    for (size_t t = 0; t < mesh.tets.size(); ++t)
      if (mesh.tet_region[t] == static_cast<int>(r))
        for (int v : mesh.tets[t]) in_region[v] = 1;
    // A boundary node must couple, with a positive coupling, to some node
    // that leaves at least one of the polygons it lies on.
    for (size_t e = 0; e < c.edges.edges.size(); ++e) {
      if (!c.positive(r, e)) continue;
      const int a = c.edges.edges[e][0], b = c.edges.edges[e][1];
      const auto pa = in_r(a), pb = in_r(b);
      if (!std::includes(pb.begin(), pb.end(), pa.begin(), pa.end())) connected[a] = 1;
      if (!std::includes(pa.begin(), pa.end(), pb.begin(), pb.end())) connected[b] = 1;
    }
    for (size_t v = 0; v < mesh.points.size(); ++v)
      if (in_region[v] && !connected[v] && !in_r(static_cast<int>(v)).empty()) {
        if (sites && !isolated[v]) {
          ViolationSite site;
          site.check = "isolated_boundary_nodes";
          site.object = "node";
          site.nodes = {static_cast<int>(v)};
          site.region = region_label(mesh, static_cast<int>(r));
          site.centroid = mesh.points[v];
          sites->push_back(std::move(site));
        }
        isolated[v] = 1;
      }
  }
  return std::count(isolated.begin(), isolated.end(), 1);
}

}  // namespace tessera::detail
