// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesher/detail/vec.hpp"
#include "mesher/mesher.hpp"

namespace tessera {
namespace {

using namespace vec;

std::array<Vec3, 4> random_tet(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::array<Vec3, 4> v;
  for (auto& p : v) p = {u(rng), u(rng), u(rng)};
  if (signed_volume(v[0], v[1], v[2], v[3]) < 0) std::swap(v[1], v[2]);
  return v;
}

TEST(Voronoi, CircumcenterIsEquidistant) {
  std::mt19937 rng(1);
  for (int k = 0; k < 100; ++k) {
    const auto v = random_tet(rng);
    const Vec3 c = circumcenter(v[0], v[1], v[2], v[3]);
    const double r = norm(v[0] - c);
    for (const auto& p : v) EXPECT_NEAR(norm(p - c), r, 1e-9 * r);
    const Vec3 f = circumcenter(v[0], v[1], v[2]);
    EXPECT_NEAR(norm(v[1] - f), norm(v[0] - f), 1e-9 * r);
    EXPECT_NEAR(norm(v[2] - f), norm(v[0] - f), 1e-9 * r);
    EXPECT_NEAR(dot(f - v[0], cross(v[1] - v[0], v[2] - v[0])), 0.0, 1e-9 * r * r * r);
  }
}

// Signed pieces make the cells tile the tetrahedron, even when the
// circumcenter is outside it.
TEST(Voronoi, VertexVolumesSumToTetVolume) {
  std::mt19937 rng(2);
  for (int k = 0; k < 200; ++k) {
    const auto v = random_tet(rng);
    const VoronoiPieces p = voronoi_pieces(v);
    const double vol = signed_volume(v[0], v[1], v[2], v[3]);
    EXPECT_NEAR(p.vertex_volume[0] + p.vertex_volume[1] + p.vertex_volume[2] + p.vertex_volume[3],
                vol, 1e-9 * std::max(1.0, std::abs(vol)));
  }
}

// A Kuhn tetrahedron of the unit cube: its circumcenter is the cube center
// and its diagonals carry no coupling, as the 7-point stencil needs. The
// cube's 12 edges each own a quarter of a unit dual face, 3 in all, shared
// by six congruent tetrahedra with three axis edges each: 1/2 per tetrahedron.
TEST(Voronoi, KuhnTetrahedronOfUnitCube) {
  const std::array<Vec3, 4> v{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 1, 1}};
  const VoronoiPieces p = voronoi_pieces(v);
  const Vec3 c = circumcenter(v[0], v[1], v[2], v[3]);
  EXPECT_NEAR(c[0], 0.5, 1e-14);
  EXPECT_NEAR(c[1], 0.5, 1e-14);
  EXPECT_NEAR(c[2], 0.5, 1e-14);
  // Edges: 01 (x axis), 02 (face diagonal), 03 (body diagonal),
  // 12 (y axis), 13 (face diagonal), 23 (z axis).
  EXPECT_NEAR(p.edge_area[1], 0.0, 1e-14);
  EXPECT_NEAR(p.edge_area[2], 0.0, 1e-14);
  EXPECT_NEAR(p.edge_area[4], 0.0, 1e-14);
  EXPECT_GT(p.edge_area[0], 0.0);
  EXPECT_GT(p.edge_area[3], 0.0);
  EXPECT_GT(p.edge_area[5], 0.0);
  EXPECT_NEAR(p.edge_area[0] + p.edge_area[3] + p.edge_area[5], 0.5, 1e-14);
}

/// Four points on a tilted plane, rounded to doubles: a sliver whose
/// orientation is nonzero exactly but whose determinant in floating point
/// is exactly zero (found by a fixed search).
std::array<Vec3, 4> rounded_sliver() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int tries = 0; tries < 100000; ++tries) {
    std::array<Vec3, 4> v;
    for (auto& p : v) {
      const double x = u(rng), y = u(rng);
      p = {x, y, 0.3 + 0.31 * x + 0.77 * y};
    }
    const int o = exact_orientation(v[0], v[1], v[2], v[3]);
    if (o < 0) std::swap(v[1], v[2]);
    if (o != 0 && dot(v[1] - v[0], cross(v[2] - v[0], v[3] - v[0])) == 0) return v;
  }
  ADD_FAILURE() << "no sliver found";
  return {};
}

// A sliver whose determinant rounds to zero (boundary-first meshes hold
// Delaunay ones, 6|V| down to 1e-16 of the edges' cube) still has a finite
// circumcentre, equidistant from its nodes, and finite pieces.
TEST(Voronoi, SliverHasAFiniteCentreAndPieces) {
  const auto v = rounded_sliver();
  const Vec3 c = circumcenter(v[0], v[1], v[2], v[3]);
  for (double x : c) ASSERT_TRUE(std::isfinite(x)) << "the centre divides by a zero volume";
  const double r = norm(v[0] - c);
  for (const auto& p : v) EXPECT_NEAR(norm(p - c), r, 1e-12 * r);
  const VoronoiPieces pieces = voronoi_pieces(v);
  for (double a : pieces.edge_area) EXPECT_TRUE(std::isfinite(a));
  for (double a : pieces.vertex_volume) EXPECT_TRUE(std::isfinite(a));
}

// Four exactly coplanar points have no circumcentre and contribute
// nothing: no dual face area, no volume (not NaN).
TEST(Voronoi, FlatTetrahedronContributesNothing) {
  const std::array<Vec3, 4> v{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}};
  EXPECT_TRUE(std::isnan(circumcenter(v[0], v[1], v[2], v[3])[0]));
  const VoronoiPieces p = voronoi_pieces(v);
  for (double a : p.edge_area) EXPECT_EQ(a, 0.0);
  for (double a : p.vertex_volume) EXPECT_EQ(a, 0.0);
  EXPECT_DOUBLE_EQ(p.edge_length[0], 1.0);
  EXPECT_DOUBLE_EQ(p.edge_length[2], std::sqrt(2.0));
}

}  // namespace
}  // namespace tessera
