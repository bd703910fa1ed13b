// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "io/writers.hpp"
#include "tests/common/cube_mesh.hpp"
#include "tests/common/test_dirs.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

// The unit cube split into six tetrahedra around its diagonal 0-7 (node i
// sits at (i&1, i>>1&1, i>>2&1)); the first three in region 0, the rest in 1.
Mesh cube_mesh() {
  Mesh mesh = test::six_tet_cube();
  mesh.tet_region = {0, 0, 0, 1, 1, 1};
  mesh.regions = {{"silicon", "Si"}, {"oxide", "SiO2"}};
  return mesh;
}

NodeFields sample_fields(const Mesh& mesh) {
  NodeFields fields;
  fields.names = {"psi", "n"};
  fields.values.resize(2);
  for (const auto& p : mesh.points) {
    fields.values[0].push_back(p[0] + 2 * p[1] + 4 * p[2]);
    fields.values[1].push_back(std::pow(10.0, 10 + p[0]));
  }
  return fields;
}

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

TEST(WriteVtu, ReadsBackWithPointsCellsAndArrays) {
  const fs::path dir = test::test_directory("vtu");
  const Mesh mesh = cube_mesh();
  const NodeFields fields = sample_fields(mesh);
  write_vtu(dir / "point.vtu", mesh, fields);

  auto grid = read_vtu(dir / "point.vtu");
  ASSERT_NE(grid, nullptr);
  ASSERT_EQ(grid->GetNumberOfPoints(), 8);
  ASSERT_EQ(grid->GetNumberOfCells(), 6);
  for (vtkIdType c = 0; c < 6; ++c) {
    EXPECT_EQ(grid->GetCellType(c), VTK_TETRA);
    vtkIdType n_ids = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, n_ids, ids);
    ASSERT_EQ(n_ids, 4);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(ids[k], mesh.tets[c][k]);
  }
  for (vtkIdType i = 0; i < 8; ++i) {
    double x[3];
    grid->GetPoint(i, x);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(x[k], mesh.points[i][k]);
  }
  vtkDataArray* region = grid->GetCellData()->GetArray("region");
  ASSERT_NE(region, nullptr);
  for (vtkIdType c = 0; c < 6; ++c) EXPECT_EQ(region->GetTuple1(c), mesh.tet_region[c]);
  for (std::size_t f = 0; f < fields.names.size(); ++f) {
    vtkDataArray* array = grid->GetPointData()->GetArray(fields.names[f].c_str());
    ASSERT_NE(array, nullptr) << fields.names[f];
    for (vtkIdType i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(array->GetTuple1(i), fields.values[f][i]);
  }
  auto* names =
      vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("region_names"));
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->GetNumberOfValues(), 2);
  EXPECT_EQ(names->GetValue(1), "oxide");
  // Only the target is left: the temporary was renamed over it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(WriteVtu, WritesMeshFlagsAsCellData) {
  const fs::path dir = test::test_directory("vtu");
  const Mesh mesh = cube_mesh();
  MeshFlags flags;
  flags.non_delaunay = {0, 1, 0, 0, 0, 0};
  flags.circumcenter_outside = {0, 0, 1, 0, 0, 0};
  flags.face_circumcenter_outside = {0, 0, 0, 1, 0, 0};
  flags.negative_coupling = {0, 0, 0, 0, 1, 0};
  flags.radius_edge_ratio = {0.8, 0.8, 0.8, 0.8, 0.8, 0.9};
  flags.min_dihedral_deg = {35, 36, 37, 38, 39, 40};
  write_vtu(dir / "mesh.vtu", mesh, NodeFields{}, &flags);

  auto grid = read_vtu(dir / "mesh.vtu");
  ASSERT_EQ(grid->GetNumberOfCells(), 6);
  vtkCellData* cells = grid->GetCellData();
  const std::pair<const char*, int> ones[] = {{"non_delaunay", 1},
                                              {"circumcenter_outside", 2},
                                              {"face_circumcenter_outside", 3},
                                              {"negative_coupling", 4}};
  for (const auto& [name, flagged] : ones) {
    vtkDataArray* array = cells->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    for (vtkIdType c = 0; c < 6; ++c) EXPECT_EQ(array->GetTuple1(c), c == flagged ? 1 : 0) << name;
  }
  ASSERT_NE(cells->GetArray("radius_edge_ratio"), nullptr);
  EXPECT_DOUBLE_EQ(cells->GetArray("radius_edge_ratio")->GetTuple1(5), 0.9);
  ASSERT_NE(cells->GetArray("min_dihedral_deg"), nullptr);
  EXPECT_DOUBLE_EQ(cells->GetArray("min_dihedral_deg")->GetTuple1(2), 37);
  EXPECT_NE(cells->GetArray("region"), nullptr);
  fs::remove_all(dir);
}

