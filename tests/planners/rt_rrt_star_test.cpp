// RT-RRT* (planners/rt_rrt_star): trials through runTrial, and the planner driven tick by tick
// for goal changes and obstacle blocking. Iteration budgets and fixed seeds only.
#include "rt_rrt_star/rt_rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rt_rrt_star/tree_index.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/rng.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using planners::GridTreeIndex;
using planners::RtRrtStar;
using ::testing::IsEmpty;

TrialConfig trialConfig(Experiment experiment, std::size_t samples, std::uint64_t seed,
                        const std::string& preset) {
  TrialConfig config;
  config.experiment = experiment;
  config.samples = samples;
  config.seed = seed;
  config.timeLimitS = 120.0;
  config.plannerParams = {{"preset", preset}};
  return config;
}

/// A planner built as runTrial would build it, for driving it tick by tick.
std::unique_ptr<RtRrtStar> makePlanner(const Scenario& scenario, std::size_t samples,
                                       const ParamOverrides& overrides, std::uint64_t seed = 1) {
  const PlanningProblem problem = planningProblem(scenario, samples);
  const PlannerEntry entry = RtRrtStar::entry();
  const ParamSet params = resolvePlannerParams(entry, scenario, overrides);
  std::unique_ptr<Planner> planner = entry.factory(problem, params, Rng(seed));
  return std::unique_ptr<RtRrtStar>(static_cast<RtRrtStar*>(planner.release()));
}

/// A robot without walls that moves at constant speed toward waypoints[0] and stops within
/// r/2 of it, like the trial's controller.
struct FakeRobot {
  Vec2 position;
  double speed = 2.0;
  double radius = 0.5;

  void step(const Plan& plan, double dt) {
    if (plan.waypoints.empty()) {
      return;
    }
    const Vec2 offset = plan.waypoints.front() - position;
    const double d = offset.norm();
    if (d > 0.5 * radius) {
      position += offset * (std::min(speed * dt, d) / d);
    }
  }
};

/// One tick of the scheduler: context, N_e iterations, plan, move, hand over.
const Plan& tick(RtRrtStar& planner, FakeRobot& robot, const Vec2& goal,
                 std::vector<ObstacleObservation> obstacles = {}) {
  PlannerContext context;
  context.goal = goal;
  context.obstacles = std::move(obstacles);
  planner.updateContext(context);
  for (int i = 0; i < 32; ++i) {
    planner.iterate();
  }
  const Plan& plan = testing::generate(planner);
  robot.step(plan, 0.02);
  planner.handOverRoot(robot.position);
  return plan;
}

ObstacleObservation discAt(const Vec2& center) { return {center, Vec2(0.0, 0.0), DiscShape{0.5}}; }

class RtRrtStarPresets : public ::testing::TestWithParam<std::string> {};

TEST_P(RtRrtStarPresets, ExperimentTwoOnTheMazeReachesTheGoal) {
  // 20 seeds for the default preset. The paper preset's kd-tree is ~3x slower in Debug builds,
  // so it runs 5 seeds here; 20 of 20 also reach the goal in a Release run (docs/rt-rrt-star.md).
  const Scenario maze = testing::scenario("maze");
  const std::uint64_t seeds = GetParam() == "rtfmt_baseline" ? 20 : 5;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const TrialRecord r = runTrial(maze, RtRrtStar::entry(),
                                   trialConfig(Experiment::kMoveAtOnce, 1500, seed, GetParam()))
                              .record;
    EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << "seed " << seed << ": " << r.failureReason;
    EXPECT_GE(r.executedCost, *maze.optimalCost - maze.goalTolerance - 1e-6) << "seed " << seed;
  }
}

TEST_P(RtRrtStarPresets, InvariantsHoldAfterEveryTickInExperimentThree) {
  const Scenario maze = testing::scenario("maze");
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    TrialConfig config = trialConfig(Experiment::kDynamic, 1000, seed, GetParam());
    config.timeLimitS = 15.0;
    std::int64_t checked = 0;
    const TrialRecord r = testing::runTicked(maze, RtRrtStar::entry(), config,
                                             [&checked, seed](const Planner& p, std::int64_t t) {
                                               ++checked;
                                               ASSERT_THAT(p.checkInvariants(), IsEmpty())
                                                   << "seed " << seed << ", tick " << t;
                                             })
                              .record;
    EXPECT_EQ(checked, r.ticks);
    EXPECT_GT(r.ticks, 100);
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, RtRrtStarPresets, ::testing::Values("paper", "rtfmt_baseline"),
                         [](const auto& paramInfo) { return paramInfo.param; });

