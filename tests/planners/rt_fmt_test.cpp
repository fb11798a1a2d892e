#include "rt_fmt/rt_fmt.hpp"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rt_fmt/node_grid.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

TEST(RtFmt, InvariantsHoldAfterEveryTickWithMovingObstacles) {
  for (const char* scene : {"maze", "wall"}) {
    TrialConfig config;
    config.experiment = Experiment::kDynamic;
    config.samples = 800;
    config.seed = 2;
    std::int64_t checked = 0;
    const TrialRecord r = testing::runTicked(testing::scenario(scene),
                                             testing::builtins().planners.get("rt_fmt"), config,
                                             [&](const Planner& planner, std::int64_t tick) {
                                               ++checked;
                                               ASSERT_THAT(planner.checkInvariants(), IsEmpty())
                                                   << scene << " tick " << tick;
                                             })
                              .record;
    EXPECT_EQ(checked, r.ticks);
    EXPECT_GT(r.ticks, 100);
  }
}

TEST(RtFmt, BlockingAndUnblockingANodeRestoresItsCost) {
  const Scenario maze = testing::scenario("maze");
  planners::RtFmt planner(planningProblem(maze, 1500), planners::RtFmtParams{}, Rng(4));
  PlannerContext context;
  context.goal = maze.goal;
  ASSERT_TRUE(testing::planUntilGlobalPath(planner, context));
  const TreeSnapshot before = planner.tree();
  const double goalCost = planner.costNear(maze.goal);
  ASSERT_TRUE(std::isfinite(goalCost));

  // An obstacle on the global path, two thirds of the way: the goal's branch is blocked.
  const std::vector<Vec2> path = planner.currentPlan().waypoints;
  context.obstacles = {ObstacleObservation{path[2 * path.size() / 3], Vec2::Zero(), DiscShape{}}};
  planner.updateContext(context);
  EXPECT_THAT(planner.checkInvariants(), IsEmpty());
  EXPECT_GT(planner.blockedCount(), 0U);
  EXPECT_TRUE(std::isinf(planner.costNear(maze.goal)));

  context.obstacles.clear();
  planner.updateContext(context);
  EXPECT_THAT(planner.checkInvariants(), IsEmpty());
  EXPECT_EQ(planner.blockedCount(), 0U);
  EXPECT_DOUBLE_EQ(planner.costNear(maze.goal), goalCost);
  const TreeSnapshot after = planner.tree();
  ASSERT_EQ(after.costs.size(), before.costs.size());
  for (std::size_t i = 0; i < after.costs.size(); ++i) {
    EXPECT_DOUBLE_EQ(after.costs[i], before.costs[i]) << "node " << i;
  }
}

TEST(RtFmt, RewiringRoutesAroundABlockedNode) {
  const Scenario maze = testing::scenario("maze");
  planners::RtFmt planner(planningProblem(maze, 1500), planners::RtFmtParams{}, Rng(5));
  PlannerContext context;
  context.goal = maze.goal;
  ASSERT_TRUE(testing::planUntilGlobalPath(planner, context));
  // Block a node in the middle of a wide corridor: the tree routes around it in Q_o steps.
  const std::vector<Vec2> path = planner.currentPlan().waypoints;
  const Vec2& obstacle = path[path.size() / 2];
  context.obstacles = {ObstacleObservation{obstacle, Vec2::Zero(), DiscShape{}}};
  for (int tick = 0; tick < 200; ++tick) {
    planner.updateContext(context);
    for (int i = 0; i < 32; ++i) {
      planner.iterate();
    }
  }
  EXPECT_THAT(planner.checkInvariants(), IsEmpty());
  EXPECT_TRUE(std::isfinite(planner.costNear(maze.goal)));
  // The repaired global path keeps r_b away from the obstacle.
  for (const Vec2& p : testing::generate(planner).waypoints) {
    EXPECT_GE((p - obstacle).norm(), maze.blockingRadius);
  }
}

