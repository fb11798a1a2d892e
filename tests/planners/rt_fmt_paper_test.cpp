// The acceptance runs on the real scenes, 20 seeds each. They take a few seconds in
// an optimised build; the sanitizer run skips them (label rtplan_rt_fmt_paper_test).
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtplan {
namespace {

using testing::trialConfig;

TEST(RtFmtPaper, ExperimentTwoOnTheMazeMatchesExperimentOneCostFor20Seeds) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TrialRecord one =
        testing::runBuiltin("maze", "rt_fmt",
                            trialConfig(Experiment::kWaitForGlobalPath, 1500, seed))
            .record;
    const TrialRecord two =
        testing::runBuiltin("maze", "rt_fmt", trialConfig(Experiment::kMoveAtOnce, 1500, seed))
            .record;
    ASSERT_TRUE(one.plannedCost.has_value()) << "seed " << seed;
    EXPECT_EQ(two.status, TrialStatus::kReachedGoal) << "seed " << seed;
    EXPECT_NEAR(two.executedCost, *one.plannedCost, 0.10 * *one.plannedCost) << "seed " << seed;
  }
}

TEST(RtFmtPaper, ExperimentThreeOnTheMazeReachesTheGoalInNineOfTenTrials) {
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TrialRecord r =
        testing::runBuiltin("maze", "rt_fmt", trialConfig(Experiment::kDynamic, 4500, seed)).record;
    reached += r.status == TrialStatus::kReachedGoal ? 1 : 0;
  }
  EXPECT_GE(reached, 18);
}

}  // namespace
}  // namespace rtplan
