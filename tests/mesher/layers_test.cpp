// SPDX-License-Identifier: GPL-3.0-or-later
// Layered mesh where layered faces meet: a fin (oxide on its top and both
// sides, layers into the silicon from all three: convex edges, blended
// normals) and an L-shaped silicon step under oxide (a concave edge, the
// layers of its two faces fanning out). All six checks zero and each
// layered node at its layer's distance from the nearest layered face. Near
// such edges some stacks are still cut short (a neighbouring face's
// triangles' spheres reach them); the counts are printed, not asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesher/mesher.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/mesh_checks.hpp"
#include "tests/common/prisms.hpp"

namespace tessera {
namespace {

CellOptions layered(std::vector<double> distances) {
  CellOptions o;
  o.max_size = {0.05, 0.05, 0.05};
  o.doping_step = 0;
  o.layers.push_back({{"silicon", "oxide"}, "silicon", std::move(distances)});
  return o;
}

/// Each layered node lies at its layer's distance (5%) from the nearest of
/// the given layered planes (axis, coordinate).
void expect_layer_distances(const Mesh& mesh, const std::vector<std::pair<int, double>>& planes,
                            const std::vector<double>& d, const std::string& what) {
  ASSERT_EQ(mesh.node_layer.size(), mesh.points.size()) << what;
  long layered = 0;
  for (size_t v = 0; v < mesh.points.size(); ++v) {
    const int k = mesh.node_layer[v];
    if (k == 0) continue;
    ++layered;
    double nearest = 1e300;
    for (const auto& [axis, at] : planes)
      nearest = std::min(nearest, std::abs(mesh.points[v][axis] - at));
    EXPECT_NEAR(nearest, d[k - 1], 0.05 * d[k - 1]) << what << " node " << v;
  }
  EXPECT_GT(layered, 0) << what;
}

/// Prints what the stacks achieved (the terminal's lines) and checks that
/// the report adds up: every interface triangle full, cut short or given
/// up, each short one with a cause, the worst places in the short ones' box.
void print_stacks(const LayerReport& r, const std::string& what) {
  std::printf("%s: %s\n", what.c_str(), describe_layers(r).c_str());
  EXPECT_EQ(r.triangles_stacked + r.triangles_cut + r.triangles_given_up, r.triangles) << what;
  long by_cause = 0;
  for (long n : r.short_by_cause) by_cause += n;
  EXPECT_EQ(by_cause, r.triangles_short()) << what;
  EXPECT_EQ(r.worst.empty(), r.triangles_short() == 0) << what;
  EXPECT_LE(r.worst.size(), LayerReport::kMaxWorst) << what;
  for (const ShortStack& w : r.worst) {
    EXPECT_LT(w.layers, r.requested) << what;
    EXPECT_GE(w.layers, r.achieved_min) << what;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(w.at[a], r.short_box.lo[a] - 1e-12) << what;
      EXPECT_LE(w.at[a], r.short_box.hi[a] + 1e-12) << what;
    }
  }
  if (!r.worst.empty()) {
    EXPECT_EQ(r.worst.front().layers, r.achieved_min) << what;
  }
}

/// Meshes `d` with layers 1, 2.5 and 4.75 nm into Si along every Si/SiO2
/// face; all six checks zero, every layered node at its distance from the
/// nearest of `planes` (the layered faces), the stacks' counts printed.
void expect_layered_by_material(const DeviceSpec& d,
                                const std::vector<std::pair<int, double>>& planes,
                                const std::string& what) {
  const std::vector<double> distances{0.001, 0.0025, 0.00475};
  CellOptions o = layered(distances);
  o.layers[0].between = {"Si", "SiO2"};
  o.layers[0].side = "Si";
  BoundaryFirstLog log;
  const Mesh mesh = build_boundary_first_mesh(d, o, &log);
  test::expect_all_six_zero(mesh, what);
  ASSERT_EQ(log.layers.size(), 1u);
  print_stacks(log.layers[0], what);
  EXPECT_EQ(log.layers[0].achieved_max, 3);
  expect_layer_distances(mesh, planes, distances, what);
}

TEST(Layers, FinWithLayersOnTopAndSidesIsWellFitted) {
  // One silicon region: a base (z < 0.1) with a fin (y in [0.2, 0.3], up to
  // z = 0.3) along x, in oxide: 10 nm over the fin, filling beside it.
  const DeviceSpec d = test::device_of(
      {test::box_region("oxide", "SiO2", 0, {0, 0.5}, {0.1, 0.31}, {0, 0.4}),
       test::prism_region(
           "silicon", "Si", 0,
           {{0, 0}, {0.5, 0}, {0.5, 0.1}, {0.3, 0.1}, {0.3, 0.3}, {0.2, 0.3}, {0.2, 0.1}, {0, 0.1}},
           0, 0.4, /*priority=*/1)});
  // Top z = 0.3, sides y = 0.2 and 0.3; the base's top z = 0.1 beside the fin.
  expect_layered_by_material(d, {{2, 0.3}, {1, 0.2}, {1, 0.3}, {2, 0.1}}, "fin");
}

TEST(Layers, ConcaveStepUnderOxideIsWellFitted) {
  // One silicon region with a step along y (z = 0.3 for x < 0.2, z = 0.2
  // beyond) under an oxide that fills the step: the edge x = 0.2, z = 0.2
  // is concave for the silicon, and the layers of its two faces fan out.
  const DeviceSpec d = test::device_of(
      {test::box_region("oxide", "SiO2", 1, {0, 0.4}, {0.2, 0.35}, {0, 0.3}),
       test::prism_region("silicon", "Si", 1,
                          {{0, 0}, {0.4, 0}, {0.4, 0.2}, {0.2, 0.2}, {0.2, 0.3}, {0, 0.3}}, 0, 0.3,
                          /*priority=*/1)});
  expect_layered_by_material(d, {{2, 0.3}, {0, 0.2}, {2, 0.2}}, "step");
}

// A recessed mesa whose gate oxide wraps its sidewalls, which end where the
// field oxide begins in the same plane: the stacks along that foot have no
// direction, and the mesher gives them up rather than break the mesh. The
// report says so, and require_full_stacks makes it an error that names the
// interface and the count.
TEST(Layers, StacksGivenUpAreReportedAndCanBeRequired) {
  const DeviceSpec d = test::device_of(
      {test::prism_region("silicon", "Si", 0,
                          {{0, 0},
                           {0.7, 0},
                           {0.7, 0.4},
                           {0.55, 0.4},
                           {0.55, 0.6},
                           {0.15, 0.6},
                           {0.15, 0.4},
                           {0, 0.4}},
                          0, 0.3, /*priority=*/1),
       test::prism_region("field_left", "SiO2", 0, {{0, 0.4}, {0.15, 0.4}, {0.15, 0.58}, {0, 0.58}},
                          0, 0.3),
       test::prism_region("field_right", "SiO2", 0,
                          {{0.55, 0.4}, {0.7, 0.4}, {0.7, 0.58}, {0.55, 0.58}}, 0, 0.3),
       test::box_region("gate_oxide", "SiO2", 0, {0.148, 0.552}, {0.58, 0.602}, {0, 0.3})});
  CellOptions o = layered(geometric_layers(0.0008, 1.5, 4));
  o.max_size = {0.1, 0.1, 0.1};
  o.layers[0].between = {"silicon", "gate_oxide"};
  BoundaryFirstLog log;
  const Mesh mesh = build_boundary_first_mesh(d, o, &log);
  test::expect_all_six_zero(mesh, "wrapped mesa");
  ASSERT_EQ(log.layers.size(), 1u);
  const LayerReport& r = log.layers[0];
  print_stacks(r, "wrapped mesa");
  EXPECT_GT(r.triangles_given_up, 0);
  EXPECT_GT(r.short_by_cause[static_cast<int>(StackCutCause::no_direction)], 0);
  EXPECT_EQ(r.achieved_min, 0);
  o.layers[0].require_full_stacks = true;
  try {
    build_boundary_first_mesh(d, o);
    ADD_FAILURE() << "require_full_stacks: no error";
  } catch (const MeshError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mesh.layer 'silicon/gate_oxide'"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(r.triangles_short()) + " of " + std::to_string(r.triangles) +
                     " interface triangles fell short"),
              std::string::npos)
        << m;
  }
}

TEST(Layers, UnknownSideOrInterfaceIsAnError) {
  const DeviceSpec d =
      test::device_of({{"silicon", "Si", test::box({0, 0, 0}, {0.2, 0.2, 0.2})},
                       {"oxide", "SiO2", test::box({0, 0, 0.2}, {0.2, 0.2, 0.21})}});
  CellOptions o = layered({0.001});
  o.layers[0].between = {"silicon", "nitride"};
  EXPECT_THROW(build_boundary_first_mesh(d, o), MeshError);
  o.layers[0].between = {"silicon", "oxide"};
  o.layers[0].side = "oxide_typo";
  EXPECT_THROW(build_boundary_first_mesh(d, o), MeshError);
  o.layers[0].side = "silicon";
  o.layers[0].distances = {0.002, 0.001};
  EXPECT_THROW(build_boundary_first_mesh(d, o), MeshError);
}

}  // namespace
}  // namespace tessera
