// The tick scheduler and simulator, driven by a scripted planner so that every rule of the
// loop is checked in isolation: budgets, experiments, end conditions, records.
#include "rtplan/framework/trial.hpp"

#include <functional>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fake_planner.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial_simulation.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::HasSubstr;

/// Does `workIterations` iterations of nothing, then offers the straight path to the goal.
class ScriptedPlanner final : public testing::FakePlanner {
 public:
  struct Log {
    std::vector<int> iterationsPerTick;
    std::vector<std::size_t> obstaclesSeen;
    std::int64_t planCalls = 0;
  };

  ScriptedPlanner(PlanningProblem problem, std::int64_t workIterations, bool fail,
                  std::shared_ptr<Log> log)
      : problem_(std::move(problem)),
        workLeft_(workIterations),
        fail_(fail),
        log_(std::move(log)) {}

  void updateContext(const PlannerContext& context) override {
    log_->iterationsPerTick.push_back(0);
    log_->obstaclesSeen.push_back(context.obstacles.size());
  }
  IterationResult iterate() override {
    ++log_->iterationsPerTick.back();
    return work(workLeft_);
  }
  void generatePath() override {
    ++log_->planCalls;
    if (workLeft_ == 0) {
      plan_.status = fail_ ? PlanStatus::kFailed : PlanStatus::kSolved;
      plan_.failureReason = fail_ ? "scripted failure" : "";
      plan_.waypoints = {problem_.goal};
      plan_.cost = 1.0;
    }
  }

 private:
  PlanningProblem problem_;
  std::int64_t workLeft_;
  bool fail_;
  std::shared_ptr<Log> log_;
};

PlannerEntry scriptedEntry(std::int64_t work, bool fail,
                           const std::shared_ptr<ScriptedPlanner::Log>& log) {
  PlannerEntry entry;
  entry.name = "scripted";
  entry.summary = "test double";
  entry.factory = [=](const PlanningProblem& problem, const ParamSet&, Rng) {
    return std::make_unique<ScriptedPlanner>(problem, work, fail, log);
  };
  return entry;
}

using testing::openRoom;

TEST(Trial, TickSettingsBuildTheTrialConfigAndATickBudgetSelectsWallClockMode) {
  TickSettings ticks;
  ticks.dt = 0.01;
  ticks.iterationsPerTick = 7;
  ticks.timeLimitS = 12.5;
  ticks.tickClock = TickClock::kMonotonic;
  ticks.wallClockCapS = 3.0;
  const TrialConfig iterations = trialConfigWith(ticks);
  EXPECT_EQ(iterations.dt, 0.01);
  EXPECT_EQ(iterations.iterationsPerTick, 7);
  EXPECT_EQ(iterations.timeLimitS, 12.5);
  EXPECT_EQ(iterations.tickClock, TickClock::kMonotonic);
  EXPECT_EQ(iterations.wallClockCapS, 3.0);
  EXPECT_EQ(iterations.budgetMode, BudgetMode::kIterations);
  ticks.tickBudgetUs = 250.0;
  const TrialConfig wall = trialConfigWith(ticks);
  EXPECT_EQ(wall.budgetMode, BudgetMode::kWallClock);
  EXPECT_EQ(wall.tickBudgetUs, 250.0);
}

TEST(Trial, IterationBudgetIsExactlyNePerTick) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.iterationsPerTick = 7;
  config.experiment = Experiment::kWaitForGlobalPath;
  const TrialRecord r = runTrial(openRoom(), scriptedEntry(100, false, log), config).record;
  ASSERT_GE(log->iterationsPerTick.size(), 15U);
  // 100 iterations of work at 7 per tick: 14 full ticks, then the 15th stops when idle.
  for (std::size_t t = 0; t < 14; ++t) {
    EXPECT_EQ(log->iterationsPerTick[t], 7) << "tick " << t;
  }
  EXPECT_EQ(log->iterationsPerTick[14], 3);  // 2 of work, then the idle one
  EXPECT_DOUBLE_EQ(*r.planningTimeS, 15 * 0.02);
  EXPECT_EQ(*r.planningIterations, 101U);  // the idle call counts too
  // GeneratePath runs once per tick: local-path rules (e.g. RT-FMT's checked leaves) depend on it.
  EXPECT_EQ(log->planCalls, r.ticks);
}

