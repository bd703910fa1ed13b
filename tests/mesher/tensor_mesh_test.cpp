// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mesher/mesher.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

void expect_all_checks_zero(const MeshQuality& q) {
  ASSERT_TRUE(q.missing_boundary_faces.has_value());
  ASSERT_TRUE(q.isolated_boundary_nodes.has_value());
  EXPECT_EQ(*q.missing_boundary_faces, 0);
  EXPECT_EQ(q.non_delaunay_faces, 0);
  EXPECT_EQ(q.circumcenters_outside_region, 0);
  EXPECT_EQ(q.face_circumcenters_outside_region, 0);
  EXPECT_EQ(q.negative_couplings, 0);
  EXPECT_EQ(*q.isolated_boundary_nodes, 0);
}

TEST(AxisLines, GradedSpacingGrowsByRatioAndKeepsBounds) {
  AxisOptions o;
  o.max_spacing = 0.5;
  o.grading = {{3.0, 0.01, 1.2}};
  const auto lines = axis_lines(0, 10, {0, 2.5, 10}, o);
  EXPECT_DOUBLE_EQ(lines.front(), 0);
  EXPECT_DOUBLE_EQ(lines.back(), 10);
  EXPECT_TRUE(std::find(lines.begin(), lines.end(), 2.5) != lines.end());
  EXPECT_TRUE(std::find(lines.begin(), lines.end(), 3.0) != lines.end());
  for (size_t i = 0; i + 1 < lines.size(); ++i) {
    const double h = lines[i + 1] - lines[i];
    EXPECT_GT(h, 0);
    EXPECT_LE(h, 0.5 + 1e-12);
    const double d = std::max(std::abs(lines[i] - 3.0), std::abs(lines[i + 1] - 3.0));
    EXPECT_LE(h, 0.01 + 0.2 * d + 1e-9) << "at " << lines[i];
    if (i + 2 < lines.size()) {
      const double next = lines[i + 2] - lines[i + 1];
      EXPECT_LE(std::max(h, next) / std::min(h, next), 1.2 * 1.2) << "at " << lines[i];
    }
  }
}

TEST(TensorMesh, BarIsWellFittedAndContactsLabelled) {
  const Mesh mesh =
      build_tensor_mesh(test::silicon_bar(4, 1, 1e16, 1e16), test::uniform_options(0.25, 0.5, 1.0));
  EXPECT_EQ(mesh.points.size(), 17u * 3u * 2u);
  EXPECT_EQ(mesh.tets.size(), 16u * 2u * 1u * 6u);
  expect_all_checks_zero(verify_mesh(mesh));
  ASSERT_EQ(mesh.contacts.size(), 2u);
  EXPECT_EQ(mesh.contacts[0].nodes.size(), 6u);
  for (int v : mesh.contacts[1].nodes) EXPECT_DOUBLE_EQ(mesh.points[v][0], 4.0);
}

TEST(TensorMesh, PlcOfOverlappingRegionsIsClosedAndConsistent) {
  const DeviceSpec device = test::layered_stack();
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.25, 0.25, 0.1));
  ASSERT_TRUE(mesh.plc.has_value());
  // Every polygon separates two different sides; the outer boundary has
  // the bounding box's area, each region's polygons enclose its volume.
  double outer = 0;
  std::vector<double> flux(device.regions.size(), 0.0);  // ∮ x n_x dA per region = volume
  for (const PlcPolygon& p : mesh.plc->polygons) {
    EXPECT_NE(p.regions[0], p.regions[1]);
    const auto& v = p.vertices;
    Vec3 n{0, 0, 0};
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec3& a = v[i];
      const Vec3& b = v[(i + 1) % v.size()];
      n[0] += a[1] * b[2] - a[2] * b[1];
      n[1] += a[2] * b[0] - a[0] * b[2];
      n[2] += a[0] * b[1] - a[1] * b[0];
    }
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (p.regions[0] < 0 || p.regions[1] < 0) outer += area;
    // Polygons are axis-aligned: the x-normal ones carry the divergence flux.
    if (std::abs(n[0]) > 0) {
      const double x = v[0][0];
      // regions[0] is below (smaller x), so the polygon is its +x face.
      if (p.regions[0] >= 0) flux[p.regions[0]] += x * area;
      if (p.regions[1] >= 0) flux[p.regions[1]] -= x * area;
    }
  }
  const double box_area = 2 * (2 * 1 + 2 * 1.2 + 1 * 1.2);
  EXPECT_NEAR(outer, box_area, 1e-12);
  EXPECT_NEAR(flux[0], 2 * 1 * 1 - 1 * 0.5 * 0.5, 1e-12);  // substrate minus island
  EXPECT_NEAR(flux[1], 2 * 1 * 0.2, 1e-12);
  EXPECT_NEAR(flux[2], 1 * 0.5 * 0.5, 1e-12);
  expect_all_checks_zero(verify_mesh(mesh));
  const MeshReport report = make_mesh_report(mesh, verify_mesh(mesh));
  EXPECT_NEAR(report.regions[0].volume_um3 + report.regions[2].volume_um3, 2.0, 1e-12);
}

