// SPDX-License-Identifier: GPL-3.0-or-later
// check_topology on good meshes (every count 0) and on broken ones, each
// breaking exactly the check that names it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesher/mesher.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

Mesh bar_mesh(double h = 0.5) {
  return build_tensor_mesh(test::silicon_bar(2, 1, 1e16, 1e16), test::uniform_options(h, h, h));
}

Vec3 tet_centroid(const Mesh& mesh, const Tet& t) {
  Vec3 c{0, 0, 0};
  for (int v : t)
    for (int a = 0; a < 3; ++a) c[a] += 0.25 * mesh.points[v][a];
  return c;
}

/// Gives the tetrahedra right of the plane x = at their own copies of the
/// plane's nodes, shifted by `shift` along x: two halves that no longer
/// share a face. Returns the number of nodes copied.
long crack_at(Mesh& mesh, double at, double shift = 0) {
  std::vector<int> copy(mesh.points.size(), -1);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (tet_centroid(mesh, mesh.tets[t])[0] < at) continue;
    for (int& v : mesh.tets[t]) {
      if (mesh.points[v][0] != at) continue;
      if (copy[v] < 0) {
        copy[v] = static_cast<int>(mesh.points.size());
        Vec3 p = mesh.points[v];
        p[0] += shift;
        mesh.points.push_back(p);
      }
      v = copy[v];
    }
  }
  return static_cast<long>(mesh.points.size() - copy.size());
}

void expect_valid(const MeshTopology& t) {
  EXPECT_EQ(t.coincident_nodes, 0);
  EXPECT_EQ(t.flat_tetrahedra, 0);
  EXPECT_EQ(t.inverted_tetrahedra, 0);
  EXPECT_EQ(t.non_manifold_faces, 0);
  EXPECT_EQ(t.folded_faces, 0);
  EXPECT_EQ(t.non_manifold_boundary_edges, 0);
  EXPECT_EQ(t.overlapping_edges, 0);
  EXPECT_EQ(t.internal_boundary_faces, 0);
  EXPECT_EQ(t.volume_mismatch, 0);
  EXPECT_NEAR(t.tetrahedra_volume_um3, t.enclosed_volume_um3, 1e-12 * t.tetrahedra_volume_um3);
  EXPECT_EQ(t.violations(), 0);
  EXPECT_TRUE(t.first_problems.empty());
}

/// The only nonzero count is `count` (a field of t), and the first problem names its check.
void expect_only(const MeshTopology& t, long MeshTopology::*count, const std::string& name) {
  EXPECT_GT(t.*count, 0) << name;
  EXPECT_EQ(t.violations(), t.*count) << name;
  ASSERT_EQ(t.first_problems.size(), 1u);
  EXPECT_EQ(t.first_problems[0].rfind(name + ": ", 0), 0u) << t.first_problems[0];
}

Mesh single_tet(const std::array<Vec3, 4>& p) {
  Mesh mesh;
  mesh.points.assign(p.begin(), p.end());
  mesh.tets = {{0, 1, 2, 3}};
  mesh.tet_region = {0};
  mesh.regions = {{"silicon", "Si"}};
  return mesh;
}

TEST(Topology, TensorMeshIsValid) {
  const Mesh mesh = bar_mesh();
  expect_valid(check_topology(mesh));
  const MeshQuality q = verify_mesh(mesh);
  expect_valid(q.topology);
  EXPECT_EQ(q.violations(), 0);
}

TEST(Topology, ExactOrientationTellsASliverFromAFlatTetrahedron) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(exact_orientation(a, b, c, {0.3, 0.3, 1}), 1);  // det[b-a, c-a, d-a] > 0
  EXPECT_EQ(exact_orientation(a, b, c, {0.3, 0.3, -1}), -1);
  EXPECT_EQ(exact_orientation(a, b, c, {0.3, 0.3, 0}), 0);
  // 1e-30 of the edge's cube: lost to a volume threshold, not to the exact sign.
  EXPECT_EQ(exact_orientation(a, b, c, {0.3, 0.3, 1e-30}), 1);
  expect_valid(check_topology(single_tet({a, b, c, Vec3{0.3, 0.3, 1e-30}})));
}

