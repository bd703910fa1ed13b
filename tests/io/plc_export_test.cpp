// SPDX-License-Identifier: GPL-3.0-or-later
// The PLC for TetGen (.poly) and Gmsh (.geo): merged vertices, facets with
// holes and a hole point inside each, region points inside their regions,
// shells with cavities as volumes with holes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/mesh_files.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/prisms.hpp"
#include "tests/common/test_dirs.hpp"
#include "tests/common/tetgen_check.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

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
  const fs::path dir = test::test_directory("plc_export");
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

  // A region point per shell of each region's polygons (one each here).
  long n_volume_holes, n_points;
  in >> n_volume_holes >> n_points;
  EXPECT_EQ(n_volume_holes, 0);
  ASSERT_EQ(n_points, static_cast<long>(device.regions.size()));
  for (long k = 0; k < n_points; ++k) {
    long index;
    Vec3 p;
    double attribute, volume;
    in >> index >> p[0] >> p[1] >> p[2] >> attribute >> volume;
    EXPECT_EQ(index, k + 1);
    EXPECT_EQ(attribute, k + 1) << "regions in order";
    EXPECT_EQ(device.region_at(p), k);
  }
  EXPECT_FALSE(in.fail());
}

/// Silicon whose top rises at `tilt_deg` along x under a stack of films
/// (thicknesses along the surface normal, µm), extruded along y: the
/// structures whose films the old grid search missed.
DeviceSpec oblique_films(double tilt_deg, const std::vector<double>& films) {
  const double length = 0.8, depth = 0.7, width = 0.4, tilt = tilt_deg * M_PI / 180;
  const double rise = length * std::tan(tilt);
  std::vector<Region> regions{test::prism_region(
      "silicon", "Si", 1, {{0, 0}, {length, 0}, {length, depth + rise}, {0, depth}}, 0, width)};
  double below = 0;
  for (std::size_t f = 0; f < films.size(); ++f) {
    const double above = below + films[f] / std::cos(tilt);
    regions.push_back(test::prism_region("film" + std::to_string(f + 1), "SiO2", 1,
                                         {{0, depth + below},
                                          {length, depth + rise + below},
                                          {length, depth + rise + above},
                                          {0, depth + above}},
                                         0, width));
    below = above;
  }
  return test::device_of(regions);
}

/// Height of p above the silicon's tilted top, along its normal.
double above_surface(const Vec3& p, double tilt_deg) {
  const double tilt = tilt_deg * M_PI / 180, depth = 0.7;
  return -std::sin(tilt) * p[0] + std::cos(tilt) * (p[2] - depth);
}

// Films 0.3-5 nm on silicon tilted 0-80 degrees, alone and stacked: every
// region gets a point in it, each film's halfway through its thickness
// (the grid over the film's box found none once a cell outgrew the film).
TEST(PlcExport, RegionPointsLieInsideThinObliqueFilms) {
  std::vector<std::vector<double>> stacks;
  for (double film : {0.0003, 0.0005, 0.001, 0.002, 0.005}) stacks.push_back({film});
  stacks.push_back({0.001, 0.002});
  stacks.push_back({0.0005, 0.0005});
  for (const std::vector<double>& films : stacks)
    for (int degrees = 0; degrees <= 80; degrees += 5) {
      const DeviceSpec device = oblique_films(degrees, films);
      const Plc plc = build_plc(device);
      double below = 0;
      for (int r = 0; r < static_cast<int>(device.regions.size()); ++r) {
        const std::string what = device.regions[r].name + " of " + std::to_string(films.size()) +
                                 " films from " + std::to_string(films[0] * 1e3) + " nm, tilt " +
                                 std::to_string(degrees);
        const std::vector<Vec3> points = region_interior_points(plc, device, r);
        ASSERT_EQ(points.size(), 1u) << what;
        EXPECT_EQ(device.region_at(points[0]), r) << what;
        if (r == 0) continue;
        const double thickness = films[r - 1];
        const double height = above_surface(points[0], degrees) - below;
        EXPECT_GT(height, 0.25 * thickness) << what;
        EXPECT_LT(height, 0.75 * thickness) << what;
        below += thickness;
      }
    }
}

// A region cut in two by a wall of higher priority: a point in each piece.
TEST(PlcExport, RegionInTwoPiecesGetsAPointInEach) {
  DeviceSpec device = test::device_of(
      {Region{"silicon", "Si", test::box({0, 0, 0}, {3, 1, 1})},
       Region{"wall", "SiO2", test::box({1, 0, 0}, {1.001, 1, 1}), std::nullopt, 1}});
  const Plc plc = build_plc(device);
  const std::vector<Vec3> silicon = region_interior_points(plc, device, 0);
  ASSERT_EQ(silicon.size(), 2u);
  EXPECT_NE(silicon[0][0] < 1, silicon[1][0] < 1) << "one point on each side of the wall";
  for (const Vec3& p : silicon) EXPECT_EQ(device.region_at(p), 0);
  const std::vector<Vec3> wall = region_interior_points(plc, device, 1);
  ASSERT_EQ(wall.size(), 1u);
  EXPECT_EQ(device.region_at(wall[0]), 1);
}

// TetGen recovers the PLC of thin oblique films, alone and stacked, and
// labels every tetrahedron with a region through the region points.
TEST(PlcExport, TetgenMeshesThinObliqueFilms) {
  if (!test::have_tetgen())
    GTEST_SKIP() << "the tetgen binary is not installed (apt-get install tetgen)";
  const fs::path dir = test::test_directory("plc_export");
  struct Case {
    double tilt;
    std::vector<double> films;
  };
  for (const Case& c :
       {Case{20, {0.0005}}, Case{45, {0.001}}, Case{70, {0.002}}, Case{35, {0.001, 0.002}}}) {
    const DeviceSpec device = oblique_films(c.tilt, c.films);
    const std::string what = std::to_string(c.films.size()) + " films from " +
                             std::to_string(c.films[0] * 1e3) + " nm, tilt " +
                             std::to_string(c.tilt);
    const fs::path d = dir / std::to_string(static_cast<int>(c.tilt));
    fs::create_directories(d);
    write_plc_poly(d / "plc.poly", build_plc(device), device);
    const test::TetgenResult r = test::run_tetgen(d / "plc.poly");
    ASSERT_EQ(r.status, 0) << what << "\n" << r.log;
    EXPECT_GT(r.tetrahedra, 0) << what;
    EXPECT_EQ(r.attribute.count(0), 0u) << what << ": tetrahedra with no region";
    for (std::size_t k = 0; k < device.regions.size(); ++k)
      EXPECT_EQ(r.attribute.count(static_cast<long>(k + 1)), 1u) << what << ": region " << k + 1;
    EXPECT_EQ(r.attribute.size(), device.regions.size()) << what;
  }
}

TEST(PlcExport, GeoNamesRegionsAndKeepsHoles) {
  const DeviceSpec device = test::layered_stack();
  const fs::path dir = test::test_directory("plc_export");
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
  const fs::path dir = test::test_directory("plc_export");
  write_plc_geo(dir / "plc.geo", build_plc(device), device, 0.5);
  const std::string geo = read_text(dir / "plc.geo");
  EXPECT_NE(geo.find("Volume(1) = {1, 2};"), std::string::npos) << geo;
  EXPECT_NE(geo.find("Volume(2) = {3};"), std::string::npos) << geo;
}

}  // namespace
}  // namespace tessera
