// RT-FMT's issue-11 fidelity switch root_blocking, on the trial the issue examined: maze
// Experiment 3, 4500 samples, seed 13, where the authors' rule lets the root be blocked and
// the robot drives into the obstacle on its frozen path.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtplan {
namespace {

TrialConfig mazeSeed13(const std::string& rootBlocking) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 4500;
  config.seed = 13;
  config.plannerParams = {{"preset", "reference_code"}, {"root_blocking", rootBlocking}};
  return config;
}

TEST(RtFmtRootBlocking, TheCodesRuleBlocksTheRootBeforeThisCollision) {
  const TrialRecord r = testing::runBuiltin("maze", "rt_fmt", mazeSeed13("blocked")).record;
  ASSERT_EQ(r.status, TrialStatus::kCollision);
  ASSERT_TRUE(r.collision.has_value());
  EXPECT_TRUE(r.collision->rootBlocked);
  EXPECT_EQ(r.collision->classification, "avoidable");
}

TEST(RtFmtRootBlocking, AnExemptRootKeepsAFiniteCostAndTheRobotGetsThrough) {
  const Scenario maze = testing::scenario("maze");
  const PlannerEntry& planner = testing::builtins().planners.get("rt_fmt");
  std::int64_t ticksWithObstructedNeighbourhood = 0;
  const TrialResult result =
      testing::runTicked(maze, planner, mazeSeed13("exempt"), [&](const Planner& p, auto) {
        const TreeSnapshot tree = p.tree();
        ASSERT_GE(tree.root, 0);
        ASSERT_TRUE(std::isfinite(tree.costs[static_cast<std::size_t>(tree.root)]));
        ticksWithObstructedNeighbourhood += std::any_of(tree.costs.begin(), tree.costs.end(),
                                                        [](double c) { return std::isinf(c); })
                                                ? 1
                                                : 0;
      });
  EXPECT_EQ(result.record.status, TrialStatus::kReachedGoal);
  EXPECT_GT(ticksWithObstructedNeighbourhood, 0);  // obstacles were sensed and blocked nodes
}

}  // namespace
}  // namespace rtplan
