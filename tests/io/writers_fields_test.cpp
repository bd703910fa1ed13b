// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "io/deck.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace {

double orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// A 1 µm silicon cube in six tetrahedra, contacts on its x = 0 and x = 1 faces.
Mesh cube_mesh() {
  Mesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  }
  const int axis_bit[3] = {1, 2, 4};
  int order[3] = {0, 1, 2};
  do {
    const int a = axis_bit[order[0]], b = a + axis_bit[order[1]];
    Tet t{0, a, b, 7};
    const auto& p = mesh.points;
    if (orientation(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[1], t[2]);
    mesh.tets.push_back(t);
  } while (std::next_permutation(order, order + 3));
  mesh.tet_region.assign(6, 0);
  mesh.regions = {{"bulk", "Si"}};
  mesh.contacts = {{"anode", {0, 2, 4, 6}}, {"cathode", {1, 3, 5, 7}}};
  return mesh;
}

DeviceSpec cube_device() {
  DeviceSpec device;
  device.name = "cube";
  device.regions = {{"bulk", "Si", {{0, 0, 0}, {1, 1, 1}}}};
  device.materials = {{"Si", material_defaults("Si")}};
  DopingProfile donors;
  donors.species = DopingSpecies::donor;
  donors.peak = 1e16;
  donors.window = {{0, 0, 0}, {1, 1, 1}};
  device.doping = {donors};
  device.contacts = {{"anode", ContactKind::ohmic, {{0, 0, 0}, {0, 1, 1}}},
                     {"cathode", ContactKind::ohmic, {{1, 0, 0}, {1, 1, 1}}}};
  return device;
}

TEST(DeviceFields, NamesAndValuesPerNode) {
  const Mesh mesh = cube_mesh();
  const BoxMesh box = build_box_mesh(mesh);
  const DeviceModel model(cube_device(), box, PhysicsOptions{});
  const int n = box.n_nodes;
  const int s = static_cast<int>(model.semi_nodes.size());
  ASSERT_EQ(n, 8);
  ASSERT_EQ(s, 8);
  std::vector<double> state(n + 2 * s);
  for (int i = 0; i < n; ++i) state[i] = 0.1 * i;
  for (int k = 0; k < s; ++k) {
    state[n + k] = 1e16 + k;
    state[n + s + k] = 1e4 * (k + 1);
  }

  // Asked in another order: written in the documented one.
  const NodeFields fields = device_fields(model, state, {"net_doping", "p", "psi", "n"});
  ASSERT_EQ(fields.names, (std::vector<std::string>{"psi", "n", "p", "net_doping"}));
  EXPECT_EQ(fields.units, (std::vector<std::string>{"V", "cm^-3", "cm^-3", "cm^-3"}));
  ASSERT_EQ(fields.values.size(), 4u);
  for (const auto& v : fields.values) ASSERT_EQ(v.size(), 8u);
  for (int i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(fields.values[0][i], 0.1 * i);
  for (int k = 0; k < s; ++k) {
    const int node = model.semi_nodes[k];
    EXPECT_DOUBLE_EQ(fields.values[1][node], 1e16 + k);
    EXPECT_DOUBLE_EQ(fields.values[2][node], 1e4 * (k + 1));
  }
  for (int i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(fields.values[3][i], 1e16);
}

TEST(DeviceFields, EveryFieldByDefaultWithUnitsAndVectorsOfThree) {
  const Mesh mesh = cube_mesh();
  const BoxMesh box = build_box_mesh(mesh);
  const DeviceModel model(cube_device(), box, PhysicsOptions{});
  std::vector<double> state(box.n_nodes, 0.0);
  for (int i = 0; i < box.n_nodes; ++i) state[i] = 0.1 * mesh.points[i][0];  // 0.1 V/µm
  state.resize(box.n_nodes + 2 * model.semi_nodes.size(), 1e16);
  for (std::size_t k = 0; k < model.semi_nodes.size(); ++k) state[box.n_nodes + 8 + k] = 1e4;
  const NodeFields fields = device_fields(model, state);
  EXPECT_EQ(fields.names, node_field_names());
  ASSERT_EQ(fields.names.size(), 16u);
  ASSERT_EQ(fields.units.size(), 16u);
  ASSERT_EQ(fields.components.size(), 16u);
  for (std::size_t f = 0; f < fields.names.size(); ++f) {
    const bool vector = fields.names[f] == "E" || fields.names[f][0] == 'J';
    EXPECT_EQ(fields.components[f], vector ? 3 : 1) << fields.names[f];
    EXPECT_EQ(fields.values[f].size(), 8u * fields.components[f]) << fields.names[f];
    EXPECT_FALSE(fields.units[f].empty()) << fields.names[f];
  }
  // E = -dψ/dx = -0.1 V/µm = -1000 V/cm at every node; J = Jn + Jp.
  const auto at = [&](const std::string& name) {
    return fields
        .values[std::find(fields.names.begin(), fields.names.end(), name) - fields.names.begin()];
  };
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(at("E")[3 * i], -1000.0, 1e-9);
    EXPECT_NEAR(at("E")[3 * i + 1], 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(at("J")[3 * i], at("Jn")[3 * i] + at("Jp")[3 * i]);
  }
  EXPECT_LT(at("Jn")[0], 0.0);  // Jn = q mu_n n E, along E, which points to -x
  EXPECT_THROW(device_fields(model, state, {"psi", "Efield"}), std::invalid_argument);
}

TEST(DeviceFields, PotentialOnlyStateIsRejected) {
  const Mesh mesh = cube_mesh();
  const BoxMesh box = build_box_mesh(mesh);
  const DeviceModel model(cube_device(), box, PhysicsOptions{});
  EXPECT_THROW(device_fields(model, std::vector<double>(box.n_nodes, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace tessera
