// SPDX-License-Identifier: GPL-3.0-or-later
// verify_mesh: the six guarantees (docs/design.md, "The guarantees") and
// the topology checks (verify_topology.cpp), computed for any mesh.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "mesher/detail/checks.hpp"
#include "mesher/detail/exact_sphere.hpp"
#include "mesher/detail/point_locator.hpp"
#include "mesher/detail/vec.hpp"
#include "mesher/detail/verify_topology.hpp"

namespace tessera {

using namespace vec;

long MeshQuality::violations() const {
  long total = topology.violations();
  for (const GuaranteeCount& g : guarantee_counts(*this)) total += g.count.value_or(0);
  return total;
}

namespace detail {

double length_tolerance(const Mesh& mesh) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : mesh.points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  double extent = 0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, hi[a] - lo[a]);
  return 1e-9 * extent;
}

std::array<Vec3, 4> tet_points(const Mesh& mesh, const Tet& t) {
  return {mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]};
}

RegionCouplings region_couplings(const Mesh& mesh) {
  RegionCouplings c;
  c.edges = build_edge_table(mesh.tets);
  c.edge_length.resize(c.edges.edges.size());
  for (size_t e = 0; e < c.edges.edges.size(); ++e)
    c.edge_length[e] = norm(mesh.points[c.edges.edges[e][1]] - mesh.points[c.edges.edges[e][0]]);
  c.area.assign(mesh.regions.size(), {});
  c.area_scale.assign(mesh.regions.size(), {});
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    auto& area = c.area[mesh.tet_region[t]];
    auto& scale = c.area_scale[mesh.tet_region[t]];
    if (area.empty()) {
      area.assign(c.edges.edges.size(), 0.0);
      scale.assign(c.edges.edges.size(), 0.0);
    }
    const VoronoiPieces pieces = voronoi_pieces(tet_points(mesh, mesh.tets[t]));
    for (int e = 0; e < 6; ++e) {
      area[c.edges.tet_edges[t][e]] += pieces.edge_area[e];
      scale[c.edges.tet_edges[t][e]] += pieces.edge_area_scale[e];
    }
  }
  return c;
}

std::string region_label(const Mesh& mesh, int region) {
  if (region < 0) return "outside";
  const std::string& name = mesh.regions[region].name;
  return name.empty() ? std::to_string(region) : name;
}

long count_non_delaunay(const Mesh& mesh, const FaceTable& faces, MeshFlags* flags, Sites* sites) {
  long count = 0;
  for (size_t f = 0; f < faces.faces.size(); ++f) {
    const int t1 = faces.tets[f][0], t2 = faces.tets[f][1];
    if (t2 < 0) continue;
    const auto p = tet_points(mesh, mesh.tets[t1]);
    const Vec3 c = circumcenter(p[0], p[1], p[2], p[3]);
    const double r2 = norm2(p[0] - c);
    const Vec3& e = mesh.points[mesh.tets[t2][faces.local[f][1]]];
    // Strictly inside by more than rounding: cospherical points are legal.
    // Rounding in the centre of a flat tetrahedron can pass that margin
    // too, so a face flagged in floating point is decided exactly.
    constexpr double kMargin = 1e-9;
    if (r2 - norm2(e - c) > kMargin * r2 &&
        exact_inside_margin(p[0], p[1], p[2], p[3], e) > kMargin) {
      ++count;
      if (flags) flags->non_delaunay[t1] = flags->non_delaunay[t2] = 1;
      if (sites) {
        const Tri& tri = faces.faces[f];
        ViolationSite v;
        v.check = "non_delaunay_faces";
        v.object = "face";
        v.tetrahedron = t1;
        v.nodes = {tri[0], tri[1], tri[2]};
        v.region = region_label(mesh, mesh.tet_region[t1]);
        v.other_regions = {region_label(mesh, mesh.tet_region[t2])};
        v.centroid = (1.0 / 3) * (mesh.points[tri[0]] + mesh.points[tri[1]] + mesh.points[tri[2]]);
        v.value = std::sqrt(r2) - norm(e - c);
        sites->push_back(std::move(v));
      }
    }
  }
  return count;
}

namespace {

/// Inside the tetrahedron itself (the common case) or else anywhere in its region.
bool in_own_region(const Mesh& mesh, const PointLocator& locator, int t, const Vec3& p) {
  const auto l = barycentric(mesh, mesh.tets[t], p);
  constexpr double tol = 1e-9;
  if (l[0] >= -tol && l[1] >= -tol && l[2] >= -tol && l[3] >= -tol) return true;
  return locator.in_region(p, mesh.tet_region[t], tol);
}

}  // namespace

