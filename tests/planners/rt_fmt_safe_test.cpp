// RT-FMT's blocking_shape and predictive_blocking switches on a hand-placed obstacle, and the
// safe preset (docs/rt-fmt.md, "Blocking shape" and "Safe preset") over a maze Experiment 3
// trial with the planner invariants checked after every tick.
#include <algorithm>
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::IsEmpty;

/// A maze tree with the goal in it (ticked by hand, no robot motion), and its global path.
struct PlannedMaze {
  Scenario maze = testing::scenario("maze");
  std::unique_ptr<planners::RtFmt> planner;
  std::vector<Vec2> path;

  explicit PlannedMaze(const planners::RtFmtParams& params) {
    planner = std::make_unique<planners::RtFmt>(planningProblem(maze, 1500), params, Rng(4));
    PlannerContext context;
    context.goal = maze.goal;
    EXPECT_TRUE(testing::planUntilGlobalPath(*planner, context));
    path = planner->currentPlan().waypoints;
  }

  void sense(const ObstacleObservation& obstacle) {
    PlannerContext context;
    context.goal = maze.goal;
    context.obstacles = {obstacle};
    planner->updateContext(context);
  }
};

planners::RtFmtParams withShape(planners::BlockingShape shape) {
  planners::RtFmtParams params;
  params.blockingShape = shape;
  return params;
}

TEST(RtFmtBlockingShape, ABoxBlocksANodeInsideItsFootprintOnlyUnderFootprint) {
  // A 6 m x 0.5 m box whose centre is 2.5 m (> r_b = 2 m) from a node of the global path
  // that lies inside the box: the code's centre rule misses the node, the footprint rule
  // blocks it.
  for (const auto shape : {planners::BlockingShape::kCenter, planners::BlockingShape::kFootprint}) {
    PlannedMaze m(withShape(shape));
    ASSERT_GE(m.path.size(), 4U);
    const Vec2 node = m.path[m.path.size() / 2];
    const ObstacleObservation box{node + Vec2(2.5, 0.0), Vec2::Zero(), BoxShape{{6.0, 0.5}}};
    m.sense(box);
    EXPECT_THAT(m.planner->checkInvariants(), IsEmpty());
    EXPECT_EQ(m.planner->obstructedNear(node), shape == planners::BlockingShape::kFootprint)
        << enumName(planners::kBlockingShapeNames, shape);
  }
}

TEST(RtFmtPredictiveBlocking, BlocksTheObstaclesPredictedTrackButNotBehindIt) {
  for (const auto predictive :
       {planners::PredictiveBlocking::kOff, planners::PredictiveBlocking::kOn}) {
    planners::RtFmtParams params;
    params.predictiveBlocking = predictive;
    params.predictionHorizonS = 2.0;
    PlannedMaze m(params);
    ASSERT_GE(m.path.size(), 4U);
    // Two path nodes at least 7 m apart: the obstacle starts 3 m ahead of `behind`, heading
    // for `ahead`, and reaches it at t = H.
    const Vec2 behind = m.path[1];
    const auto far = std::find_if(m.path.begin(), m.path.end(),
                                  [&](const Vec2& p) { return (p - behind).norm() > 7.0; });
    ASSERT_NE(far, m.path.end());
    const Vec2 ahead = *far;
    const Vec2 heading = (ahead - behind).normalized();
    const Vec2 start = behind + 3.0 * heading;
    const Vec2 velocity = (ahead - start) / params.predictionHorizonS;
    m.sense(ObstacleObservation{start, velocity, DiscShape{0.5}});
    EXPECT_THAT(m.planner->checkInvariants(), IsEmpty());
    const bool on = predictive == planners::PredictiveBlocking::kOn;
    EXPECT_EQ(m.planner->obstructedNear(ahead), on);  // on the predicted track, > r_b away now
    EXPECT_FALSE(m.planner->obstructedNear(behind));  // 3 m behind: never on the track
    const Vec2 midway = 0.5 * (start + ahead);
    if ((midway - start).norm() > params.blockingRadius) {
      EXPECT_EQ(m.planner->obstructedNear(midway), on);
    }
  }
}

