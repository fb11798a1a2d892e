// The hard-case scenes (scenarios/narrow_passage.json, crossing.json, crowd.json;
// docs/hard-cases.md): they load, their traffic keeps off the start and the goal, the static
// world is solvable, and RT-FMT's safe preset runs on them deterministically.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/rng.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

/// How far the footprint reaches from the obstacle's centre.
double reach(const ObstacleShape& shape) {
  if (const auto* disc = std::get_if<DiscShape>(&shape)) {
    return disc->radius;
  }
  return 0.5 * std::get<BoxShape>(shape).size.norm();
}

class HardCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HardCase, LoadsWithTrafficThatKeepsClearOfTheStartAndTheGoal) {
  const Scenario s = testing::scenario(GetParam());
  EXPECT_EQ(s.name, GetParam());
  ASSERT_FALSE(s.dynamicObstacles.empty());
  EXPECT_TRUE(s.world->isDiscFree(s.start, s.robot.radius));
  EXPECT_TRUE(s.world->isDiscFree(s.goal, s.robot.radius));
  // Over 60 s of traffic from several trial seeds (each draws its own phases and headings),
  // no obstacle comes within 1 m of the robot standing at the start (the first 10 s: the
  // pedestrians wander anywhere later) or, for the scripted traffic, at the goal.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (std::size_t i = 0; i < s.dynamicObstacles.size(); ++i) {
      const DynamicObstacleSpec& spec = s.dynamicObstacles[i];
      DynamicObstacle obstacle(spec, obstacleStreamSeed(seed, i, spec.seed), *s.world);
      const bool scripted = !std::holds_alternative<PedestrianMotion>(spec.motion);
      double nearest = std::numeric_limits<double>::infinity();
      for (int tick = 0; tick < 3000; ++tick) {
        const double margin = reach(spec.shape) + s.robot.radius;
        if (tick < 500 || scripted) {
          nearest = std::min(nearest, (obstacle.position() - s.start).norm() - margin);
        }
        if (scripted) {
          nearest = std::min(nearest, (obstacle.position() - s.goal).norm() - margin);
        }
        obstacle.advance(0.02, *s.world);
      }
      EXPECT_GT(nearest, 1.0) << spec.name << ", seed " << seed;
    }
  }
}

TEST_P(HardCase, TheStaticWorldIsSolvable) {
  // FMT* in Experiment 1 (no traffic): the goal is reachable.
  TrialConfig config;
  config.experiment = Experiment::kWaitForGlobalPath;
  config.samples = 4500;
  config.seed = 1;
  const TrialResult r = testing::runBuiltin(GetParam(), "fmt_star", config);
  EXPECT_EQ(r.record.status, TrialStatus::kReachedGoal) << r.record.failureReason;
}

TEST_P(HardCase, TheSafePresetGivesTheSameRecordTwice) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    TrialConfig config;
    config.experiment = Experiment::kDynamic;
    config.samples = 1500;
    config.seed = seed;
    config.timeLimitS = 12.0;  // short: a part of the trial, traffic included
    config.plannerParams["preset"] = "safe";
    const TrialResult a = testing::runBuiltin(GetParam(), "rt_fmt", config);
    const TrialResult b = testing::runBuiltin(GetParam(), "rt_fmt", config);
    EXPECT_EQ(withoutCpuFields(toJson(a.record)), withoutCpuFields(toJson(b.record)))
        << "seed " << seed;
    EXPECT_GT(a.record.ticks, 0) << "seed " << seed;
    EXPECT_TRUE(a.record.minClearance.has_value()) << "the traffic was simulated";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HardCase,
                         ::testing::Values("narrow_passage", "crossing", "crowd"));

}  // namespace
}  // namespace rtplan