namespace {

/// Calls found(t, face, from, centre) for each circumcentre of tetrahedron
/// t (its own when `own`, face -1; its faces' when `faces`, face the local
/// face, kTetFaces) that lies outside t's region; `from` is the
/// tetrahedron's or the face's centroid.
template <class Found>
void walk_centres_outside(const Mesh& mesh, bool own, bool faces, Found found) {
  const PointLocator locator(mesh);
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto p = tet_points(mesh, mesh.tets[t]);
    const int tet = static_cast<int>(t);
    if (own) {
      const Vec3 c = circumcenter(p[0], p[1], p[2], p[3]);
      if (!in_own_region(mesh, locator, tet, c))
        found(tet, -1, 0.25 * (p[0] + p[1] + p[2] + p[3]), c);
    }
    if (!faces) continue;
    for (int k = 0; k < 4; ++k) {
      const auto& f = kTetFaces[k];
      const Vec3 c = circumcenter(p[f[0]], p[f[1]], p[f[2]]);
      if (!in_own_region(mesh, locator, tet, c))
        found(tet, k, (1.0 / 3) * (p[f[0]] + p[f[1]] + p[f[2]]), c);
    }
  }
}

}  // namespace

/// A circumcentre outside its tetrahedron's region, as a site.
ViolationSite centre_site(const Mesh& mesh, int t, int face, const Vec3& from, const Vec3& centre) {
  ViolationSite v;
  v.check = face < 0 ? "circumcenters_outside_region" : "face_circumcenters_outside_region";
  v.object = face < 0 ? "tetrahedron" : "face";
  v.tetrahedron = t;
  const Tet& k = mesh.tets[t];
  if (face < 0)
    v.nodes = {k[0], k[1], k[2], k[3]};
  else
    for (int l : kTetFaces[face]) v.nodes.push_back(k[l]);
  v.region = region_label(mesh, mesh.tet_region[t]);
  v.centroid = from;
  v.centre = centre;
  return v;
}

long count_circumcenters_outside(const Mesh& mesh, MeshFlags* flags, Sites* sites) {
  long count = 0;
  walk_centres_outside(mesh, true, false, [&](int t, int face, const Vec3& from, const Vec3& c) {
    ++count;
    if (flags) flags->circumcenter_outside[t] = 1;
    if (sites) sites->push_back(centre_site(mesh, t, face, from, c));
  });
  return count;
}

long count_face_circumcenters_outside(const Mesh& mesh, MeshFlags* flags, Sites* sites) {
  long count = 0;
  walk_centres_outside(mesh, false, true, [&](int t, int face, const Vec3& from, const Vec3& c) {
    ++count;
    if (flags) flags->face_circumcenter_outside[t] = 1;
    if (sites) sites->push_back(centre_site(mesh, t, face, from, c));
  });
  return count;
}

std::vector<CentreOutside> centres_outside(const Mesh& mesh) {
  std::vector<CentreOutside> out;
  walk_centres_outside(mesh, true, true, [&](int t, int, const Vec3& from, const Vec3& centre) {
    out.push_back({t, from, centre});
  });
  return out;
}

long count_negative_couplings(const Mesh& mesh, const RegionCouplings& c, MeshFlags* flags,
                              Sites* sites) {
  long count = 0;
  std::vector<std::vector<char>> negative(c.area.size());
  for (size_t r = 0; r < c.area.size(); ++r) {
    negative[r].assign(c.area[r].size(), 0);
    for (size_t e = 0; e < c.area[r].size(); ++e)
      if (c.negative(r, e)) {
        negative[r][e] = 1;
        ++count;
        if (!sites) continue;
        const auto [a, b] = c.edges.edges[e];
        ViolationSite v;
        v.check = "negative_couplings";
        v.object = "edge";
        v.nodes = {a, b};
        v.region = region_label(mesh, static_cast<int>(r));
        v.centroid = midpoint(mesh.points[a], mesh.points[b]);
        v.value = c.area[r][e] / c.edge_length[e];
        sites->push_back(std::move(v));
      }
  }
  if (flags)
    for (size_t t = 0; t < mesh.tets.size(); ++t)
      for (int e : c.edges.tet_edges[t])
        if (negative[mesh.tet_region[t]][e]) flags->negative_coupling[t] = 1;
  return count;
}

