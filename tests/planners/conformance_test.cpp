// The contract every registered planner must meet; a new planner gets these tests for free.
#include <gtest/gtest.h>

#include "rtplan/framework/record_json.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

class PlannerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  static TrialConfig wallConfig(std::uint64_t seed) {
    TrialConfig config;
    config.experiment = Experiment::kWaitForGlobalPath;
    config.samples = 1500;
    config.seed = seed;
    config.timeLimitS = 120.0;
    return config;
  }
};

TEST_P(PlannerConformance, SolvesWallWithACollisionFreePathNoShorterThanTheOptimum) {
  const Scenario wall = testing::scenario("wall");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    TrialConfig config = wallConfig(seed);
    config.afterTick = [&](const Planner& planner, std::int64_t tick) {
      const std::vector<std::string> errors = planner.checkInvariants();
      ASSERT_TRUE(errors.empty()) << "seed " << seed << " tick " << tick << ": " << errors[0];
    };
    const TrialResult result = runTrial(wall, testing::builtins().planners.get(GetParam()), config);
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
  const PlannerEntry& planner = testing::builtins().planners.get(GetParam());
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
  const PlannerEntry& planner = testing::builtins().planners.get(GetParam());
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
  const TrialResult result = runTrial(testing::scenario("wall"),
                                      testing::builtins().planners.get(GetParam()), wallConfig(2));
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

INSTANTIATE_TEST_SUITE_P(Builtins, PlannerConformance,
                         ::testing::ValuesIn(testing::builtins().planners.names()),
                         [](const auto& paramInfo) { return paramInfo.param; });

}  // namespace
}  // namespace rtplan
