// RT-FMT's time_check (docs/rt-fmt.md, "Time check"): a predictable truck crossing the robot's
// way is waited for instead of driven around, an oncoming one in a corridor is let past from a
// side bay, and only obstacles that move steadily are predicted.
#include <algorithm>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::IsEmpty;

/// An open 40 m x 20 m arena crossed west to east; `obstacles` is the scenario's
/// dynamic_obstacles array and `walls` its boxes.
Scenario arena(const std::string& walls, const std::string& obstacles) {
  return environments::parseScenario(R"({
    "format": "rtplan-scenario/1", "name": "time_check_arena",
    "bounds": {"x": [-20, 20], "y": [-10, 10]},
    "start": [-17, 0], "goal": [17, 0],
    "robot": {"radius": 0.5, "speed": 2.0}, "goal_tolerance": 0.5,
    "blocking_radius": 2.0, "sensing_range": 30.0,
    "obstacles": {"boxes": [)" + walls + R"(]},
    "dynamic_obstacles": [)" + obstacles +
                                         R"(]})",
                                     "time_check_arena");
}

struct TimedRun {
  TrialRecord record;
  std::uint64_t waits = 0;
  std::uint64_t refuges = 0;
  std::size_t mostPredictable = 0;
};

TimedRun run(const Scenario& scenario, Experiment experiment, const ParamOverrides& params) {
  TrialConfig config;
  config.experiment = experiment;
  config.samples = 3000;
  config.seed = 3;
  config.timeLimitS = 120.0;
  config.plannerParams = params;
  TimedRun out;
  out.record = testing::runTicked(
                   scenario, testing::builtins().planners.get("rt_fmt"), config,
                   [&](const Planner& planner, std::int64_t tick) {
                     ASSERT_THAT(planner.checkInvariants(), IsEmpty()) << "tick " << tick;
                     const auto& p = dynamic_cast<const planners::RtFmt&>(planner);
                     out.waits = p.timeCheckWaits();
                     out.refuges = p.refugeMoves();
                     out.mostPredictable = std::max(out.mostPredictable, p.predictableSensed());
                   })
                   .record;
  return out;
}

// A 2 x 4 m truck drives north across the robot's way at x = 0, at 2 m/s, reaching y = 0
// when the robot (2 m/s from x = -17) would: it has to wait for the truck or go around it.
const char* const kCrossingTruck = R"({"name": "truck", "shape": {"type": "box", "size": [2, 4]},
    "start": [0, -17], "collides_with_static": false,
    "motion": {"model": "straight_line", "speed": 2.0, "direction": [0, 1]}})";

TEST(RtFmtTimeCheck, WaitsForACrossingTruckInsteadOfDrivingAroundIt) {
  const Scenario scene = arena("", kCrossingTruck);
  const TimedRun calm = run(scene, Experiment::kMoveAtOnce, {{"preset", "safe"}});
  const TimedRun safe = run(scene, Experiment::kDynamic, {{"preset", "safe"}});
  ASSERT_EQ(calm.record.status, TrialStatus::kReachedGoal);
  ASSERT_EQ(safe.record.status, TrialStatus::kReachedGoal);
  EXPECT_GT(safe.waits, 0U);
  EXPECT_EQ(safe.mostPredictable, 1U);
  ASSERT_TRUE(safe.record.minClearance.has_value());
  EXPECT_GT(*safe.record.minClearance, 0.0);
  // Waiting costs time, not distance: the way is the one driven without the truck.
  EXPECT_LT(safe.record.executedCost, 1.02 * calm.record.executedCost);
  EXPECT_GT(*safe.record.arrivalTimeS, *calm.record.arrivalTimeS + 0.5);

  // Without the time check the same trial drives around the truck (42.2 m against 33.8 m).
  const TimedRun off =
      run(scene, Experiment::kDynamic, {{"preset", "safe"}, {"time_check", "off"}});
  EXPECT_EQ(off.waits, 0U);
  EXPECT_GT(off.record.executedCost, 1.1 * calm.record.executedCost);
}