TEST(RtRrtStar, GridAndKdTreeIndexBothSolveTheMaze) {
  const Scenario maze = testing::scenario("maze");
  for (const std::string index : {"grid", "kd_tree"}) {
    for (std::uint64_t seed = 1; seed <= 1; ++seed) {
      TrialConfig config = trialConfig(Experiment::kMoveAtOnce, 1500, seed, "rtfmt_baseline");
      config.plannerParams["spatial_index"] = index;
      const TrialResult result = runTrial(maze, RtRrtStar::entry(), config);
      EXPECT_EQ(result.record.status, TrialStatus::kReachedGoal) << index << ", seed " << seed;
      EXPECT_EQ(std::get<std::string>(result.record.params.at("spatial_index")), index);
    }
  }
}

TEST(RtRrtStar, SameSeedGivesTheSameRecordInExperimentThree) {
  const Scenario maze = testing::scenario("maze");
  const auto record = [&maze](std::uint64_t seed) {
    TrialConfig config = trialConfig(Experiment::kDynamic, 1000, seed, "rtfmt_baseline");
    config.timeLimitS = 20.0;
    return withoutCpuFields(toJson(runTrial(maze, RtRrtStar::entry(), config).record));
  };
  EXPECT_EQ(record(5), record(5));
  EXPECT_NE(record(5), record(6));
}

TEST(RtRrtStar, SampleBudgetCountsAttemptsThenOnlyRewires) {
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(maze, 300, {});
  FakeRobot robot{maze.start};
  std::size_t sizeAtBudget = 0;
  std::uint64_t checksAtBudget = 0;
  for (int t = 0; t < 40; ++t) {
    tick(*planner, robot, maze.goal);
    if (planner->attempts() == 300 && sizeAtBudget == 0) {
      sizeAtBudget = planner->treeSize();
      checksAtBudget = planner->counters().collisionChecks;
    }
  }
  EXPECT_EQ(planner->attempts(), 300U);  // iterations went on: 40 x 32 = 1280 > 300
  EXPECT_EQ(planner->counters().iterations, 40U * 32U);
  EXPECT_LE(planner->treeSize(), 300U + 2U);  // colliding attempts add nothing (+ root, goal)
  ASSERT_GT(sizeAtBudget, 0U);
  EXPECT_EQ(planner->treeSize(), sizeAtBudget);                    // no growth after the budget
  EXPECT_GT(planner->counters().collisionChecks, checksAtBudget);  // but rewiring continues
}

TEST(RtRrtStar, DensityControlLimitsGrowthInThePaperPreset) {
  const Scenario maze = testing::scenario("maze");
  auto paper = makePlanner(maze, 6000, {{"preset", "paper"}});
  auto baseline = makePlanner(maze, 6000, {{"preset", "rtfmt_baseline"}});
  FakeRobot a{maze.start};
  FakeRobot b{maze.start};
  for (int t = 0; t < 200; ++t) {
    tick(*paper, a, maze.goal);
    tick(*baseline, b, maze.goal);
  }
  EXPECT_LT(paper->treeSize(), baseline->treeSize());
}

TEST(RtRrtStar, NewGoalReusesTheTree) {
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(maze, 2000, {});
  FakeRobot robot{maze.start};
  const std::vector<Vec2> goals{maze.goal, Vec2(-12.0, -4.0), Vec2(12.0, -12.0)};
  std::size_t lastSize = planner->treeSize();
  for (const Vec2& goal : goals) {
    bool reached = false;
    for (int t = 0; t < 3000 && !reached; ++t) {
      const Plan& plan = tick(*planner, robot, goal);
      ASSERT_GE(planner->treeSize(), lastSize) << "the tree shrank";
      lastSize = planner->treeSize();
      ASSERT_NE(plan.status, PlanStatus::kFailed) << plan.failureReason;
      reached = (robot.position - goal).norm() < maze.goalTolerance;
    }
    EXPECT_TRUE(reached) << "goal (" << goal.x() << ", " << goal.y() << ")";
    EXPECT_THAT(planner->checkInvariants(), IsEmpty());
  }
}