TEST(TensorMesh, CoveredRegionIsAnError) {
  DeviceSpec device = test::layered_stack();
  device.regions.push_back({"cover", "Si", test::box({0, 0, 0}, {2, 1, 1.2})});
  EXPECT_THROW(build_tensor_mesh(device, test::uniform_options(0.5, 0.5, 0.5)), MeshError);
}

// Moving nodes off their grid positions breaks the guarantees, and the
// checks must say so.
TEST(Verify, PerturbedMeshIsCaught) {
  Mesh mesh = build_tensor_mesh(test::layered_stack(), test::uniform_options(0.25, 0.25, 0.1));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (Vec3& p : mesh.points)
    for (double& c : p) c += u(rng);
  for (Tet& t : mesh.tets)
    if (signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) <
        0)
      std::swap(t[1], t[2]);
  MeshFlags flags;
  const MeshQuality q = verify_mesh(mesh, &flags);
  EXPECT_GT(q.non_delaunay_faces, 0);
  EXPECT_GT(q.negative_couplings, 0);
  EXPECT_GT(*q.missing_boundary_faces, 0);
  EXPECT_GT(q.circumcenters_outside_region, 0);
  EXPECT_GT(q.face_circumcenters_outside_region, 0);
  EXPECT_GT(std::count(flags.non_delaunay.begin(), flags.non_delaunay.end(), 1), 0);
}

/// One tetrahedron as a mesh, with its four faces as the PLC.
Mesh single_tet_mesh(std::array<Vec3, 4> v) {
  Mesh mesh;
  mesh.points.assign(v.begin(), v.end());
  mesh.tets = {{0, 1, 2, 3}};
  if (signed_volume(v[0], v[1], v[2], v[3]) < 0) std::swap(mesh.tets[0][1], mesh.tets[0][2]);
  mesh.tet_region = {0};
  mesh.regions = {{"r", "Si"}};
  Plc plc;
  const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (const auto& f : faces) plc.polygons.push_back({{v[f[0]], v[f[1]], v[f[2]]}, {}, {0, -1}});
  mesh.plc = plc;
  return mesh;
}

// A flat cap: the apex sits just above the base's centroid, so the
// circumcenter lies far below the base, outside the mesh, and the base
// edges get negative dual areas.
TEST(Verify, CapTetrahedronViolatesFitness) {
  const Mesh mesh = single_tet_mesh(
      {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 0.8660254, 0}, Vec3{0.5, 0.2886751, 0.05}});
  const MeshQuality q = verify_mesh(mesh);
  EXPECT_EQ(*q.missing_boundary_faces, 0);
  EXPECT_EQ(q.non_delaunay_faces, 0);
  EXPECT_EQ(q.circumcenters_outside_region, 1);
  EXPECT_EQ(q.negative_couplings, 3);
  EXPECT_EQ(*q.isolated_boundary_nodes, 0);  // each base node still couples to the apex
}

// A tetrahedron (found by random search) whose vertex 1 has negative dual
// areas on all three of its edges: it couples to nothing, so it is isolated.
TEST(Verify, VertexWithoutPositiveCouplingIsIsolated) {
  const Mesh mesh = single_tet_mesh({Vec3{-0.811, 0.684, 0.738}, Vec3{-0.597, 0.672, -0.343},
                                     Vec3{0.382, 0.856, -0.986}, Vec3{-0.727, 0.634, 0.060}});
  const MeshQuality q = verify_mesh(mesh);
  EXPECT_GE(q.negative_couplings, 3);
  EXPECT_EQ(*q.isolated_boundary_nodes, 1);
}

}  // namespace
}  // namespace tessera