void shape_statistics(const Mesh& mesh, MeshQuality& q, MeshFlags* flags) {
  q.min_dihedral_deg = 180;
  q.max_radius_edge_ratio = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto p = tet_points(mesh, mesh.tets[t]);
    const Vec3 c = circumcenter(p[0], p[1], p[2], p[3]);
    double shortest = 1e300;
    for (const auto& e : kTetEdges) shortest = std::min(shortest, norm(p[e[1]] - p[e[0]]));
    const double ratio = norm(p[0] - c) / shortest;
    // Outward face normals; the dihedral angle at an edge is pi minus the
    // angle between the normals of its two faces.
    std::array<Vec3, 4> normal;
    for (int f = 0; f < 4; ++f) {
      const auto& v = kTetFaces[f];
      normal[f] = normalized(cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]));
      if (dot(normal[f], p[f] - p[v[0]]) > 0) normal[f] = -1.0 * normal[f];
    }
    double min_angle = 180;
    for (const auto& e : kTetEdges) {
      // The faces containing edge (i, j) are those opposite the other two vertices.
      int others[2], m = 0;
      for (int v = 0; v < 4; ++v)
        if (v != e[0] && v != e[1]) others[m++] = v;
      const double cosine = std::clamp(-dot(normal[others[0]], normal[others[1]]), -1.0, 1.0);
      min_angle = std::min(min_angle, std::acos(cosine) * 180.0 / M_PI);
    }
    q.min_dihedral_deg = std::min(q.min_dihedral_deg, min_angle);
    q.max_radius_edge_ratio = std::max(q.max_radius_edge_ratio, ratio);
    if (flags) {
      flags->radius_edge_ratio[t] = ratio;
      flags->min_dihedral_deg[t] = min_angle;
    }
  }
}

}  // namespace detail

namespace {

MeshFlags cleared_flags(size_t n) {
  return MeshFlags{std::vector<unsigned char>(n, 0), std::vector<unsigned char>(n, 0),
                   std::vector<unsigned char>(n, 0), std::vector<unsigned char>(n, 0),
                   std::vector<double>(n, 0),        std::vector<double>(n, 0)};
}

/// The six guarantees and shape statistics, on a mesh whose topology lets
/// them be defined (no flat tetrahedron, no triangle in three).
MeshQuality verify_guarantees(const Mesh& mesh, MeshFlags* flags) {
  using namespace detail;
  if (flags) *flags = cleared_flags(mesh.tets.size());
  MeshQuality q;
  const FaceTable faces = build_face_table(mesh.tets);
  const RegionCouplings couplings = region_couplings(mesh);
  q.non_delaunay_faces = count_non_delaunay(mesh, faces, flags);
  q.circumcenters_outside_region = count_circumcenters_outside(mesh, flags);
  q.face_circumcenters_outside_region = count_face_circumcenters_outside(mesh, flags);
  q.negative_couplings = count_negative_couplings(mesh, couplings, flags);
  shape_statistics(mesh, q, flags);
  if (mesh.plc) {
    q.missing_boundary_faces =
        count_missing_boundary_faces(mesh, *mesh.plc, faces, couplings.edges);
    q.isolated_boundary_nodes = count_isolated_boundary_nodes(mesh, *mesh.plc, couplings);
  }
  return q;
}

/// The guarantees on the tetrahedra `kept` only, their flags put back at
/// the tetrahedra's places in `mesh`.
MeshQuality verify_guarantees_on(const Mesh& mesh, const std::vector<int>& kept, MeshFlags* flags) {
  const Mesh part = detail::restricted_to(mesh, kept);
  MeshFlags part_flags;
  const MeshQuality q = verify_guarantees(part, flags ? &part_flags : nullptr);
  if (flags) {
    *flags = cleared_flags(mesh.tets.size());
    for (size_t i = 0; i < kept.size(); ++i) {
      flags->non_delaunay[kept[i]] = part_flags.non_delaunay[i];
      flags->circumcenter_outside[kept[i]] = part_flags.circumcenter_outside[i];
      flags->face_circumcenter_outside[kept[i]] = part_flags.face_circumcenter_outside[i];
      flags->negative_coupling[kept[i]] = part_flags.negative_coupling[i];
      flags->radius_edge_ratio[kept[i]] = part_flags.radius_edge_ratio[i];
      flags->min_dihedral_deg[kept[i]] = part_flags.min_dihedral_deg[i];
    }
  }
  return q;
}

}  // namespace

MeshQuality verify_mesh(const Mesh& mesh, MeshFlags* flags) {
  MeshTopology topology = check_topology(mesh);
  const std::vector<int> kept = detail::checkable_tetrahedra(mesh, topology);
  MeshQuality q = kept.size() == mesh.tets.size() ? verify_guarantees(mesh, flags)
                                                  : verify_guarantees_on(mesh, kept, flags);
  q.topology = std::move(topology);
  return q;
}

std::vector<GuaranteeCount> guarantee_counts(const MeshQuality& q) {
  return {{"missing_boundary_faces", q.missing_boundary_faces},
          {"non_delaunay_faces", q.non_delaunay_faces},
          {"circumcenters_outside_region", q.circumcenters_outside_region},
          {"face_circumcenters_outside_region", q.face_circumcenters_outside_region},
          {"negative_couplings", q.negative_couplings},
          {"isolated_boundary_nodes", q.isolated_boundary_nodes}};
}

}  // namespace tessera
