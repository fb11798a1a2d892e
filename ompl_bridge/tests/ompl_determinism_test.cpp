// Determinism of the bridge: the same seed gives the same record (CPU-time fields aside), also
// when another OMPL trial runs in between, tick by tick, in the same process (as the
// experiment runner's threads do): the planners' seeds come from the trial, not from the
// order in which OMPL's process-wide seed generator is used.
#include <string>

#include <gtest/gtest.h>

#include "ompl_planner.hpp"
#include "ompl_planners.hpp"
#include "register.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"
#include "test_support.hpp"

namespace rtplan::ompl_bridge {
namespace {

TrialConfig small(std::uint64_t seed) {
  TrialConfig c;
  c.samples = 500;
  c.seed = seed;
  return c;
}

nlohmann::json comparable(const TrialRecord& record) { return withoutCpuFields(toJson(record)); }

std::vector<std::string> deterministicNames() {
  std::vector<std::string> names;
  for (const OmplPlannerSpec& spec : omplPlannerSpecs()) {
    if (spec.deterministic) {
      names.push_back(spec.name);
    }
  }
  return names;
}

// One test over all of them (a process per planner would cost more than the trials).
TEST(OmplDeterminism, EveryDeclaredDeterministicPlannerGivesTheSameRecordAlsoInterleaved) {
  const Scenario wall = testing::scenario("wall");
  const std::vector<std::string> names = deterministicNames();
  ASSERT_GE(names.size(), 25U);
  for (const std::string& name : names) {
    SCOPED_TRACE("ompl." + name);
    const PlannerEntry entry = plannerEntry("ompl." + name);
    const nlohmann::json alone = comparable(runTrial(wall, entry, small(3)).record);
    EXPECT_EQ(comparable(runTrial(wall, entry, small(3)).record), alone);
    // Another trial of the same planner (another seed) advances tick by tick alongside.
    TrialSimulation mine(wall, entry, small(3));
    TrialSimulation other(wall, entry, small(4));
    while (!mine.finished()) {
      mine.step();
      other.step();
    }
    EXPECT_EQ(comparable(mine.result().record), alone);
  }
}

TEST(OmplReplanning, ABlockedPathInExperimentThreeIsReplannedFromTheRobot) {
  TrialConfig c;
  c.experiment = Experiment::kDynamic;
  c.samples = 4500;
  c.seed = 1;
  TrialSimulation sim(testing::scenario("maze"), plannerEntry("ompl.RRTConnect"), c);
  while (sim.step()) {
  }
  const auto& planner = dynamic_cast<const OmplPlanner&>(sim.planner());
  const TrialRecord r = sim.result().record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << r.failureReason;
  EXPECT_GT(planner.replans(), 0U);
  EXPECT_GE(planner.solves(), planner.replans() + 1);
  EXPECT_GT(r.iterations, *r.planningIterations);  // the replans' work is counted
}

TEST(OmplReplanning, OffKeepsTheFirstPath) {
  TrialConfig c;
  c.experiment = Experiment::kDynamic;
  c.samples = 4500;
  c.seed = 1;
  c.plannerParams = {{"rtplan_replan", "false"}};
  TrialSimulation sim(testing::scenario("maze"), plannerEntry("ompl.RRTConnect"), c);
  while (sim.step()) {
  }
  const auto& planner = dynamic_cast<const OmplPlanner&>(sim.planner());
  EXPECT_EQ(planner.replans(), 0U);
  EXPECT_EQ(planner.solves(), 1U);
}

}  // namespace
}  // namespace rtplan::ompl_bridge
