// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "io/writers.hpp"
#include "tests/common/cube_mesh.hpp"
#include "tests/common/test_dirs.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

// The unit cube split into six tetrahedra around its diagonal 0-7, scaled
// so that coordinates are not all 0 or 1.
Mesh cube_mesh() {
  Mesh mesh = test::six_tet_cube({0.5, 0.25, 2.0});
  mesh.tet_region = {0, 0, 1, 1, 1, 0};
  mesh.regions = {{"silicon", "Si"}, {"oxide", "SiO2"}};
  mesh.contacts = {{"anode", {0, 2, 4, 6}}, {"cathode", {1, 3, 5, 7}}};
  return mesh;
}

StoredPoint stored_point(int index, double v, int n_nodes, bool with_fields) {
  StoredPoint s;
  s.point.index = index;
  s.point.voltages = {v, 0.0};
  s.point.currents = {1e-12 * (index + 1), -1e-12 * (index + 1)};
  s.point.newton_iterations = 3 + index;
  if (with_fields) {
    s.fields.names = {"psi", "n"};
    s.fields.values.resize(2);
    for (int i = 0; i < n_nodes; ++i) {
      s.fields.values[0].push_back(v + 0.01 * i);
      s.fields.values[1].push_back(1e10 * (i + 1));
    }
  }
  return s;
}

std::vector<StoredSweep> sample_sweeps() {
  StoredSweep iv{"iv", {"anode", "cathode"}, {}};
  iv.points = {stored_point(0, 0.0, 8, true), stored_point(1, 0.1, 8, false),
               stored_point(2, 0.2, 8, true)};
  StoredSweep reverse{"reverse", {"anode", "cathode"}, {}};
  return {iv, reverse};
}

// ---- reading back with the C API ---------------------------------------

struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> doubles;
  std::vector<int> ints;
};

std::vector<hsize_t> extent(hid_t space) {
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

Dataset read_dataset(hid_t file, const std::string& path, bool as_int) {
  Dataset out;
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  if (set < 0) return out;
  const hid_t space = H5Dget_space(set);
  out.dims = extent(space);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  if (as_int) {
    out.ints.resize(n);
    if (n > 0) {
      EXPECT_GE(H5Dread(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.ints.data()), 0);
    }
  } else {
    out.doubles.resize(n);
    if (n > 0) {
      EXPECT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.doubles.data()),
                0);
    }
  }
  H5Sclose(space);
  H5Dclose(set);
  return out;
}

hid_t vlen_string_type() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

std::vector<std::string> take_strings(std::vector<char*>& pointers) {
  std::vector<std::string> out;
  for (char* p : pointers) {
    out.emplace_back(p != nullptr ? p : "");
    H5free_memory(p);
  }
  return out;
}

std::vector<std::string> read_string_dataset(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  const hid_t space = H5Dget_space(set);
  std::vector<char*> pointers(H5Sget_simple_extent_npoints(space));
  const hid_t type = vlen_string_type();
  EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), 0);
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
  return take_strings(pointers);
}

std::vector<std::string> read_string_attribute(hid_t file, const std::string& object,
                                               const std::string& name) {
  const hid_t attribute =
      H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attribute, 0) << object << " " << name;
  const hid_t space = H5Aget_space(attribute);
  std::vector<char*> pointers(H5Sget_simple_extent_npoints(space));
  const hid_t type = vlen_string_type();
  EXPECT_GE(H5Aread(attribute, type, pointers.data()), 0);
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attribute);
  return take_strings(pointers);
}

std::vector<double> read_double_attribute(hid_t file, const std::string& object,
                                          const std::string& name) {
  const hid_t attribute =
      H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attribute, 0) << object << " " << name;
  const hid_t space = H5Aget_space(attribute);
  std::vector<double> values(H5Sget_simple_extent_npoints(space));
  EXPECT_GE(H5Aread(attribute, H5T_NATIVE_DOUBLE, values.data()), 0);
  H5Sclose(space);
  H5Aclose(attribute);
  return values;
}

bool link_exists(hid_t file, const std::string& path) {
  return H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
}

class ResultsH5 : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::test_directory("h5");
    write_results_h5(dir_ / "results.h5", mesh_, sample_sweeps());
    file_ = H5Fopen((dir_ / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
    fs::remove_all(dir_);
  }
  fs::path dir_;
  Mesh mesh_ = cube_mesh();
  hid_t file_ = -1;
};

