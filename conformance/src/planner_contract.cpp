// The contract tests. Every test runs real trials (or drives the planner tick by tick) on the
// built-in scenes with fixed seeds and iteration budgets; nothing depends on wall-clock time
// except the one test of wall-clock mode, which asserts no timing.
#include "rtplan/conformance/planner_contract.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/robot_motion.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::conformance {

std::vector<PlannerCase> casesFor(const std::vector<PlannerEntry>& entries) {
  std::vector<PlannerCase> cases;
  cases.reserve(entries.size());
  for (const PlannerEntry& entry : entries) {
    cases.push_back({entry.name, entry, {}, entry.capabilities});
  }
  return cases;
}

std::vector<PlannerCase> casesFor(const PlannerRegistry& registry) {
  std::vector<PlannerEntry> entries;
  for (const std::string& name : registry.names()) {
    entries.push_back(registry.get(name));
  }
  return casesFor(entries);
}

PlannerCase withParams(const PlannerEntry& entry, std::string label, ParamOverrides params) {
  return {std::move(label), entry, std::move(params), entry.capabilities};
}

void PrintTo(const PlannerCase& c, std::ostream* out) { *out << c.label; }

std::string caseName(const ::testing::TestParamInfo<PlannerCase>& info) {
  std::string name = info.param.label;
  std::replace_if(
      name.begin(), name.end(),
      [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return name;
}

namespace {

const Scenario& scene(const std::string& name) {
  static const EnvironmentRegistry registry = [] {
    EnvironmentRegistry r("scenario");
    environments::registerAll(r);
    return r;
  }();
  static std::map<std::string, Scenario> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache.emplace(name, environments::resolveScenario(registry, name)).first;
  }
  return it->second;
}

TrialConfig trialConfig(const PlannerCase& c, Experiment experiment, std::size_t samples,
                        std::uint64_t seed) {
  TrialConfig config;
  config.experiment = experiment;
  config.samples = samples;
  config.seed = seed;
  config.timeLimitS = 120.0;
  config.plannerParams = c.params;
  return config;
}

/// The planner's own invariants and the generic tree checks; "" when both hold.
std::string invariantFailure(const Planner& planner) {
  std::vector<std::string> errors = planner.checkInvariants();
  for (std::string& e : checkTreeSnapshot(planner.tree())) {
    errors.push_back(std::move(e));
  }
  return errors.empty() ? std::string() : fmt::format("{}", fmt::join(errors, "; "));
}

/// Steps a trial to its end, checking the invariants every `every` ticks and at the end.
TrialResult runChecked(const Scenario& scenario, const PlannerCase& c, const TrialConfig& config,
                       std::int64_t every) {
  TrialSimulation simulation(scenario, c.entry, config);
  while (simulation.step()) {
    if (simulation.ticks() % every == 0) {
      const std::string failure = invariantFailure(simulation.planner());
      EXPECT_EQ(failure, "") << "seed " << config.seed << ", tick " << simulation.ticks();
      if (!failure.empty()) {
        break;
      }
    }
  }
  EXPECT_EQ(invariantFailure(simulation.planner()), "") << "seed " << config.seed << ", end";
  return simulation.result();
}

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    length += (path[i] - path[i - 1]).norm();
  }
  return length;
}

/// Work in the primitives the counters count.
std::uint64_t work(const PlannerCounters& c) {
  return c.collisionChecks + c.neighborQueries + c.nodeUpdates;
}

/// The largest work of one tick in Experiment 2 on the maze with `samples`.
std::uint64_t maxWorkPerTick(const PlannerCase& c, std::size_t samples) {
  TrialConfig config = trialConfig(c, Experiment::kMoveAtOnce, samples, 1);
  config.timeLimitS = 60.0;
  TrialSimulation simulation(scene("maze"), c.entry, config);
  std::uint64_t before = work(simulation.planner().counters());
  std::uint64_t most = 0;
  while (simulation.step()) {
    const std::uint64_t now = work(simulation.planner().counters());
    most = std::max(most, now - before);
    before = now;
  }
  return most;
}