/// A fake wall clock in which every iteration takes exactly 1 us; it counts its readings.
std::function<double()> iterationClock(const std::shared_ptr<ScriptedPlanner::Log>& log,
                                       const std::shared_ptr<std::int64_t>& readings) {
  return [log, readings] {
    ++*readings;
    std::int64_t iterations = 0;
    for (int n : log->iterationsPerTick) {
      iterations += n;
    }
    return 1e-6 * static_cast<double>(iterations);
  };
}

TEST(Trial, WallClockBudgetStopsIteratingAtTheDeadline) {
  // Iterations of 1 us and a 10.5 us budget: exactly 11 iterations per tick, as a clock check
  // after every iteration would give (the half microsecond keeps rounding away from the
  // comparison), but the clock is read only every k iterations, k fitted to the time left.
  auto log = std::make_shared<ScriptedPlanner::Log>();
  auto readings = std::make_shared<std::int64_t>(0);
  TrialConfig config;
  config.budgetMode = BudgetMode::kWallClock;
  config.tickBudgetUs = 10.5;
  config.wallClock = iterationClock(log, readings);
  TrialSimulation simulation(openRoom(), scriptedEntry(104, false, log), config);
  for (int t = 0; t < 10; ++t) {
    simulation.step();
  }
  const std::int64_t readingsInTenTicks = *readings;
  while (simulation.step()) {
  }
  const TrialRecord r = simulation.result().record;
  ASSERT_GE(log->iterationsPerTick.size(), 10U);
  for (std::size_t t = 0; t < 9; ++t) {
    EXPECT_EQ(log->iterationsPerTick[t], 11) << "tick " << t;
  }
  EXPECT_EQ(log->iterationsPerTick[9], 6);  // 5 of work, then the idle one
  // 1 reading for the deadline and 7 checks (after 1, 5, 7, 8, 9, 10, 11 iterations) per full
  // tick, instead of 12; the last tick ends idle after 2 checks.
  EXPECT_EQ(readingsInTenTicks, 9 * 8 + 3);
  EXPECT_EQ(r.budgetMode, "wall_clock");
  EXPECT_DOUBLE_EQ(r.tickBudgetUs, 10.5);
  EXPECT_DOUBLE_EQ(*r.planningTimeS, 10 * 0.02);
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal);
}

TEST(Trial, WallClockBudgetReadsTheClockLogarithmicallyOften) {
  // A 1000.5 us budget of 1 us iterations: 1001 iterations per tick with a few dozen clock
  // readings (k is capped at 64 iterations), not 1002.
  auto log = std::make_shared<ScriptedPlanner::Log>();
  auto readings = std::make_shared<std::int64_t>(0);
  TrialConfig config;
  config.budgetMode = BudgetMode::kWallClock;
  config.tickBudgetUs = 1000.5;
  config.wallClock = iterationClock(log, readings);
  TrialSimulation simulation(openRoom(), scriptedEntry(std::int64_t{3} * 1001, false, log), config);
  for (int t = 0; t < 3; ++t) {
    simulation.step();
  }
  ASSERT_EQ(log->iterationsPerTick.size(), 3U);
  for (std::size_t t = 0; t < 3; ++t) {
    EXPECT_EQ(log->iterationsPerTick[t], 1001) << "tick " << t;
  }
  EXPECT_LT(*readings, 3 * 40);
  EXPECT_GT(*readings, 3 * 10);
}

