// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary-first mesher: the six guarantees hold (all zero) on
// structures without angles below 90 degrees inside one region and without
// films thinner than their cells: boxes, a thin axis-aligned film, and 60
// random structures of buried oxide prisms with sloped (chamfered) walls
// and boxes in silicon, from fixed seeds. Every boundary triangle lies on
// its polygon, the region volumes are exact, and no PLC vertex is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "mesher/mesher.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/mesh_checks.hpp"
#include "tests/common/prisms.hpp"

namespace tessera {
namespace {

DeviceSpec with_materials(DeviceSpec d) {
  d.materials["Si"] = material_defaults("Si");
  d.materials["SiO2"] = material_defaults("SiO2");
  return d;
}

using test::region_volume;

double polygon_area(const std::vector<std::array<double, 2>>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto &u = p[i], &v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return std::abs(a) / 2;
}

TEST(BoundaryFirst, BoxBarIsWellFitted) {
  DeviceSpec d = with_materials({});
  d.regions.push_back({"silicon", "Si", test::box({0, 0, 0}, {2, 0.5, 0.5})});
  CellOptions o;
  o.max_size = {0.1, 0.25, 0.25};
  const Mesh mesh = build_boundary_first_mesh(d, o);
  test::expect_all_six_zero(mesh, "bar");
  EXPECT_NEAR(region_volume(mesh, 0), 0.5, 1e-12);
}

TEST(BoundaryFirst, ThinOxideFilmOnSiliconIsWellFitted) {
  // A 5 nm film under cells 40 nm wide: its two faces must get the same
  // points, or the film's tetrahedra have their circumcentres outside it.
  DeviceSpec d = with_materials({});
  d.regions.push_back({"silicon", "Si", test::box({0, 0, 0}, {0.4, 0.3, 0.2})});
  d.regions.push_back({"oxide", "SiO2", test::box({0, 0, 0.2}, {0.4, 0.3, 0.205})});
  CellOptions o;
  o.max_size = {0.1, 0.1, 0.1};
  o.refine.push_back({test::box({0.1, 0, 0.15}, {0.3, 0.3, 0.2}), {0.01, 0.02, 0.01}});
  const Mesh mesh = build_boundary_first_mesh(d, o);
  test::expect_all_six_zero(mesh, "film");
  EXPECT_NEAR(region_volume(mesh, 1), 0.4 * 0.3 * 0.005, 1e-12);
}

/// A rectangle [u0, u1] x [v0, v1] with its corners cut: all interior
/// angles above 90 degrees, the cut walls sloped at random angles.
test::Polygon2 chamfered(std::mt19937& rng, double u0, double u1, double v0, double v1) {
  std::uniform_real_distribution<double> cut(0.15, 0.35);
  const double w = u1 - u0, h = v1 - v0;
  const double a = cut(rng) * w, b = cut(rng) * h, c = cut(rng) * w, e = cut(rng) * h;
  return {{u0 + a, v0}, {u1 - c, v0}, {u1, v0 + e}, {u1, v1 - b},
          {u1 - a, v1}, {u0 + c, v1}, {u0, v1 - e}, {u0, v0 + b}};
}

struct RandomStructure {
  DeviceSpec device;
  CellOptions options;
  std::vector<double> expected_volume;
};

/// Silicon with a buried oxide prism along a random axis (chamfered when
/// `sloped`, else rectangular) and a box of oxide on one face, kept a few
/// cells apart.
RandomStructure random_structure(unsigned seed, bool sloped) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  RandomStructure s;
  s.device = with_materials({});
  const double h = 0.05 + 0.05 * unit(rng);  // cell size
  s.options.max_size = {h, h * (0.8 + 0.4 * unit(rng)), h * (0.8 + 0.4 * unit(rng))};
  s.options.doping_step = 0;
  const Vec3 size{1 + unit(rng), 1 + unit(rng), 1 + unit(rng)};
  s.device.regions.push_back({"silicon", "Si", test::box({0, 0, 0}, size)});
  const int axis = static_cast<int>(rng() % 3);
  const auto uv = polygon_axes(axis);
  const double gap = 3 * h;
  auto span = [&](int k, double lo_frac, double hi_frac) {
    return std::array<double, 2>{gap + lo_frac * (size[k] - 2 * gap),
                                 gap + hi_frac * (size[k] - 2 * gap)};
  };
  const auto u = span(uv[0], 0.1 * unit(rng), 0.5 + 0.4 * unit(rng));
  const auto v = span(uv[1], 0.1 * unit(rng), 0.5 + 0.4 * unit(rng));
  const auto a = span(axis, 0.1 * unit(rng), 0.6 + 0.3 * unit(rng));
  const test::Polygon2 polygon =
      sloped ? chamfered(rng, u[0], u[1], v[0], v[1])
             : test::Polygon2{{u[0], v[0]}, {u[1], v[0]}, {u[1], v[1]}, {u[0], v[1]}};
  s.device.regions.push_back(
      test::prism_region("trench", "SiO2", axis, polygon, a[0], a[1], /*priority=*/1));
  // A box on the top face, clear of the prism (which stays 3 cells inside).
  const double t = (1.5 + 0.5 * unit(rng)) * h;
  s.device.regions.push_back({"cap", "SiO2",
                              test::box({0, 0, size[2] - t}, {size[0] / 2, size[1], size[2]}),
                              std::nullopt, 2});
  const double prism_volume = polygon_area(polygon) * (a[1] - a[0]);
  const double cap_volume = size[0] / 2 * size[1] * t;
  s.expected_volume = {size[0] * size[1] * size[2] - prism_volume - cap_volume, prism_volume,
                       cap_volume};
  return s;
}

TEST(BoundaryFirst, SixtyRandomBoxStructuresAreWellFitted) {
  long total_nodes = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    RandomStructure s = random_structure(seed, /*sloped=*/false);
    const Mesh mesh = build_boundary_first_mesh(s.device, s.options);
    const std::string what = "seed " + std::to_string(seed);
    test::expect_all_six_zero(mesh, what);
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(region_volume(mesh, r), s.expected_volume[r], 1e-9) << what << " region " << r;
    total_nodes += static_cast<long>(mesh.points.size());
  }
  EXPECT_GT(total_nodes, 60 * 100);
}