/// Ticks a planner by hand: context, N_e iterations, GeneratePath; the robot steers toward
/// the first waypoint and the root is handed over only when `move` is set.
class ManualDriver {
 public:
  ManualDriver(const PlannerCase& c, const Scenario& scenario, std::size_t samples)
      : scenario_(scenario),
        planner_(makePlanner(c.entry, scenario, samples, 1, c.params)),
        robot_(scenario.start) {}

  const Plan& tick(const Vec2& goal, bool move) {
    PlannerContext context;
    context.goal = goal;
    planner_->updateContext(context);
    for (int i = 0; i < 32; ++i) {
      if (planner_->iterate() == IterationResult::kIdle) {
        break;
      }
    }
    planner_->generatePath();
    const Plan& plan = planner_->currentPlan();
    if (move) {
      if (!plan.waypoints.empty()) {
        robot_ = steerRobot(robot_, *plan.driveBegin(), scenario_.robot, 0.02, *scenario_.world)
                     .position;
      }
      planner_->handOverRoot(robot_);
    }
    return plan;
  }
  const Vec2& robot() const { return robot_; }
  const Planner& planner() const { return *planner_; }

 private:
  const Scenario& scenario_;
  std::unique_ptr<Planner> planner_;
  Vec2 robot_;
};

}  // namespace

TEST_P(PlannerContract, DeclaresDocumentedParametersWithValidDefaults) {
  const PlannerEntry& entry = GetParam().entry;
  EXPECT_FALSE(entry.name.empty());
  EXPECT_FALSE(entry.summary.empty()) << entry.name;
  ASSERT_TRUE(entry.factory) << entry.name << " has no factory";
  for (const ParamSpec& spec : entry.schema.specs()) {
    EXPECT_FALSE(spec.doc.empty()) << entry.name << "." << spec.key << " has no doc";
  }
  EXPECT_NO_THROW(ParamSet::resolve(entry.schema, GetParam().params, entry.name));
  EXPECT_THROW(ParamSet::resolve(entry.schema, {{"no_such_parameter", "1"}}, entry.name),
               ConfigError);
}

TEST_P(PlannerContract, SolvesTheWallWithAFreePathNoShorterThanTheOptimum) {
  const Scenario& wall = scene("wall");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const TrialResult result = runChecked(
        wall, GetParam(), trialConfig(GetParam(), Experiment::kWaitForGlobalPath, 1500, seed), 10);
    const TrialRecord& r = result.record;
    EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << "seed " << seed << ": " << r.failureReason;
    ASSERT_TRUE(r.plannedCost.has_value()) << "seed " << seed;
    EXPECT_GE(*r.plannedCost, *wall.optimalCost - 1e-6) << "seed " << seed;
    ASSERT_GE(result.plannedPath.size(), 2U);
    EXPECT_TRUE(result.plannedPath.front().isApprox(wall.start)) << "seed " << seed;
    EXPECT_LE((result.plannedPath.back() - wall.goal).norm(), wall.goalTolerance)
        << "seed " << seed;
    // The planned cost is the length of the planned path.
    EXPECT_NEAR(*r.plannedCost, pathLength(result.plannedPath), 1e-6 * (1.0 + *r.plannedCost))
        << "seed " << seed;
    for (std::size_t i = 1; i < result.plannedPath.size(); ++i) {
      EXPECT_TRUE(wall.world->isSegmentFree(result.plannedPath[i - 1], result.plannedPath[i],
                                            wall.robot.radius))
          << "seed " << seed << ", segment " << i;
    }
  }
}

TEST_P(PlannerContract, ReportsATreeRootedAtTheStartWhileTheRobotWaits) {
  TrialConfig config = trialConfig(GetParam(), Experiment::kWaitForGlobalPath, 1500, 2);
  config.timeLimitS = 0.2;  // ten ticks: the robot has not moved, the root is the start
  const TrialResult result = runTrial(scene("wall"), GetParam().entry, config);
  const TreeSnapshot& tree = result.finalTree;
  ASSERT_GE(tree.root, 0);
  EXPECT_EQ(tree.positions.size(), result.record.treeNodes);
  EXPECT_TRUE(tree.positions[static_cast<std::size_t>(tree.root)].isApprox(scene("wall").start));
  const std::vector<std::string> errors = checkTreeSnapshot(tree);
  EXPECT_TRUE(errors.empty()) << errors.front();
}

