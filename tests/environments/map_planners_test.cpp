// The done-when of ROS maps: a scenario on a map_server map of our own (scenarios/maps/,
// with a PGM comment line, a non-zero origin, cells decided by both thresholds and unknown
// cells) is solved by every built-in planner, and the trial SVG draws the map.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/world.hpp"
#include "rtplan/metrics/trial_svg.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

const Scenario& office() {
  static const Scenario s = environments::loadScenarioFile("scenarios/maps/office.json");
  return s;
}

TrialResult run(const std::string& planner, Experiment experiment, std::uint64_t seed) {
  TrialConfig config;
  config.experiment = experiment;
  config.samples = 1500;
  config.seed = seed;
  return runTrial(office(), testing::builtins().planners.get(planner), config);
}

class OfficeMapPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(OfficeMapPlanner, ReachesTheGoalRoundTheMapsWalls) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const TrialResult result = run(GetParam(), Experiment::kWaitForGlobalPath, seed);
    ASSERT_EQ(result.record.status, TrialStatus::kReachedGoal)
        << "seed " << seed << ": " << result.record.failureReason;
    // The straight line crosses both walls; the way round them is at least 14 m.
    ASSERT_TRUE(result.record.plannedCost.has_value());
    EXPECT_GT(*result.record.plannedCost, 14.0);
    for (const Vec2& p : result.executedPath) {
      ASSERT_GT(office().world->clearance(p), office().robot.radius) << p.transpose();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, OfficeMapPlanner,
                         ::testing::Values("rt_fmt", "rt_rrt_star", "fmt_star", "rrt_star"));

TEST(OfficeMap, TheRealTimePlannersAlsoDodgeThePatrollingPerson) {
  for (const char* planner : {"rt_fmt", "rt_rrt_star"}) {
    const TrialResult result = run(planner, Experiment::kDynamic, 1);
    EXPECT_EQ(result.record.status, TrialStatus::kReachedGoal) << planner;
  }
}

TEST(OfficeMap, TheTrialSvgDrawsTheMergedMapBoxes) {
  const TrialResult result = run("rt_fmt", Experiment::kWaitForGlobalPath, 1);
  const std::string svg = metrics::renderTrialSvg(office(), result);
  std::size_t filled = 0;
  for (std::size_t at = svg.find("fill=\"#444\""); at != std::string::npos;
       at = svg.find("fill=\"#444\"", at + 1)) {
    ++filled;
  }
  EXPECT_EQ(filled, office().world->boxes().size());
}

}  // namespace
}  // namespace rtplan