TEST(RtFmtTimeCheck, LetsAnOncomingTruckPassFromASideBay) {
  // A corridor 3 m wide along y = 0 with a bay at x in [-3, 3] reaching y = -6, and a truck
  // 1.6 m wide coming west at 1.5 m/s: too wide to pass beside, so the robot must wait in the
  // bay (the refuge) until the truck is by.
  const std::string walls = R"(
      {"name": "north", "min": [-20, 1.5], "max": [20, 10]},
      {"name": "south west", "min": [-20, -10], "max": [-3, -1.5]},
      {"name": "south east", "min": [3, -10], "max": [20, -1.5]},
      {"name": "bay floor", "min": [-3, -10], "max": [3, -6]})";
  const Scenario scene = arena(walls, R"({"name": "truck", "shape": {"type": "box",
      "size": [4, 1.6]}, "start": [19, 0], "collides_with_static": false,
      "motion": {"model": "straight_line", "speed": 1.5, "direction": [-1, 0]}})");
  const TimedRun safe = run(scene, Experiment::kDynamic, {{"preset", "safe"}});
  EXPECT_EQ(safe.record.status, TrialStatus::kReachedGoal) << safe.record.failureReason;
  EXPECT_GT(safe.refuges, 0U);
  ASSERT_TRUE(safe.record.minClearance.has_value());
  EXPECT_GT(*safe.record.minClearance, 0.0);
  EXPECT_FALSE(safe.record.collision.has_value());
}

TEST(RtFmtTimeCheck, JudgesTheSpotWhereTheRobotStopsNotTheNodeItStopsShortOf) {
  // The motion model stops the robot within half its radius of the point it steers to. In
  // this mine trial the robot waited 0.72 m short of a refuge node beside a truck's lane: the
  // node kept 1.79 m from the truck's footprint (1.75 m needed), the spot where the robot
  // stood 1.18 m, and the truck hit it after 32.66 s (an avoidable collision, the only one in
  // 1000 repetitions of the mine's Exp 3). The check now stands the robot where it stops.
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 4500;
  config.seed = 3488345251780908779ULL;
  config.plannerParams = {{"preset", "safe"}};
  const TrialRecord r = testing::runBuiltin("mine", "rt_fmt", config).record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << r.failureReason;
  EXPECT_FALSE(r.collision.has_value());
  ASSERT_TRUE(r.minClearance.has_value());
  EXPECT_GT(*r.minClearance, 0.0);
}

TEST(RtFmtTimeCheck, PredictsOnlyObstaclesThatMoveSteadily) {
  // The maze's random walkers keep turning: none of them is ever predictable, so time_check
  // never changes a plan there.
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 1500;
  config.seed = 5;
  // Without time_check every obstacle gets blocking_margin; with it, an unpredictable one
  // gets erratic_margin (and no reach term here). Given the same margin, the trials must be
  // the same.
  config.plannerParams = {{"preset", "safe"}, {"erratic_margin", "0.6"}, {"erratic_reach_s", "0"}};
  std::size_t predictable = 0;
  const auto rtFmt = testing::builtins().planners.get("rt_fmt");
  const TrialRecord on =
      testing::runTicked(testing::scenario("maze"), rtFmt, config,
                         [&](const Planner& planner, std::int64_t) {
                           predictable = std::max(
                               predictable,
                               dynamic_cast<const planners::RtFmt&>(planner).predictableSensed());
                         })
          .record;
  EXPECT_EQ(predictable, 0U);
  config.plannerParams = {{"preset", "safe"}, {"time_check", "off"}, {"blocking_margin", "0.6"}};
  const TrialRecord off = testing::runBuiltin("maze", "rt_fmt", config).record;
  EXPECT_EQ(on.executedCost, off.executedCost);
  EXPECT_EQ(on.ticks, off.ticks);
  // predictable_after=0 trusts every prediction, and the walkers' then change the trial.
  config.plannerParams = {{"preset", "safe"}, {"predictable_after", "0"}};
  const TrialRecord trusting = testing::runBuiltin("maze", "rt_fmt", config).record;
  EXPECT_NE(trusting.ticks, on.ticks);
}

}  // namespace
}  // namespace rtplan