TEST(Trial, SteppingTheSimulationGivesTheSameTrialAsRunTrial) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  TrialSimulation simulation(openRoom(), scriptedEntry(40, false, log), config);
  std::int64_t steps = 0;
  Vec2 previous = simulation.robot();
  while (simulation.step()) {
    ++steps;
    EXPECT_EQ(simulation.ticks(), steps);
    EXPECT_LE((simulation.robot() - previous).norm(), 2.0 * 0.02 + 1e-12);  // speed x dt
    previous = simulation.robot();
  }
  EXPECT_TRUE(simulation.finished());
  EXPECT_FALSE(simulation.step());  // a finished trial stays finished
  const TrialResult stepped = simulation.result();
  EXPECT_EQ(stepped.record.ticks, steps + 1);  // the last step ends the trial
  auto log2 = std::make_shared<ScriptedPlanner::Log>();
  const TrialResult whole = runTrial(openRoom(), scriptedEntry(40, false, log2), config);
  EXPECT_EQ(withoutCpuFields(toJson(stepped.record)), withoutCpuFields(toJson(whole.record)));
  EXPECT_EQ(stepped.executedPath.size(), whole.executedPath.size());
}

TEST(Trial, PhaseTimingSplitsEachTickAndChangesNoRecord) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  TrialSimulation timed(openRoom(), scriptedEntry(40, false, log), config);
  timed.setPhaseTiming(true);
  TrialSimulation untimed(openRoom(), scriptedEntry(40, false, log), config);
  double iterationsS = 0.0;  // over the trial: 40 iterations a tick take some time
  while (timed.step()) {
    untimed.step();
    const TickPhases& p = timed.lastTickPhases();
    iterationsS += p.iterationsS;
    EXPECT_GE(p.handOverS, 0.0);
    EXPECT_GE(p.contextS, 0.0);
    EXPECT_GE(p.iterationsS, 0.0);
    EXPECT_GE(p.pathS, 0.0);
    const TickPhases& none = untimed.lastTickPhases();
    EXPECT_EQ(none.handOverS + none.contextS + none.iterationsS + none.pathS, 0.0);
  }
  EXPECT_GT(iterationsS, 0.0);
  untimed.step();
  EXPECT_TRUE(untimed.finished());
  EXPECT_EQ(withoutCpuFields(toJson(timed.result().record)),
            withoutCpuFields(toJson(untimed.result().record)));
}

TEST(Trial, ExperimentOneWaitsForTheGlobalPathAndExperimentTwoDoesNot) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.iterationsPerTick = 10;
  config.experiment = Experiment::kWaitForGlobalPath;
  const TrialRecord one = runTrial(openRoom(), scriptedEntry(500, false, log), config).record;
  EXPECT_EQ(one.status, TrialStatus::kReachedGoal);
  EXPECT_DOUBLE_EQ(*one.planningTimeS, 50 * 0.02);
  EXPECT_DOUBLE_EQ(*one.firstMotionS, *one.planningTimeS);  // moves in the same tick
  // 16 m minus the 0.5 m goal tolerance, at 2 m/s, after 1 s of planning.
  EXPECT_NEAR(one.executedCost, 15.5, 0.04 + 1e-9);
  EXPECT_NEAR(*one.arrivalTimeS, 1.0 + 15.5 / 2.0, 0.021);
  EXPECT_EQ(one.ticks, static_cast<std::int64_t>(std::llround(*one.arrivalTimeS / 0.02)));
}

TEST(Trial, PlannerFailureEndsTheTrial) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  const TrialRecord r = runTrial(openRoom(), scriptedEntry(10, true, log), TrialConfig{}).record;
  EXPECT_EQ(r.status, TrialStatus::kPlannerFailed);
  EXPECT_EQ(r.failureReason, "scripted failure");
  EXPECT_FALSE(r.plannedCost.has_value());
  EXPECT_FALSE(r.arrivalTimeS.has_value());
}