TEST_P(PlannerContract, SameSeedGivesTheSameRecord) {
  if (!GetParam().capabilities.deterministic) {
    GTEST_SKIP() << "declared non-deterministic";
  }
  const auto record = [&](std::uint64_t seed) {
    return withoutCpuFields(
        toJson(runTrial(scene("wall"), GetParam().entry,
                        trialConfig(GetParam(), Experiment::kMoveAtOnce, 1500, seed))
                   .record));
  };
  const nlohmann::json a = record(9);
  EXPECT_EQ(a, record(9));
  EXPECT_NE(a, record(10));
}

TEST_P(PlannerContract, PlanningWorkIsDoneInIterationsNotInTicks) {
  // The same planning work spread over ticks of 8 or of 32 iterations: the number of
  // iterations needed for the complete global path must not depend on the split, and the
  // solution comes in the tick that runs the last of them.
  if (!GetParam().capabilities.deterministic) {
    GTEST_SKIP() << "declared non-deterministic";
  }
  TrialConfig small = trialConfig(GetParam(), Experiment::kWaitForGlobalPath, 1500, 4);
  small.iterationsPerTick = 8;
  TrialConfig large = small;
  large.iterationsPerTick = 32;
  const TrialRecord a = runTrial(scene("wall"), GetParam().entry, small).record;
  const TrialRecord b = runTrial(scene("wall"), GetParam().entry, large).record;
  ASSERT_TRUE(a.planningIterations && b.planningIterations);
  EXPECT_NEAR(static_cast<double>(*a.planningIterations),
              static_cast<double>(*b.planningIterations), 32.0);
  // Each split solves in the first tick whose cumulative budget covers those iterations.
  for (const TrialRecord* r : {&a, &b}) {
    const auto ticks = static_cast<std::uint64_t>(std::llround(*r->planningTimeS / r->dt));
    const auto perTick = static_cast<std::uint64_t>(r->iterationsPerTick);
    EXPECT_LE(*r->planningIterations, perTick * ticks) << "n_e " << perTick;
    EXPECT_GT(*r->planningIterations + perTick, perTick * ticks)
        << "n_e " << perTick << ": the planner waited for ticks instead of iterating";
  }
}

TEST_P(PlannerContract, RunsUnderAWallClockBudget) {
  // Real-time mode: the planner gets 500 us of wall time per tick. Nothing about time is
  // asserted (machines are shared and noisy); the trial must run and say which mode it used.
  TrialConfig config = trialConfig(GetParam(), Experiment::kWaitForGlobalPath, 1500, 5);
  config.budgetMode = BudgetMode::kWallClock;
  config.tickBudgetUs = 500.0;
  const TrialRecord r = runTrial(scene("wall"), GetParam().entry, config).record;
  EXPECT_EQ(r.budgetMode, "wall_clock");
  EXPECT_DOUBLE_EQ(r.tickBudgetUs, 500.0);
  EXPECT_GT(r.iterations, 0U);
  EXPECT_EQ(r.status, TrialStatus::kReachedGoal) << r.failureReason;
}

TEST_P(PlannerContract, BoundedWorkPerTickDoesNotGrowWithTheSampleCount) {
  // Nine times the samples: k ~ log n neighbours per query grows the work per tick by about
  // 1.35x; linear work (a whole-tree or whole-subtree pass) by up to 9x.
  if (!GetParam().capabilities.boundedIteration) {
    GTEST_SKIP() << "declares no bound on the work per iteration";
  }
  const std::uint64_t small = maxWorkPerTick(GetParam(), 500);
  const std::uint64_t large = maxWorkPerTick(GetParam(), 4500);
  ASSERT_GT(small, 0U);
  EXPECT_LE(static_cast<double>(large), 3.0 * static_cast<double>(small))
      << "max work per tick: " << small << " at 500 samples, " << large << " at 4500";
}

