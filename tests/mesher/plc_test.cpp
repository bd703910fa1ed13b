// SPDX-License-Identifier: GPL-3.0-or-later
// build_plc: every primitive along every axis, and overlaps resolved by
// priority, give a PLC whose regions are closed and have the right volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "mesher/mesher.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/prisms.hpp"
#include "tests/mesher/plc_checks.hpp"

namespace tessera {
namespace {

using test::box_region;
using test::device_of;
using test::expect_closed;
using test::expect_closed_regions;
using test::prism_region;

constexpr int kAxes[] = {0, 1, 2};

TEST(BuildPlc, BoxIsSixRectangles) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const Plc plc = build_plc(device_of({box_region("b", "Si", axis, {0, 2}, {0, 1}, {0, 3})}));
    EXPECT_EQ(plc.polygons.size(), 6u);
    expect_closed_regions(plc, {6.0});
  }
}

TEST(BuildPlc, ConvexPrismEachAxis) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const Plc plc = build_plc(device_of({prism_region("p", "Si", axis, test::kPentagon, 1, 2)}));
    EXPECT_EQ(plc.polygons.size(), 5u + 2u);
    expect_closed_regions(plc, {test::polygon_area(test::kPentagon)});
  }
}

TEST(BuildPlc, NonConvexLShapedPrismEachAxis) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const Plc plc = build_plc(device_of({prism_region("l", "Si", axis, test::kLShape, 0, 0.5)}));
    expect_closed_regions(plc, {4 * 0.5});
  }
}

TEST(BuildPlc, ClockwisePolygonGivesTheSameSurface) {
  test::Polygon2 clockwise(test::kLShape.rbegin(), test::kLShape.rend());
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    expect_closed_regions(build_plc(device_of({prism_region("l", "Si", axis, clockwise, 0, 1)})),
                          {4.0});
  }
}

TEST(BuildPlc, TrapezoidHasSlopedWallsEachAxis) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const Plc plc = build_plc(device_of({prism_region("t", "Si", axis, test::kTrapezoid, 0, 2)}));
    expect_closed_regions(plc, {2 * 2.0});
    int sloped = 0;
    for (const PlcPolygon& p : plc.polygons) {
      const Vec3 n = test::vector_area(p);
      int nonzero = 0;
      for (double c : n) nonzero += std::abs(c) > 1e-12;
      sloped += nonzero == 2;
    }
    EXPECT_EQ(sloped, 2);
  }
}

// The prism comes first but has the higher priority; it sticks out of the
// box in v and along the axis.
TEST(BuildPlc, BoxCutByHigherPriorityPrism) {
  const test::Polygon2 trench{{1, 1}, {3, 1}, {2.5, 3}, {1.5, 3}};  // area 3
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const DeviceSpec device = device_of({prism_region("trench", "SiO2", axis, trench, 1, 3, 1),
                                         box_region("bulk", "Si", axis, {0, 4}, {0, 2}, {0, 2})});
    // Overlap: the trench's v in [1, 2] part (area 1.75) over a in [1, 2].
    expect_closed_regions(build_plc(device), {3 * 2.0, 4 * 2 * 2 - 1.75});
  }
}

// Equal priorities: the later box takes the overlap.
TEST(BuildPlc, PrismCutByLaterBox) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const DeviceSpec device =
        device_of({prism_region("l", "Si", axis, test::kLShape, 0, 2),
                   box_region("cut", "SiO2", axis, {0.5, 2}, {0.5, 1.5}, {1, 3})});
    // The box's cross-section meets the L in area 0.75 + 0.25, over a in [1, 2].
    expect_closed_regions(build_plc(device), {4 * 2 - 1.0, 1.5 * 1 * 2});
  }
}

TEST(BuildPlc, LowerPriorityLaterBoxLosesTheOverlap) {
  const DeviceSpec device = device_of({box_region("a", "Si", 2, {0, 2}, {0, 1}, {0, 1}, 1),
                                       box_region("b", "SiO2", 2, {1, 3}, {0, 1}, {0, 1})});
  expect_closed_regions(build_plc(device), {2.0, 1.0});
}

// The outer block is a (square) prism, so that the extrusion axis, across
// which caps lie, is `axis`.
TEST(BuildPlc, NestedBoxGivesACapWithAHole) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const DeviceSpec device =
        device_of({prism_region("outer", "Si", axis, {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, 0, 3),
                   box_region("inner", "Si", axis, {1, 2}, {1, 2}, {2, 3})});
    const Plc plc = build_plc(device);
    expect_closed_regions(plc, {26.0, 1.0});
    int with_hole = 0;
    for (const PlcPolygon& p : plc.polygons) {
      if (p.holes.empty()) continue;
      ++with_hole;
      EXPECT_EQ(p.holes.size(), 1u);
      EXPECT_EQ(p.holes[0].size(), 4u);
      for (const Vec3& v : p.vertices) EXPECT_EQ(v[axis], 3.0);
    }
    EXPECT_EQ(with_hole, 1);
  }
}

