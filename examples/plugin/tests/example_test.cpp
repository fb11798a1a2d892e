// The example's own tests: the conformance suite for its planner (one macro), and checks of
// its scenario generator.
#include <gtest/gtest.h>

#include "plain_rrt.hpp"
#include "rtplan/conformance/planner_contract.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/trial.hpp"
#include "slalom.hpp"

namespace example {
namespace {

RTPLAN_PLANNER_CONFORMANCE_TESTS(Example, rtplan::conformance::casesFor({PlainRrt::entry()}));

rtplan::Scenario slalom(const rtplan::ParamOverrides& overrides = {}) {
  const rtplan::EnvironmentEntry entry = slalomEntry();
  return entry.factory(rtplan::ParamSet::resolve(entry.schema, overrides, "scenario 'slalom'"));
}

TEST(Slalom, StartAndGoalAreFreeAndEveryGateIsAWall) {
  const rtplan::Scenario s = slalom({{"gates", "6"}});
  EXPECT_EQ(s.world->boxes().size(), 6U);
  EXPECT_EQ(s.dynamicObstacles.size(), 6U);
  EXPECT_TRUE(s.world->isDiscFree(s.start, s.robot.radius));
  EXPECT_TRUE(s.world->isDiscFree(s.goal, s.robot.radius));
  EXPECT_FALSE(s.world->isSegmentFree(s.start, s.goal, s.robot.radius));  // no straight way
}

TEST(Slalom, PlainRrtCrossesItInExperimentOne) {
  rtplan::TrialConfig config;
  config.samples = 5000;
  config.seed = 2;
  const rtplan::TrialRecord r = rtplan::runTrial(slalom(), PlainRrt::entry(), config).record;
  EXPECT_EQ(r.status, rtplan::TrialStatus::kReachedGoal) << r.failureReason;
}

TEST(Slalom, ImpossibleLayoutsAreConfigErrors) {
  EXPECT_THROW(slalom({{"gap", "0.5"}}), rtplan::ConfigError);  // narrower than the robot
  EXPECT_THROW(slalom({{"gates", "50"}, {"length", "10"}}), rtplan::ConfigError);
}

}  // namespace
}  // namespace example
