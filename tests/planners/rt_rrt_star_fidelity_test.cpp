// RT-RRT*'s issue-11 fidelity switch planned_cost_from: the code measures the plan's cost from
// the root, which the hand-over moves to the next node as soon as the robot reaches the old
// one, so it can be a whole (long) edge ahead of the robot.
#include <algorithm>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtplan {
namespace {

TrialRecord mine(std::uint64_t seed, const std::string& from) {
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  config.samples = 4500;
  config.seed = seed;
  config.plannerParams = {{"preset", "rtfmt_baseline"}, {"planned_cost_from", from}};
  return testing::runBuiltin("mine", "rt_rrt_star", config).record;
}

TEST(RtRrtStarPlannedCost, FromTheRobotAddsTheRunAheadAndChangesNothingElse) {
  double largestRunAhead = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const TrialRecord root = mine(seed, "root");
    const TrialRecord robot = mine(seed, "robot");
    ASSERT_TRUE(root.plannedCost && robot.plannedCost) << "seed " << seed;
    EXPECT_GE(*robot.plannedCost, *root.plannedCost) << "seed " << seed;
    largestRunAhead = std::max(largestRunAhead, *robot.plannedCost - *root.plannedCost);
    // Only the reported cost differs: the drive is the same.
    EXPECT_EQ(robot.executedCost, root.executedCost) << "seed " << seed;
    EXPECT_EQ(robot.ticks, root.ticks) << "seed " << seed;
  }
  // The mine's long corridors give edges of tens of metres (docs/rt-rrt-star.md).
  EXPECT_GT(largestRunAhead, 5.0);
}

}  // namespace
}  // namespace rtplan