TEST(RtRrtStar, BlockedNodesGetInfiniteCostAndRecover) {
  const Scenario maze = testing::scenario("maze");
  for (const std::string preset : {"paper", "rtfmt_baseline"}) {
    auto planner = makePlanner(maze, 1500, {{"preset", preset}});
    FakeRobot robot{maze.start};
    robot.speed = 0.0;  // keep the root at the start
    for (int t = 0; t < 60; ++t) {
      tick(*planner, robot, maze.goal);
    }
    // An obstacle in the first corridor, near the start: nodes within r_b of it block.
    const Vec2 obstacle(8.0, -11.0);
    tick(*planner, robot, maze.goal, {discAt(obstacle)});
    const TreeSnapshot tree = planner->tree();
    std::size_t blocked = 0;
    for (std::size_t i = 0; i < tree.positions.size(); ++i) {
      if (planner->isBlocked(i)) {
        ++blocked;
        EXPECT_LT((tree.positions[i] - obstacle).norm(), planner->blockingRadius());
        EXPECT_TRUE(std::isinf(tree.costs[i]));
        EXPECT_TRUE(std::isinf(planner->costOf(i)));
      }
    }
    EXPECT_GT(blocked, 3U) << preset;
    EXPECT_THAT(planner->checkInvariants(), IsEmpty()) << preset;
    // The obstacle leaves: every node is reachable again.
    tick(*planner, robot, maze.goal);
    const TreeSnapshot after = planner->tree();
    for (std::size_t i = 0; i < after.positions.size(); ++i) {
      EXPECT_FALSE(planner->isBlocked(i));
      EXPECT_TRUE(std::isfinite(after.costs[i])) << preset << ", node " << i;
      EXPECT_TRUE(std::isfinite(planner->costOf(i))) << preset << ", node " << i;
    }
    EXPECT_THAT(planner->checkInvariants(), IsEmpty()) << preset;
  }
}

TEST(RtRrtStar, RewiringRoutesAroundABlockedRegion) {
  // Nodes behind the obstacle are infinite at first; rewiring re-parents them around it.
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(maze, 1500, {{"preset", "paper"}});
  FakeRobot robot{maze.start};
  robot.speed = 0.0;
  for (int t = 0; t < 60; ++t) {
    tick(*planner, robot, maze.goal);
  }
  const std::vector<ObstacleObservation> obstacle{discAt(Vec2(9.0, -12.0))};
  PlannerContext context;
  context.goal = maze.goal;
  context.obstacles = obstacle;
  planner->updateContext(context);  // blocked, before any rewiring
  const auto infiniteUnblocked = [&planner]() {
    std::size_t count = 0;
    const TreeSnapshot tree = planner->tree();
    for (std::size_t i = 0; i < tree.positions.size(); ++i) {
      count += std::isinf(tree.costs[i]) && !planner->isBlocked(i) ? 1U : 0U;
    }
    return count;
  };
  const std::size_t before = infiniteUnblocked();
  for (int t = 0; t < 50; ++t) {
    tick(*planner, robot, maze.goal, obstacle);
  }
  EXPECT_GT(before, 0U);
  EXPECT_LT(infiniteUnblocked(), before / 4 + 1);
  EXPECT_THAT(planner->checkInvariants(), IsEmpty());
}

TEST(RtRrtStar, ABlockedRootBlocksTheWholeTreeAndItsFreeingFreesIt) {
  // exempt_root=false: the root's flag decides every cost in the tree, although the root's
  // own cost is never cached; the cache must notice both changes. A small tree, so that the
  // cache is updated subtree by subtree rather than all at once.
  const Scenario maze = testing::scenario("maze");
  for (const std::string preset : {"paper", "rtfmt_baseline"}) {
    auto planner = makePlanner(maze, 100, {{"preset", preset}, {"exempt_root", "false"}});
    FakeRobot robot{maze.start};
    robot.speed = 0.0;  // keep the root at the start
    for (int t = 0; t < 60; ++t) {
      tick(*planner, robot, maze.goal);
    }
    const Vec2 root = planner->tree().positions[planner->root()];
    tick(*planner, robot, maze.goal, {discAt(root)});
    ASSERT_TRUE(planner->isBlocked(planner->root())) << preset;
    for (std::size_t i = 0; i < planner->treeSize(); ++i) {
      ASSERT_TRUE(std::isinf(planner->costOf(i))) << preset << ", node " << i;
    }
    EXPECT_THAT(planner->checkInvariants(), IsEmpty()) << preset;
    tick(*planner, robot, maze.goal);
    ASSERT_FALSE(planner->isBlocked(planner->root())) << preset;
    for (std::size_t i = 0; i < planner->treeSize(); ++i) {
      ASSERT_TRUE(std::isfinite(planner->costOf(i))) << preset << ", node " << i;
    }
    EXPECT_THAT(planner->checkInvariants(), IsEmpty()) << preset;
  }
}

