// Micro-benchmarks of RT-RRT* (planners/rt_rrt_star): one iterate() call once the sample
// budget is spent (the steady state: a sample that only seeds Q_r, a Q_r slice and a Q_s slice
// over the full tree), and one whole tick of Experiment 3 (TrialSimulation: obstacles,
// updateContext, N_e = 32 iterations, generatePath(), robot step, handOverRoot()) on the maze
// and the mine at 4500 samples, for both presets.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "rt_rrt_star/rt_rrt_star.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan {
namespace {

constexpr std::size_t kSamples = 4500;
constexpr int kIterationsPerTick = 32;

/// A planner whose k = 4500 attempts are spent, the robot still at the start.
std::unique_ptr<Planner> grownPlanner(const Scenario& scenario, const std::string& preset) {
  std::unique_ptr<Planner> planner =
      makePlanner(planners::RtRrtStar::entry(), scenario, kSamples, 1, {{"preset", preset}});
  PlannerContext context;
  context.goal = scenario.goal;
  const auto ticks = static_cast<int>(kSamples / kIterationsPerTick) + 2;
  for (int t = 0; t < ticks; ++t) {
    planner->updateContext(context);
    for (int i = 0; i < kIterationsPerTick; ++i) {
      planner->iterate();
    }
    planner->generatePath();
  }
  return planner;
}

void iterationBench(benchmark::State& state, const Scenario& scenario, const std::string& preset) {
  std::unique_ptr<Planner> planner = grownPlanner(scenario, preset);
  const PlannerCounters before = planner->counters();
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner->iterate());
  }
  const PlannerCounters after = planner->counters();
  state.counters["tree_nodes"] = static_cast<double>(planner->treeSize());
  state.counters["collision_checks"] =
      benchmark::Counter(static_cast<double>(after.collisionChecks - before.collisionChecks),
                         benchmark::Counter::kAvgIterations);
  state.counters["neighbor_queries"] =
      benchmark::Counter(static_cast<double>(after.neighborQueries - before.neighborQueries),
                         benchmark::Counter::kAvgIterations);
}

/// Whole ticks of Experiment 3 as a trial runs them (TrialSimulation): obstacles, context,
/// N_e = 32 iterations, GeneratePath, the robot's step and the root hand-over. A trial that
/// ends is replaced by the next seed's, outside the timing.
void tickBench(benchmark::State& state, const Scenario& scenario, const std::string& preset) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = kSamples;
  config.iterationsPerTick = kIterationsPerTick;
  config.plannerParams = {{"preset", preset}};
  const PlannerEntry entry = planners::RtRrtStar::entry();
  auto simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
  std::size_t ticksWithoutGoalPath = 0;
  for (auto _ : state) {
    if (simulation->finished()) {
      state.PauseTiming();
      ++config.seed;
      simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
      state.ResumeTiming();
    }
    simulation->step();
    ticksWithoutGoalPath += reachesGoal(simulation->planner().currentPlan().status) ? 0U : 1U;
  }
  state.counters["ticks_without_goal_path"] = static_cast<double>(ticksWithoutGoalPath);
  state.counters["tree_nodes"] = static_cast<double>(simulation->planner().treeSize());
}

void registerBenchmarks(const Registries& registries) {
  for (const std::string preset : {"rtfmt_baseline", "paper"}) {
    for (const std::string envName : {"maze", "mine"}) {
      const Scenario scenario = environments::resolveScenario(registries.environments, envName);
      benchmark::RegisterBenchmark(
          fmt::format("rt_rrt_star_iterate/preset={}/env={}/samples={}", preset, envName, kSamples)
              .c_str(),
          [scenario, preset](benchmark::State& state) { iterationBench(state, scenario, preset); });
      benchmark::RegisterBenchmark(
          fmt::format("rt_rrt_star_tick/preset={}/env={}/samples={}/n_e={}", preset, envName,
                      kSamples, kIterationsPerTick)
              .c_str(),
          [scenario, preset](benchmark::State& state) { tickBench(state, scenario, preset); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  rtplan::registerBenchmarks(registries);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