// Buried prisms with chamfered (oblique) walls at random slopes, along a
// random axis: all six checks zero and the region volumes exact.
TEST(BoundaryFirst, FiftyRandomSlopedStructuresAreWellFitted) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    RandomStructure s = random_structure(seed, /*sloped=*/true);
    const Mesh mesh = build_boundary_first_mesh(s.device, s.options);
    const std::string what = "sloped seed " + std::to_string(seed);
    test::expect_all_six_zero(mesh, what);
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(region_volume(mesh, r), s.expected_volume[r], 1e-9) << what << " region " << r;
  }
}

// An oxide wedge (a bird's beak) whose tip edge lies inside the silicon:
// its end caps have corners of the full wedge angle, where midpoint
// splitting of the two edges never ends (at 30 degrees it ran out of
// rounds); concentric-shell splits end it. Above 16 degrees the wedge's
// upper face also leaves the silicon's top face at half the angle, a
// second wedge (of silicon). Both tips get mirrored rows (wedges.hpp);
// before them 17-21 and 35-40 degrees left thousands of circumcentres
// outside. 10-14 degrees failed where repair asked for one circumcentre
// twice (a cocircular pair of triangles) and the zero-area triangle between
// the two copies then asked for a point off the face; 24 degrees where a
// cell plane crossed both cap edges near one distance from the tip, and
// mirroring the two splits left a subsegment 2% of its neighbours. Every
// whole degree from 3 to 60 is checked.
void expect_oxide_wedge_tip_well_fitted(double degrees) {
  {
    const double t = std::tan(degrees * M_PI / 360);
    DeviceSpec d = with_materials({});
    d.regions.push_back({"silicon", "Si", test::box({0, 0, 0}, {1, 0.5, 0.5})});
    d.regions.push_back(test::prism_region(
        "oxide", "SiO2", 1, {{0.3, 0.4}, {1.0, 0.4 - 0.7 * t}, {1.0, 0.4 + 0.7 * t}}, 0, 0.5, 1));
    CellOptions o;
    o.max_size = {0.1, 0.1, 0.1};
    o.min_size = {0.005, 0.005, 0.002};
    const Mesh mesh = build_boundary_first_mesh(d, o);
    const std::string what = "wedge " + std::to_string(degrees) + " deg";
    test::expect_all_six_zero(mesh, what);
    EXPECT_NEAR(region_volume(mesh, 1), 0.5 * 0.7 * 1.4 * t * 0.5, 1e-9) << what;
  }
}

TEST(BoundaryFirst, OxideWedgeTipInSiliconIsWellFitted) {
  for (int whole = 3; whole <= 60; ++whole) expect_oxide_wedge_tip_well_fitted(whole);
}

// At 27 degrees the wedge's upper face, which leaves the silicon's top,
// carries the second tip's band too, so its cap split at a cell plane was
// not its own row (own_cap_splits); the row the lower face took from its
// split there had the upper face's offset rounded from the distance, a
// quantum off the split, and moved it: four points of two rows not on one
// plane, a sliver dropped as flat, one face missing and a crack. Rows take
// every split's exact offset (set_row_offsets).
TEST(BoundaryFirst, OxideWedgeTipInSiliconIsWellFittedAt27Degrees) {
  expect_oxide_wedge_tip_well_fitted(27);
}

TEST(BoundaryFirst, EveryPlcVertexIsAMeshNode) {
  RandomStructure s = random_structure(7, /*sloped=*/true);
  const Mesh mesh = build_boundary_first_mesh(s.device, s.options);
  ASSERT_TRUE(mesh.plc.has_value());
  std::vector<Vec3> nodes = mesh.points;
  std::sort(nodes.begin(), nodes.end());
  for (const PlcPolygon& p : mesh.plc->polygons)
    for (const Vec3& v : p.vertices) EXPECT_TRUE(std::binary_search(nodes.begin(), nodes.end(), v));
}

}  // namespace
}  // namespace tessera