TEST(WriteVtu, ReplacesAnExistingFile) {
  const fs::path dir = test::test_directory("vtu");
  const Mesh mesh = cube_mesh();
  write_vtu(dir / "point.vtu", mesh, sample_fields(mesh));
  NodeFields other;
  other.names = {"p"};
  other.values = {std::vector<double>(8, 1e5)};
  write_vtu(dir / "point.vtu", mesh, other);
  auto grid = read_vtu(dir / "point.vtu");
  EXPECT_EQ(grid->GetPointData()->GetArray("psi"), nullptr);
  ASSERT_NE(grid->GetPointData()->GetArray("p"), nullptr);
  EXPECT_DOUBLE_EQ(grid->GetPointData()->GetArray("p")->GetTuple1(7), 1e5);
  fs::remove_all(dir);
}

TEST(WriteVtu, VectorsHaveThreeComponentsAndUnitsAndBiasAreFieldData) {
  const fs::path dir = test::test_directory("vtu");
  Mesh mesh = cube_mesh();
  mesh.contacts = {{"anode", {0, 2, 4, 6}}, {"cathode", {1, 3, 5, 7}}};
  NodeFields fields = sample_fields(mesh);
  fields.names.push_back("E");
  fields.values.push_back({});
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 3; ++c) fields.values.back().push_back(10.0 * i + c);
  fields.components = {1, 1, 3};
  fields.units = {"V", "cm^-3", "V/cm"};
  const FieldsPoint point{7, {"anode", "cathode"}, {0.35, 0.0}, {2e-9, -2e-9}};
  write_vtu(dir / "point.vtu", mesh, fields, nullptr, &point);

  auto grid = read_vtu(dir / "point.vtu");
  vtkDataArray* E = grid->GetPointData()->GetArray("E");
  ASSERT_NE(E, nullptr);
  ASSERT_EQ(E->GetNumberOfComponents(), 3);
  ASSERT_EQ(E->GetNumberOfTuples(), 8);
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(E->GetComponent(i, c), 10.0 * i + c);
  auto* units = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("units"));
  ASSERT_NE(units, nullptr);
  ASSERT_EQ(units->GetNumberOfValues(), 3);
  EXPECT_EQ(units->GetValue(0), "psi [V]");
  EXPECT_EQ(units->GetValue(2), "E [V/cm]");
  auto single = [&](const char* name) {
    vtkDataArray* a = grid->GetFieldData()->GetArray(name);
    EXPECT_NE(a, nullptr) << name;
    return a ? a->GetTuple1(0) : std::nan("");
  };
  EXPECT_EQ(single("V(anode)"), 0.35);
  EXPECT_EQ(single("V(cathode)"), 0.0);
  EXPECT_EQ(single("I(anode)"), 2e-9);
  EXPECT_EQ(single("I(cathode)"), -2e-9);
  EXPECT_EQ(single("point_index"), 7);
  // Contacts: one index per node into contact_names.
  vtkDataArray* contact = grid->GetPointData()->GetArray("contact");
  ASSERT_NE(contact, nullptr);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(contact->GetTuple1(i), i % 2) << i;
  auto* contact_names =
      vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("contact_names"));
  ASSERT_NE(contact_names, nullptr);
  EXPECT_EQ(contact_names->GetValue(1), "cathode");
  // The interface: 1 on the nodes both regions' tetrahedra hold.
  vtkDataArray* on = grid->GetPointData()->GetArray("interface silicon/oxide");
  ASSERT_NE(on, nullptr);
  const std::vector<NodeSet> shared = interface_node_sets(mesh);
  ASSERT_EQ(shared.size(), 1u);
  for (int i = 0; i < 8; ++i) {
    const bool in = std::binary_search(shared[0].nodes.begin(), shared[0].nodes.end(), i);
    EXPECT_EQ(on->GetTuple1(i), in ? 1 : 0) << i;
  }
  EXPECT_EQ(on->GetTuple1(0), 1);  // the diagonal 0-7 is in every tetrahedron
  fs::remove_all(dir);
}

TEST(WriteVtu, VectorFieldOfScalarLengthIsRejected) {
  const fs::path dir = test::test_directory("vtu");
  NodeFields bad;
  bad.names = {"E"};
  bad.values = {std::vector<double>(8, 0.0)};
  bad.components = {3};
  EXPECT_THROW(write_vtu(dir / "bad.vtu", cube_mesh(), bad), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(WriteVtu, FieldOfWrongLengthIsRejected) {
  const fs::path dir = test::test_directory("vtu");
  NodeFields bad;
  bad.names = {"psi"};
  bad.values = {std::vector<double>(7, 0.0)};
  EXPECT_THROW(write_vtu(dir / "bad.vtu", cube_mesh(), bad), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "bad.vtu"));
  fs::remove_all(dir);
}

TEST(WriteVtu, MissingDirectoryThrowsIoError) {
  const fs::path dir = test::test_directory("vtu");
  EXPECT_THROW(write_vtu(dir / "missing" / "a.vtu", cube_mesh(), NodeFields{}), IoError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera
