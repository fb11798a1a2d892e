// The built-in scenes against the numbers of scenes.md.
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/rng.hpp"

namespace rtplan::environments {
namespace {

using ::testing::ElementsAre;
using ::testing::UnorderedElementsAreArray;

Scenario builtin(const std::string& name) {
  EnvironmentRegistry registry{"scenario"};
  registerAll(registry);
  return resolveScenario(registry, name);
}

// Boxes as [x_min, x_max, y_min, y_max], the encoding of scenes.md 9.
using Extent = std::vector<double>;
std::vector<Extent> extents(const Scenario& s) {
  std::vector<Extent> out;
  for (const Box& b : s.world->boxes()) {
    out.push_back({b.min.x(), b.max.x(), b.min.y(), b.max.y()});
  }
  return out;
}

std::vector<Vec2> dynamicStarts(const Scenario& s) {
  std::vector<Vec2> out;
  for (const auto& d : s.dynamicObstacles) {
    out.push_back(d.start);
  }
  return out;
}

/// Monte-Carlo estimate of the fraction of the bounds where a disc of `radius` is free.
double freeFraction(const Scenario& s, double radius, int samples) {
  Rng rng(12345);
  const Box& b = s.world->bounds();
  int free = 0;
  for (int i = 0; i < samples; ++i) {
    const Vec2 p(rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y()));
    free += s.world->isDiscFree(p, radius) ? 1 : 0;
  }
  return static_cast<double>(free) / samples;
}

TEST(BuiltinScenes, AllAreRegistered) {
  EnvironmentRegistry registry{"scenario"};
  registerAll(registry);
  EXPECT_THAT(registry.names(),
              ElementsAre("crossing", "crowd", "dynamic", "maze", "maze_tour", "mine", "mine_tour",
                          "narrow_passage", "random_boxes", "wall"));
  EXPECT_FALSE(registry.get("maze").summary.empty());
}

TEST(BuiltinScenes, Maze) {
  const Scenario s = builtin("maze");
  EXPECT_EQ(s.name, "maze");
  EXPECT_EQ(s.world->bounds().min, Vec2(-15, -15));
  EXPECT_EQ(s.world->bounds().max, Vec2(15, 15));
  EXPECT_THAT(extents(s),
              ElementsAre(Extent{14.75, 15.25, -15, 15}, Extent{-15.25, -14.75, -15, 15},
                          Extent{-15, 15, -15.25, -14.75}, Extent{-15, 15, 14.75, 15.25},
                          Extent{-14.83, 9.17, -7.75, -7.25}, Extent{-9.07, 14.93, -0.25, 0.25},
                          Extent{-14.91, 9.09, 7.25, 7.75}));
  EXPECT_EQ(s.start, Vec2(12, -12));
  EXPECT_EQ(s.goal, Vec2(0, 10));
  EXPECT_EQ(s.robot.radius, 0.5);
  EXPECT_EQ(s.robot.speed, 2.0);
  EXPECT_EQ(s.goalTolerance, 0.5);
  EXPECT_EQ(s.blockingRadius, 2.0);
  EXPECT_EQ(s.sensingRange, 10.0);
  EXPECT_EQ(s.optimalCost, 57.78);
  EXPECT_THAT(dynamicStarts(s), ElementsAre(Vec2(-1.10, 5.273), Vec2(-9.83, -1.387),
                                            Vec2(5.82, -5.797), Vec2(8.49, 1.633)));
  for (std::size_t i = 0; i < s.dynamicObstacles.size(); ++i) {
    const auto& d = s.dynamicObstacles[i];
    EXPECT_EQ(d.seed, i + 1);
    EXPECT_EQ(std::get<DiscShape>(d.shape).radius, 0.5);
    const auto& walk = std::get<RandomWalkMotion>(d.motion);
    EXPECT_EQ(walk.speed, 1.0);
    EXPECT_EQ(walk.smoothing, 0.6);
    EXPECT_TRUE(d.collidesWithStatic);
  }
}

TEST(BuiltinScenes, Mine) {
  const Scenario s = builtin("mine");
  EXPECT_EQ(s.world->bounds().min, Vec2(-48.5, -71));
  EXPECT_EQ(s.world->bounds().max, Vec2(48.5, 71));
  std::vector<Extent> pillars;
  for (const auto& [x0, x1] : std::vector<std::pair<double, double>>{
           {-41.5, -30.5}, {-23.5, -12.5}, {-5.5, 5.5}, {12.5, 23.5}, {30.5, 41.5}}) {
    for (const auto& [z0, z1] : std::vector<std::pair<double, double>>{
             {-64, -44}, {-37, -17}, {-10, 10}, {17, 37}, {44, 64}}) {
      pillars.push_back({x0, x1, z0, z1});
    }
  }
  EXPECT_THAT(extents(s), UnorderedElementsAreArray(pillars));
  EXPECT_TRUE(s.world->circles().empty());
  EXPECT_EQ(s.start, Vec2(45, -66));
  EXPECT_EQ(s.goal, Vec2(-27, 55));
  EXPECT_EQ(s.robot.radius, 1.5);
  EXPECT_EQ(s.robot.speed, 4.0);
  EXPECT_EQ(s.goalTolerance, 1.5);
  EXPECT_EQ(s.blockingRadius, 14.0);
  EXPECT_EQ(s.sensingRange, 50.0);
  EXPECT_EQ(s.optimalCost, 160.04);
  const std::vector<double> truckX = {-26.9, -9.2, 9.0, 27.1};
  ASSERT_EQ(s.dynamicObstacles.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& d = s.dynamicObstacles[i];
    EXPECT_EQ(d.start, Vec2(truckX[i], -53.4));
    EXPECT_EQ(std::get<BoxShape>(d.shape).size, Vec2(2.5, 7));
    EXPECT_FALSE(d.collidesWithStatic);
    const auto& line = std::get<StraightLineMotion>(d.motion);
    EXPECT_EQ(line.speed, 2.0);
    EXPECT_EQ(line.direction, Vec2(0, 1));
    EXPECT_TRUE(line.crossCenter);
    EXPECT_THAT(d.startChoices,
                ElementsAre(Vec2(truckX[i], -54), Vec2(truckX[i], -27), Vec2(truckX[i], 0),
                            Vec2(truckX[i], 27), Vec2(truckX[i], 54)));
  }
}

TEST(BuiltinScenes, Wall) {
  const Scenario s = builtin("wall");
  EXPECT_THAT(extents(s),
              ElementsAre(Extent{14.75, 15.25, -15, 15}, Extent{-15.25, -14.75, -15, 15},
                          Extent{-15, 15, -15.25, -14.75}, Extent{-15, 15, 14.75, 15.25},
                          Extent{-12.69, 9.31, 0.75, 1.25}));
  EXPECT_EQ(s.start, Vec2(-11.79, -11.79));
  EXPECT_EQ(s.goal, Vec2(0, 10));
  EXPECT_EQ(s.robot.radius, 0.5);
  EXPECT_EQ(s.optimalCost, 29.02);
  EXPECT_THAT(dynamicStarts(s), ElementsAre(Vec2(-9.3, 6.063), Vec2(-9.3, -5.267),
                                            Vec2(7.7, -5.267), Vec2(7.7, 6.063)));
  for (std::size_t i = 0; i < s.dynamicObstacles.size(); ++i) {
    EXPECT_EQ(s.dynamicObstacles[i].seed, i + 1);
    EXPECT_TRUE(std::holds_alternative<RandomWalkMotion>(s.dynamicObstacles[i].motion));
  }
}

TEST(BuiltinScenes, Dynamic) {
  const Scenario s = builtin("dynamic");
  EXPECT_EQ(s.world->bounds().min, Vec2(-15, -20));
  EXPECT_EQ(s.world->bounds().max, Vec2(15, 20));
  EXPECT_THAT(extents(s),
              ElementsAre(Extent{14.75, 15.25, -20, 20}, Extent{-15.25, -14.75, -20, 20},
                          Extent{-15, 15, -20.22, -19.72}, Extent{-15, 15, 19.91, 20.41}));
  EXPECT_EQ(s.start, Vec2(-1.17, -12.87));
  EXPECT_EQ(s.goal, Vec2(0, 18));
  EXPECT_EQ(s.optimalCost, 30.89);
  EXPECT_THAT(dynamicStarts(s), ElementsAre(Vec2(-13.2707, 12.343), Vec2(-7.5707, 2.633),
                                            Vec2(5.9693, -2.587), Vec2(11.9993, 7.383)));
  for (const auto& d : s.dynamicObstacles) {
    const auto& shuttle = std::get<BackAndForthMotion>(d.motion);
    EXPECT_EQ(shuttle.speed, 2.0);
    EXPECT_EQ(shuttle.direction, Vec2(1, 0));
  }
}

TEST(BuiltinScenes, StraightLineDistancesAndFreeEndpoints) {
  const std::vector<std::pair<std::string, double>> expected = {
      {"maze", 25.06}, {"mine", 140.80}, {"wall", 24.78}, {"dynamic", 30.89}};
  for (const auto& [name, length] : expected) {
    SCOPED_TRACE(name);
    const Scenario s = builtin(name);
    EXPECT_NEAR((s.goal - s.start).norm(), length, 0.005);
    EXPECT_TRUE(s.world->isDiscFree(s.start, s.robot.radius));
    EXPECT_TRUE(s.world->isDiscFree(s.goal, s.robot.radius));
    // A path is never shorter than the straight line (up to the 0.01 m rounding of L*).
    EXPECT_GE(*s.optimalCost, (s.goal - s.start).norm() - 0.01);
  }
  // The dynamic example's straight segment is unobstructed (scenes.md 5.1).
  const Scenario dynamic = builtin("dynamic");
  EXPECT_TRUE(dynamic.world->isSegmentFree(dynamic.start, dynamic.goal, dynamic.robot.radius));
}

TEST(BuiltinScenes, ObstaclesThatCollideStartClear) {
  for (const std::string name : {"maze", "wall", "dynamic"}) {
    SCOPED_TRACE(name);
    const Scenario s = builtin(name);
    for (const auto& d : s.dynamicObstacles) {
      EXPECT_GT(s.world->clearance(d.start), std::get<DiscShape>(d.shape).radius) << d.name;
    }
  }
}

TEST(BuiltinScenes, FreeFractionsMatchTheReference) {
  // rt-fmt.md 3.2: p = 0.783 (maze, r = 0.5) and 0.420 (mine, 2-D disc r = 1.5). The table
  // rounds to 3 decimals, so allow 4 standard errors plus that rounding.
  constexpr int kSamples = 100000;
  const auto tolerance = [](double p) { return 4.0 * std::sqrt(p * (1 - p) / kSamples) + 0.001; };
  EXPECT_NEAR(freeFraction(builtin("maze"), 0.5, kSamples), 0.783, tolerance(0.783));
  EXPECT_NEAR(freeFraction(builtin("mine"), 1.5, kSamples), 0.420, tolerance(0.420));
}

TEST(BuiltinScenes, DynamicSpheresShuttleBetweenTheSideWalls) {
  const Scenario s = builtin("dynamic");
  for (std::size_t i = 0; i < s.dynamicObstacles.size(); ++i) {
    const auto& spec = s.dynamicObstacles[i];
    DynamicObstacle obstacle(spec, deriveSeed(1, "obstacle", i), *s.world);
    // scenes.md 5.1: centres left of 0 start toward +x, the others toward -x.
    obstacle.advance(0.02, *s.world);
    EXPECT_EQ(obstacle.velocity().x() > 0, spec.start.x() < 0) << spec.name;
    double lo = obstacle.position().x();
    double hi = lo;
    for (int tick = 0; tick < 2000; ++tick) {  // 40 s: at least one full lap at 2 m/s
      obstacle.advance(0.02, *s.world);
      lo = std::min(lo, obstacle.position().x());
      hi = std::max(hi, obstacle.position().x());
      ASSERT_EQ(obstacle.position().y(), spec.start.y());
    }
    // The centre reverses about 0.04 m (one tick) short of x = +-14.25.
    EXPECT_GT(lo, -14.25);
    EXPECT_LT(lo, -14.2);
    EXPECT_LT(hi, 14.25);
    EXPECT_GT(hi, 14.2);
  }
}

TEST(BuiltinScenes, MineTrucksStayInTheirCorridors) {
  const Scenario s = builtin("mine");
  for (std::size_t i = 0; i < s.dynamicObstacles.size(); ++i) {
    DynamicObstacle truck(s.dynamicObstacles[i], deriveSeed(7, "obstacle", i), *s.world);
    for (int tick = 0; tick < 700; ++tick) {  // 70 s at 10 Hz: every truck leaves the map
      const Box footprint = Box::fromCenter(truck.position(), Vec2(2.5, 7));
      ASSERT_TRUE(s.world->isBoxFree(footprint)) << truck.name() << " at tick " << tick;
      truck.advance(0.1, *s.world);
    }
    EXPECT_GT(std::abs(truck.position().y()), 71.0);
  }
}

}  // namespace
}  // namespace rtplan::environments

namespace rtplan::environments {
namespace {

TEST(BuiltinSceneParams, TheWalkRateRenamesTheSceneAndSetsEveryRandomWalk) {
  EnvironmentRegistry registry{"scenario"};
  registerAll(registry);
  const Scenario fast = resolveScenario(registry, "maze", {{"walk_rate_hz", "200"}});
  EXPECT_EQ(fast.name, "maze[walk_rate_hz=200]");
  ASSERT_FALSE(fast.dynamicObstacles.empty());
  for (const DynamicObstacleSpec& spec : fast.dynamicObstacles) {
    EXPECT_EQ(std::get<RandomWalkMotion>(spec.motion).rateHz, 200.0);
  }
  EXPECT_EQ(resolveScenario(registry, "maze").name, "maze");
  // The mine's trucks do not walk: the mine has no such parameter.
  EXPECT_THROW(resolveScenario(registry, "mine", {{"walk_rate_hz", "200"}}), ConfigError);
}

TEST(BuiltinSceneParams, TheToursGoToTheGoalAndBack) {
  EnvironmentRegistry registry{"scenario"};
  registerAll(registry);
  const Scenario maze = resolveScenario(registry, "maze");
  const Scenario tour = resolveScenario(registry, "maze_tour");
  ASSERT_EQ(tour.goals.size(), 2U);
  EXPECT_EQ(tour.goals[0].position, maze.goal);
  EXPECT_EQ(tour.goals[0].dwellS, 2.0);
  EXPECT_EQ(tour.goals[1].position, maze.start);
  EXPECT_EQ(tour.dynamicObstacles.size(), maze.dynamicObstacles.size());
}

}  // namespace
}  // namespace rtplan::environments
