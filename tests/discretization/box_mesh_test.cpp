// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "discretization/discretization.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

/// Half the adjacent intervals: the width of a node's dual cell along an axis.
double dual_width(const std::vector<double>& lines, size_t i) {
  double w = 0;
  if (i > 0) w += 0.5 * (lines[i] - lines[i - 1]);
  if (i + 1 < lines.size()) w += 0.5 * (lines[i + 1] - lines[i]);
  return w;
}

size_t index_of(const std::vector<double>& lines, double x) {
  size_t best = 0;
  for (size_t i = 0; i < lines.size(); ++i)
    if (std::abs(lines[i] - x) < std::abs(lines[best] - x)) best = i;
  return best;
}

// On a tensor mesh the box method must be the 7-point finite-difference
// stencil: axis edges couple by (dual area / spacing), diagonals by zero,
// and each node's volume is its dual box.
TEST(BoxMesh, TensorMeshGivesSevenPointStencil) {
  DeviceSpec device = test::silicon_bar(1.0, 0.5, 0, 1e16);
  device.regions[0].box.hi = {1.0, 0.5, 0.5};
  MesherOptions options = test::uniform_options(10, 10, 10);
  options.axes[0].lines = {0.1, 0.3, 0.6};
  options.axes[1].lines = {0.2};
  options.axes[2].lines = {0.4};
  const std::vector<std::vector<double>> lines{
      {0, 0.1, 0.3, 0.6, 1.0}, {0, 0.2, 0.5}, {0, 0.4, 0.5}};
  const BoxMesh box = build_box_mesh(build_tensor_mesh(device, options));
  ASSERT_EQ(box.parts.size(), 1u);
  const RegionPart& part = box.parts[0];
  ASSERT_EQ(part.nodes.size(), 5u * 3u * 3u);
  for (size_t k = 0; k < part.nodes.size(); ++k) {
    const Vec3& p = box.points[part.nodes[k]];
    double expected = 1;
    for (int a = 0; a < 3; ++a) expected *= dual_width(lines[a], index_of(lines[a], p[a]));
    EXPECT_NEAR(part.node_volume[k], expected, 1e-14);
  }
  int axis_edges = 0;
  for (size_t k = 0; k < part.edges.size(); ++k) {
    const auto& e = box.edges[part.edges[k]];
    const Vec3 &a = box.points[e[0]], &b = box.points[e[1]];
    int differing = 0, axis = 0;
    for (int d = 0; d < 3; ++d)
      if (std::abs(a[d] - b[d]) > 1e-12) {
        ++differing;
        axis = d;
      }
    if (differing > 1) {
      EXPECT_NEAR(part.edge_coupling[k], 0.0, 1e-14);
      continue;
    }
    ++axis_edges;
    double area = 1;
    for (int d = 0; d < 3; ++d)
      if (d != axis) area *= dual_width(lines[d], index_of(lines[d], a[d]));
    EXPECT_NEAR(part.edge_coupling[k], area / std::abs(b[axis] - a[axis]), 1e-13);
  }
  EXPECT_EQ(axis_edges, 4 * 3 * 3 + 5 * 2 * 3 + 5 * 3 * 2);
}

// Σ_j κ_ij (x_j - x_i) = 0 at every interior node: a linear potential
// carries no net flux out of a closed control volume. With signed pieces
// this holds on any mesh, a perturbed non-Delaunay one too.
void expect_linear_field_balances(const Mesh& mesh) {
  const BoxMesh box = build_box_mesh(mesh);
  std::vector<Vec3> balance(box.n_nodes, Vec3{0, 0, 0});
  for (const RegionPart& part : box.parts)
    for (size_t k = 0; k < part.edges.size(); ++k) {
      const auto& e = box.edges[part.edges[k]];
      for (int d = 0; d < 3; ++d) {
        const double flux = part.edge_coupling[k] * (box.points[e[1]][d] - box.points[e[0]][d]);
        balance[e[0]][d] += flux;
        balance[e[1]][d] -= flux;
      }
    }
  int interior = 0;
  for (int v = 0; v < box.n_nodes; ++v) {
    const Vec3& p = box.points[v];
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside = inside && p[d] > 1e-9 && p[d] < 1 - 1e-9;
    if (!inside) continue;
    ++interior;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(balance[v][d], 0.0, 1e-12) << "node " << v;
  }
  EXPECT_GT(interior, 0);
}

TEST(BoxMesh, LinearPotentialHasNoNetFlux) {
  DeviceSpec device = test::silicon_bar(1.0, 1.0, 1e16, 1e16);
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.2, 0.25, 1.0 / 3));
  expect_linear_field_balances(mesh);
  Mesh perturbed = mesh;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Vec3& p : perturbed.points)
    for (double& c : p)
      if (c > 1e-9 && c < 1 - 1e-9) c += u(rng);
  expect_linear_field_balances(perturbed);
}

TEST(BoxMesh, InterfaceNodesSplitTheirVolumeByRegion) {
  const DeviceSpec device = test::layered_stack();
  const Mesh mesh = build_tensor_mesh(device, test::uniform_options(0.25, 0.25, 0.1));
  const BoxMesh box = build_box_mesh(mesh);
  ASSERT_EQ(box.parts.size(), 3u);
  std::map<std::string, double> volume;
  for (const RegionPart& part : box.parts)
    for (double v : part.node_volume) volume[part.name] += v;
  EXPECT_NEAR(volume["substrate"], 2.0 - 0.25, 1e-12);
  EXPECT_NEAR(volume["oxide"], 0.4, 1e-12);
  EXPECT_NEAR(volume["island"], 0.25, 1e-12);
  double total = 0;
  for (double v : box.node_volume) total += v;
  EXPECT_NEAR(total, 2.4, 1e-12);
  // A node on the Si/SiO2 plane z = 1 away from the island has a part in
  // each: half its dual box below, half above.
  int shared = 0;
  for (const RegionPart& part : box.parts)
    if (part.name == "oxide")
      for (size_t k = 0; k < part.nodes.size(); ++k) {
        const Vec3& p = box.points[part.nodes[k]];
        if (std::abs(p[2] - 1.0) < 1e-12 && p[0] > 0 && p[0] < 2 && p[1] > 0 && p[1] < 1 &&
            (p[0] < 0.5 || p[0] > 1.5)) {
          EXPECT_NEAR(part.node_volume[k], 0.25 * 0.25 * 0.05, 1e-14);
          ++shared;
        }
      }
  EXPECT_GT(shared, 0);
}

}  // namespace
}  // namespace tessera
