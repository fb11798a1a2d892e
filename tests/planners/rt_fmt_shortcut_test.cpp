// RT-FMT's shortcut switch (docs/rt-fmt-safe.md, "Shortcuts"): the robot drives straight to a
// farther path node when the way is clear of walls and of every sensed obstacle's blocking
// discs, and the root follows it along the path.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::IsEmpty;

/// A maze planner grown by hand (no robot motion) until its goal is in the tree; the robot
/// stands at the start, which is the root.
std::unique_ptr<planners::RtFmt> plannedMaze(const planners::RtFmtParams& params) {
  const Scenario maze = testing::scenario("maze");
  auto planner = std::make_unique<planners::RtFmt>(planningProblem(maze, 1500), params, Rng(4));
  PlannerContext context;
  context.goal = maze.goal;
  EXPECT_TRUE(testing::planUntilGlobalPath(*planner, context));
  return planner;
}

planners::RtFmtParams withShortcut(planners::Shortcut shortcut, double blockingRadius) {
  planners::RtFmtParams params;
  params.shortcut = shortcut;
  params.blockingRadius = blockingRadius;
  return params;
}

/// Shortcuts on, r_b per obstacle (blocking_margin beyond contact, no time check), and the
/// edge guard on or off: the hand-over's rules apply only with it on.
planners::RtFmtParams guardedShortcut(planners::EdgeGuard guard) {
  planners::RtFmtParams params = withShortcut(planners::Shortcut::kOn, 2.0);
  params.edgeGuard = guard;
  params.blockingRadiusRule = planners::BlockingRadiusRule::kObstacle;
  return params;
}

TEST(RtFmtShortcut, SteersPastTheNextNodeOnlyWhereNoBlockingDiscLies) {
  // Off, the robot steers to the root; on, the plan is the same but the robot steers to a
  // path node beyond the next one (the maze's start is open). A disc sensed on that straight
  // line, farther than r_b from every path node up to the target (so the path itself stays
  // free), must shorten the shortcut to one that keeps r_b from it.
  const Scenario maze = testing::scenario("maze");
  const auto off = plannedMaze(withShortcut(planners::Shortcut::kOff, 2.0));
  const std::vector<Vec2> path = off->currentPlan().waypoints;
  ASSERT_GE(path.size(), 4U);
  EXPECT_EQ(path.front(), maze.start);

  EXPECT_EQ(off->currentPlan().steerTo, 0U);

  const auto on = plannedMaze(withShortcut(planners::Shortcut::kOn, 2.0));
  EXPECT_EQ(on->currentPlan().waypoints, path);  // the same plan, from the root
  const std::size_t k = on->currentPlan().steerTo;
  ASSERT_LT(k, path.size());
  ASSERT_GE(k, 2U);
  const Vec2& target = path[k];

  // The disc: on the straight line, where it is farthest from the path's nodes up to k.
  Vec2 disc = maze.start;
  double roomy = 0.0;
  for (int step = 1; step < 20; ++step) {
    const Vec2 p = maze.start + (target - maze.start) * (step / 20.0);
    double nearestNode = kInf;
    for (std::size_t j = 0; j <= k; ++j) {
      nearestNode = std::min(nearestNode, (path[j] - p).norm());
    }
    if (nearestNode > roomy) {
      roomy = nearestNode;
      disc = p;
    }
  }
  ASSERT_GT(roomy, 0.05);
  const double rb = 0.9 * roomy;
  const auto guarded = plannedMaze(withShortcut(planners::Shortcut::kOn, rb));
  ASSERT_EQ(guarded->currentPlan().steerTo, k);  // the same tree and shortcut
  PlannerContext context;
  context.goal = maze.goal;
  context.obstacles = {ObstacleObservation{disc, Vec2::Zero(), DiscShape{0.01}}};
  guarded->updateContext(context);
  const Plan& plan = testing::generate(*guarded);
  ASSERT_EQ(plan.waypoints, path);  // no path node is within r_b of the disc
  EXPECT_LT(plan.steerTo, k);
  EXPECT_GE(distanceToSegment(disc, maze.start, plan.waypoints[plan.steerTo]), rb);
  EXPECT_THAT(guarded->checkInvariants(), IsEmpty());
}

