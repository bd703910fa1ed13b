// SPDX-License-Identifier: GPL-3.0-or-later
// check_topology: whether the tetrahedra form a valid mesh at all (no
// crack, overlap, flat or inverted tetrahedron, a closed boundary), for any
// mesh. Orientation by CGAL's exact predicate, so that a sliver of positive
// orientation is told apart from a truly flat tetrahedron.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <tuple>
#include <unordered_map>

#include "mesher/detail/point_locator.hpp"
#include "mesher/detail/topology.hpp"
#include "mesher/detail/vec.hpp"
#include "mesher/detail/verify_topology.hpp"

namespace tessera {

using namespace vec;

long MeshTopology::violations() const {
  return coincident_nodes + flat_tetrahedra + inverted_tetrahedra + non_manifold_faces +
         folded_faces + non_manifold_boundary_edges + overlapping_edges + internal_boundary_faces +
         volume_mismatch;
}

int exact_orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto point = [](const Vec3& p) { return K::Point_3(p[0], p[1], p[2]); };
  return static_cast<int>(CGAL::orientation(point(a), point(b), point(c), point(d)));
}

namespace {

using detail::kTetFaces;

std::string format_point(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g) um", p[0], p[1], p[2]);
  return text;
}

Vec3 centroid(const Mesh& mesh, const Tet& t) {
  Vec3 c{0, 0, 0};
  for (int v : t) c = c + 0.25 * mesh.points[v];
  return c;
}

std::string describe_tet(const Mesh& mesh, int t) {
  const Tet& k = mesh.tets[t];
  return "tetrahedron " + std::to_string(t) + " (nodes " + std::to_string(k[0]) + " " +
         std::to_string(k[1]) + " " + std::to_string(k[2]) + " " + std::to_string(k[3]) +
         ", centroid " + format_point(centroid(mesh, k)) + ")";
}

/// Records the first offending object of a check.
void note(MeshTopology& topology, long& count, const char* check, const std::string& what) {
  if (count++ == 0) topology.first_problems.push_back(std::string(check) + ": " + what);
}

// ---- coincident nodes: a hash grid of cells a few tolerances wide ----------

struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& c) const {
    const auto mix = [](std::uint64_t h, std::int64_t v) {
      return (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ull;
    };
    return mix(mix(mix(0xcbf29ce484222325ull, c.i), c.j), c.k);
  }
};

double bounding_extent(const Mesh& mesh) {
  Vec3 lo = mesh.points.front(), hi = mesh.points.front();
  for (const Vec3& p : mesh.points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

void check_coincident_nodes(const Mesh& mesh, MeshTopology& topology) {
  if (mesh.points.empty()) return;
  const double tol = MeshTopology::kCoincidentTolerance * bounding_extent(mesh);
  // Cells four tolerances wide: a node looks into a neighbouring cell only
  // when it lies within the tolerance of the border, which is rare.
  const double h = tol > 0 ? 4 * tol : 1;
  std::unordered_map<CellKey, std::vector<int>, CellHash> cells;
  cells.reserve(mesh.points.size());
  const auto close = [&](const Vec3& p, const Vec3& q) {
    return std::abs(p[0] - q[0]) <= tol && std::abs(p[1] - q[1]) <= tol &&
           std::abs(p[2] - q[2]) <= tol;
  };
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v) {
    const Vec3& p = mesh.points[v];
    std::array<std::int64_t, 3> cell{};
    std::array<std::array<int, 2>, 3> reach{};  // neighbour offsets to look at, per axis
    for (int a = 0; a < 3; ++a) {
      const double x = p[a] / h;
      cell[a] = static_cast<std::int64_t>(std::floor(x));
      const double frac = x - std::floor(x);
      reach[a] = {frac * h <= tol ? -1 : 0, (1 - frac) * h <= tol ? 1 : 0};
    }
    int earlier = -1;
    for (int di = reach[0][0]; di <= reach[0][1] && earlier < 0; ++di)
      for (int dj = reach[1][0]; dj <= reach[1][1] && earlier < 0; ++dj)
        for (int dk = reach[2][0]; dk <= reach[2][1] && earlier < 0; ++dk) {
          const auto it = cells.find({cell[0] + di, cell[1] + dj, cell[2] + dk});
          if (it == cells.end()) continue;
          for (int u : it->second)
            if (close(mesh.points[u], p)) {
              earlier = u;
              break;
            }
        }
    if (earlier >= 0)
      note(topology, topology.coincident_nodes, "coincident_nodes",
           "node " + std::to_string(v) + " at " + format_point(p) + " coincides with node " +
               std::to_string(earlier) + " at " + format_point(mesh.points[earlier]) +
               " (a crack: tetrahedra that should share the node each have a copy)");
    cells[{cell[0], cell[1], cell[2]}].push_back(v);
  }
}

// ---- orientation -----------------------------------------------------------

std::vector<int> check_orientation(const Mesh& mesh, MeshTopology& topology) {
  std::vector<int> sign(mesh.tets.size());
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t) {
    const Tet& k = mesh.tets[t];
    sign[t] = exact_orientation(mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]],
                                mesh.points[k[3]]);
    if (sign[t] == 0)
      note(topology, topology.flat_tetrahedra, "flat_tetrahedra",
           describe_tet(mesh, t) + " is flat: its four nodes are exactly coplanar");
    else if (sign[t] < 0)
      note(topology, topology.inverted_tetrahedra, "inverted_tetrahedra",
           describe_tet(mesh, t) + " is inverted (negative orientation)");
  }
  return sign;
}