/// Drives a robot by hand (the scheduler's steering rule) until it is near `goal`.
int driveTo(planners::RtFmt& planner, Vec2& robot, const Vec2& goal, const Scenario& s) {
  for (int tick = 0; tick < 20000; ++tick) {
    PlannerContext context;
    context.goal = goal;
    planner.updateContext(context);
    for (int i = 0; i < 32; ++i) {
      planner.iterate();
    }
    const Plan& plan = testing::generate(planner);
    if (!plan.waypoints.empty()) {
      const Vec2 offset = plan.waypoints.front() - robot;
      const double d = offset.norm();
      if (d > 0.5 * s.robot.radius) {
        robot += offset * std::min(1.0, s.robot.speed * 0.02 / d);
      }
    }
    planner.handOverRoot(robot);
    if ((robot - goal).norm() < s.goalTolerance) {
      return tick;
    }
  }
  return -1;
}

TEST(RtFmt, ANewGoalIsReachedWithTheSameTree) {
  const Scenario maze = testing::scenario("maze");
  planners::RtFmt planner(planningProblem(maze, 1500), planners::RtFmtParams{}, Rng(6));
  Vec2 robot = maze.start;
  ASSERT_GE(driveTo(planner, robot, maze.goal, maze), 0);
  const std::size_t nodes = planner.nodeCount();
  const std::size_t treeSize = planner.treeSize();
  // Back to the start corridor: one new goal node, no resampling, no tree reset.
  const Vec2 second(-12.0, -11.0);
  ASSERT_GE(driveTo(planner, robot, second, maze), 0);
  EXPECT_EQ(planner.nodeCount(), nodes + 1);
  EXPECT_GE(planner.treeSize(), treeSize);
  EXPECT_THAT(planner.checkInvariants(), IsEmpty());
}

/// The wall scene with a parked obstacle on the goal whose r_b covers every neighbour of the
/// goal: the goal can never join the tree, and the closed nodes next to it are recorded for
/// reopening again and again (rt-fmt.md 3.7).
Scenario reopenTrap() {
  Scenario s = testing::scenario("wall");
  s.blockingRadius = 5.0;
  s.sensingRange = 100.0;
  DynamicObstacleSpec parked;
  parked.name = "parked";
  parked.start = s.goal;
  parked.motion = WaypointMotion{0.0, {s.goal}, false};
  s.dynamicObstacles = {parked};
  return s;
}

TEST(RtFmt, ReopenGuardEndsTheEndlessReopenCycle) {
  const Scenario trap = reopenTrap();
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 1000;
  config.timeLimitS = 120.0;
  const TrialRecord guarded = runTrial(trap, planners::RtFmt::entry(), config).record;
  EXPECT_EQ(guarded.status, TrialStatus::kPlannerFailed);
  EXPECT_THAT(guarded.failureReason, HasSubstr("reopen cycle"));
  EXPECT_LT(guarded.durationS, 60.0);

  // Without the guard (the authors' code) the same trial never ends by itself.
  config.plannerParams = {{"reopen_guard_passes", "0"}};
  config.timeLimitS = 2.0 * guarded.durationS;
  const TrialRecord unguarded = runTrial(trap, planners::RtFmt::entry(), config).record;
  EXPECT_EQ(unguarded.status, TrialStatus::kTimeout);

  // reopen_guard_moving=wait keeps reopening only while a sensed obstacle moves: the trap's
  // obstacle is parked, so the guard still ends the trial.
  config.plannerParams = {{"reopen_guard_moving", "wait"}};
  config.timeLimitS = 120.0;
  const TrialRecord waiting = runTrial(trap, planners::RtFmt::entry(), config).record;
  EXPECT_EQ(waiting.status, TrialStatus::kPlannerFailed);
  EXPECT_THAT(waiting.failureReason, HasSubstr("reopen cycle"));
}

TEST(RtFmt, ReopenGuardWaitsWhileAMovingObstacleCutsTheGoalOff) {
  // narrow_passage, safe preset: the shuttle in the corridor cuts the goal off for a while.
  // With the guard's plain rule the trial ends as planner_failed; with wait (the safe
  // preset's value) the robot gets through (docs/hard-cases.md, suite repetition 6). The safe
  // preset as it was then: the scene's r_b, no time_check and no shortcuts, under which this
  // trial meets the cut-off.
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 4500;
  config.seed = 6621945103490291378ULL;
  const ParamOverrides before = {{"preset", "safe"},    {"blocking_radius_rule", "scene"},
                                 {"time_check", "off"}, {"shortcut", "off"},
                                 {"evasion", "on"},     {"root_hand_back", "allow"}};
  config.plannerParams = before;
  config.plannerParams["reopen_guard_moving"] = "fail";
  const TrialRecord failing = testing::runBuiltin("narrow_passage", "rt_fmt", config).record;
  EXPECT_EQ(failing.status, TrialStatus::kPlannerFailed);
  EXPECT_THAT(failing.failureReason, HasSubstr("reopen cycle"));
  config.plannerParams = before;
  const TrialRecord waiting = testing::runBuiltin("narrow_passage", "rt_fmt", config).record;
  EXPECT_EQ(waiting.status, TrialStatus::kReachedGoal);
}

