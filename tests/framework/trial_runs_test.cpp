// TrialConfig::cpuRuns: a trial run several times keeps each CPU time's least value, and
// refuses runs that differ beyond their CPU times. A fake CPU clock, advanced by the planner
// double, makes the times exact.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fake_planner.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::HasSubstr;
using testing::openRoom;

/// What the runs share: the fake clock [s], the number of planners set up so far, and per
/// run the extra CPU time of each tick [s] and the plan's cost.
struct Script {
  double clock = 0.0;
  int runs = 0;
  std::vector<std::vector<double>> extraPerTick;  ///< [run][tick]; missing = none
  std::vector<double> planCost;                   ///< [run]; missing = 1.0
};

/// Works 5 iterations, then plans straight to the goal; every tick costs 10 us of the fake
/// clock plus its run's extra, and setting it up 3 us.
class ClockedPlanner final : public testing::FakePlanner {
 public:
  ClockedPlanner(PlanningProblem problem, std::shared_ptr<Script> script)
      : problem_(std::move(problem)), script_(std::move(script)), run_(script_->runs++) {
    script_->clock += 3e-6;
  }

  void updateContext(const PlannerContext& /*context*/) override {
    script_->clock += 10e-6;
    const auto run = static_cast<std::size_t>(run_);
    if (run < script_->extraPerTick.size() && tick_ < script_->extraPerTick[run].size()) {
      script_->clock += script_->extraPerTick[run][tick_];
    }
    ++tick_;
  }
  IterationResult iterate() override { return work(workLeft_); }
  void generatePath() override {
    if (workLeft_ == 0) {
      const auto run = static_cast<std::size_t>(run_);
      plan_.status = PlanStatus::kSolved;
      plan_.waypoints = {problem_.goal};
      plan_.cost = run < script_->planCost.size() ? script_->planCost[run] : 1.0;
    }
  }

 private:
  PlanningProblem problem_;
  std::shared_ptr<Script> script_;
  int run_;
  std::size_t tick_ = 0;
  std::int64_t workLeft_ = 5;
};

PlannerEntry clockedEntry(const std::shared_ptr<Script>& script) {
  PlannerEntry entry;
  entry.name = "clocked";
  entry.summary = "test double";
  entry.factory = [script](const PlanningProblem& problem, const ParamSet&, Rng) {
    return std::make_unique<ClockedPlanner>(problem, script);
  };
  return entry;
}

TrialConfig clockedConfig(const std::shared_ptr<Script>& script, std::int64_t runs) {
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  config.cpuRuns = runs;
  config.cpuClock = [script] { return script->clock; };
  return config;
}

TEST(TrialRuns, EachTickKeepsItsLeastCpuTimeOverTheRuns) {
  // Tick 2 is slow in run 1 (a stall of 5 ms), tick 5 in run 2 (2 ms), tick 7 in all three
  // (the planner's own work: 1 ms, 1.5 ms, 1.2 ms). The least of each tick is 10 us, except
  // tick 7's 1010 us.
  auto script = std::make_shared<Script>();
  script->extraPerTick = {{0, 0, 5e-3, 0, 0, 0, 0, 1e-3},
                          {0, 0, 0, 0, 0, 2e-3, 0, 1.5e-3},
                          {0, 0, 0, 0, 0, 0, 0, 1.2e-3}};
  const TrialResult result = runTrial(openRoom(), clockedEntry(script), clockedConfig(script, 3));
  EXPECT_EQ(script->runs, 3);
  const TrialRecord& r = result.record;
  ASSERT_EQ(r.status, TrialStatus::kReachedGoal);
  ASSERT_GT(result.tickCpuUs.size(), 8U);
  for (std::size_t t = 0; t < result.tickCpuUs.size(); ++t) {
    EXPECT_NEAR(result.tickCpuUs[t], t == 7 ? 1010.0 : 10.0, 1e-6) << "tick " << t;
  }
  EXPECT_NEAR(r.tickCpuMaxUs, 1010.0, 1e-6);
  EXPECT_NEAR(r.tickCpuP50Us, 10.0, 1e-6);
  EXPECT_EQ(r.minCpuOfRuns, 3);
  EXPECT_NEAR(r.setupCpuS, 3e-6, 1e-12);
  // Each total is its own least over the runs: run 3's (no stall, the smallest tick 7).
  const auto ticks = static_cast<double>(r.ticks);
  EXPECT_NEAR(r.totalCpuS, 3e-6 + ticks * 10e-6 + 1.2e-3, 1e-9);

  // One run: the stall is in the record.
  auto single = std::make_shared<Script>();
  single->extraPerTick = script->extraPerTick;
  const TrialResult one = runTrial(openRoom(), clockedEntry(single), clockedConfig(single, 1));
  EXPECT_EQ(single->runs, 1);
  EXPECT_NEAR(one.record.tickCpuMaxUs, 5010.0, 1e-6);
  EXPECT_EQ(one.record.minCpuOfRuns, 1);
  // Apart from the CPU-time fields (min_cpu_of_runs among them), the records are the same.
  EXPECT_EQ(withoutCpuFields(toJson(one.record)), withoutCpuFields(toJson(r)));
  EXPECT_EQ(toJson(r).at("min_cpu_of_runs"), 3);
}

TEST(TrialRuns, RunsThatDifferBeyondTheirCpuTimesAreRefused) {
  auto script = std::make_shared<Script>();
  script->planCost = {1.0, 1.0, 2.5};  // run 3 plans another cost: not deterministic
  EXPECT_THAT([&] { runTrial(openRoom(), clockedEntry(script), clockedConfig(script, 3)); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  AllOf(HasSubstr("run 3 of clocked on room"), HasSubstr("'planned_cost'"),
                        HasSubstr("not deterministic"))));
}

TEST(TrialRuns, MoreThanOneRunNeedsTheIterationsBudget) {
  auto script = std::make_shared<Script>();
  TrialConfig wall = clockedConfig(script, 2);
  wall.budgetMode = BudgetMode::kWallClock;
  EXPECT_THAT([&] { runTrial(openRoom(), clockedEntry(script), wall); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("cpu_runs: more than one run")));
  TrialConfig capped = clockedConfig(script, 2);
  capped.wallClockCapS = 10.0;
  EXPECT_THAT([&] { runTrial(openRoom(), clockedEntry(script), capped); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("cpu_runs")));
  EXPECT_THAT([&] { runTrial(openRoom(), clockedEntry(script), clockedConfig(script, 0)); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("cpu_runs: must be in [1, 1000]")));
  EXPECT_EQ(script->runs, 0);  // refused before any planner is set up
}

TEST(TrialRuns, RecordsWithoutTheFieldReadAsOneRun) {
  auto script = std::make_shared<Script>();
  nlohmann::json j =
      toJson(runTrial(openRoom(), clockedEntry(script), clockedConfig(script, 2)).record);
  EXPECT_EQ(fromJson(j, "test").minCpuOfRuns, 2);
  j.erase("min_cpu_of_runs");
  EXPECT_EQ(fromJson(j, "test").minCpuOfRuns, 1);
  j["min_cpu_of_runs"] = 0;
  EXPECT_THAT([&] { fromJson(j, "test"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("min_cpu_of_runs")));
}

}  // namespace
}  // namespace rtplan