TEST(RtRrtStar, TheRootIsNeverBlocked) {
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(maze, 1500, {{"preset", "paper"}});
  FakeRobot robot{maze.start};
  for (int t = 0; t < 300; ++t) {
    // An obstacle sitting on the robot: everything around is blocked but the root.
    const Plan& plan = tick(*planner, robot, maze.goal, {discAt(robot.position)});
    ASSERT_FALSE(planner->isBlocked(planner->root())) << "tick " << t;
    ASSERT_EQ(planner->costOf(planner->root()), 0.0);
    ASSERT_FALSE(plan.waypoints.empty());
    ASSERT_THAT(planner->checkInvariants(), IsEmpty()) << "tick " << t;
  }
}

TEST(RtRrtStar, PlanStartsAtTheRootAndHandsOverToTheNextNode) {
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(maze, 1500, {});
  FakeRobot robot{maze.start};
  int handOvers = 0;
  for (int t = 0; t < 400; ++t) {
    const std::size_t rootBefore = planner->root();
    PlannerContext context;
    context.goal = maze.goal;
    planner->updateContext(context);
    for (int i = 0; i < 32; ++i) {
      planner->iterate();
    }
    const Plan plan = testing::generate(*planner);
    const TreeSnapshot tree = planner->tree();
    ASSERT_FALSE(plan.waypoints.empty());
    ASSERT_TRUE(plan.waypoints.front().isApprox(tree.positions[rootBefore]));
    robot.step(plan, 0.02);
    planner->handOverRoot(robot.position);
    if (planner->root() != rootBefore) {
      ++handOvers;
      ASSERT_GE(plan.waypoints.size(), 2U);
      EXPECT_TRUE(plan.waypoints[1].isApprox(tree.positions[planner->root()]));
      EXPECT_LT((robot.position - tree.positions[rootBefore]).norm(), maze.robot.radius);
    }
    ASSERT_THAT(planner->checkInvariants(), IsEmpty()) << "tick " << t;
  }
  EXPECT_GT(handOvers, 3);
}

TEST(RtRrtStar, SolvedOnlyOnceTheBudgetIsSpentAndAPathExists) {
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(maze, 1500, {});
  FakeRobot robot{maze.start};
  robot.speed = 0.0;
  bool sawComplete = false;
  for (int t = 0; t < 80; ++t) {
    const Plan& plan = tick(*planner, robot, maze.goal);
    const bool solved = plan.status == PlanStatus::kSolved;
    if (planner->attempts() < 1500) {
      EXPECT_FALSE(solved) << "tick " << t;
    }
    EXPECT_EQ(solved, planner->attempts() >= 1500 && reachesGoal(plan.status));
    sawComplete = sawComplete || solved;
    EXPECT_NE(plan.status, PlanStatus::kFailed);
  }
  EXPECT_TRUE(sawComplete);
}

TEST(RtRrtStar, ExperimentOneStyleWaitThenFollowStartsAtTheStart) {
  // The reference drivers hand the root over only in ticks where the robot may move
  // (rt-rrt-star.md 4.2, rt-fmt.md 3.13): wait without hand-over until the plan is complete,
  // then follow it. The complete plan starts at the start and ends at the goal.
  const Scenario wall = testing::scenario("wall");
  auto planner = makePlanner(wall, 1500, {});
  FakeRobot robot{wall.start};
  PlannerContext context;
  context.goal = wall.goal;
  Plan first;
  for (int t = 0; t < 200 && first.status != PlanStatus::kSolved; ++t) {
    planner->updateContext(context);
    for (int i = 0; i < 32; ++i) {
      planner->iterate();
    }
    first = testing::generate(*planner);
  }
  ASSERT_EQ(first.status, PlanStatus::kSolved);
  EXPECT_TRUE(first.waypoints.front().isApprox(wall.start));
  EXPECT_TRUE(first.waypoints.back().isApprox(wall.goal));
  EXPECT_GE(first.cost, *wall.optimalCost - 1e-6);
  for (std::size_t i = 1; i < first.waypoints.size(); ++i) {
    EXPECT_TRUE(
        wall.world->isSegmentFree(first.waypoints[i - 1], first.waypoints[i], wall.robot.radius));
  }
  bool reached = false;
  for (int t = 0; t < 3000 && !reached; ++t) {
    tick(*planner, robot, wall.goal);
    reached = (robot.position - wall.goal).norm() < wall.goalTolerance;
  }
  EXPECT_TRUE(reached);
}