TEST(RtFmt, PresetsChooseTheSwitchesAndExplicitValuesWin) {
  const auto resolve = [](const ParamOverrides& overrides) {
    return planners::RtFmtParams::fromParamSet(
        ParamSet::resolve(planners::RtFmtParams::schema(), overrides, "rt_fmt"));
  };
  const planners::RtFmtParams code = resolve({});
  EXPECT_EQ(code.radiusLog, RadiusLog::kLog10);
  EXPECT_EQ(code.innerOrder, planners::InnerOrder::kObstaclesExpandRoot);
  EXPECT_EQ(code.localPath, planners::LocalPath::kGreedyDescent);
  const planners::RtFmtParams paper = resolve({{"preset", "paper"}});
  EXPECT_EQ(paper.radiusLog, RadiusLog::kNatural);
  EXPECT_EQ(paper.innerOrder, planners::InnerOrder::kExpandObstaclesRoot);
  EXPECT_EQ(paper.localPath, planners::LocalPath::kArgminCostToGo);
  EXPECT_EQ(paper.reopenRule, planners::ReopenRule::kWhileBlocked);
  const planners::RtFmtParams mixed = resolve({{"preset", "paper"}, {"radius_log", "log10"}});
  EXPECT_EQ(mixed.radiusLog, RadiusLog::kLog10);
  // The safe preset's own values (docs/rt-fmt-safe.md), and the code's elsewhere.
  const planners::RtFmtParams safe = resolve({{"preset", "safe"}});
  EXPECT_EQ(safe.rootHandBack, planners::RootHandBack::kGlobalPathOnly);
  EXPECT_EQ(safe.evasion, planners::Evasion::kNeighbors);
  EXPECT_EQ(code.rootHandBack, planners::RootHandBack::kAllow);
  EXPECT_EQ(paper.rootHandBack, planners::RootHandBack::kAllow);
  EXPECT_EQ(code.evasion, planners::Evasion::kOff);
  EXPECT_EQ(resolve({{"preset", "safe"}, {"root_hand_back", "allow"}}).rootHandBack,
            planners::RootHandBack::kAllow);
}

TEST(RtFmt, TheRecordStatesTheResolvedSwitches) {
  TrialConfig config;
  config.samples = 300;
  config.plannerParams = {{"preset", "paper"}};
  const TrialRecord r = testing::runBuiltin("wall", "rt_fmt", config).record;
  EXPECT_EQ(r.params.at("radius_log"), ParamValue(std::string("auto")));
  const auto resolved = std::find(r.resolved.begin(), r.resolved.end(),
                                  std::make_pair(std::string("radius_log"), std::string("ln")));
  EXPECT_NE(resolved, r.resolved.end());
}

TEST(RtFmt, RadiusIsTheAuthorsLog10RadiusByDefault) {
  const Scenario maze = testing::scenario("maze");
  const planners::RtFmt planner(planningProblem(maze, 4500), planners::RtFmtParams{}, Rng(1));
  EXPECT_NEAR(planner.radius(), 1.16, 0.02);  // rt-fmt.md 3.2
}

TEST(RtFmt, PaperPresetAlsoReachesTheGoal) {
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  config.samples = 1500;
  config.seed = 3;
  config.plannerParams = {{"preset", "paper"}};
  const TrialRecord r = testing::runTicked(testing::scenario("maze"),
                                           testing::builtins().planners.get("rt_fmt"), config,
                                           [](const Planner& planner, std::int64_t tick) {
                                             if (tick % 25 == 0) {
                                               ASSERT_THAT(planner.checkInvariants(), IsEmpty())
                                                   << "tick " << tick;
                                             }
                                           })
                            .record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal);
}

