// SPDX-License-Identifier: GPL-3.0-or-later
// The exact circumsphere margin that decides faces the floating-point
// Delaunay check flags: inside, on and outside the sphere, and a flat
// tetrahedron (which a mesh read from a file may hold) without a sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "mesher/detail/exact_sphere.hpp"

namespace tessera::detail {
namespace {

// The corner tetrahedron's circumsphere: centre (1/2, 1/2, 1/2), r^2 = 3/4.
const Vec3 kO{0, 0, 0}, kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

TEST(ExactSphere, MarginInsideOnAndOutside) {
  EXPECT_DOUBLE_EQ(exact_inside_margin(kO, kX, kY, kZ, {0.5, 0.5, 0.5}), 1.0);
  EXPECT_EQ(exact_inside_margin(kO, kX, kY, kZ, {1, 1, 0}), 0.0);  // a cube corner: on it
  EXPECT_DOUBLE_EQ(exact_inside_margin(kO, kX, kY, kZ, {2, 2, 2}), -8.0);
}

TEST(ExactSphere, ResolvesMarginsBelowRoundingAtASliver) {
  // Three points on the unit circle in z = 0 and one 1e-9 above, off the
  // circle: a sliver whose sphere has a radius near 1e8. A point on the unit
  // circle 1e-13 below or above the plane lies inside or outside it by a
  // relative 2e-21, which the floating-point test reads as 0.
  const Vec3 a{1, 0, 0}, b{0, 1, 0}, c{-1, 0, 0}, d{0, -0.9, 1e-9};
  EXPECT_GT(exact_inside_margin(a, b, c, d, {0.6, 0.8, -1e-13}), 0.0);
  EXPECT_LT(exact_inside_margin(a, b, c, d, {0.6, 0.8, 1e-13}), 0.0);
}

TEST(ExactSphere, FlatTetrahedronHasEveryPointInside) {
  EXPECT_TRUE(std::isinf(exact_inside_margin(kO, kX, kY, {1, 1, 0}, {5, 5, 5})));
}

}  // namespace
}  // namespace tessera::detail
