// SPDX-License-Identifier: GPL-3.0-or-later
// Region shapes, the priority rule of region_at, and the prism checks of
// DeviceSpec::validate.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "device/device.hpp"
#include "tests/common/prisms.hpp"
#include "tests/common/time_limit.hpp"

namespace tessera {
namespace {

using test::box_region;
using test::device_of;
using test::prism_region;
using test::uva;

TEST(Prism, ContainsFollowsThePolygonAlongEachAxis) {
  for (int axis : {0, 1, 2}) {
    SCOPED_TRACE("axis " + std::to_string(axis));
    const Prism l{axis, test::kLShape, 1, 2};
    EXPECT_TRUE(l.contains(uva(axis, 0.5, 1.5, 1.5), 0));
    EXPECT_TRUE(l.contains(uva(axis, 2.5, 0.5, 1.5), 0));
    EXPECT_FALSE(l.contains(uva(axis, 2, 1.5, 1.5), 0));  // the notch of the L
    EXPECT_FALSE(l.contains(uva(axis, 0.5, 0.5, 2.5), 0));
    EXPECT_TRUE(l.contains(uva(axis, 1, 1.5, 2), 0));  // on the boundary: closed
    EXPECT_TRUE(l.contains(uva(axis, 1 + 1e-10, 1.5, 1), 1e-9));
    const Box b = l.bounds();
    EXPECT_EQ(b.lo, uva(axis, 0, 0, 1));
    EXPECT_EQ(b.hi, uva(axis, 3, 2, 2));
  }
}

TEST(Region, ShapeIsThePrismWhenThereIsOne) {
  const Region box = box_region("b", "Si", 2, {0, 3}, {0, 2}, {0, 1});
  const Region l = prism_region("l", "Si", 2, test::kLShape, 0, 1);
  const Vec3 notch{2, 1.5, 0.5};
  EXPECT_TRUE(box.shape_contains(notch, 0));
  EXPECT_FALSE(l.shape_contains(notch, 0));
  EXPECT_TRUE(l.box.contains(notch, 0));  // the bounding box does hold it
}

TEST(RegionAt, LaterRegionWinsAmongEqualPriorities) {
  const DeviceSpec d = device_of({box_region("a", "Si", 2, {0, 2}, {0, 1}, {0, 1}),
                                  box_region("b", "Si", 2, {1, 3}, {0, 1}, {0, 1})});
  EXPECT_EQ(d.region_at({0.5, 0.5, 0.5}), 0);
  EXPECT_EQ(d.region_at({1.5, 0.5, 0.5}), 1);
  EXPECT_EQ(d.region_at({2.5, 0.5, 0.5}), 1);
  EXPECT_EQ(d.region_at({3.5, 0.5, 0.5}), -1);
}

TEST(RegionAt, HigherPriorityWinsWhateverTheOrder) {
  const DeviceSpec d = device_of({box_region("a", "Si", 2, {0, 2}, {0, 1}, {0, 1}, 2),
                                  prism_region("t", "SiO2", 2, test::kTrapezoid, 0, 1, 1),
                                  box_region("c", "Si", 2, {0, 3}, {0, 1}, {0, 1}, -1)});
  EXPECT_EQ(d.region_at({1.5, 0.5, 0.5}), 0);  // a beats t and c
  EXPECT_EQ(d.region_at({2.2, 0.5, 0.5}), 1);  // inside the trapezoid, outside a
  EXPECT_EQ(d.region_at({2.9, 0.9, 0.5}), 2);  // outside the sloped wall
  EXPECT_EQ(d.region_at({2.0, 0.5, 0.5}), 0);  // interface a/t: the higher priority
  EXPECT_EQ(d.region_at({2.5, 0.5, 0.5}), 1);  // on the sloped wall t/c
}

std::string validate_message(const DeviceSpec& d) {
  try {
    d.validate();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

std::string prism_message(test::Polygon2 polygon, double from = 0, double to = 1, int axis = 2) {
  return validate_message(device_of({prism_region("p", "Si", axis, std::move(polygon), from, to)}));
}

TEST(Validate, GoodPrismsPass) {
  EXPECT_EQ(prism_message(test::kLShape), "");
  EXPECT_EQ(prism_message(test::kTrapezoid, -1, 0, 0), "");
  EXPECT_EQ(prism_message({{0, 0}, {1, 0}, {2, 0}, {2, 1}}), "");  // collinear run is fine
}

TEST(Validate, TooFewVertices) {
  EXPECT_EQ(prism_message({{0, 0}, {1, 0}}),
            "region 'p': prism polygon has 2 vertices; a polygon needs at least 3");
}

TEST(Validate, RepeatedVertex) {
  EXPECT_EQ(prism_message({{0, 0}, {1, 0}, {1, 1}, {0, 0.5}, {1, 0}}),
            "region 'p': prism polygon vertices 2 and 5 are the same point (1, 0)");
}

TEST(Validate, ZeroArea) {
  EXPECT_EQ(prism_message({{0, 0}, {1, 1}, {2, 2}}), "region 'p': prism polygon has zero area");
}

TEST(Validate, SelfIntersection) {
  // A bow tie: zero signed area, but the complaint is the crossing.
  EXPECT_EQ(prism_message({{0, 0}, {1, 1}, {1, 0}, {0, 1}}),
            "region 'p': prism polygon intersects itself: edge 1 (vertex 1 to 2) and edge 3 "
            "(vertex 3 to 4) touch or cross");
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(prism_message({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}).find("intersects itself"),
            std::string::npos);
}

/// A comb of `vertices` vertices: a spine along x = 0..0.1 and teeth to
/// x = 1, each tooth's long edges side by side with all the others'.
test::Polygon2 comb(int vertices) {
  const int teeth = vertices / 4;
  const double h = 1.0 / (2 * teeth);
  test::Polygon2 p{{0, 0}, {1, 0}, {1, h}};
  for (int k = 1; k < teeth; ++k) {
    p.push_back({0.1, (2 * k - 1) * h});
    p.push_back({0.1, 2 * k * h});
    p.push_back({1, 2 * k * h});
    p.push_back({1, (2 * k + 1) * h});
  }
  p.push_back({0, (2 * teeth - 1) * h});
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(Validate, PolygonsOfAHundredThousandVerticesInAboutNLogN) {
  // All pairs would be 5e9 tests; a comb's teeth defeated a sweep that tests
  // every edge overlapping in x (160 s here), a circle did not (0.06 s).
  constexpr int kVertices = 100000;
  test::Polygon2 circle;
  for (int k = 0; k < kVertices; ++k)
    circle.push_back({std::cos(2 * M_PI * k / kVertices), std::sin(2 * M_PI * k / kVertices)});
  test::Polygon2 teeth = comb(kVertices);
  ASSERT_EQ(teeth.size(), static_cast<size_t>(kVertices));
  for (const test::Polygon2* polygon : {&circle, &teeth}) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(simple_polygon_problem(*polygon), "");
    EXPECT_LT(seconds_since(t0),
              test::time_limit(30));  // 0.3 s here (2 s under ASan); all pairs: minutes
  }
  // A tooth's root poking through the spine's outer edge is found.
  teeth[kVertices / 2][0] = -0.05;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(simple_polygon_problem(teeth),
            "intersects itself: edge 50000 (vertex 50000 to 50001) and edge 100000 (vertex "
            "100000 to 1) touch or cross");
  EXPECT_LT(seconds_since(t0), test::time_limit(30));
  // A tooth's tip raised into the next tooth (vertex 6 + 4 j is a tip's
  // top corner; comb[2] is (1, h)), and a short comb (the first sweep).
  test::Polygon2 touching = comb(kVertices);
  touching[kVertices / 2 + 2][1] += 1.5 * touching[2][1];
  EXPECT_NE(simple_polygon_problem(touching).find("intersects itself"), std::string::npos);
  test::Polygon2 short_comb = comb(40);
  EXPECT_EQ(simple_polygon_problem(short_comb), "");
  short_comb[22][1] += 1.5 * short_comb[2][1];
  EXPECT_NE(simple_polygon_problem(short_comb).find("intersects itself"), std::string::npos);
}

TEST(Validate, FoldBack) {
  EXPECT_EQ(prism_message({{0, 0}, {2, 0}, {1, 0}, {1, 1}}),
            "region 'p': prism polygon folds back on itself at vertex 2 (2, 0)");
}

TEST(Validate, ReversedRangeAndBadAxis) {
  EXPECT_EQ(prism_message(test::kLShape, 1, 1, 1),
            "region 'p': prism range along y must have from < to, got [1, 1]");
  DeviceSpec d = device_of({prism_region("p", "Si", 2, test::kLShape, 0, 1)});
  d.regions[0].prism->axis = 3;
  EXPECT_EQ(validate_message(d), "region 'p': prism axis must be 0, 1 or 2 (x, y or z), got 3");
}

TEST(Validate, BoxMustBeThePrismBounds) {
  DeviceSpec d = device_of({prism_region("p", "Si", 2, test::kLShape, 0, 1)});
  d.regions[0].box.hi[0] = 4;
  EXPECT_EQ(validate_message(d), "region 'p': box is not the bounding box of its prism");
}

}  // namespace
}  // namespace tessera
