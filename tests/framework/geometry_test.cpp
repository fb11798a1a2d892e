#include "rtplan/framework/geometry.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {
namespace {

/// The oracle: the segment sampled every 0.1 mm, each sample's distance to the box.
double sampledSegmentBoxDistance(const Vec2& a, const Vec2& b, const Box& box) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(length / 1e-4));
  double best = distance(a, box);
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    best = std::min(best, distance(Vec2(a + t * (b - a)), box));
  }
  return best;
}

TEST(Geometry, PointBoxDistance) {
  const Box box{{0, 0}, {2, 1}};
  EXPECT_DOUBLE_EQ(distance(Vec2(1, 0.5), box), 0.0);
  EXPECT_DOUBLE_EQ(distance(Vec2(3, 0.5), box), 1.0);
  EXPECT_DOUBLE_EQ(distance(Vec2(5, 5), box), 5.0);  // 3-4-5 from the corner (2, 1)
}

TEST(Geometry, SegmentCrossingABoxHasZeroDistance) {
  const Box box{{0, 0}, {1, 1}};
  EXPECT_TRUE(segmentIntersectsBox({-1, 0.5}, {2, 0.5}, box));
  EXPECT_DOUBLE_EQ(distanceSegmentToBox({-1, 0.5}, {2, 0.5}, box), 0.0);
  EXPECT_FALSE(segmentIntersectsBox({-1, 2}, {2, 2}, box));
  EXPECT_DOUBLE_EQ(distanceSegmentToBox({-1, 2}, {2, 2}, box), 1.0);
}

TEST(Geometry, SegmentBoxDistanceMatchesDenseSamplingOracle) {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 center(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Vec2 size(rng.uniform(0.1, 3), rng.uniform(0.1, 3));
    const Box box = Box::fromCenter(center, size);
    const Vec2 a(rng.uniform(-6, 6), rng.uniform(-6, 6));
    const Vec2 b = a + Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const double exact = distanceSegmentToBox(a, b, box);
    const double sampled = sampledSegmentBoxDistance(a, b, box);
    // Sampling can only overestimate, by at most half the sample spacing.
    EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
    EXPECT_NEAR(exact, sampled, 1e-4) << "trial " << trial;
  }
}

TEST(StaticWorld, SweptDiscAgreesWithOracleAwayFromTheBoundary) {
  const StaticWorld world(Box{{-10, -10}, {10, 10}}, {Box{{-1, -1}, {1, 1}}, Box{{3, -5}, {4, 5}}},
                          {Circle{{-5, 5}, 1.0}});
  Rng rng(11);
  int decided = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec2 a(rng.uniform(-7, 7), rng.uniform(-7, 7));
    const Vec2 b = a + Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double radius = 0.5;
    double oracle = std::numeric_limits<double>::infinity();
    const int steps = static_cast<int>((b - a).norm() / 1e-3) + 1;  // 1 mm spacing
    for (int i = 0; i <= steps; ++i) {
      oracle = std::min(oracle, world.clearance(Vec2(a + (b - a) * (double(i) / steps))));
    }
    if (std::abs(oracle - radius) < 1e-3) {
      continue;  // within the sampling error of the oracle: undecidable by it
    }
    ++decided;
    EXPECT_EQ(world.isSegmentFree(a, b, radius), oracle > radius) << "trial " << trial;
  }
  EXPECT_GT(decided, 950);
}

TEST(StaticWorld, DiscMustStayInBoundsAndClear) {
  const StaticWorld world(Box{{0, 0}, {10, 10}}, {Box{{4, 4}, {6, 6}}}, {});
  EXPECT_TRUE(world.isDiscFree({1, 1}, 0.5));
  EXPECT_FALSE(world.isDiscFree({-0.1, 1}, 0.5));  // centre out of bounds
  EXPECT_FALSE(world.isDiscFree({3.6, 5}, 0.5));   // 0.4 from the box
  EXPECT_FALSE(world.isDiscFree({3.5, 5}, 0.5));   // touching counts as collision
  EXPECT_TRUE(world.isDiscFree({3.4, 5}, 0.5));
  EXPECT_FALSE(world.isSegmentFree({1, 5}, {9, 5}, 0.5));
  EXPECT_TRUE(world.isSegmentFree({1, 3.4}, {9, 3.4}, 0.5));
  EXPECT_FALSE(world.isSegmentFree({1, 3.5}, {9, 3.5}, 0.5));
}

TEST(StaticWorld, ClosestObstaclePoint) {
  const StaticWorld world(Box{{0, 0}, {10, 10}}, {Box{{4, 4}, {6, 6}}}, {Circle{{8, 8}, 1}});
  EXPECT_TRUE(world.closestObstaclePoint({2, 5})->isApprox(Vec2(4, 5)));
  EXPECT_TRUE(world.closestObstaclePoint({8, 10})->isApprox(Vec2(8, 9)));
  const StaticWorld empty(Box{{0, 0}, {1, 1}}, {}, {});
  EXPECT_FALSE(empty.closestObstaclePoint({0.5, 0.5}).has_value());
}

}  // namespace
}  // namespace rtplan