TEST(RtFmt, ARootChangeRecomputesNoCostUntilOneIsRead) {
  // The code recomputes every cost-to-come when the root changes (O(|T|)); here the costs
  // are recomputed from the parent chain when read. A root change itself does no cost work,
  // and the costs read afterwards are still bit for bit the sums along the new root paths
  // (checkInvariants compares every one with a fresh sum).
  const Scenario maze = testing::scenario("maze");
  planners::RtFmt planner(planningProblem(maze, 1500), planners::RtFmtParams{}, Rng(4));
  PlannerContext context;
  context.goal = maze.goal;
  ASSERT_TRUE(testing::planUntilGlobalPath(planner, context));
  ASSERT_GT(planner.treeSize(), 1000U);
  const Plan& plan = testing::generate(planner);
  ASSERT_GE(plan.waypoints.size(), 2U);
  const std::uint64_t before = planner.counters().nodeUpdates;
  planner.handOverRoot(plan.waypoints.front());
  EXPECT_EQ(planner.rootChanges(), 1U);
  EXPECT_EQ(planner.counters().nodeUpdates, before);
  EXPECT_THAT(planner.checkInvariants(), IsEmpty());
  EXPECT_GT(planner.counters().nodeUpdates, before + 1000U) << "checkInvariants read every cost";
  EXPECT_EQ(planner.costNear(plan.waypoints[1]), 0.0) << "the new root";
}

/// Counts root hand-backs (the root returning to the root before it) made on local paths
/// during a maze trial of Experiment 3 (seed 1 with `allow`: 1703 of 1975 root changes).
std::uint64_t localPathHandBacks(const std::string& rootHandBack) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 45000;  // the bounce is rare below ~10^4 samples (none at 12 000, seed 1)
  config.seed = 1;
  config.plannerParams["root_hand_back"] = rootHandBack;
  std::uint64_t seen = 0;
  std::uint64_t onLocalPaths = 0;
  testing::runTicked(
      testing::scenario("maze"), testing::builtins().planners.get("rt_fmt"), config,
      [&](const Planner& planner, std::int64_t) {
        const auto& rtFmt = dynamic_cast<const planners::RtFmt&>(planner);
        if (rtFmt.rootHandBacks() > seen && !reachesGoal(planner.currentPlan().status)) {
          onLocalPaths += rtFmt.rootHandBacks() - seen;
        }
        seen = rtFmt.rootHandBacks();
      });
  return onLocalPaths;
}

TEST(RtFmt, RootHandBackGlobalPathOnlyKeepsLocalPathsFromHandingTheRootBack) {
  EXPECT_GT(localPathHandBacks("allow"), 0U) << "the code's behaviour bounces the root";
  EXPECT_EQ(localPathHandBacks("global_path_only"), 0U);
}

TEST(RtFmtNodeGrid, FindsExactlyThePointsStrictlyWithinTheRadius) {
  // The oracle: a brute-force scan with the shared index's test (squared distance < r^2).
  Rng rng(7);
  constexpr int kPoints = 3000;
  std::vector<Vec2> points;
  points.reserve(kPoints + 2);  // and the two points added below
  for (int i = 0; i < kPoints; ++i) {
    points.emplace_back(rng.uniform(-5.0, 25.0), rng.uniform(0.0, 10.0));
  }
  const Vec2 onBoundary = points[10] + Vec2(0.5, 0.0);  // exactly on a query's boundary below
  points.push_back(onBoundary);
  planners::NodeGrid grid;
  grid.build(points, 0.7);
  grid.add(static_cast<std::uint32_t>(points.size()), Vec2(3.0, 3.0));  // a later goal
  points.emplace_back(3.0, 3.0);
  for (int q = 0; q < 200; ++q) {
    const Vec2 centre =
        q == 0 ? points[10] : Vec2(rng.uniform(-8.0, 28.0), rng.uniform(-3.0, 13.0));
    const double r = q == 0 ? 0.5 : rng.uniform(0.05, 3.0);
    std::vector<std::uint32_t> found;
    grid.appendWithin(centre, r, found);
    std::sort(found.begin(), found.end());
    std::vector<std::uint32_t> expected;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec2 d = centre - points[i];
      if (d.x() * d.x() + d.y() * d.y() < r * r) {
        expected.push_back(static_cast<std::uint32_t>(i));
      }
    }
    ASSERT_EQ(found, expected) << "query " << q;
  }
}

}  // namespace
}  // namespace rtplan