TEST(RtFmtShortcut, TheRootMovesOnToThePathNodeNearestTheRobot) {
  // The robot stands beside the path's fourth node, far from the root: with shortcuts the
  // root is handed over along the path up to that node; without, it stays (the robot is not
  // within its radius of the root).
  for (const auto shortcut : {planners::Shortcut::kOff, planners::Shortcut::kOn}) {
    const auto planner = plannedMaze(withShortcut(shortcut, 2.0));
    const TreeSnapshot before = planner->tree();
    const Vec2 root = before.positions[static_cast<std::size_t>(before.root)];
    const auto off = plannedMaze(withShortcut(planners::Shortcut::kOff, 2.0));
    const std::vector<Vec2> path = off->currentPlan().waypoints;
    ASSERT_GE(path.size(), 5U);
    const Vec2 robot = path[3] + Vec2(0.01, 0.0);
    ASSERT_GT((robot - root).norm(), testing::scenario("maze").robot.radius);
    planner->handOverRoot(robot);
    const TreeSnapshot after = planner->tree();
    const Vec2 expected = shortcut == planners::Shortcut::kOn ? path[3] : root;
    EXPECT_EQ(after.positions[static_cast<std::size_t>(after.root)], expected)
        << enumName(planners::kShortcutNames, shortcut);
    EXPECT_THAT(planner->checkInvariants(), IsEmpty());
  }
}

TEST(RtFmtShortcut, HandsTheRootOnOnlyWhereTheWayThereKeepsTheEdgesClearance) {
  // The robot stands within its radius of the root, off the path's first edge, so the
  // authors' rule hands the root to the next node and the robot drives straight there. A disc
  // sensed beside that straight line (nearer to it than every edge between unblocked nodes
  // keeps, yet not so near that the edge guard's contact test fires, and outside r_b of every
  // path node, so the plan stays) must stop the hand-over with edge_guard=on: the robot then
  // waits at the root. With edge_guard=off it goes on (maze Experiment 3 at 500 samples, seed
  // 14305781001629085625 of the paper suite: the walker came on and the robot drove into it).
  const Scenario maze = testing::scenario("maze");
  const double robotRadius = maze.robot.radius;
  for (const auto guard : {planners::EdgeGuard::kOff, planners::EdgeGuard::kOn}) {
    const planners::RtFmtParams params = guardedShortcut(guard);
    const auto planner = plannedMaze(params);
    const std::vector<Vec2> path = planner->currentPlan().waypoints;
    ASSERT_GE(path.size(), 3U);
    const Vec2& root = path[0];
    const Vec2& next = path[1];
    const Vec2 along = (next - root).normalized();
    const Vec2 robot = root + 0.9 * robotRadius * Vec2(-along.y(), along.x());

    const double discRadius = 0.01;
    const double clear = robotRadius + discRadius + params.blockingMargin;
    const double rb = std::hypot(clear, 0.5 * planner->radius());
    // Search a disc position that meets every condition above.
    std::optional<Vec2> disc;
    for (int i = -80; i <= 80 && !disc; ++i) {
      for (int j = -80; j <= 80 && !disc; ++j) {
        const Vec2 p = robot + Vec2(0.05 * i, 0.05 * j);
        const double line = distanceToSegment(p, robot, next);
        const bool pathFree = std::all_of(
            path.begin(), path.end(), [&](const Vec2& n) { return (n - p).norm() > rb + 0.02; });
        if (pathFree && line > robotRadius + discRadius + 0.05 && line < clear - 0.02 &&
            (p - robot).norm() > line + 0.05) {
          disc = p;
        }
      }
    }
    ASSERT_TRUE(disc.has_value());
    PlannerContext context;
    context.goal = maze.goal;
    context.obstacles = {ObstacleObservation{*disc, Vec2::Zero(), DiscShape{discRadius}}};
    planner->updateContext(context);
    ASSERT_EQ(testing::generate(*planner).waypoints, path);  // the plan is unchanged

    planner->handOverRoot(robot);
    const TreeSnapshot after = planner->tree();
    const Vec2 expected = guard == planners::EdgeGuard::kOn ? root : next;
    EXPECT_EQ(after.positions[static_cast<std::size_t>(after.root)], expected)
        << enumName(planners::kEdgeGuardNames, guard);
    EXPECT_THAT(planner->checkInvariants(), IsEmpty());
  }
}

