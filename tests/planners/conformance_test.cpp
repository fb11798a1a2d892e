// The contract every registered planner must meet; a new planner gets these tests for free.
#include <algorithm>

#include <gtest/gtest.h>

#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial_simulation.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

class PlannerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  /// The parameter is a planner name, optionally with one preset: "rt_fmt:preset=paper".
  const PlannerEntry& entry() const {
    return testing::builtins().planners.get(GetParam().substr(0, GetParam().find(':')));
  }
  ParamOverrides overrides() const {
    const std::size_t colon = GetParam().find(':');
    if (colon == std::string::npos) {
      return {};
    }
    return {parseAssignment(GetParam().substr(colon + 1))};
  }

  TrialConfig wallConfig(std::uint64_t seed) const {
    TrialConfig config;
    config.experiment = Experiment::kWaitForGlobalPath;
    config.samples = 1500;
    config.seed = seed;
    config.timeLimitS = 120.0;
    config.plannerParams = overrides();
    return config;
  }
};

TEST_P(PlannerConformance, SolvesWallWithACollisionFreePathNoShorterThanTheOptimum) {
  const Scenario wall = testing::scenario("wall");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    TrialSimulation simulation(wall, entry(), wallConfig(seed));
    while (simulation.step()) {
      if (simulation.ticks() % 10 == 0) {  // the planners' own tests check every tick
        const std::vector<std::string> errors = simulation.planner().checkInvariants();
        ASSERT_TRUE(errors.empty())
            << "seed " << seed << " tick " << simulation.ticks() << ": " << errors[0];
      }
    }
    const TrialResult result = simulation.result();
    const TrialRecord& r = result.record;
    EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << "seed " << seed;
    ASSERT_TRUE(r.plannedCost.has_value()) << "seed " << seed;
    EXPECT_GE(*r.plannedCost, *wall.optimalCost - 1e-6) << "seed " << seed;
    ASSERT_GE(result.plannedPath.size(), 2U);
    EXPECT_TRUE(result.plannedPath.front().isApprox(wall.start));
    EXPECT_TRUE(result.plannedPath.back().isApprox(wall.goal));
    for (std::size_t i = 1; i < result.plannedPath.size(); ++i) {
      EXPECT_TRUE(wall.world->isSegmentFree(result.plannedPath[i - 1], result.plannedPath[i],
                                            wall.robot.radius))
          << "seed " << seed << ", segment " << i;
    }
  }
}

TEST_P(PlannerConformance, SameSeedGivesTheSameRecord) {
  const Scenario wall = testing::scenario("wall");
  const PlannerEntry& planner = entry();
  const nlohmann::json a = withoutCpuFields(toJson(runTrial(wall, planner, wallConfig(9)).record));
  const nlohmann::json b = withoutCpuFields(toJson(runTrial(wall, planner, wallConfig(9)).record));
  EXPECT_EQ(a, b);
  const nlohmann::json c = withoutCpuFields(toJson(runTrial(wall, planner, wallConfig(10)).record));
  EXPECT_NE(a, c);
}

TEST_P(PlannerConformance, WorkDependsOnIterationsNotOnTicks) {
  // The same planning work spread over ticks of 8 or of 32 iterations: the number of
  // iterations needed for the global path must not depend on the split, and no tick may
  // do more than its budget.
  const Scenario wall = testing::scenario("wall");
  const PlannerEntry& planner = entry();
  TrialConfig small = wallConfig(4);
  small.iterationsPerTick = 8;
  TrialConfig large = wallConfig(4);
  large.iterationsPerTick = 32;
  const TrialRecord a = runTrial(wall, planner, small).record;
  const TrialRecord b = runTrial(wall, planner, large).record;
  ASSERT_TRUE(a.planningIterations && b.planningIterations);
  EXPECT_NEAR(static_cast<double>(*a.planningIterations),
              static_cast<double>(*b.planningIterations), 32.0);
  EXPECT_LE(*a.planningIterations, static_cast<std::uint64_t>(8 * a.ticks));
  EXPECT_NEAR(*a.planningTimeS / *b.planningTimeS, 4.0, 0.2);
}

TEST_P(PlannerConformance, ReportsATreeRootedAtTheStart) {
  const TrialResult result = runTrial(testing::scenario("wall"), entry(), wallConfig(2));
  const TreeSnapshot& tree = result.finalTree;
  ASSERT_GE(tree.root, 0);
  EXPECT_EQ(tree.positions.size(), result.record.treeNodes);
  EXPECT_EQ(tree.parents.size(), tree.positions.size());
  EXPECT_EQ(tree.parents[static_cast<std::size_t>(tree.root)], TreeSnapshot::kNoParent);
  for (std::size_t i = 0; i < tree.positions.size(); ++i) {
    if (static_cast<std::int32_t>(i) != tree.root) {
      EXPECT_NE(tree.parents[i], TreeSnapshot::kNoParent) << "node " << i;
    }
  }
}

/// Every registered planner with its defaults, plus the other presets of the paper planners.
std::vector<std::string> conformanceCases() {
  std::vector<std::string> cases = testing::builtins().planners.names();
  cases.push_back("rt_fmt:preset=paper");
  cases.push_back("rt_rrt_star:preset=paper");
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Builtins, PlannerConformance, ::testing::ValuesIn(conformanceCases()),
                         [](const auto& paramInfo) {
                           std::string name = paramInfo.param;
                           std::replace_if(
                               name.begin(), name.end(),
                               [](char c) { return c == ':' || c == '='; }, '_');
                           return name;
                         });

}  // namespace
}  // namespace rtplan
