// Goal sequences and collision records in the trial loop, driven by a straight-line planner
// so that every rule is checked in isolation.
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fake_planner.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

/// Plans the straight line to the goal of its context (or of its problem), after
/// `workPerGoal` iterations for each new goal; counts how often it is built.
class StraightLinePlanner final : public testing::FakePlanner {
 public:
  StraightLinePlanner(const PlanningProblem& problem, std::int64_t workPerGoal)
      : goal_(problem.goal), workPerGoal_(workPerGoal), workLeft_(workPerGoal) {}

  void updateContext(const PlannerContext& context) override {
    if (!context.goal.isApprox(goal_, 0.0)) {
      goal_ = context.goal;
      workLeft_ = workPerGoal_;
      plan_ = Plan{};
    }
  }
  IterationResult iterate() override { return work(workLeft_); }
  void generatePath() override {
    if (workLeft_ == 0) {
      plan_.status = PlanStatus::kSolved;
      plan_.waypoints = {goal_};
    }
  }

 private:
  Vec2 goal_;
  std::int64_t workPerGoal_;
  std::int64_t workLeft_;
};

PlannerEntry straightLine(bool supportsGoalChange, const std::shared_ptr<int>& builds) {
  PlannerEntry entry;
  entry.name = "straight";
  entry.summary = "test double";
  entry.capabilities.supportsGoalChange = supportsGoalChange;
  entry.factory = [=](const PlanningProblem& problem, const ParamSet&, Rng) {
    ++*builds;
    return std::make_unique<StraightLinePlanner>(problem, 64);
  };
  return entry;
}

/// An open room with three goals: (8, 0) with a 1 s dwell, (8, 8), (-8, 8).
Scenario tour() {
  Scenario s = testing::openRoom();
  s.name = "tour";
  s.goals = {GoalStop{{8, 0}, 1.0}, GoalStop{{8, 8}, 0.0}, GoalStop{{-8, 8}, 0.0}};
  s.goal = s.goals.front().position;
  return s;
}

TEST(GoalSequence, EveryGoalIsServedInTurnWithItsDwell) {
  auto builds = std::make_shared<int>(0);
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  const TrialRecord r = runTrial(tour(), straightLine(true, builds), config).record;
  ASSERT_EQ(r.status, TrialStatus::kReachedGoal);
  ASSERT_EQ(r.legs.size(), 3U);
  EXPECT_EQ(*builds, 1);  // one planner kept its tree for all three goals
  for (const LegRecord& leg : r.legs) {
    EXPECT_TRUE(leg.treeKept);
    ASSERT_TRUE(leg.arrivalTimeS.has_value());
    ASSERT_TRUE(leg.planningTimeS.has_value());
    // 64 iterations at N_e = 32: the straight line is solved in the second tick of a leg.
    EXPECT_NEAR(*leg.planningTimeS, 0.04, 1e-9);
    EXPECT_EQ(*leg.planningIterations, 64U);
  }
  EXPECT_EQ(r.legs[0].goal, Vec2(8, 0));
  EXPECT_EQ(r.legs[2].goal, Vec2(-8, 8));
  EXPECT_EQ(r.iterations, std::uint64_t{3} * 64 + static_cast<std::uint64_t>(r.ticks - 6));
  // The second leg starts after the 1 s dwell at the first goal: 50 ticks standing still.
  EXPECT_NEAR(r.legs[1].startS, r.legs[0].startS + *r.legs[0].arrivalTimeS + 1.0, 1e-9);
  EXPECT_NEAR(r.legs[2].startS, r.legs[1].startS + *r.legs[1].arrivalTimeS, 1e-9);
  // Leg costs add up to the executed cost; each is about its straight line (15.5, 8, 16 m
  // less the tolerance), driven at 2 m/s.
  EXPECT_NEAR(r.legs[0].executedCost + r.legs[1].executedCost + r.legs[2].executedCost,
              r.executedCost, 1e-9);
  EXPECT_NEAR(r.legs[1].executedCost, 8.0, 0.6);
  EXPECT_NEAR(*r.arrivalTimeS, r.legs[2].startS + *r.legs[2].arrivalTimeS, 1e-9);
}

TEST(GoalSequence, APlannerWithoutGoalChangesIsSetUpAfreshFromTheRobot) {
  auto builds = std::make_shared<int>(0);
  TrialConfig config;
  config.experiment = Experiment::kWaitForGlobalPath;
  const TrialRecord r = runTrial(tour(), straightLine(false, builds), config).record;
  ASSERT_EQ(r.status, TrialStatus::kReachedGoal);
  EXPECT_EQ(*builds, 3);
  ASSERT_EQ(r.legs.size(), 3U);
  EXPECT_TRUE(r.legs[0].treeKept);
  EXPECT_FALSE(r.legs[1].treeKept);
  EXPECT_FALSE(r.legs[2].treeKept);
  // Iterations of the replaced planners still count in the record: 64 of work per leg in
  // its first two ticks, then one idle call in each of the other ticks.
  EXPECT_EQ(r.iterations, std::uint64_t{3} * 64 + static_cast<std::uint64_t>(r.ticks - 6));
}