// The mesh checks understand holes: a tensor mesh of the nested boxes
// covers the PLC of build_plc exactly, hole and all.
TEST(BuildPlc, TensorMeshCoversACapWithAHole) {
  const DeviceSpec device = device_of({box_region("outer", "Si", 2, {0, 3}, {0, 3}, {0, 3}),
                                       box_region("inner", "Si", 2, {1, 2}, {1, 2}, {2, 3})});
  Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.5, 0.5, 0.5));
  mesh.plc = build_plc(device);
  int with_hole = 0;
  for (const PlcPolygon& p : mesh.plc->polygons) with_hole += !p.holes.empty();
  ASSERT_EQ(with_hole, 1);
  const MeshQuality q = verify_mesh(mesh);
  ASSERT_TRUE(q.missing_boundary_faces.has_value());
  EXPECT_EQ(*q.missing_boundary_faces, 0);
  EXPECT_EQ(*q.isolated_boundary_nodes, 0);
}

// Faces with the same regions on both sides merge: the bottom of a box
// holding a buried box is one rectangle, though the arrangement cuts it.
TEST(BuildPlc, CapsOfEqualRegionsMerge) {
  const DeviceSpec device = device_of({box_region("outer", "Si", 2, {0, 3}, {0, 3}, {0, 3}),
                                       box_region("inner", "Si", 2, {1, 2}, {1, 2}, {1, 2})});
  const Plc plc = build_plc(device);
  expect_closed_regions(plc, {26.0, 1.0});
  int bottom = 0;
  for (const PlcPolygon& p : plc.polygons) {
    bool at_bottom = true;
    for (const Vec3& v : p.vertices) at_bottom = at_bottom && v[2] == 0.0;
    if (!at_bottom) continue;
    ++bottom;
    EXPECT_EQ(p.vertices.size(), 4u);
    EXPECT_TRUE(p.holes.empty());
  }
  EXPECT_EQ(bottom, 1);
}

// Silicon, a sloped isolation trench of higher priority cut into it, and an
// oxide layer on top whose bottom runs along the trench's top edge.
TEST(BuildPlc, SiliconSlopedIsolationOxideStack) {
  const test::Polygon2 trench{{1.5, 2}, {1.8, 1}, {2.2, 1}, {2.5, 2}};  // area 0.7
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const DeviceSpec device =
        device_of({box_region("silicon", "Si", axis, {0, 4}, {0, 2}, {0, 1}),
                   prism_region("isolation", "SiO2", axis, trench, 0, 1, 1),
                   box_region("oxide", "SiO2", axis, {0, 4}, {2, 2.1}, {0, 1})});
    expect_closed_regions(build_plc(device), {8 - 0.7, 0.7, 0.4});
  }
}

// Region "ring" keeps a C-shaped cross-section whose ends touch at one
// vertex: its caps pass through that vertex twice.
TEST(BuildPlc, CapTouchingItselfAtAVertex) {
  const DeviceSpec device = device_of({box_region("ring", "Si", 2, {0, 3}, {0, 3}, {0, 1}),
                                       box_region("core", "SiO2", 2, {1, 2}, {1, 2}, {0, 1}, 1),
                                       box_region("notch", "SiO2", 2, {0, 1}, {0, 1}, {0, 1}, 1)});
  expect_closed_regions(build_plc(device), {7.0, 1.0, 1.0});
}

// Sloped prisms crossing each other at odd angles, with mixed priorities
// and ranges: every region stays closed and they fill the outer boundary.
TEST(BuildPlc, CrossingSlopedPrismsStayClosed) {
  for (int axis : kAxes) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const DeviceSpec device = device_of(
        {prism_region("a", "Si", axis, {{0, 0}, {4, 0.3}, {3.7, 2.9}, {0.2, 2.5}}, 0, 2),
         prism_region("b", "SiO2", axis, {{1, -1}, {2.3, 0.7}, {1.1, 3.3}, {0.1, 1.4}}, 0.5, 1.7,
                      2),
         prism_region("c", "Si", axis, {{2, 1}, {5, 1.3}, {2.5, 1.31}, {3.3, 2.7}}, 1.2, 3, 1),
         prism_region("d", "SiO2", axis, test::kTrapezoid, 0.5, 2.5, -1)});
    const Plc plc = build_plc(device);
    const std::vector<double> volume = expect_closed(plc, 4);
    double sum = 0;
    for (double v : volume) {
      EXPECT_GT(v, 0);
      sum += v;
    }
    EXPECT_NEAR(sum, test::outer_volume(plc), 1e-11);
    // Region b has the highest priority: nothing cuts it.
    EXPECT_NEAR(volume[1], 1.2 * test::polygon_area(device.regions[1].prism->polygon), 1e-12);
  }
}