TEST(RtFmtShortcut, GivesUpTheWayToTheRootWhenAnObstacleComesOntoIt) {
  // The root is handed to the next node while the robot is near the start; then a disc is
  // sensed on the robot's straight way to that root. With edge_guard=on the root goes back to
  // the start (the robot backs off); with edge_guard=off the robot keeps driving at it.
  const Scenario maze = testing::scenario("maze");
  for (const auto guard : {planners::EdgeGuard::kOff, planners::EdgeGuard::kOn}) {
    planners::RtFmtParams params = guardedShortcut(guard);
    params.rootBlocking = planners::RootBlocking::kExempt;
    const auto planner = plannedMaze(params);
    const std::vector<Vec2> path = planner->currentPlan().waypoints;
    ASSERT_GE(path.size(), 3U);
    const Vec2& start = path[0];
    const Vec2& next = path[1];
    ASSERT_GT((next - start).norm(), 0.8);
    const Vec2 robot = start + 0.2 * (next - start).normalized();
    planner->handOverRoot(robot);
    TreeSnapshot tree = planner->tree();
    ASSERT_EQ(tree.positions[static_cast<std::size_t>(tree.root)], next);

    PlannerContext context;
    context.goal = maze.goal;
    context.obstacles = {ObstacleObservation{0.5 * (robot + next), Vec2::Zero(), DiscShape{0.01}}};
    planner->updateContext(context);
    planner->handOverRoot(robot);
    tree = planner->tree();
    const Vec2 expected = guard == planners::EdgeGuard::kOn ? start : next;
    EXPECT_EQ(tree.positions[static_cast<std::size_t>(tree.root)], expected)
        << enumName(planners::kEdgeGuardNames, guard);
    EXPECT_THAT(planner->checkInvariants(), IsEmpty());
  }
}

TEST(RtFmtShortcut, DrivesAShorterWayAndTouchesTheWallsLess) {
  // Maze Experiment 2 (static walls only), the safe preset with and without shortcuts. Without,
  // the robot takes the next node over from up to its radius away and drives straight at it,
  // which can graze a wall's end; with, it hands the root on only to a node it can drive to
  // straight (docs/rt-fmt-safe.md, "Shortcuts": 31 contacts and 9 in this trial).
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  config.samples = 1500;
  config.seed = 3;
  TrialRecord records[2];
  for (const bool shortcut : {false, true}) {
    config.plannerParams = {{"preset", "safe"}, {"shortcut", shortcut ? "on" : "off"}};
    const TrialResult result =
        testing::runTicked(testing::scenario("maze"), testing::builtins().planners.get("rt_fmt"),
                           config, [&](const Planner& planner, std::int64_t tick) {
                             ASSERT_THAT(planner.checkInvariants(), IsEmpty()) << "tick " << tick;
                           });
    EXPECT_EQ(result.record.status, TrialStatus::kReachedGoal) << shortcut;
    records[shortcut ? 1 : 0] = result.record;
  }
  EXPECT_LT(records[1].executedCost, records[0].executedCost);
  EXPECT_LT(records[1].staticContacts, records[0].staticContacts);
}

}  // namespace
}  // namespace rtplan