TEST(RtFmtErraticReach, AWalkerThatKeepsItsHeadingGetsMoreRoomThanOneThatJitters) {
  // Two unpredicted walkers at the same place, 100 contexts each: one keeps its velocity, the
  // other reverses it every context. With erratic_reach_s = 1 s the steady one's mean speed
  // (1 m/s) widens its clearance by 1 m, the jittering one's (about 0.02 m/s) by almost
  // nothing; a node at the clearance of a 0.7 m margin is obstructed by the first only.
  for (const bool steady : {true, false}) {
    planners::RtFmtParams params;
    params.blockingRadiusRule = planners::BlockingRadiusRule::kObstacle;
    params.timeCheck = planners::TimeCheck::kOn;
    params.predictableAfter = 1000000;  // neither becomes predictable
    params.erraticMargin = 0.2;
    params.erraticReachS = 1.0;
    params.mobilityContexts = 25;
    PlannedMaze m(params);
    ASSERT_GE(m.path.size(), 4U);
    const Vec2 node = m.path[m.path.size() / 2];
    const double clear = m.maze.robot.radius + 0.5 + 0.7;
    const Vec2 centre = node + Vec2(0.0, std::hypot(clear, 0.5 * m.planner->radius()));
    for (int k = 0; k < 100; ++k) {
      const double sign = steady || k % 2 == 0 ? 1.0 : -1.0;
      m.sense(ObstacleObservation{centre, Vec2(sign, 0.0), DiscShape{0.5}});
    }
    EXPECT_THAT(m.planner->checkInvariants(), IsEmpty());
    EXPECT_EQ(m.planner->obstructedNear(node), steady) << (steady ? "steady" : "jittering");
  }
}

TEST(RtFmtEdgeGuard, ChecksTheSegmentFromTheRobotAsWellAsTheTreesEdge) {
  // The robot stands 0.6 m beside the root (not yet close enough to take it over) and a disc
  // sits 0.9 m from the middle of the first edge, on the robot's side: the edge clears the
  // disc's footprint by more than the robot's radius (0.6 > 0.5 m), the segment from the
  // robot to the next node does not (about 0.3 m), so the guard keeps the robot at the root.
  planners::RtFmtParams params;
  params.edgeGuard = planners::EdgeGuard::kOn;
  params.blockingRadius = 0.01;  // no node is blocked: only the guard acts
  PlannedMaze m(params);
  ASSERT_GE(m.path.size(), 3U);
  const Vec2 root = m.path[0];
  const Vec2 next = m.path[1];
  const Vec2 side = Vec2(-(next - root).y(), (next - root).x()).normalized();
  const Vec2 disc = 0.5 * (root + next) + 0.9 * side;
  m.sense(ObstacleObservation{disc, Vec2::Zero(), DiscShape{0.3}});
  EXPECT_GE(testing::generate(*m.planner).waypoints.size(), 2U);  // the robot at the root
  const std::uint64_t stops = m.planner->edgeGuardStops();
  m.planner->handOverRoot(root + 0.6 * side);
  m.sense(ObstacleObservation{disc, Vec2::Zero(), DiscShape{0.3}});
  EXPECT_EQ(testing::generate(*m.planner).waypoints.size(), 1U);
  EXPECT_EQ(m.planner->edgeGuardStops(), stops + 1);
  EXPECT_THAT(m.planner->checkInvariants(), IsEmpty());
}

TEST(RtFmtSafePreset, KeepsThePlannerInvariantsOverAMazeExperiment3Trial) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 4500;
  config.seed = 14;  // under blocked_path=stop alone the robot waits here and is hit
  config.plannerParams = {{"preset", "safe"}};
  std::int64_t checked = 0;
  std::uint64_t evasionSteps = 0;
  const TrialRecord r =
      testing::runTicked(testing::scenario("maze"), testing::builtins().planners.get("rt_fmt"),
                         config,
                         [&](const Planner& planner, std::int64_t tick) {
                           ++checked;
                           ASSERT_THAT(planner.checkInvariants(), IsEmpty()) << "tick " << tick;
                           const auto& rtFmt = dynamic_cast<const planners::RtFmt&>(planner);
                           evasionSteps = rtFmt.evasionSteps();
                         })
          .record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal);
  EXPECT_EQ(checked, r.ticks);
  EXPECT_GT(evasionSteps, 0U);  // the obstacle came at the waiting robot, and it stepped away
}

