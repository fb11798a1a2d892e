// The dynamic-obstacle motion models (scenes.md 6).
#include "rtplan/framework/obstacles.hpp"

#include <cmath>
#include <set>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtplan {
namespace {

constexpr double kDt = 0.02;

using testing::discObstacle;
using testing::openSquare;

std::vector<Vec2> track(const DynamicObstacleSpec& spec, std::uint64_t seed,
                        const StaticWorld& world, int ticks) {
  DynamicObstacle obstacle(spec, seed, world);
  std::vector<Vec2> out;
  for (int i = 0; i < ticks; ++i) {
    obstacle.advance(kDt, world);
    out.push_back(obstacle.position());
  }
  return out;
}

TEST(RandomWalk, KeepsItsSpeedAndFollowsTheRecurrence) {
  const StaticWorld world = openSquare(1000.0);
  const RandomWalkMotion walk{1.5, 0.6};
  DynamicObstacle obstacle(discObstacle(Vec2(1, 2), walk), 42, world);
  // The rule of RandomMotion.cs, reproduced from the same stream.
  Rng rng(42);
  Vec2 memory(0, 0);
  Vec2 position(1, 2);
  for (int tick = 0; tick < 500; ++tick) {
    const auto nx = static_cast<double>(rng.uniformInt(0, 1999));
    const auto nz = static_cast<double>(rng.uniformInt(0, 1999));
    const Vec2 u((nx - 1000) / 1000, (nz - 1000) / 1000);
    memory = 0.4 * u + 0.6 * memory;
    memory *= 1.5 / memory.norm();
    position += memory * kDt;
    obstacle.advance(kDt, world);
    ASSERT_NEAR(obstacle.velocity().norm(), 1.5, 1e-9) << "tick " << tick;
    ASSERT_NEAR((obstacle.velocity() - memory).norm(), 0.0, 1e-9) << "tick " << tick;
    ASSERT_NEAR((obstacle.position() - position).norm(), 0.0, 1e-9) << "tick " << tick;
  }
}

TEST(RandomWalk, TheSeedDeterminesTheTrack) {
  const StaticWorld world = openSquare(20.0);
  const auto spec = discObstacle(Vec2(0, 0), RandomWalkMotion{});
  EXPECT_EQ(track(spec, 5, world, 300), track(spec, 5, world, 300));
  EXPECT_NE(track(spec, 5, world, 300), track(spec, 6, world, 300));
}

TEST(RandomWalk, NeverOverlapsTheWallsOfASmallRoom) {
  // A 3 x 3 m room: the walk hits the walls often and has to slide along them.
  const StaticWorld world(Box{Vec2(-5, -5), Vec2(5, 5)},
                          {Box{Vec2(-2, -2), Vec2(2, -1.5)}, Box{Vec2(-2, 1.5), Vec2(2, 2)},
                           Box{Vec2(-2, -2), Vec2(-1.5, 2)}, Box{Vec2(1.5, -2), Vec2(2, 2)}},
                          {});
  DynamicObstacle obstacle(discObstacle(Vec2(0, 0), RandomWalkMotion{3.0, 0.9}), 9, world);
  for (int tick = 0; tick < 5000; ++tick) {
    obstacle.advance(kDt, world);
    ASSERT_GT(world.clearance(obstacle.position()), 0.5) << "tick " << tick;
  }
}

TEST(StraightLine, TrucksPickAStartRowAndCrossTheMap) {
  const StaticWorld world(Box{Vec2(-48.5, -71), Vec2(48.5, 71)}, {}, {});
  DynamicObstacleSpec spec;
  spec.shape = BoxShape{Vec2(2.5, 7)};
  spec.start = Vec2(-26.9, -53.4);
  for (double z : {-54.0, -27.0, 0.0, 27.0, 54.0}) {
    spec.startChoices.emplace_back(-26.9, z);
  }
  spec.motion = StraightLineMotion{2.0, Vec2(0, 1), true};
  spec.collidesWithStatic = false;
  std::set<double> rowsSeen;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    DynamicObstacle truck(spec, seed, world);
    const Vec2 start = truck.position();
    ASSERT_EQ(start.x(), -26.9);
    rowsSeen.insert(start.y());
    // scenes.md 6.2: z < 0 moves toward +z, z >= 0 toward -z.
    const double expectedVy = start.y() < 0 ? 2.0 : -2.0;
    for (int tick = 0; tick < 700; ++tick) {  // 70 s at 10 Hz
      truck.advance(0.1, world);
      ASSERT_DOUBLE_EQ(truck.velocity().y(), expectedVy) << "never reverses";
      ASSERT_EQ(truck.velocity().x(), 0.0);
    }
    // It drove through the bounds and kept going.
    EXPECT_NEAR(truck.position().y(), start.y() + 70 * expectedVy, 1e-9);
    EXPECT_GT(std::abs(truck.position().y()), 71.0);
  }
  EXPECT_EQ(rowsSeen, (std::set<double>{-54, -27, 0, 27, 54}));
}