TEST(Trial, TimeLimitEndsATrialThatNeverPlans) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.timeLimitS = 1.0;
  const TrialRecord r =
      runTrial(openRoom(), scriptedEntry(1'000'000'000, false, log), config).record;
  EXPECT_EQ(r.status, TrialStatus::kTimeout);
  EXPECT_EQ(r.ticks, 50);
  EXPECT_DOUBLE_EQ(r.durationS, 1.0);
}

TEST(Trial, DynamicObstaclesOnlyInExperimentThreeAndCollisionsEndTheTrial) {
  Scenario s = openRoom();
  DynamicObstacleSpec truck;
  truck.name = "truck";
  truck.shape = DiscShape{0.5};
  truck.start = {8, 0};
  truck.motion = StraightLineMotion{1.0, Vec2(-1, 0), false};
  s.dynamicObstacles.push_back(truck);
  s.sensingRange = 5.0;

  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  const TrialRecord two = runTrial(s, scriptedEntry(0, false, log), config).record;
  EXPECT_EQ(two.status, TrialStatus::kReachedGoal);
  EXPECT_FALSE(two.minClearance.has_value());
  EXPECT_TRUE(two.obstacleSeeds.empty());

  log = std::make_shared<ScriptedPlanner::Log>();
  config.experiment = Experiment::kDynamic;
  const TrialRecord three = runTrial(s, scriptedEntry(0, false, log), config).record;
  EXPECT_EQ(three.status, TrialStatus::kCollision);
  ASSERT_TRUE(three.minClearance.has_value());
  EXPECT_LE(*three.minClearance, 0.0);
  EXPECT_EQ(three.obstacleSeeds.size(), 1U);
  // Robot and obstacle close at 3 m/s over 16 m minus the two radii: about 5 s.
  EXPECT_NEAR(three.durationS, 15.0 / 3.0, 0.05);
  // Sensing: nothing beyond r_o = 5 m at the start, the obstacle once it is closer.
  EXPECT_EQ(log->obstaclesSeen.front(), 0U);
  EXPECT_EQ(log->obstaclesSeen.back(), 1U);
}

TEST(Trial, RobotSlidesAlongAWallInsteadOfStopping) {
  Scenario s = openRoom();
  // A wall across the straight line, with a gap above it.
  s.world = std::make_shared<StaticWorld>(Box{{-10, -10}, {10, 10}},
                                          std::vector<Box>{Box{{-0.25, -10}, {0.25, 1.0}}},
                                          std::vector<Circle>{});
  s.goal = {8, 2};  // the straight line meets the wall 0.1 m below its end
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.timeLimitS = 30.0;
  const TrialResult result = runTrial(s, scriptedEntry(0, false, log), config);
  const TrialRecord& r = result.record;
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << result.executedPath.back().transpose();
  EXPECT_GT(r.staticContacts, 0);
}

TEST(Trial, InvalidConfigurationNamesTheField) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  TrialConfig config;
  config.dt = 0.0;
  EXPECT_THAT([&] { runTrial(openRoom(), scriptedEntry(1, false, log), config); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("dt")));
  config = TrialConfig{};
  config.iterationsPerTick = 0;
  EXPECT_THAT([&] { runTrial(openRoom(), scriptedEntry(1, false, log), config); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("n_e")));
  config = TrialConfig{};
  config.plannerParams = {{"nope", "1"}};
  EXPECT_THAT([&] { runTrial(openRoom(), scriptedEntry(1, false, log), config); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("unknown parameter 'nope'")));
}

TEST(TrialRecord, JsonHasEveryDocumentedFieldAndCpuFieldsCanBeStripped) {
  auto log = std::make_shared<ScriptedPlanner::Log>();
  const TrialRecord r = runTrial(openRoom(), scriptedEntry(5, false, log), TrialConfig{}).record;
  const nlohmann::json j = toJson(r);
  for (const char* key :
       {"scenario", "planner", "experiment", "samples", "seed", "status", "planned_cost",
        "executed_cost", "planning_time_s", "planning_cpu_s", "arrival_time_s", "first_motion_s",
        "tree_nodes", "ticks", "tick_cpu_p50_us", "tick_cpu_p99_us", "tick_cpu_max_us",
        "min_clearance", "params"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "reached_goal");
  EXPECT_TRUE(j["min_clearance"].is_null());
  const nlohmann::json stripped = withoutCpuFields(j);
  for (const char* key :
       {"planning_cpu_s", "setup_cpu_s", "total_cpu_s", "tick_cpu_p50_us", "tick_cpu_p99_us",
        "tick_cpu_max_us", "thread_cpu_share", "min_cpu_of_runs"}) {
    EXPECT_FALSE(stripped.contains(key)) << key;
  }
  EXPECT_EQ(stripped.size(), j.size() - 8);
  EXPECT_EQ(stripped.at("tick_clock"), "thread_cpu");
}

}  // namespace
}  // namespace rtplan