// ---- faces -----------------------------------------------------------------

struct FaceEntry {
  Tri key;  ///< sorted node ids
  int tet, local;
};

std::vector<FaceEntry> sorted_faces(const Mesh& mesh) {
  std::vector<FaceEntry> entries;
  entries.reserve(mesh.tets.size() * 4);
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      const auto& l = kTetFaces[f];
      Tri key{mesh.tets[t][l[0]], mesh.tets[t][l[1]], mesh.tets[t][l[2]]};
      std::sort(key.begin(), key.end());
      entries.push_back({key, t, f});
    }
  std::sort(entries.begin(), entries.end(), [](const FaceEntry& a, const FaceEntry& b) {
    return std::tie(a.key, a.tet) < std::tie(b.key, b.tet);
  });
  return entries;
}

std::string describe_face(const Mesh& mesh, const Tri& f) {
  const Vec3 c = (1.0 / 3) * (mesh.points[f[0]] + mesh.points[f[1]] + mesh.points[f[2]]);
  return "the triangle of nodes " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
         std::to_string(f[2]) + " at " + format_point(c);
}

/// Whether the two tetrahedra on a shared triangle lie on opposite sides of it.
bool on_opposite_sides(const Mesh& mesh, const Tri& f, int t1, int l1, int t2, int l2) {
  const Vec3 &a = mesh.points[f[0]], &b = mesh.points[f[1]], &c = mesh.points[f[2]];
  const int s1 = exact_orientation(a, b, c, mesh.points[mesh.tets[t1][l1]]);
  const int s2 = exact_orientation(a, b, c, mesh.points[mesh.tets[t2][l2]]);
  return s1 * s2 < 0;
}

/// Interior triangles in two tetrahedra on opposite sides, none in three;
/// returns the boundary triangles (those of one tetrahedron).
std::vector<FaceEntry> check_faces(const Mesh& mesh, const std::vector<int>& sign,
                                   MeshTopology& topology) {
  const std::vector<FaceEntry> entries = sorted_faces(mesh);
  std::vector<FaceEntry> boundary;
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    const FaceEntry& e = entries[i];
    if (j - i == 1) {
      boundary.push_back(e);
    } else if (j - i > 2) {
      std::string tets;
      for (std::size_t k = i; k < j; ++k)
        tets += (k == i ? "" : ", ") + std::to_string(entries[k].tet);
      note(topology, topology.non_manifold_faces, "non_manifold_faces",
           describe_face(mesh, e.key) + " is shared by " + std::to_string(j - i) + " tetrahedra (" +
               tets + "): they overlap");
    } else {
      const FaceEntry& o = entries[i + 1];
      // A flat tetrahedron has no side; it is counted once, as flat.
      if (sign[e.tet] != 0 && sign[o.tet] != 0 &&
          !on_opposite_sides(mesh, e.key, e.tet, e.local, o.tet, o.local))
        note(topology, topology.folded_faces, "folded_faces",
             "tetrahedra " + std::to_string(e.tet) + " and " + std::to_string(o.tet) +
                 " lie on the same side of " + describe_face(mesh, e.key) +
                 ": one is folded over the other");
    }
    i = j;
  }
  return boundary;
}

// ---- edges: the boundary surface and the winding around each edge --------

std::string describe_edge(const Mesh& mesh, const std::array<int, 2>& e) {
  return "edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) + " at " +
         format_point(midpoint(mesh.points[e[0]], mesh.points[e[1]]));
}