TEST(Topology, FlatTetrahedronIsCountedAndTheOtherChecksStillRun) {
  // Four coplanar nodes (z = 0), as a file may hold them.
  Mesh mesh = single_tet({Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  const MeshTopology t = check_topology(mesh);
  EXPECT_EQ(t.flat_tetrahedra, 1);
  ASSERT_FALSE(t.first_problems.empty());
  EXPECT_NE(t.first_problems[0].find("flat_tetrahedra: tetrahedron 0 (nodes 0 1 2 3"),
            std::string::npos)
      << t.first_problems[0];
  EXPECT_NE(t.first_problems[0].find("exactly coplanar"), std::string::npos);
  // Beside a good mesh: the six guarantees are computed on the others.
  mesh = bar_mesh();
  const int n = static_cast<int>(mesh.points.size());
  mesh.points.push_back({5, 0, 0});
  mesh.points.push_back({6, 0, 0});
  mesh.points.push_back({5, 1, 0});
  mesh.points.push_back({6, 1, 0});
  mesh.tets.push_back({n, n + 1, n + 2, n + 3});
  mesh.tet_region.push_back(0);
  MeshFlags flags;
  const MeshQuality q = verify_mesh(mesh, &flags);
  EXPECT_EQ(q.topology.flat_tetrahedra, 1);
  EXPECT_EQ(q.non_delaunay_faces, 0);
  EXPECT_EQ(q.negative_couplings, 0);
  EXPECT_EQ(flags.non_delaunay.size(), mesh.tets.size());
}

TEST(Topology, InvertedTetrahedronIsCounted) {
  Mesh mesh = bar_mesh();
  std::swap(mesh.tets[7][1], mesh.tets[7][2]);
  const MeshTopology t = check_topology(mesh);
  // The geometry is unchanged: only the stored orientation is wrong.
  expect_only(t, &MeshTopology::inverted_tetrahedra, "inverted_tetrahedra");
  EXPECT_EQ(t.inverted_tetrahedra, 1);
  EXPECT_NE(t.first_problems[0].find("tetrahedron 7 "), std::string::npos);
}

TEST(Topology, CrackIsCoincidentNodesAndInternalBoundaryFaces) {
  Mesh mesh = bar_mesh();
  const long copied = crack_at(mesh, 1.0);
  EXPECT_EQ(copied, 9);  // the 3 x 3 nodes of the plane x = 1
  const MeshTopology t = check_topology(mesh);
  // Two closed halves: each boundary is a closed manifold, faces pair.
  EXPECT_EQ(t.coincident_nodes, copied);
  EXPECT_EQ(t.internal_boundary_faces, 16);  // 8 triangles on each side of the crack
  EXPECT_EQ(t.violations(), copied + 16);
  ASSERT_EQ(t.first_problems.size(), 2u);
  EXPECT_EQ(t.first_problems[0].rfind("coincident_nodes: node ", 0), 0u);
  EXPECT_NE(t.first_problems[0].find("at (1, "), std::string::npos) << t.first_problems[0];
  EXPECT_EQ(t.first_problems[1].rfind("internal_boundary_faces: ", 0), 0u);
}

TEST(Topology, CoincidenceToleranceIsRelativeToTheExtent) {
  Mesh near = bar_mesh();
  crack_at(near, 1.0, 0.5 * MeshTopology::kCoincidentTolerance * 2);  // extent 2 µm
  EXPECT_EQ(check_topology(near).coincident_nodes, 9);
  // Farther apart the copies are distinct nodes, and the crack is still seen.
  Mesh apart = bar_mesh();
  crack_at(apart, 1.0, 1e-9);
  const MeshTopology t = check_topology(apart);
  EXPECT_EQ(t.coincident_nodes, 0);
  EXPECT_EQ(t.internal_boundary_faces, 16);
}

TEST(Topology, HangingNodesAreInternalBoundaryFaces) {
  // The right half of the bar meshed twice as finely in y and z: the
  // triangles of the interface x = 1 do not match.
  Mesh mesh = bar_mesh(0.5);
  const Mesh fine = bar_mesh(0.25);
  const int n = static_cast<int>(mesh.points.size());
  mesh.tets.erase(std::remove_if(mesh.tets.begin(), mesh.tets.end(),
                                 [&](const Tet& t) { return tet_centroid(mesh, t)[0] > 1; }),
                  mesh.tets.end());
  mesh.points.insert(mesh.points.end(), fine.points.begin(), fine.points.end());
  for (Tet t : fine.tets) {
    if (tet_centroid(fine, t)[0] < 1) continue;
    for (int& v : t) v += n;
    mesh.tets.push_back(t);
  }
  mesh.tet_region.assign(mesh.tets.size(), 0);
  const MeshTopology t = check_topology(mesh);
  EXPECT_GT(t.internal_boundary_faces, 0);
}

TEST(Topology, SeparateOverlappingTetrahedraAreInternalBoundaryFaces) {
  // Two tetrahedra with their own nodes, one across the other's face.
  Mesh mesh = single_tet({Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const Mesh other =
      single_tet({Vec3{0.1, 0.1, 0.1}, {1.1, 0.1, 0.1}, {0.1, 1.1, 0.1}, {0.1, 0.1, 1.1}});
  mesh.points.insert(mesh.points.end(), other.points.begin(), other.points.end());
  mesh.tets.push_back({4, 5, 6, 7});
  mesh.tet_region.push_back(0);
  const MeshTopology t = check_topology(mesh);
  expect_only(t, &MeshTopology::internal_boundary_faces, "internal_boundary_faces");
}

TEST(Topology, TetrahedronSoupIsCoincidentNodes) {
  const Mesh mesh = bar_mesh();
  Mesh soup = mesh;
  soup.points.clear();
  for (Tet& t : soup.tets)
    for (int& v : t) {
      soup.points.push_back(mesh.points[v]);
      v = static_cast<int>(soup.points.size()) - 1;
    }
  const MeshTopology t = check_topology(soup);
  EXPECT_EQ(t.coincident_nodes, static_cast<long>(soup.points.size() - mesh.points.size()));
  EXPECT_GT(t.internal_boundary_faces, 0);
  EXPECT_EQ(t.violations(), t.coincident_nodes + t.internal_boundary_faces);
}

/// A triangle of tetrahedron t shared with another tetrahedron.
Tri interior_face(const Mesh& mesh, int t) {
  for (int skip = 0; skip < 4; ++skip) {
    Tri f{};
    for (int i = 0, m = 0; i < 4; ++i)
      if (i != skip) f[m++] = mesh.tets[t][i];
    int holders = 0;
    for (const Tet& k : mesh.tets)
      holders += std::count(k.begin(), k.end(), f[0]) && std::count(k.begin(), k.end(), f[1]) &&
                 std::count(k.begin(), k.end(), f[2]);
    if (holders == 2) return f;
  }
  return {-1, -1, -1};
}

TEST(Topology, TriangleInThreeTetrahedraIsANonManifoldFace) {
  Mesh mesh = bar_mesh();
  const Tri f = interior_face(mesh, 0);
  ASSERT_GE(f[0], 0);
  mesh.points.push_back(tet_centroid(mesh, mesh.tets[0]));
  Tet extra{f[0], f[1], f[2], static_cast<int>(mesh.points.size()) - 1};
  if (exact_orientation(mesh.points[extra[0]], mesh.points[extra[1]], mesh.points[extra[2]],
                        mesh.points[extra[3]]) < 0)
    std::swap(extra[1], extra[2]);
  mesh.tets.push_back(extra);
  mesh.tet_region.push_back(0);
  MeshQuality q;
  ASSERT_NO_THROW(q = verify_mesh(mesh));
  EXPECT_EQ(q.topology.non_manifold_faces, 1);
  EXPECT_EQ(q.topology.volume_mismatch, 1);  // the extra tetrahedron's volume, enclosed by nothing
  ASSERT_FALSE(q.topology.first_problems.empty());
  bool named = false;
  for (const std::string& p : q.topology.first_problems)
    named |= p.rfind("non_manifold_faces: ", 0) == 0 && p.find("shared by 3") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_NO_THROW(make_mesh_report(mesh, q));
}

TEST(Topology, NodeMovedThroughAFaceFoldsTetrahedra) {
  Mesh mesh = bar_mesh();
  // The interior node (0.5, 0.5, 0.5), moved past its neighbours' faces.
  int v = -1;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    if (mesh.points[i] == Vec3{0.5, 0.5, 0.5}) v = static_cast<int>(i);
  ASSERT_GE(v, 0);
  mesh.points[v] = {1.2, 0.55, 0.6};  // its star spans x in [0, 1]
  // As an import does: every tetrahedron turned to positive orientation.
  for (Tet& t : mesh.tets)
    if (exact_orientation(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
                          mesh.points[t[3]]) < 0)
      std::swap(t[1], t[2]);
  const MeshTopology t = check_topology(mesh);
  EXPECT_GT(t.folded_faces, 0);
  EXPECT_GT(t.overlapping_edges, 0);
  EXPECT_EQ(t.volume_mismatch, 1);  // the folded tetrahedra's overlap counted twice
  EXPECT_EQ(t.coincident_nodes + t.flat_tetrahedra + t.inverted_tetrahedra + t.non_manifold_faces,
            0);
}

TEST(Topology, TetrahedronListedTwiceIsVolumeCountedTwice) {
  // Every triangle is shared by the two copies, on the same side: no
  // boundary at all, so nothing encloses the doubled volume.
  Mesh mesh = single_tet({Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  mesh.tets.push_back(mesh.tets.front());
  mesh.tet_region.push_back(0);
  const MeshTopology t = check_topology(mesh);
  EXPECT_EQ(t.folded_faces, 4);
  EXPECT_EQ(t.volume_mismatch, 1);
  EXPECT_NEAR(t.tetrahedra_volume_um3, 2.0 / 6, 1e-15);
  EXPECT_EQ(t.enclosed_volume_um3, 0);
  EXPECT_GT(t.overlapping_edges, 0);  // each edge turned twice around
  ASSERT_EQ(t.first_problems.size(), 3u);
  EXPECT_NE(t.first_problems.back().find("volume_mismatch: the tetrahedra's volumes add up to "
                                         "0.333333333 um^3, the boundary encloses 0 um^3"),
            std::string::npos)
      << t.first_problems.back();
}

TEST(Topology, TwoBlocksTouchingAlongAnEdgeArePinched) {
  Mesh mesh = bar_mesh();
  const Mesh other = bar_mesh();
  // The copy moved by (2, 1, 0): its edge x = 0, y = 0 lies on our x = 2, y = 1.
  std::vector<int> index(other.points.size());
  const int n = static_cast<int>(mesh.points.size());
  for (std::size_t i = 0; i < other.points.size(); ++i) {
    const Vec3 p{other.points[i][0] + 2, other.points[i][1] + 1, other.points[i][2]};
    index[i] = -1;
    for (int j = 0; j < n; ++j)
      if (mesh.points[j] == p) index[i] = j;
    if (index[i] < 0) {
      index[i] = static_cast<int>(mesh.points.size());
      mesh.points.push_back(p);
    }
  }
  for (Tet t : other.tets) {
    for (int& v : t) v = index[v];
    mesh.tets.push_back(t);
    mesh.tet_region.push_back(0);
  }
  const MeshTopology t = check_topology(mesh);
  expect_only(t, &MeshTopology::non_manifold_boundary_edges, "non_manifold_boundary_edges");
  EXPECT_EQ(t.non_manifold_boundary_edges, 2);  // the shared edge, in two pieces (h = 0.5)
  EXPECT_NE(t.first_problems[0].find("pinched"), std::string::npos) << t.first_problems[0];
}

TEST(Topology, EdgeWoundAroundTwiceIsOverlappingThoughEveryFacePairs) {
  // Five tetrahedra on the edge a-b, their ring of nodes going round it
  // twice (a pentagram): every interior triangle is shared by two
  // tetrahedra on opposite sides, the boundary is a closed manifold, and
  // the volumes add up to what the boundary encloses (counted twice where
  // it winds twice). The angle sum at a-b tells the overlap, and so does
  // each boundary triangle, with the other sheet just outside it.
  Mesh mesh;
  mesh.points = {{0, 0, 0}, {0, 0, 1}};
  for (int k = 0; k < 5; ++k) {
    const double angle = k * 4 * M_PI / 5;
    mesh.points.push_back({std::cos(angle), std::sin(angle), 0.5});
  }
  for (int k = 0; k < 5; ++k) {
    Tet t{0, 1, 2 + k, 2 + (k + 1) % 5};
    if (exact_orientation(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
                          mesh.points[t[3]]) < 0)
      std::swap(t[2], t[3]);
    mesh.tets.push_back(t);
    mesh.tet_region.push_back(0);
  }
  mesh.regions = {{"silicon", "Si"}};
  const MeshTopology t = check_topology(mesh);
  EXPECT_EQ(t.overlapping_edges, 1);
  EXPECT_EQ(t.internal_boundary_faces, 10);
  EXPECT_EQ(t.violations(), 11);
  ASSERT_EQ(t.first_problems.size(), 2u);
  EXPECT_NE(t.first_problems[0].find("overlapping_edges: "), std::string::npos);
  EXPECT_NE(t.first_problems[0].find("interior edge 0-1"), std::string::npos)
      << t.first_problems[0];
  EXPECT_NE(t.first_problems[0].find("turn 2 times"), std::string::npos) << t.first_problems[0];
}

TEST(Topology, BoundaryFirstMeshIsValid) {
  CellOptions options;
  options.max_size = {0.5, 0.5, 0.5};
  BoundaryFirstLog log;
  const Mesh mesh = build_boundary_first_mesh(test::silicon_bar(2, 1, 1e16, 1e18), options, &log);
  ASSERT_TRUE(log.quality.has_value());
  expect_valid(log.quality->topology);
}

}  // namespace
}  // namespace tessera