TEST_F(ResultsH5, MeshDatasetsHaveTheirShapesAndValues) {
  const Dataset points = read_dataset(file_, "/mesh/points", false);
  ASSERT_EQ(points.dims, (std::vector<hsize_t>{8, 3}));
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(points.doubles[3 * i + k], mesh_.points[i][k]);
  }
  const Dataset tets = read_dataset(file_, "/mesh/tetrahedra", true);
  ASSERT_EQ(tets.dims, (std::vector<hsize_t>{6, 4}));
  for (int t = 0; t < 6; ++t) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(tets.ints[4 * t + k], mesh_.tets[t][k]);
  }
  const Dataset region = read_dataset(file_, "/mesh/tet_region", true);
  ASSERT_EQ(region.dims, (std::vector<hsize_t>{6}));
  EXPECT_EQ(region.ints, mesh_.tet_region);
  EXPECT_EQ(read_string_dataset(file_, "/mesh/region_names"),
            (std::vector<std::string>{"silicon", "oxide"}));
  EXPECT_EQ(read_string_dataset(file_, "/mesh/region_materials"),
            (std::vector<std::string>{"Si", "SiO2"}));
  const Dataset cathode = read_dataset(file_, "/mesh/contacts/cathode", true);
  EXPECT_EQ(cathode.ints, (std::vector<int>{1, 3, 5, 7}));
}

TEST_F(ResultsH5, RootCarriesFormatVersion) {
  const hid_t attribute = H5Aopen(file_, "format_version", H5P_DEFAULT);
  ASSERT_GE(attribute, 0);
  int version = 0;
  EXPECT_GE(H5Aread(attribute, H5T_NATIVE_INT, &version), 0);
  H5Aclose(attribute);
  EXPECT_EQ(version, 2);
}

TEST_F(ResultsH5, CurvesHaveTheCsvColumnsAndOneRowPerPoint) {
  const Dataset iv = read_dataset(file_, "/curves/iv", false);
  ASSERT_EQ(iv.dims, (std::vector<hsize_t>{3, 5}));
  EXPECT_EQ(read_string_attribute(file_, "/curves/iv", "columns"),
            (std::vector<std::string>{"V(anode)", "V(cathode)", "I(anode)", "I(cathode)",
                                      "newton_iterations"}));
  const auto sweeps = sample_sweeps();
  for (int r = 0; r < 3; ++r) {
    const BiasPoint& p = sweeps[0].points[r].point;
    EXPECT_DOUBLE_EQ(iv.doubles[5 * r + 0], p.voltages[0]);
    EXPECT_DOUBLE_EQ(iv.doubles[5 * r + 1], p.voltages[1]);
    EXPECT_DOUBLE_EQ(iv.doubles[5 * r + 2], p.currents[0]);
    EXPECT_DOUBLE_EQ(iv.doubles[5 * r + 3], p.currents[1]);
    EXPECT_DOUBLE_EQ(iv.doubles[5 * r + 4], p.newton_iterations);
  }
  // A sweep with no converged point still has its (empty) table.
  const Dataset reverse = read_dataset(file_, "/curves/reverse", false);
  EXPECT_EQ(reverse.dims, (std::vector<hsize_t>{0, 5}));
}

TEST_F(ResultsH5, FieldsArePerPointWithTheirBias) {
  const auto sweeps = sample_sweeps();
  for (int index : {0, 2}) {
    const std::string group = "/fields/iv/" + point_group_name(index);
    const auto& stored = sweeps[0].points[index];
    for (std::size_t f = 0; f < stored.fields.names.size(); ++f) {
      const Dataset d = read_dataset(file_, group + "/" + stored.fields.names[f], false);
      ASSERT_EQ(d.dims, (std::vector<hsize_t>{8}));
      EXPECT_EQ(d.doubles, stored.fields.values[f]);
    }
    EXPECT_EQ(read_double_attribute(file_, group, "bias"), stored.point.voltages);
    EXPECT_EQ(read_double_attribute(file_, group, "currents"), stored.point.currents);
  }
  EXPECT_FALSE(link_exists(file_, "/fields/iv/00001"));  // saved without fields
  EXPECT_EQ(read_string_attribute(file_, "/fields/iv", "contacts"),
            (std::vector<std::string>{"anode", "cathode"}));
}

TEST_F(ResultsH5, EachPointNamesItsBiasPerContact) {
  const std::vector<StoredSweep> sweeps = sample_sweeps();
  const BiasPoint& p = sweeps[0].points[2].point;
  const std::string group = "/fields/iv/00002";
  EXPECT_EQ(read_double_attribute(file_, group, "V(anode)"), std::vector<double>{p.voltages[0]});
  EXPECT_EQ(read_double_attribute(file_, group, "V(cathode)"), std::vector<double>{0.0});
  EXPECT_EQ(read_double_attribute(file_, group, "I(anode)"), std::vector<double>{p.currents[0]});
  EXPECT_EQ(read_double_attribute(file_, group, "I(cathode)"), std::vector<double>{p.currents[1]});
  EXPECT_EQ(read_double_attribute(file_, group, "index"), std::vector<double>{2.0});
}