/// Boundary triangles at each edge of the table.
std::vector<int> boundary_triangles_per_edge(const detail::EdgeTable& edges,
                                             const std::vector<FaceEntry>& boundary) {
  std::vector<int> count(edges.edges.size(), 0);
  for (const FaceEntry& b : boundary) {
    const Tri& f = b.key;
    for (const auto& [a, b] : {std::array<int, 2>{f[0], f[1]}, {f[0], f[2]}, {f[1], f[2]}}) {
      const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
      const auto it = std::lower_bound(edges.edges.begin(), edges.edges.end(), key);
      ++count[it - edges.edges.begin()];
    }
  }
  return count;
}

/// The dihedral angle of tetrahedron p at its edge (i, j), in [0, π].
double dihedral_angle(const std::array<Vec3, 4>& p, int i, int j) {
  int others[2], m = 0;
  for (int v = 0; v < 4; ++v)
    if (v != i && v != j) others[m++] = v;
  const Vec3 e = p[j] - p[i];
  const Vec3 n1 = cross(e, p[others[0]] - p[i]);
  const Vec3 n2 = cross(e, p[others[1]] - p[i]);
  return std::atan2(norm(cross(n1, n2)), dot(n1, n2));
}

void check_edges(const Mesh& mesh, const std::vector<int>& sign,
                 const std::vector<FaceEntry>& boundary, MeshTopology& topology) {
  const detail::EdgeTable edges = detail::build_edge_table(mesh.tets);
  const std::vector<int> on_boundary = boundary_triangles_per_edge(edges, boundary);
  for (std::size_t e = 0; e < edges.edges.size(); ++e)
    if (on_boundary[e] != 0 && on_boundary[e] != 2)
      note(topology, topology.non_manifold_boundary_edges, "non_manifold_boundary_edges",
           "boundary " + describe_edge(mesh, edges.edges[e]) + " is in " +
               std::to_string(on_boundary[e]) +
               " boundary triangles, not 2: the boundary surface is " +
               (on_boundary[e] % 2 ? "open" : "pinched") + " there");
  std::vector<double> turn(edges.edges.size(), 0.0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (sign[t] == 0) continue;  // no angles; counted as flat
    const auto& k = mesh.tets[t];
    const std::array<Vec3, 4> p{mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]],
                                mesh.points[k[3]]};
    for (int l = 0; l < 6; ++l)
      turn[edges.tet_edges[t][l]] += dihedral_angle(p, kTetEdges[l][0], kTetEdges[l][1]);
  }
  constexpr double kTurn = 2 * M_PI;
  for (std::size_t e = 0; e < edges.edges.size(); ++e) {
    const bool interior = on_boundary[e] == 0;
    const double excess = turn[e] - kTurn;
    if (excess > MeshTopology::kWindingTolerance ||
        (interior && excess < -MeshTopology::kWindingTolerance)) {
      char turns[32];
      std::snprintf(turns, sizeof turns, "%.6g", turn[e] / kTurn);
      note(topology, topology.overlapping_edges, "overlapping_edges",
           "the tetrahedra around " + std::string(interior ? "interior " : "boundary ") +
               describe_edge(mesh, edges.edges[e]) + " turn " + turns + " times around it, not " +
               (interior ? "once" : "at most once") +
               (excess > 0 ? ": they overlap" : ": a gap (or only flat tetrahedra) beside it"));
    }
  }
}

// ---- boundary triangles inside the mesh ------------------------------------

/// A point just outside boundary triangle b, off it along its outward
/// normal by kOffset of its longest edge.
Vec3 just_outside(const Mesh& mesh, const FaceEntry& b) {
  constexpr double kOffset = 1e-5;
  const Tet& t = mesh.tets[b.tet];
  const auto& l = kTetFaces[b.local];
  const Vec3 &p = mesh.points[t[l[0]]], &q = mesh.points[t[l[1]]], &r = mesh.points[t[l[2]]];
  Vec3 n = normalized(cross(q - p, r - p));
  if (dot(n, mesh.points[t[b.local]] - p) > 0) n = -1.0 * n;
  const double longest = std::max({norm(q - p), norm(r - q), norm(p - r)});
  return (1.0 / 3) * (p + q + r) + (kOffset * longest) * n;
}

void check_boundary_inside(const Mesh& mesh, const std::vector<int>& sign,
                           const std::vector<FaceEntry>& boundary, MeshTopology& topology) {
  if (boundary.empty()) return;
  const detail::PointLocator locator(mesh);
  // In the closure of a tetrahedron: the point is far outside a valid mesh
  // in rounding terms, so no tolerance is needed either way (and a negative
  // one would make the locator skip points on the border of its bins).
  constexpr double kInside = 0;
  for (const FaceEntry& b : boundary) {
    if (sign[b.tet] == 0) continue;  // no outside; counted as flat
    const Vec3 q = just_outside(mesh, b);
    for (int region = 0; region < static_cast<int>(mesh.regions.size()); ++region)
      if (locator.in_region(q, region, kInside)) {
        note(topology, topology.internal_boundary_faces, "internal_boundary_faces",
             describe_face(mesh, b.key) + ", on the boundary of tetrahedron " +
                 std::to_string(b.tet) + " only, has the mesh (region " +
                 (mesh.regions[region].name.empty() ? std::to_string(region)
                                                    : "'" + mesh.regions[region].name + "'") +
                 ") on its outer side too: a crack, a non-conforming interface or overlapping "
                 "tetrahedra");
        break;
      }
  }
}

