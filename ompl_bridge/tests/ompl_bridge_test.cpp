// The OMPL bridge: registration and parameters, the tick harness (iterations per tick, work
// spread over ticks), replanning, and determinism (docs/ompl.md).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "ompl_planners.hpp"
#include "register.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"
#include "test_support.hpp"

namespace rtplan::ompl_bridge {
namespace {

using testing::trialConfig;

TEST(OmplBridge, RegistersEveryPlannerOfTheTableWithItsOmplParameters) {
  Registries registries;
  registerPlanners(registries);
  EXPECT_EQ(registries.planners.names().size(), omplPlannerSpecs().size());
  const PlannerEntry& connect = registries.planners.get("ompl.RRTConnect");
  ASSERT_NE(connect.schema.find("range"), nullptr);
  EXPECT_EQ(connect.schema.find("range")->type, ParamType::kReal);
  ASSERT_NE(connect.schema.find("rtplan_iterations"), nullptr);
  const PlannerEntry& star = registries.planners.get("ompl.RRTstar");
  ASSERT_NE(star.schema.find("use_k_nearest"), nullptr);
  EXPECT_EQ(star.schema.find("use_k_nearest")->type, ParamType::kBool);
}

TEST(OmplBridge, BadParameterNamesAndValuesAreConfigErrors) {
  const PlannerEntry entry = plannerEntry("ompl.RRTConnect");
  EXPECT_THROW(ParamSet::resolve(entry.schema, {{"rnage", "2"}}, "planner 'ompl.RRTConnect'"),
               ConfigError);
  EXPECT_THROW(ParamSet::resolve(entry.schema, {{"range", "far"}}, "planner 'ompl.RRTConnect'"),
               ConfigError);
  EXPECT_THROW(ParamSet::resolve(entry.schema, {{"range", "-1"}}, "planner 'ompl.RRTConnect'"),
               ConfigError);
  EXPECT_THROW(plannerEntry("ompl.NoSuchPlanner"), ConfigError);
}

TEST(OmplBridge, RrtConnectSolvesTheMazeOverSeveralTicksWithinItsBudget) {
  TrialConfig c = trialConfig(Experiment::kWaitForGlobalPath, 4500, 1);
  const TrialRecord r =
      runTrial(testing::scenario("maze"), plannerEntry("ompl.RRTConnect"), c).record;
  ASSERT_EQ(r.status, TrialStatus::kReachedGoal) << r.failureReason;
  ASSERT_TRUE(r.planningIterations.has_value());
  // N_e = 32 iterations per tick: the solve spans ceil(iterations / 32) ticks.
  const auto planningTicks = static_cast<std::int64_t>(std::llround(*r.planningTimeS / c.dt));
  EXPECT_EQ(planningTicks, static_cast<std::int64_t>((*r.planningIterations + 31) / 32));
  EXPECT_LE(*r.planningIterations, 4500U);
  EXPECT_GT(*r.planningIterations, 32U);
  EXPECT_GT(r.collisionChecks, 0U);
}

TEST(OmplBridge, TheIterationBudgetBoundsASolve) {
  TrialConfig c = trialConfig(Experiment::kWaitForGlobalPath, 4500, 1);
  c.plannerParams = {{"rtplan_iterations", "20"}};
  const TrialRecord r = runTrial(testing::scenario("maze"), plannerEntry("ompl.RRTstar"), c).record;
  EXPECT_EQ(r.status, TrialStatus::kPlannerFailed);
  EXPECT_EQ(r.iterations, 20U);
  EXPECT_NE(r.failureReason.find("after 20 iterations"), std::string::npos) << r.failureReason;
}

TEST(OmplBridge, AValueOutsideOmplsSuggestedRangeIsAConfigErrorAtTrialSetUp) {
  TrialConfig c = trialConfig(Experiment::kWaitForGlobalPath, 500, 1);
  c.plannerParams = {{"goal_bias", "2"}};  // outside OMPL's suggested 0:1
  try {
    runTrial(testing::scenario("maze"), plannerEntry("ompl.RRT"), c);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'goal_bias': must be in [0, 1]"), std::string::npos)
        << e.what();
  }
}

TEST(OmplBridge, TheOmplSuiteIsValidWithTheBridgesPlanners) {
  Registries registries = makeBuiltinRegistries();
  registerPlanners(registries);
  const experiments::Suite suite = experiments::loadSuiteFile("bench/suites/ompl.json", registries);
  std::size_t omplPlanners = 0;
  for (const auto& planner : suite.planners) {
    omplPlanners += planner.planner.rfind("ompl.", 0) == 0 ? 1U : 0U;
  }
  EXPECT_GE(omplPlanners, 6U);
}

}  // namespace
}  // namespace rtplan::ompl_bridge