TEST(GoalSequence, ExperimentOneWaitsForEachLegsPath) {
  auto builds = std::make_shared<int>(0);
  TrialConfig config;
  config.experiment = Experiment::kWaitForGlobalPath;
  TrialSimulation simulation(tour(), straightLine(true, builds), config);
  Vec2 legStart = simulation.robot();
  std::size_t legs = 1;
  int checkedTicks = 0;
  while (simulation.step()) {
    const std::vector<LegRecord>& record = simulation.record().legs;
    if (record.size() != legs) {
      legs = record.size();
      legStart = simulation.robot();
    } else if (legs >= 2 && !record.back().planningTimeS) {
      // No path for this goal yet: the robot waits where the leg started.
      EXPECT_EQ(simulation.robot(), legStart) << "leg " << legs;
      ++checkedTicks;
    }
  }
  EXPECT_EQ(simulation.record().status, TrialStatus::kReachedGoal);
  EXPECT_EQ(checkedTicks, 2);  // the first tick of legs 2 and 3
}

TEST(GoalSequence, TheRecordReadsBackWithItsLegs) {
  auto builds = std::make_shared<int>(0);
  const TrialRecord r = runTrial(tour(), straightLine(true, builds), TrialConfig{}).record;
  const TrialRecord back = fromJson(toJson(r), "memory");
  ASSERT_EQ(back.legs.size(), r.legs.size());
  EXPECT_EQ(toJson(back), toJson(r));
}

TEST(GoalSequence, AFirstGoalThatIsNotTheScenesGoalIsAConfigError) {
  Scenario s = tour();
  s.goal = {0, 0};
  auto builds = std::make_shared<int>(0);
  EXPECT_THROW(runTrial(s, straightLine(true, builds), TrialConfig{}), ConfigError);
}

/// A corridor-free room where an obstacle shuttles across the robot's straight path.
Scenario crossing(const Vec2& a, const Vec2& b, double speed) {
  Scenario s;
  s.name = "crossing";
  s.world = std::make_shared<StaticWorld>(Box{{-10, -10}, {10, 10}}, std::vector<Box>{},
                                          std::vector<Circle>{});
  s.start = {-8, 0};
  s.goal = {8, 0};
  s.robot = {0.5, 2.0};
  s.sensingRange = 10.0;
  DynamicObstacleSpec obstacle;
  obstacle.name = "shuttle";
  obstacle.shape = DiscShape{0.5};
  PingPongMotion motion;
  motion.a = a;
  motion.b = b;
  motion.speed = speed;
  obstacle.motion = motion;
  obstacle.start = a;
  s.dynamicObstacles = {obstacle};
  return s;
}

TEST(CollisionRecord, AHeadOnHitOfASensedObstacleIsAvoidable) {
  // The obstacle comes down the robot's line from the goal side; the planner ignores it.
  auto builds = std::make_shared<int>(0);
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  const TrialRecord r =
      runTrial(crossing({6, 0}, {-6, 0}, 1.0), straightLine(true, builds), config).record;
  ASSERT_EQ(r.status, TrialStatus::kCollision);
  ASSERT_TRUE(r.collision.has_value());
  const CollisionRecord& c = *r.collision;
  EXPECT_EQ(c.obstacle, "shuttle");
  EXPECT_EQ(c.shape, "disc");
  EXPECT_EQ(c.motion, "ping_pong");
  ASSERT_TRUE(c.sensedForS.has_value());
  EXPECT_GT(*c.sensedForS, 1.0);  // within the 10 m range from the first tick
  EXPECT_NEAR(c.robotSpeed, 2.0, 1e-9);
  EXPECT_NEAR(c.obstacleSpeed, 1.0, 1e-9);
  EXPECT_TRUE(c.robotMovingToward);
  EXPECT_TRUE(c.pathBlocked);
  EXPECT_FALSE(c.rootBlocked);  // the test planner has no tree
  EXPECT_EQ(c.classification, "avoidable");
  EXPECT_EQ(fromJson(toJson(r), "memory").collision->classification, "avoidable");
}

TEST(CollisionRecord, AHitFromBehindIsUnavoidable) {
  // The obstacle overtakes the robot from behind at 4 m/s along its line.
  auto builds = std::make_shared<int>(0);
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  const TrialRecord r =
      runTrial(crossing({-9.4, 0}, {9, 0}, 4.0), straightLine(true, builds), config).record;
  ASSERT_EQ(r.status, TrialStatus::kCollision);
  ASSERT_TRUE(r.collision.has_value());
  EXPECT_FALSE(r.collision->robotMovingToward);
  EXPECT_EQ(r.collision->classification, "unavoidable");
}

TEST(CollisionRecord, NoCollisionLeavesItNull) {
  auto builds = std::make_shared<int>(0);
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  // A shuttle far off the robot's line.
  const TrialRecord r =
      runTrial(crossing({-6, 6}, {6, 6}, 1.0), straightLine(true, builds), config).record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal);
  EXPECT_FALSE(r.collision.has_value());
  EXPECT_TRUE(toJson(r)["collision"].is_null());
}

}  // namespace
}  // namespace rtplan
