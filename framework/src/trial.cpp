#include "rtplan/framework/trial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan {

Experiment parseExperiment(std::int64_t number) {
  if (number < 1 || number > 3) {
    throw ConfigError(fmt::format("experiment: expected 1, 2 or 3, got {}", number));
  }
  return static_cast<Experiment>(number);
}

std::uint64_t plannerStreamSeed(std::uint64_t trialSeed) {
  return deriveSeed(trialSeed, "planner");
}

std::uint64_t obstacleStreamSeed(std::uint64_t trialSeed, std::size_t index,
                                 std::uint64_t obstacleSeed) {
  return deriveSeed(deriveSeed(trialSeed, "obstacle", index), "scene_seed", obstacleSeed);
}

void validate(const TrialConfig& config) {
  const auto require = [](bool ok, std::string_view field, std::string_view problem) {
    if (!ok) {
      throw ConfigError(fmt::format("{}: {}", field, problem));
    }
  };
  require(config.samples >= 1 && config.samples <= 10'000'000, "samples",
          "must be in [1, 10000000]");
  require(std::isfinite(config.dt) && config.dt > 0.0 && config.dt <= 1.0, "dt",
          "must be in (0, 1] seconds");
  require(config.iterationsPerTick >= 1 && config.iterationsPerTick <= 1'000'000, "n_e",
          "must be in [1, 1000000]");
  require(
      std::isfinite(config.tickBudgetUs) && config.tickBudgetUs > 0.0 && config.tickBudgetUs <= 1e7,
      "tick_budget_us", "must be in (0, 1e7] microseconds");
  require(std::isfinite(config.timeLimitS) && config.timeLimitS > 0.0 && config.timeLimitS <= 1e6,
          "time_limit_s", "must be in (0, 1e6] seconds");
  // Each tick keeps its CPU time for the percentiles: 10^10 ticks (1e6 s at dt 1e-4) would be
  // 80 GB before the trial ends.
  require(config.timeLimitS / config.dt <= 1e7, "time_limit_s",
          "time_limit_s / dt must be at most 1e7 ticks");
  require(std::isfinite(config.wallClockCapS) && config.wallClockCapS >= 0.0, "wall_clock_cap_s",
          "must be >= 0 seconds");
  require(config.cpuRuns >= 1 && config.cpuRuns <= 1000, "cpu_runs", "must be in [1, 1000]");
  const std::string runsProblem = cpuRunsProblem(config);
  require(runsProblem.empty(), "cpu_runs", runsProblem);
}

std::string cpuRunsProblem(const TrialConfig& config) {
  // Least times over runs only mean something when every run does the same work.
  if (config.cpuRuns > 1 &&
      (config.budgetMode != BudgetMode::kIterations || config.wallClockCapS > 0.0)) {
    return "more than one run needs the iterations budget and no wall-clock cap (no "
           "tick_budget_us, no wall_clock_cap_s): their runs would not do the same work";
  }
  return "";
}

std::vector<GoalStop> goalSequence(const Scenario& scenario) {
  if (scenario.goals.empty()) {
    return {GoalStop{scenario.goal, 0.0}};
  }
  return scenario.goals;
}

PlanningProblem planningProblem(const Scenario& scenario, std::size_t samples) {
  PlanningProblem problem;
  problem.world = scenario.world;
  problem.start = scenario.start;
  problem.goal = scenario.goal;
  problem.robotRadius = scenario.robot.radius;
  problem.goalTolerance = scenario.goalTolerance;
  problem.samples = samples;
  return problem;
}

TrialConfig trialConfigWith(const TickSettings& settings) {
  TrialConfig config;
  config.dt = settings.dt;
  config.iterationsPerTick = settings.iterationsPerTick;
  config.timeLimitS = settings.timeLimitS;
  config.wallClockCapS = settings.wallClockCapS;
  config.tickClock = settings.tickClock;
  config.cpuRuns = settings.cpuRuns;
  if (settings.tickBudgetUs > 0.0) {
    config.budgetMode = BudgetMode::kWallClock;
    config.tickBudgetUs = settings.tickBudgetUs;
  }
  return config;
}

ParamOverrides sceneParameterDefaults(const Scenario& scenario) {
  // fmt's "{}" is the shortest text that reads back to the same double.
  return {{"blocking_radius", fmt::format("{}", scenario.blockingRadius)},
          {"robot_speed", fmt::format("{}", scenario.robot.speed)}};
}

ParamSet resolvePlannerParams(const PlannerEntry& planner, const Scenario& scenario,
                              const ParamOverrides& overrides) {
  return ParamSet::resolve(planner.schema, overrides, fmt::format("planner '{}'", planner.name),
                           sceneParameterDefaults(scenario));
}

std::unique_ptr<Planner> makePlanner(const PlannerEntry& planner, const Scenario& scenario,
                                     std::size_t samples, std::uint64_t trialSeed,
                                     const ParamOverrides& overrides) {
  return planner.factory(planningProblem(scenario, samples),
                         resolvePlannerParams(planner, scenario, overrides),
                         Rng(plannerStreamSeed(trialSeed)));
}

}  // namespace rtplan