TEST_P(PlannerContract, RealTimePlannersKeepTheRootAtTheRobotBatchPlannersMoveWhenSolved) {
  const bool realTime = GetParam().capabilities.realTime;
  const bool movesEarly = GetParam().capabilities.movesBeforeGlobalPath;
  const Scenario& maze = scene("maze");
  TrialSimulation simulation(maze, GetParam().entry,
                             trialConfig(GetParam(), Experiment::kMoveAtOnce, 1500, 1));
  while (simulation.step()) {
    if (realTime) {
      // The planner keeps its root at the robot: the plan it made this tick starts at the
      // root, or, when the robot reached the root and it was handed over, the root is now
      // the plan's second waypoint.
      const Plan& plan = simulation.planner().currentPlan();
      const TreeSnapshot tree = simulation.planner().tree();
      ASSERT_FALSE(plan.waypoints.empty()) << "tick " << simulation.ticks();
      ASSERT_LT(plan.steerTo, plan.waypoints.size()) << "tick " << simulation.ticks();
      ASSERT_GE(tree.root, 0);
      const Vec2& root = tree.positions[static_cast<std::size_t>(tree.root)];
      const bool atFirst = plan.waypoints.front().isApprox(root);
      const bool handedOver = plan.waypoints.size() >= 2 && plan.waypoints[1].isApprox(root);
      ASSERT_TRUE(atFirst || handedOver) << "tick " << simulation.ticks();
      if (simulation.ticks() >= 200) {
        break;
      }
    }
  }
  const TrialRecord r = simulation.result().record;
  ASSERT_TRUE(r.firstMotionS.has_value()) << r.failureReason;
  if (movesEarly) {
    EXPECT_TRUE(!r.planningTimeS || *r.firstMotionS < *r.planningTimeS)
        << "declared to move on local paths before the global path exists";
  } else if (!realTime) {
    ASSERT_TRUE(r.planningTimeS.has_value());
    EXPECT_GE(*r.firstMotionS, *r.planningTimeS) << "a batch planner moves once it has solved";
  }
}

TEST_P(PlannerContract, AnytimeCostToTheGoalNeverIncreasesWhileTheRobotWaits) {
  if (!GetParam().capabilities.anytime) {
    GTEST_SKIP() << "not declared anytime";
  }
  ManualDriver driver(GetParam(), scene("wall"), 1500);
  double best = std::numeric_limits<double>::infinity();
  int goalPaths = 0;
  for (int tick = 0; tick < 300; ++tick) {
    const Plan& plan = driver.tick(scene("wall").goal, false);
    ASSERT_NE(plan.status, PlanStatus::kFailed) << plan.failureReason;
    if (reachesGoal(plan.status)) {
      ++goalPaths;
      EXPECT_LE(plan.cost, best + 1e-9 * (1.0 + best)) << "tick " << tick;
      best = std::min(best, plan.cost);
    }
  }
  EXPECT_GE(goalPaths, 10) << "the planner found no path to the goal to improve";
}

TEST_P(PlannerContract, ANewGoalIsServedFromTheKeptTree) {
  if (!GetParam().capabilities.supportsGoalChange) {
    GTEST_SKIP() << "goal changes not declared";
  }
  const Scenario& wall = scene("wall");
  ManualDriver driver(GetParam(), wall, 1500);
  std::size_t size = driver.planner().treeSize();
  for (const Vec2& goal : {wall.goal, wall.start}) {
    bool reached = false;
    for (int tick = 0; tick < 6000 && !reached; ++tick) {
      const Plan& plan = driver.tick(goal, true);
      ASSERT_NE(plan.status, PlanStatus::kFailed) << plan.failureReason;
      ASSERT_GE(driver.planner().treeSize(), size) << "the tree shrank at tick " << tick;
      size = driver.planner().treeSize();
      reached = (driver.robot() - goal).norm() < wall.goalTolerance;
    }
    EXPECT_TRUE(reached) << "goal (" << goal.x() << ", " << goal.y() << ")";
    EXPECT_EQ(invariantFailure(driver.planner()), "");
  }
}

}  // namespace rtplan::conformance