TEST(RtRrtStar, FailsWhenTheBudgetIsSpentWithoutAPath) {
  const TrialRecord r = runTrial(testing::scenario("maze"), RtRrtStar::entry(),
                                 trialConfig(Experiment::kMoveAtOnce, 20, 1, "rtfmt_baseline"))
                            .record;
  EXPECT_EQ(r.status, TrialStatus::kPlannerFailed);
  EXPECT_EQ(r.failureReason, "sample budget spent without a path to the goal");
}

TEST(RtRrtStar, ParametersOverrideThePreset) {
  const PlannerEntry entry = RtRrtStar::entry();
  const auto resolved = [&entry](const ParamOverrides& overrides) {
    return planners::RtRrtStarParams::fromParamSet(
        ParamSet::resolve(entry.schema, overrides, "rt_rrt_star"));
  };
  const planners::RtRrtStarParams baseline = resolved({});
  EXPECT_EQ(baseline.preset, planners::RtRrtPreset::kRtfmtBaseline);
  EXPECT_EQ(baseline.spatialIndex, planners::RtRrtIndex::kGrid);
  EXPECT_FALSE(baseline.densityControl);
  EXPECT_DOUBLE_EQ(baseline.ellipseProbability, 0.40);
  const planners::RtRrtStarParams paper = resolved({{"preset", "paper"}});
  EXPECT_EQ(paper.spatialIndex, planners::RtRrtIndex::kKdTree);
  EXPECT_TRUE(paper.densityControl);
  EXPECT_TRUE(paper.markLeaves);
  EXPECT_DOUBLE_EQ(paper.ellipseProbability, 0.45);
  const planners::RtRrtStarParams mixed =
      resolved({{"preset", "paper"}, {"spatial_index", "grid"}, {"density_control", "off"}});
  EXPECT_EQ(mixed.spatialIndex, planners::RtRrtIndex::kGrid);
  EXPECT_FALSE(mixed.densityControl);
  EXPECT_TRUE(mixed.markLeaves);  // the rest still follows the preset

  const Scenario mine = testing::scenario("mine");
  EXPECT_DOUBLE_EQ(makePlanner(mine, 10, {})->blockingRadius(), 14.0);
  EXPECT_DOUBLE_EQ(makePlanner(mine, 10, {{"preset", "paper"}})->blockingRadius(), 4.5);
  EXPECT_DOUBLE_EQ(makePlanner(mine, 10, {{"blocking_radius", "3"}})->blockingRadius(), 3.0);
}

TEST(GridTreeIndex, WindowIsTheCellAndTheNearestPopulatedCellInEachDirection) {
  // 10 x 10 cells of 1 m.
  GridTreeIndex grid(Box{Vec2(0.0, 0.0), Vec2(10.0, 10.0)}, 1.0);
  grid.add(0, Vec2(5.5, 5.5));  // cell (row 5, col 5)
  grid.add(1, Vec2(8.5, 5.5));  // east, 3 cells away
  grid.add(2, Vec2(6.5, 5.5));  // east, 1 cell away: hides node 1 from cell (5, 5)
  grid.add(3, Vec2(2.5, 8.5));  // north-west quadrant
  EXPECT_EQ(grid.cellOf(Vec2(5.5, 5.5)), 55);
  std::vector<std::int32_t> cells;
  grid.window(55, cells);
  EXPECT_THAT(cells, ::testing::UnorderedElementsAre(55, 56, 82));
  // x_closest is searched in the window only: from (5.5, 5.5)'s cell, node 1 is invisible.
  GridTreeIndex::IdList near;
  grid.near(Vec2(5.5, 5.5), 100.0, near);
  EXPECT_THAT(near, ::testing::UnorderedElementsAre(0, 2, 3));
  // An empty cell still sees the nearest populated cells around it.
  // (row 0, col 9): every node is in its NW quadrant, where (5, 8) is the nearest cell.
  EXPECT_EQ(grid.closest(Vec2(9.5, 0.5)).value(), 1U);
  const planners::BlockRegion region = grid.blockRegion(Vec2(5.5, 5.5));
  EXPECT_TRUE(grid.inRegion(region, 2));
  EXPECT_FALSE(grid.inRegion(region, 1));
}