TEST_F(ResultsH5, RegionsAndInterfacesAreNamedNodeSets) {
  // Tetrahedra 0, 1, 5 are silicon, 2, 3, 4 oxide; all six share 0 and 7.
  const std::vector<NodeSet> regions = region_node_sets(mesh_);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(read_dataset(file_, "/mesh/regions/silicon", true).ints, regions[0].nodes);
  EXPECT_EQ(read_dataset(file_, "/mesh/regions/oxide", true).ints, regions[1].nodes);
  const Dataset shared = read_dataset(file_, "/mesh/interfaces/silicon/oxide", true);
  std::vector<int> expected;
  std::set_intersection(regions[0].nodes.begin(), regions[0].nodes.end(), regions[1].nodes.begin(),
                        regions[1].nodes.end(), std::back_inserter(expected));
  EXPECT_EQ(shared.ints, expected);
  EXPECT_LT(shared.ints.size(), 8u);
  EXPECT_NE(std::find(shared.ints.begin(), shared.ints.end(), 7), shared.ints.end());
}

TEST(PointGroupName, IsZeroPaddedSoThatNamesSortAsNumbers) {
  EXPECT_EQ(point_group_name(0), "00000");
  EXPECT_EQ(point_group_name(42), "00042");
  EXPECT_EQ(point_group_name(99999), "99999");
  std::vector<std::string> names;
  for (int k : {10, 2, 100, 1}) names.push_back(point_group_name(k));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"00001", "00002", "00010", "00100"}));
}

TEST(WriteResultsH5, VectorFieldsAreNByThreeAndEveryFieldHasUnits) {
  const fs::path dir = test::test_directory("h5");
  StoredSweep sweep{"iv", {"anode", "cathode"}, {}};
  StoredPoint point = stored_point(3, 0.3, 8, false);
  point.state = {1.0, 2.0};  // the maker below turns it into fields
  sweep.points = {point};
  const FieldMaker make = [](const std::vector<double>& state) {
    NodeFields f;
    f.names = {"psi", "E"};
    f.components = {1, 3};
    f.units = {"V", "V/cm"};
    f.values.resize(2);
    for (int i = 0; i < 8; ++i) {
      f.values[0].push_back(state[0] * i);
      for (int c = 0; c < 3; ++c) f.values[1].push_back(state[1] * (3 * i + c));
    }
    return f;
  };
  write_results_h5(dir / "results.h5", cube_mesh(), {sweep}, make);
  const hid_t file = H5Fopen((dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const Dataset E = read_dataset(file, "/fields/iv/00003/E", false);
  ASSERT_EQ(E.dims, (std::vector<hsize_t>{8, 3}));
  for (int k = 0; k < 24; ++k) EXPECT_EQ(E.doubles[k], 2.0 * k);  // node-major x, y, z
  EXPECT_EQ(read_dataset(file, "/fields/iv/00003/psi", false).dims, (std::vector<hsize_t>{8}));
  EXPECT_EQ(read_string_attribute(file, "/fields/iv/00003/E", "units"),
            std::vector<std::string>{"V/cm"});
  EXPECT_EQ(read_string_attribute(file, "/fields/iv/00003/psi", "units"),
            std::vector<std::string>{"V"});
  H5Fclose(file);
  fs::remove_all(dir);
}

TEST(WriteResultsH5, ReplacesTheOldFileAndLeavesNoTemporary) {
  const fs::path dir = test::test_directory("h5");
  write_results_h5(dir / "results.h5", cube_mesh(), sample_sweeps());
  write_results_h5(dir / "results.h5", cube_mesh(), {});
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  const hid_t file = H5Fopen((dir / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_TRUE(link_exists(file, "/mesh"));
  EXPECT_FALSE(link_exists(file, "/curves/iv"));
  H5Fclose(file);
  fs::remove_all(dir);
}

TEST(WriteResultsH5, MissingDirectoryThrowsIoErrorNamingTheFile) {
  const fs::path dir = test::test_directory("h5");
  const fs::path path = dir / "missing" / "results.h5";
  try {
    write_results_h5(path, cube_mesh(), {});
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(WriteResultsH5, SweepNameThatIsNoGroupNameIsRefused) {
  const fs::path dir = test::test_directory("h5");
  StoredSweep bad{"a/b", {"anode"}, {}};
  EXPECT_THROW(write_results_h5(dir / "results.h5", cube_mesh(), {bad}), IoError);
  EXPECT_FALSE(fs::exists(dir / "results.h5"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
  fs::remove_all(dir);
}

TEST(WriteResultsH5, DuplicatePointIndexThrowsIoError) {
  const fs::path dir = test::test_directory("h5");
  StoredSweep sweep{"iv", {"anode", "cathode"}, {}};
  sweep.points = {stored_point(0, 0.0, 8, true), stored_point(0, 0.0, 8, true)};
  EXPECT_THROW(write_results_h5(dir / "results.h5", cube_mesh(), {sweep}), IoError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera
