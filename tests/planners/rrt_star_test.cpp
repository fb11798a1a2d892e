#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtplan {
namespace {

using testing::experimentOne;

TEST(RrtStar, MoreIterationsNeverGiveAWorsePath) {
  // The same seed draws the same samples, so the tree after 2000 iterations is a prefix of
  // the tree after 6000: RRT*'s cost can only improve.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const TrialRecord shortRun =
        testing::runBuiltin("wall", "rrt_star", experimentOne(2000, seed)).record;
    const TrialRecord longRun =
        testing::runBuiltin("wall", "rrt_star", experimentOne(6000, seed)).record;
    ASSERT_TRUE(shortRun.plannedCost && longRun.plannedCost) << "seed " << seed;
    EXPECT_LE(*longRun.plannedCost, *shortRun.plannedCost + 1e-9) << "seed " << seed;
  }
}

TEST(RrtStar, SampleBudgetCountsAttemptsIncludingCollisions) {
  const TrialRecord r = testing::runBuiltin("maze", "rrt_star", experimentOne(3000, 1)).record;
  EXPECT_EQ(*r.planningIterations, 3000U);
  EXPECT_LT(r.treeNodes, 3001U);  // colliding attempts add no node
}

TEST(RrtStar, BudgetTooSmallToReachTheGoalFails) {
  const TrialRecord r = testing::runBuiltin("maze", "rrt_star", experimentOne(20, 1)).record;
  EXPECT_EQ(r.status, TrialStatus::kPlannerFailed);
  EXPECT_EQ(r.failureReason, "sample budget spent without reaching the goal");
}

TEST(RrtStar, KNearestVariantAlsoSolves) {
  TrialConfig config = experimentOne(3000, 2);
  config.plannerParams = {{"use_k_nearest", "true"}};
  const TrialRecord r = testing::runBuiltin("wall", "rrt_star", config).record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal);
  EXPECT_GE(*r.plannedCost, 29.02 - 1e-6);
}

}  // namespace
}  // namespace rtplan