// ---- volumes: the tetrahedra's against what the boundary encloses ---------

void check_volumes(const Mesh& mesh, const std::vector<FaceEntry>& boundary,
                   MeshTopology& topology) {
  if (mesh.tets.empty()) return;
  // Volumes about a point of the mesh rather than the origin: a device far
  // from the origin would lose digits to the cones' cancelling parts.
  const Vec3 ref = mesh.points[mesh.tets.front()[0]];
  double tets = 0, enclosed = 0;
  for (const Tet& t : mesh.tets) {
    // Unsigned: an inverted tetrahedron is counted as such above, and
    // still fills its volume.
    tets += std::abs(
        signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]));
  }
  for (const FaceEntry& b : boundary) {
    const Tet& t = mesh.tets[b.tet];
    const auto& l = kTetFaces[b.local];
    const Vec3 &p = mesh.points[t[l[0]]], &q = mesh.points[t[l[1]]], &r = mesh.points[t[l[2]]];
    // The cone from ref over the triangle, signed by the triangle's outward
    // side: outward is away from the tetrahedron's fourth node.
    const double toward = signed_volume(p, q, r, mesh.points[t[b.local]]);
    const double cone = signed_volume(ref, p, q, r);
    enclosed += toward > 0 ? -cone : toward < 0 ? cone : 0;
  }
  topology.tetrahedra_volume_um3 = tets;
  topology.enclosed_volume_um3 = enclosed;
  if (std::abs(tets - enclosed) <= MeshTopology::kVolumeTolerance * tets) return;
  char text[160];
  std::snprintf(text, sizeof text,
                "the tetrahedra's volumes add up to %.9g um^3, the boundary encloses %.9g um^3",
                tets, enclosed);
  note(topology, topology.volume_mismatch, "volume_mismatch",
       std::string(text) + ": volume lost or counted twice where tetrahedra overlap");
}

}  // namespace

namespace detail {

Mesh restricted_to(const Mesh& mesh, const std::vector<int>& kept) {
  Mesh part = mesh;
  part.tets.clear();
  part.tet_region.clear();
  for (int t : kept) {
    part.tets.push_back(mesh.tets[t]);
    part.tet_region.push_back(mesh.tet_region[t]);
  }
  return part;
}

std::vector<int> checkable_tetrahedra(const Mesh& mesh, const MeshTopology& topology) {
  std::vector<char> keep(mesh.tets.size(), 1);
  if (topology.flat_tetrahedra > 0 || topology.non_manifold_faces > 0) {
    const std::vector<FaceEntry> entries = sorted_faces(mesh);
    for (std::size_t i = 0; i < entries.size();) {
      std::size_t j = i + 1;
      while (j < entries.size() && entries[j].key == entries[i].key) ++j;
      for (std::size_t k = i + 2; k < j; ++k) keep[entries[k].tet] = 0;
      i = j;
    }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      const Tet& k = mesh.tets[t];
      if (exact_orientation(mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]],
                            mesh.points[k[3]]) == 0)
        keep[t] = 0;
    }
  }
  std::vector<int> kept;
  for (std::size_t t = 0; t < keep.size(); ++t)
    if (keep[t]) kept.push_back(static_cast<int>(t));
  return kept;
}

long count_region_boundary_triangles(const Mesh& mesh) {
  const std::vector<FaceEntry> entries = sorted_faces(mesh);
  long count = 0;
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    count += j - i != 2 || mesh.tet_region[entries[i].tet] != mesh.tet_region[entries[i + 1].tet];
    i = j;
  }
  return count;
}

}  // namespace detail

MeshTopology check_topology(const Mesh& mesh) {
  MeshTopology topology;
  check_coincident_nodes(mesh, topology);
  const std::vector<int> sign = check_orientation(mesh, topology);
  const std::vector<FaceEntry> boundary = check_faces(mesh, sign, topology);
  check_edges(mesh, sign, boundary, topology);
  check_boundary_inside(mesh, sign, boundary, topology);
  check_volumes(mesh, boundary, topology);
  return topology;
}

}  // namespace tessera
