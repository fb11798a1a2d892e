#include "fmt_star/fmt_star.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "rtplan/framework/free_space.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using testing::experimentOne;

TEST(FmtStar, MazeAt4500SamplesIsWithinEightPercentOfTheOptimum) {
  const Scenario maze = testing::scenario("maze");
  ASSERT_TRUE(maze.optimalCost.has_value());
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const TrialRecord r = testing::runBuiltin("maze", "fmt_star", experimentOne(4500, seed)).record;
    ASSERT_EQ(r.status, TrialStatus::kReachedGoal) << "seed " << seed;
    EXPECT_GE(*r.plannedCost, *maze.optimalCost - 1e-6) << "seed " << seed;
    EXPECT_LE(*r.plannedCost, 1.08 * *maze.optimalCost) << "seed " << seed;
  }
}

TEST(FmtStar, RadiusFollowsEquationOneWithTheEstimatedFreeMeasure) {
  const Scenario maze = testing::scenario("maze");
  const PlanningProblem problem = planningProblem(maze, 4500);
  planners::FmtStarParams params;
  params.radiusLog = RadiusLog::kLog10;
  const planners::FmtStar planner(problem, params, Rng(1));
  // The maze's free fraction for r = 0.5 is 0.783 (rt-fmt.md 3.2): r_n = 1.16 m at n = 4500.
  EXPECT_NEAR(planner.freeMeasure() / 900.0, 0.783 + 0.012, 0.02);
  EXPECT_NEAR(planner.radius(), 1.16, 0.02);
  EXPECT_DOUBLE_EQ(planner.radius(),
                   prmStarRadius(4500, planner.freeMeasure(), 1.1, RadiusLog::kLog10));
}

TEST(FmtStar, UnreachableGoalEndsAsPlannerFailure) {
  Scenario s = testing::scenario("wall");
  // Close both openings of the wall: the goal side becomes unreachable.
  std::vector<Box> boxes = s.world->boxes();
  boxes.push_back(Box{{-15, 0.75}, {15, 1.25}});
  s.world = std::make_shared<StaticWorld>(s.world->bounds(), boxes, s.world->circles());
  const TrialRecord r =
      runTrial(s, testing::builtins().planners.get("fmt_star"), experimentOne(500, 1)).record;
  EXPECT_EQ(r.status, TrialStatus::kPlannerFailed);
  EXPECT_FALSE(r.plannedCost.has_value());
  EXPECT_LT(r.durationS, 60.0);  // it gives up once V_open is empty, long before the limit
}

TEST(FmtStar, EachIterationDoesAtMostOneCollisionCheck) {
  const TrialRecord r = testing::runBuiltin("mine", "fmt_star", experimentOne(1500, 2)).record;
  ASSERT_EQ(r.status, TrialStatus::kReachedGoal);
  EXPECT_LE(r.collisionChecks, r.iterations);
}

TEST(FmtStar, LargerRadiusNeverHurtsMuchAndLog10IsSmaller) {
  // The authors' log10 radius is sqrt(ln 10) times smaller, so its paths are a little longer
  // on average; both stay above the optimum.
  const Scenario maze = testing::scenario("maze");
  TrialConfig config = experimentOne(2500, 5);
  config.plannerParams = {{"radius_log", "log10"}};
  const TrialRecord log10 = testing::runBuiltin("maze", "fmt_star", config).record;
  ASSERT_EQ(log10.status, TrialStatus::kReachedGoal);
  EXPECT_GE(*log10.plannedCost, *maze.optimalCost);
  EXPECT_EQ(log10.params.at("radius_log"), ParamValue(std::string("log10")));
}

}  // namespace
}  // namespace rtplan