TEST(RtFmtEvasion, StepsToANeighbourOfTheRootWhenItsChildrenGainNoClearance) {
  // In this narrow-passage trial the robot follows the shuttle out of the corridor and the
  // shuttle turns back 1.7 m from it. The rewiring has left the root one child, on the
  // shuttle's side, so evasion=on (the root's children) stays and the robot is hit while
  // standing; every node within r_n (0.46 m) is obstructed. evasion=neighbors steps to the
  // neighbour farthest from the shuttle, obstructed or not, and the robot gets away.
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 4500;
  config.seed = 2928972416088928556ULL;
  // The safe preset as it was when the case was found: root_hand_back=allow (with the
  // preset's global_path_only this trial goes otherwise, and both rules reach the goal).
  config.plannerParams = {{"preset", "safe"}, {"root_hand_back", "allow"}, {"evasion", "on"}};
  const TrialRecord children = testing::runBuiltin("narrow_passage", "rt_fmt", config).record;
  EXPECT_EQ(children.status, TrialStatus::kCollision);

  config.plannerParams = {{"preset", "safe"}, {"root_hand_back", "allow"}};  // evasion=neighbors
  std::uint64_t adoptions = 0;
  const TrialRecord r =
      testing::runTicked(testing::scenario("narrow_passage"),
                         testing::builtins().planners.get("rt_fmt"), config,
                         [&](const Planner& planner, std::int64_t tick) {
                           // The invariants after every tick that adopted a node (a full check
                           // every tick took 20 s under the sanitizers), and then every 25th tick.
                           const std::uint64_t now =
                               dynamic_cast<const planners::RtFmt&>(planner).evasionAdoptions();
                           if (now != adoptions || tick % 25 == 0) {
                             ASSERT_THAT(planner.checkInvariants(), IsEmpty()) << "tick " << tick;
                           }
                           adoptions = now;
                         })
          .record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << r.failureReason;
  EXPECT_GT(adoptions, 0U);
}

TEST(RtFmtDetourWaiting, WaitsAtMostThePatienceInARowAndReachesTheGoal) {
  // The mine's trucks cut the short path off; with detour_patience_ticks the robot waits for
  // them (the projected executed cost above the best by more than the tolerance) rather than
  // taking the tree's detour at once, never longer than the patience in a row.
  constexpr std::int64_t kPatience = 100;
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 4500;
  config.seed = 1;
  // time_check=off: its own detour waiting (time_check_patience_ticks) stays out of this.
  config.plannerParams = {{"preset", "safe"},
                          {"time_check", "off"},
                          {"detour_patience_ticks", std::to_string(kPatience)}};
  std::uint64_t waits = 0;
  std::int64_t inARow = 0;
  std::int64_t longest = 0;
  const TrialRecord r =
      testing::runTicked(testing::scenario("mine"), testing::builtins().planners.get("rt_fmt"),
                         config,
                         [&](const Planner& planner, std::int64_t /*tick*/) {
                           const auto& rtFmt = dynamic_cast<const planners::RtFmt&>(planner);
                           inARow = rtFmt.detourWaits() > waits ? inARow + 1 : 0;
                           longest = std::max(longest, inARow);
                           waits = rtFmt.detourWaits();
                           if (inARow > 0) {
                             EXPECT_EQ(planner.currentPlan().waypoints.size(), 1U);
                           }
                         })
          .record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal);
  EXPECT_GT(waits, 0U);
  EXPECT_LE(longest, kPatience);

  config.plannerParams = {{"preset", "safe"}, {"time_check", "off"}};  // 0: never waits
  std::uint64_t defaultWaits = 0;
  testing::runTicked(testing::scenario("mine"), testing::builtins().planners.get("rt_fmt"), config,
                     [&](const Planner& planner, std::int64_t /*tick*/) {
                       defaultWaits = dynamic_cast<const planners::RtFmt&>(planner).detourWaits();
                     });
  EXPECT_EQ(defaultWaits, 0U);
}

}  // namespace
}  // namespace rtplan
