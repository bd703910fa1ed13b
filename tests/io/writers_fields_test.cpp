// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "io/deck.hpp"
#include "io/writers.hpp"
#include "tests/common/cube_mesh.hpp"

namespace tessera {
namespace {

// A 1 µm silicon cube in six tetrahedra, contacts on its x = 0 and x = 1 faces.
Mesh cube_mesh() {
  Mesh mesh = test::six_tet_cube();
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
