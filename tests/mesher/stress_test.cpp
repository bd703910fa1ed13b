// SPDX-License-Identifier: GPL-3.0-or-later
// The stress set of sloped structures (layered mesh and boundary repair):
// from fixed seeds, silicon whose surface is tilted by 0-35 degrees under
// an oxide film 1-5 nm thick that ends on the device's vertical faces (not
// at right angles to the film), and a buried oxide wedge (a bird's beak)
// with a tip angle of 10-60 degrees at a random place and heading, all
// extruded along a random horizontal axis. All six checks zero and region
// volumes exact in all 50. Seed 29 was the last to fall (8 faces at the
// beak's 64-degree base corners): repair from verification asked for
// points that each split a subsegment another had split already, so it
// stalled, until a point that splits a subsegment is tried again on the
// split chain (add_requested, mesher/detail/boundary_triangulation.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "mesher/mesher.hpp"
#include "tests/common/mesh_checks.hpp"
#include "tests/common/prisms.hpp"

namespace tessera {
namespace {

struct SlopedFilmStructure {
  DeviceSpec device;
  CellOptions options;
  std::vector<double> expected_volume;
  std::string what;
};

using test::region_volume;

/// A wedge (triangle) with its tip at `tip`, pointing away along angle
/// `heading`, opening by `angle`, `length` long on each side.
test::Polygon2 wedge(std::array<double, 2> tip, double heading, double angle, double length) {
  auto corner = [&](double a) {
    return std::array<double, 2>{tip[0] + length * std::cos(a), tip[1] + length * std::sin(a)};
  };
  return {tip, corner(heading - angle / 2), corner(heading + angle / 2)};
}

/// The cross-sections of silicon `length` wide and `depth` deep whose top
/// rises at `tilt` (radians), and of an oxide film `film` thick along the
/// surface normal on it, ending on the vertical faces u = 0 and u = length.
struct TiltedFilm {
  test::Polygon2 silicon, oxide;
};

TiltedFilm tilted_film(double length, double depth, double tilt, double film) {
  const double rise = length * std::tan(tilt), lift = film / std::cos(tilt);
  return {{{0, 0}, {length, 0}, {length, depth + rise}, {0, depth}},
          {{0, depth}, {length, depth + rise}, {length, depth + rise + lift}, {0, depth + lift}}};
}

bool inside(const test::Polygon2& p, double u0, double u1, double v0, double v1) {
  for (const auto& x : p)
    if (x[0] < u0 || x[0] > u1 || x[1] < v0 || x[1] > v1) return false;
  return true;
}

SlopedFilmStructure sloped_film_structure(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const int axis = static_cast<int>(rng() % 2);  // extruded along x or y; v is z
  const double h = 0.05 + 0.05 * unit(rng);
  const double length = 0.6 + 0.4 * unit(rng), depth = 0.6 + 0.3 * unit(rng);
  const double width = 0.3 + 0.3 * unit(rng);
  const double tilt = 35 * unit(rng) * M_PI / 180;
  const double film = 0.001 + 0.004 * unit(rng);  // along the surface normal
  const double angle = (10 + 50 * unit(rng)) * M_PI / 180;
  // The wedge stays two cells inside the silicon below its lowest surface.
  const double margin = 2 * h;
  test::Polygon2 beak;
  do {
    const std::array<double, 2> tip{margin + (length - 2 * margin) * unit(rng),
                                    margin + (depth - 2 * margin) * unit(rng)};
    beak = wedge(tip, 2 * M_PI * unit(rng), angle, 0.1 + 0.15 * unit(rng));
  } while (!inside(beak, margin, length - margin, margin, depth - margin));
  const auto [silicon, oxide] = tilted_film(length, depth, tilt, film);
  SlopedFilmStructure s;
  s.device = test::device_of({test::prism_region("silicon", "Si", axis, silicon, 0, width),
                              test::prism_region("film", "SiO2", axis, oxide, 0, width),
                              test::prism_region("beak", "SiO2", axis, beak, 0, width, 1)});
  s.options.max_size = {h, h, h};
  s.options.min_size = {0.002, 0.002, 0.002};
  s.options.doping_step = 0;
  const double beak_area = test::polygon_area(beak);
  s.expected_volume = {(test::polygon_area(silicon) - beak_area) * width,
                       test::polygon_area(oxide) * width, beak_area * width};
  char what[160];
  std::snprintf(what, sizeof what,
                "seed %u (axis %d, cell %.3f, tilt %.1f deg, film %.2f nm, wedge %.1f deg)", seed,
                axis, h, tilt * 180 / M_PI, film * 1e3, angle * 180 / M_PI);
  s.what = what;
  return s;
}

TEST(StressSet, FiftyRandomSlopedStructuresWithThinFilmsAndSharpWedges) {
  int clean = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const SlopedFilmStructure s = sloped_film_structure(seed);
    const Mesh mesh = build_boundary_first_mesh(s.device, s.options);
    const MeshQuality q = verify_mesh(mesh);
    EXPECT_EQ(q.violations(), 0) << s.what;
    EXPECT_EQ(q.missing_boundary_faces.value_or(-1), 0) << s.what;
    EXPECT_EQ(q.isolated_boundary_nodes.value_or(-1), 0) << s.what;
    bool volumes = true;
    for (int r = 0; r < 3; ++r) {
      const double v = region_volume(mesh, r);
      EXPECT_NEAR(v, s.expected_volume[r], 1e-9) << s.what << " region " << r;
      volumes = volumes && std::abs(v - s.expected_volume[r]) <= 1e-9;
    }
    clean += q.violations() == 0 && volumes;
    std::printf("%s: %zu nodes, %ld violations%s\n", s.what.c_str(), mesh.points.size(),
                q.violations(), volumes ? "" : ", volumes off");
  }
  std::printf("%d of 50 structures with all six checks zero\n", clean);
  EXPECT_EQ(clean, 50);
}

// Oxide 1 and 2 nm thick on a silicon surface tilted by 10-60 degrees,
// ending on the vertical end faces: at one end the end face leans over the
// film's foot, at the other it overhangs it, so the stacks there slide
// along it by thickness x tan(tilt). Above 40 degrees this left 73-133
// faces and tetrahedra with their circumcentre outside the film until the
// first row at the leaning end went where its stack meets the film's top
// corner.
TEST(StressSet, ThinFilmsOnSurfacesTiltedTenToSixtyDegrees) {
  const double length = 0.8, depth = 0.7, width = 0.4, h = 0.086;
  for (double film : {0.001, 0.002})
    for (int degrees = 10; degrees <= 60; degrees += 5) {
      const auto [silicon, oxide] = tilted_film(length, depth, degrees * M_PI / 180, film);
      const DeviceSpec device =
          test::device_of({test::prism_region("silicon", "Si", 1, silicon, 0, width),
                           test::prism_region("film", "SiO2", 1, oxide, 0, width)});
      CellOptions options;
      options.max_size = {h, h, h};
      options.min_size = {0.002, 0.002, 0.002};
      options.doping_step = 0;
      const Mesh mesh = build_boundary_first_mesh(device, options);
      const std::string what =
          "film " + std::to_string(film * 1e3) + " nm, tilt " + std::to_string(degrees) + " deg";
      test::expect_all_six_zero(mesh, what);
      EXPECT_NEAR(region_volume(mesh, 1), test::polygon_area(oxide) * width, 1e-12) << what;
    }
}

}  // namespace
}  // namespace tessera
