// SPDX-License-Identifier: GPL-3.0-or-later
// The PLC for TetGen (.poly) and Gmsh (.geo): merged vertices, facets with
// holes and a hole point inside each, region points inside their regions,
// shells with cavities as volumes with holes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/io.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

fs::path fresh_directory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() /
      ("tessera_plc_export_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The data lines of a .poly file, comments dropped.
std::istringstream poly_data(const fs::path& path) {
  std::istringstream in(read_text(path));
  std::string out, line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    out += line + "\n";
  }
  return std::istringstream(out);
}

/// A substrate whose top face is pierced by an island: the substrate/oxide
/// polygon there has a hole.
TEST(PlcExport, PolyFacetsHolesAndRegionPoints) {
  const DeviceSpec device = test::layered_stack();
  const Plc plc = build_plc(device);
  const fs::path dir = fresh_directory();
  write_plc_poly(dir / "plc.poly", plc, device);

  std::istringstream in = poly_data(dir / "plc.poly");
  long n_nodes, dim, n_attributes, n_markers;
  in >> n_nodes >> dim >> n_attributes >> n_markers;
  ASSERT_EQ(dim, 3);
  std::vector<Vec3> nodes(n_nodes);
  for (long v = 0; v < n_nodes; ++v) {
    long index;
    in >> index >> nodes[v][0] >> nodes[v][1] >> nodes[v][2];
    ASSERT_EQ(index, v + 1);
  }
  for (long a = 0; a < n_nodes; ++a)
    for (long b = a + 1; b < n_nodes; ++b) EXPECT_NE(nodes[a], nodes[b]) << "not merged";

  long n_facets, with_markers;
  in >> n_facets >> with_markers;
  ASSERT_EQ(n_facets, static_cast<long>(plc.polygons.size()));
  long n_holes_total = 0;
  for (const PlcPolygon& polygon : plc.polygons) {
    long n_rings, n_holes, marker;
    in >> n_rings >> n_holes >> marker;
    ASSERT_EQ(n_holes, static_cast<long>(polygon.holes.size()));
    EXPECT_EQ(n_rings, 1 + n_holes);
    EXPECT_EQ(marker, polygon.regions[0] < 0 || polygon.regions[1] < 0 ? 1 : 0);
    std::vector<std::vector<Vec3>> rings(n_rings);
    for (auto& ring : rings) {
      long n;
      in >> n;
      for (long k = 0; k < n; ++k) {
        long v;
        in >> v;
        ring.push_back(nodes.at(v - 1));
      }
    }
    EXPECT_EQ(rings[0], polygon.vertices);
    for (long h = 0; h < n_holes; ++h) {
      long index;
      Vec3 p;
      in >> index >> p[0] >> p[1] >> p[2];
      // Strictly inside the hole's box, on its plane (these holes are boxes).
      const std::vector<Vec3>& hole = polygon.holes[h];
      for (int a = 0; a < 3; ++a) {
        double lo = hole[0][a], hi = hole[0][a];
        for (const Vec3& q : hole) lo = std::min(lo, q[a]), hi = std::max(hi, q[a]);
        if (lo == hi)
          EXPECT_DOUBLE_EQ(p[a], lo);
        else
          EXPECT_TRUE(p[a] > lo && p[a] < hi) << "axis " << a;
      }
    }
    n_holes_total += n_holes;
  }
  EXPECT_GT(n_holes_total, 0) << "the island should pierce a polygon";

  long n_volume_holes, n_regions;
  in >> n_volume_holes >> n_regions;
  EXPECT_EQ(n_volume_holes, 0);
  ASSERT_EQ(n_regions, static_cast<long>(device.regions.size()));
  for (long r = 0; r < n_regions; ++r) {
    long index;
    Vec3 p;
    double attribute, volume;
    in >> index >> p[0] >> p[1] >> p[2] >> attribute >> volume;
    EXPECT_EQ(device.region_at(p), r);
    EXPECT_EQ(attribute, r + 1);
  }
  EXPECT_FALSE(in.fail());
}

TEST(PlcExport, GeoNamesRegionsAndKeepsHoles) {
  const DeviceSpec device = test::layered_stack();
  const fs::path dir = fresh_directory();
  write_plc_geo(dir / "plc.geo", build_plc(device), device, 0.125);
  const std::string geo = read_text(dir / "plc.geo");
  EXPECT_NE(geo.find("DefineConstant[ lc = 0.125 ];"), std::string::npos);
  EXPECT_NE(geo.find("Mesh.CharacteristicLengthMax = lc;"), std::string::npos);
  for (const Region& r : device.regions)
    EXPECT_NE(geo.find("Physical Volume(\"" + r.name + "\""), std::string::npos) << r.name;
  // A Plane Surface of two curve loops: the pierced polygon.
  bool with_hole = false;
  std::istringstream lines(geo);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("Plane Surface(", 0) == 0 && line.find(',') != std::string::npos)
      with_hole = true;
  EXPECT_TRUE(with_hole);
}

TEST(PlcExport, GeoCavityIsAVolumeHole) {
  DeviceSpec device;
  device.materials["Si"] = material_defaults("Si");
  device.materials["SiO2"] = material_defaults("SiO2");
  device.regions.push_back({"outer", "Si", test::box({0, 0, 0}, {3, 3, 3})});
  device.regions.push_back({"inner", "SiO2", test::box({1, 1, 1}, {2, 2, 2})});
  const fs::path dir = fresh_directory();
  write_plc_geo(dir / "plc.geo", build_plc(device), device, 0.5);
  const std::string geo = read_text(dir / "plc.geo");
  EXPECT_NE(geo.find("Volume(1) = {1, 2};"), std::string::npos) << geo;
  EXPECT_NE(geo.find("Volume(2) = {3};"), std::string::npos) << geo;
}

}  // namespace
}  // namespace tessera