TEST(GridTreeIndex, SubCellsGiveWholeCellScanResultsWithAFractionOfTheScans) {
  // The same nodes into a grid of whole cells (1 sub-cell) and one of 4 x 4 sub-cells: every
  // query must give the same ids in the same order (the region scan: the same ids, in no
  // particular order); the sub-cells scan far fewer nodes.
  const Box bounds{Vec2(0.0, 0.0), Vec2(30.0, 30.0)};
  GridTreeIndex whole(bounds, 2.0, 1);
  GridTreeIndex sub(bounds, 2.0, 4);
  Rng rng(11);
  std::vector<Vec2> points;
  for (GridTreeIndex::Id id = 0; id < 40000; ++id) {  // ~180 per cell, as at 45 000 samples
    // Some nodes on the sub-cell lattice (boundaries, duplicates), a few outside the bounds.
    const Vec2 p = id % 7 == 0 ? Vec2(0.5 * static_cast<double>(rng.uniformInt(-1, 61)),
                                      0.5 * static_cast<double>(rng.uniformInt(0, 60)))
                               : Vec2(rng.uniform(0.0, 30.0), rng.uniform(0.0, 30.0));
    points.push_back(p);
    whole.add(id, p);
    sub.add(id, p);
  }
  GridTreeIndex::IdList a;
  GridTreeIndex::IdList b;
  for (int q = 0; q < 2000; ++q) {
    const Vec2 query = q % 3 == 0   ? points[static_cast<std::size_t>(rng.uniformInt(0, 39999))]
                       : q % 3 == 1 ? Vec2(0.5 * static_cast<double>(rng.uniformInt(-2, 62)),
                                           0.5 * static_cast<double>(rng.uniformInt(-2, 62)))
                                    : Vec2(rng.uniform(-1.0, 31.0), rng.uniform(-1.0, 31.0));
    const double radius =
        q % 5 == 0 ? 0.5 * static_cast<double>(rng.uniformInt(1, 6)) : rng.uniform(0.3, 2.5);
    ASSERT_EQ(whole.closest(query), sub.closest(query)) << "query " << q;
    whole.near(query, radius, a);
    sub.near(query, radius, b);
    ASSERT_EQ(a, b) << "query " << q;
    const planners::BlockRegion region = whole.blockRegion(query);
    ASSERT_EQ(region.cells, sub.blockRegion(query).cells);
    whole.nodesInRegion(region, query, radius, a);
    sub.nodesInRegion(region, query, radius, b);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << "query " << q;
    ASSERT_TRUE(std::adjacent_find(b.begin(), b.end()) == b.end()) << "query " << q;
  }
  // A closest-node tie between two cells of the window goes to the earlier window cell.
  GridTreeIndex tieWhole(bounds, 2.0, 1);
  GridTreeIndex tieSub(bounds, 2.0, 4);
  for (const Vec2& p : {Vec2(3.0, 1.0), Vec2(1.0, 1.0), Vec2(2.5, 1.0), Vec2(1.5, 1.0)}) {
    tieWhole.add(0, p);
    tieSub.add(0, p);
  }
  EXPECT_EQ(tieWhole.closest(Vec2(2.0, 1.0)), tieSub.closest(Vec2(2.0, 1.0)));
  // The work: at the RT-RRT* ball sizes (0.5 m) in dense cells, under a quarter of the nodes
  // scanned (sparse cells, <= 48 nodes, are scanned whole).
  const std::uint64_t wholeBefore = whole.pointsScanned();
  const std::uint64_t subBefore = sub.pointsScanned();
  for (int q = 0; q < 500; ++q) {
    const Vec2& p = points[static_cast<std::size_t>(q) * 71];
    whole.near(p, 0.5, a);
    sub.near(p, 0.5, b);
  }
  EXPECT_LT(4 * (sub.pointsScanned() - subBefore), whole.pointsScanned() - wholeBefore);
}

}  // namespace
}  // namespace rtplan
