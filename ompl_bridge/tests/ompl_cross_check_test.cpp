// Cross-checks of rtplan's FMT* and RRT* against OMPL's, on the maze at 4500 samples over
// seeds 1..10 (docs/ompl.md, "Cross-checks"): the same radius or neighbourhood rule on both
// sides, each side its own samples; the mean planned costs (to the goal point: the bridge
// appends the goal to OMPL's path, which ends anywhere in the goal disc) agree within 1 %.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "register.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan::ompl_bridge {
namespace {

struct Mean {
  double cost = 0.0;
  int solved = 0;
};

Mean meanPlannedCost(const PlannerEntry& entry, const ParamOverrides& params) {
  const Scenario maze = testing::scenario("maze");
  Mean mean;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    TrialConfig c;
    c.samples = 4500;
    c.seed = seed;
    c.plannerParams = params;
    c.timeLimitS = 30.0;  // Experiment 1: the planned cost is known once planning is done
    const TrialRecord r = runTrial(maze, entry, c).record;
    if (r.plannedCost) {
      mean.cost += *r.plannedCost;
      ++mean.solved;
    }
  }
  mean.cost /= std::max(mean.solved, 1);
  return mean;
}

/// The two means in the test's log (docs/ompl.md quotes them).
void report(const Mean& ours, const Mean& theirs) {
  std::printf("rtplan mean planned cost %.4f, OMPL %.4f, ratio %.4f\n", ours.cost, theirs.cost,
              theirs.cost / ours.cost);
}

TEST(OmplCrossCheck, FmtStarAndOmplFmtWithTheSameRadiusRule) {
  const Registries builtins = makeBuiltinRegistries();
  const Mean ours = meanPlannedCost(builtins.planners.get("fmt_star"), {});
  // OMPL's FMT radius is 2 (1/d)^(1/d) (mu/zeta_d)^(1/d) (log n / n)^(1/d) times its
  // multiplier; rtplan's eq. (1) has the PRM* constant 2 (1 + 1/d)^(1/d): in 2-D the
  // multiplier sqrt(3) gamma_s gives the same r_n. r-disc mode, no extension, the same mu
  // estimate (rtplan_free_space_volume 0: rejection sampling, Wald upper bound).
  const Mean theirs = meanPlannedCost(
      plannerEntry("ompl.FMT"), {{"use_k_nearest", "false"},
                                 {"extended_fmt", "false"},
                                 {"radius_multiplier", std::to_string(1.1 * std::sqrt(3.0))}});
  ASSERT_EQ(ours.solved, 10);
  ASSERT_EQ(theirs.solved, 10);
  report(ours, theirs);
  EXPECT_NEAR(theirs.cost / ours.cost, 1.0, 0.01) << ours.cost << " vs " << theirs.cost;
}

TEST(OmplCrossCheck, RrtStarAndOmplRrtStarWithTheSameNeighbourhoodRule) {
  const Registries builtins = makeBuiltinRegistries();
  // Both: the r-disc of OMPL's r_rrt with rewire factor 1.1, range 0.2 x the bounds'
  // diagonal, goal bias 0.05, 4500 iterations.
  const Mean ours = meanPlannedCost(builtins.planners.get("rrt_star"), {});
  const Mean theirs = meanPlannedCost(plannerEntry("ompl.RRTstar"), {{"use_k_nearest", "false"}});
  ASSERT_EQ(ours.solved, 10);
  ASSERT_EQ(theirs.solved, 10);
  report(ours, theirs);
  EXPECT_NEAR(theirs.cost / ours.cost, 1.0, 0.01) << ours.cost << " vs " << theirs.cost;
}

}  // namespace
}  // namespace rtplan::ompl_bridge