double shortest_edge(const Plc& plc) {
  double shortest = 1e300;
  for (const PlcPolygon& p : plc.polygons)
    for (const auto* ring : test::rings(p))
      for (size_t i = 0; i < ring->size(); ++i) {
        const Vec3 d = test::sub((*ring)[(i + 1) % ring->size()], (*ring)[i]);
        shortest = std::min(shortest, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
      }
  return shortest;
}

// 0.1*3 is 0.30000000000000004: the two boxes still share one interface.
TEST(BuildPlc, BoundsThatDifferByRoundingSnap) {
  const DeviceSpec device = device_of({box_region("a", "Si", 2, {0, 1}, {0, 1}, {0, 0.1 * 3}),
                                       box_region("b", "SiO2", 2, {0, 1}, {0, 1}, {0.3, 1})});
  const Plc plc = build_plc(device);
  EXPECT_EQ(plc.polygons.size(), 11u);
  EXPECT_GT(shortest_edge(plc), 0.1);
  expect_closed_regions(plc, {0.3, 0.7});
}

// (2.3, 0.7) lies on the trapezoid's wall x + y = 3, but not in doubles.
TEST(BuildPlc, VertexOnASlopedEdgeSnaps) {
  const DeviceSpec device =
      device_of({prism_region("t", "Si", 2, test::kTrapezoid, 0, 1),
                 prism_region("q", "SiO2", 2, {{2.3, 0.7}, {4, 0.5}, {4, 2}}, 0, 1)});
  const Plc plc = build_plc(device);
  EXPECT_GT(shortest_edge(plc), 0.1);
  expect_closed(plc, 2);
}

// Three edges through (1, 1) in decimals, not in doubles, and no vertex
// there to snap to.
TEST(BuildPlc, NearlyConcurrentEdgesAreRefused) {
  const DeviceSpec device =
      device_of({prism_region("a", "Si", 2, {{0, 0}, {3, 0}, {3, 3}}, 0, 1),
                 prism_region("b", "Si", 2, {{0, 0}, {2, 0}, {0, 2}}, 0, 1),
                 prism_region("c", "Si", 2, {{0.1, 0.7}, {1.9, 0.7}, {1.9, 1.3}}, 0, 1)});
  try {
    build_plc(device);
    FAIL() << "no GeometryError";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("nearly, but not exactly, meet"), std::string::npos)
        << e.what();
  }
}

TEST(BuildPlc, LayeredBoxStack) {
  expect_closed_regions(build_plc(test::layered_stack()), {2 - 0.25, 0.4, 0.25});
}

TEST(BuildPlc, MixedExtrusionAxesAreAnError) {
  const DeviceSpec device = device_of({prism_region("p", "Si", 0, test::kPentagon, 0, 1),
                                       prism_region("q", "Si", 2, test::kPentagon, 0, 1)});
  try {
    build_plc(device);
    FAIL() << "no GeometryError";
  } catch (const GeometryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'p'"), std::string::npos) << what;
    EXPECT_NE(what.find("'q'"), std::string::npos) << what;
    EXPECT_NE(what.find("mixed extrusion axes are not supported"), std::string::npos) << what;
  }
}

TEST(BuildPlc, RegionLeftEmptyByPrioritiesIsAnError) {
  const DeviceSpec device =
      device_of({box_region("hidden", "Si", 2, {1, 2}, {1, 2}, {0, 1}),
                 prism_region("cover", "SiO2", 2, {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, 0, 1)});
  try {
    build_plc(device);
    FAIL() << "no GeometryError";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("'hidden'"), std::string::npos) << e.what();
  }
}

TEST(TensorMesh, PrismIsRejected) {
  const DeviceSpec device = device_of({prism_region("p", "Si", 2, test::kTrapezoid, 0, 1)});
  try {
    build_tensor_mesh(device, test::uniform_options(0.5, 0.5, 0.5));
    FAIL() << "no MeshError";
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()),
              "region 'p' is a prism; mesh.type = \"tensor\" meshes boxes only; use mesh.type = "
              "\"boundary_first\"");
  }
}

TEST(TensorMesh, PrioritiesDecideTheGridLabels) {
  const DeviceSpec device = device_of({box_region("a", "Si", 2, {0, 2}, {0, 1}, {0, 1}, 1),
                                       box_region("b", "SiO2", 2, {1, 3}, {0, 1}, {0, 1})});
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.5, 0.5, 0.5));
  const MeshReport report = make_mesh_report(mesh, verify_mesh(mesh));
  EXPECT_NEAR(report.regions[0].volume_um3, 2.0, 1e-12);
  EXPECT_NEAR(report.regions[1].volume_um3, 1.0, 1e-12);
  expect_closed_regions(*mesh.plc, {2.0, 1.0});
}

}  // namespace
}  // namespace tessera
