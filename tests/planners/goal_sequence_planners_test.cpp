// The paper's central promise on the built-in round trips: a real-time planner serves the
// second goal from the tree it kept, a batch planner plans it afresh.
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rtplan {
namespace {

TrialRecord tour(const std::string& planner, std::uint64_t seed) {
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  config.samples = 1500;
  config.seed = seed;
  return testing::runBuiltin("maze_tour", planner, config).record;
}

class KeptTree : public ::testing::TestWithParam<std::string> {};

TEST_P(KeptTree, TheSecondLegIsPlannedFromTheKeptTreeInAFractionOfTheFirstsTime) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const TrialRecord r = tour(GetParam(), seed);
    ASSERT_EQ(r.status, TrialStatus::kReachedGoal) << "seed " << seed;
    ASSERT_EQ(r.legs.size(), 2U);
    EXPECT_TRUE(r.legs[1].treeKept);
    ASSERT_TRUE(r.legs[0].planningTimeS && r.legs[1].planningTimeS);
    // Simulated time, so deterministic: the whole maze is in the tree when the robot turns.
    EXPECT_LE(*r.legs[1].planningTimeS, 0.1 * *r.legs[0].planningTimeS) << "seed " << seed;
    EXPECT_LE(*r.legs[1].planningIterations, *r.legs[0].planningIterations / 10);
  }
}

INSTANTIATE_TEST_SUITE_P(RealTime, KeptTree, ::testing::Values("rt_fmt", "rt_rrt_star"));

TEST(FreshTree, ABatchPlannerPlansTheSecondLegFromScratch) {
  const TrialRecord r = tour("fmt_star", 1);
  ASSERT_EQ(r.status, TrialStatus::kReachedGoal);
  ASSERT_EQ(r.legs.size(), 2U);
  EXPECT_FALSE(r.legs[1].treeKept);
  ASSERT_TRUE(r.legs[1].planningTimeS.has_value());
  // FMT* needs about as long for the way back as for the way out.
  EXPECT_GE(*r.legs[1].planningTimeS, 0.5 * *r.legs[0].planningTimeS);
}

}  // namespace
}  // namespace rtplan