TEST(StraightLine, WithoutCrossCenterFollowsTheDirection) {
  const StaticWorld world = openSquare(20.0);
  DynamicObstacle obstacle(discObstacle(Vec2(5, 5), StraightLineMotion{1.0, Vec2(3, 4), false}), 1,
                           world);
  obstacle.advance(1.0, world);
  EXPECT_NEAR((obstacle.velocity() - Vec2(0.6, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((obstacle.position() - Vec2(5.6, 5.8)).norm(), 0.0, 1e-12);
}

TEST(BackAndForth, ReversesAtTheWallsAndStaysBetweenThem) {
  const StaticWorld world(Box{Vec2(-10, -10), Vec2(10, 10)},
                          {Box{Vec2(-5.5, -10), Vec2(-5, 10)}, Box{Vec2(5, -10), Vec2(5.5, 10)}},
                          {});
  DynamicObstacle obstacle(discObstacle(Vec2(1, 3), BackAndForthMotion{2.0, Vec2(1, 0), true}), 1,
                           world);
  int reversals = 0;
  double lastVx = 0.0;
  double lo = 1.0;
  double hi = 1.0;
  for (int tick = 0; tick < 1000; ++tick) {  // 20 s: about 4 crossings of the 9 m gap
    obstacle.advance(kDt, world);
    const double x = obstacle.position().x();
    ASSERT_GT(x, -4.5);
    ASSERT_LT(x, 4.5);
    ASSERT_EQ(obstacle.position().y(), 3.0);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    const double vx = obstacle.velocity().x();
    if (tick == 0) {
      EXPECT_LT(vx, 0.0) << "starts right of the centre, so it heads toward -x";
    }
    if (vx != 0.0) {
      reversals += (lastVx != 0.0 && (vx > 0) != (lastVx > 0)) ? 1 : 0;
      lastVx = vx;
    }
  }
  EXPECT_GE(reversals, 3);
  EXPECT_LT(lo, -4.4);
  EXPECT_GT(hi, 4.4);
}

TEST(Waypoints, VisitsThePointsInOrderAndLoops) {
  const StaticWorld world = openSquare(20.0);
  const WaypointMotion square{1.0, {Vec2(2, 0), Vec2(2, 2), Vec2(0, 2), Vec2(0, 0)}, true};
  DynamicObstacle obstacle(discObstacle(Vec2(0, 0), square), 1, world);
  const std::vector<std::pair<int, Vec2>> checkpoints = {
      {8, Vec2(2, 0)}, {16, Vec2(2, 2)}, {24, Vec2(0, 2)}, {32, Vec2(0, 0)}, {36, Vec2(1, 0)}};
  int tick = 0;
  for (const auto& [at, expected] : checkpoints) {
    while (tick < at) {
      obstacle.advance(0.25, world);
      ++tick;
      ASSERT_NEAR(obstacle.velocity().norm(), 1.0, 1e-12) << "tick " << tick;
    }
    EXPECT_NEAR((obstacle.position() - expected).norm(), 0.0, 1e-9) << "tick " << tick;
  }
}

TEST(Waypoints, TurnsCornersWithinAStepAndStopsAtTheLastPoint) {
  const StaticWorld world = openSquare(20.0);
  const WaypointMotion path{1.0, {Vec2(2, 0), Vec2(2, 2)}, false};
  DynamicObstacle obstacle(discObstacle(Vec2(0, 0), path), 1, world);
  for (int i = 0; i < 7; ++i) {  // 2.1 m: 2 along x, then 0.1 up, no overshoot past (2, 0)
    obstacle.advance(0.3, world);
  }
  EXPECT_NEAR((obstacle.position() - Vec2(2, 0.1)).norm(), 0.0, 1e-9);
  for (int i = 0; i < 20; ++i) {
    obstacle.advance(0.3, world);
  }
  EXPECT_EQ(obstacle.position(), Vec2(2, 2));
  EXPECT_EQ(obstacle.velocity(), Vec2(0, 0));
}

TEST(StaticContacts, ADiscSlidesAlongAWallInsteadOfEnteringIt) {
  const StaticWorld world(Box{Vec2(-10, -10), Vec2(10, 10)}, {Box{Vec2(0, -10), Vec2(0.5, 10)}},
                          {});
  DynamicObstacle obstacle(discObstacle(Vec2(-3, -3), StraightLineMotion{1.0, Vec2(1, 1), false}),
                           1, world);
  for (int tick = 0; tick < 500; ++tick) {  // 10 s: reaches the wall after about 3.5 s
    obstacle.advance(kDt, world);
    ASSERT_GT(world.clearance(obstacle.position()), 0.5) << "tick " << tick;
  }
  EXPECT_GT(obstacle.position().x(), -0.5 - 0.02);  // within a step of contact
  EXPECT_NEAR(obstacle.velocity().x(), 0.0, 1e-12);
  EXPECT_NEAR(obstacle.velocity().y(), std::sqrt(0.5), 1e-12);
  EXPECT_GT(obstacle.position().y(), 3.0);
}

TEST(StaticContacts, ABoxObstacleStopsAtAStaticBox) {
  const StaticWorld world(Box{Vec2(-10, -10), Vec2(10, 10)}, {Box{Vec2(3, -10), Vec2(4, 10)}}, {});
  DynamicObstacleSpec spec;
  spec.shape = BoxShape{Vec2(1, 2)};
  spec.motion = StraightLineMotion{1.0, Vec2(1, 0), false};
  DynamicObstacle obstacle(spec, 1, world);
  for (int tick = 0; tick < 500; ++tick) {
    obstacle.advance(kDt, world);
    ASSERT_TRUE(world.isBoxFree(Box::fromCenter(obstacle.position(), Vec2(1, 2))));
  }
  EXPECT_GT(obstacle.position().x(), 2.5 - 0.03);
  EXPECT_EQ(obstacle.velocity(), Vec2(0, 0));
}

TEST(StaticContacts, ObstaclesThatIgnoreStaticGeometryPassThrough) {
  const StaticWorld world(Box{Vec2(-10, -10), Vec2(10, 10)}, {Box{Vec2(0, -10), Vec2(0.5, 10)}},
                          {});
  auto spec = discObstacle(Vec2(-3, 0), StraightLineMotion{1.0, Vec2(1, 0), false});
  spec.collidesWithStatic = false;
  DynamicObstacle obstacle(spec, 1, world);
  for (int tick = 0; tick < 300; ++tick) {
    obstacle.advance(kDt, world);
  }
  EXPECT_NEAR(obstacle.position().x(), 3.0, 1e-9);
}

TEST(SurfaceDistance, Disc) {
  const StaticWorld world = openSquare(20.0);
  DynamicObstacle obstacle(discObstacle(Vec2(1, 1), StraightLineMotion{}, 0.5), 1, world);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(4, 5)), 4.5);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(1.5, 1)), 0.0);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(1, 1)), -0.5);
}

TEST(SurfaceDistance, BoxIsSignedWithTheDepthInside) {
  const StaticWorld world = openSquare(20.0);
  DynamicObstacleSpec spec;
  spec.shape = BoxShape{Vec2(2, 4)};  // x in [-1, 1], y in [-2, 2]
  DynamicObstacle obstacle(spec, 1, world);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(3, 0)), 2.0);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(4, 6)), 5.0);  // to the corner (1, 2)
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(1, 2)), 0.0);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(0, 0)), -1.0);
  EXPECT_DOUBLE_EQ(obstacle.surfaceDistance(Vec2(0.5, 1.75)), -0.25);
  EXPECT_EQ(obstacle.observe().center, Vec2(0, 0));
}

}  // namespace
}  // namespace rtplan
