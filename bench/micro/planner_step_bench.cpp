// Micro-benchmarks of the planners' unit of work: one iterate() call of FMT* and RRT* on the
// built-in maze and mine, the planner set-up (sampling and index build), and one whole trial.
//
// A batch planner goes idle once its plan is complete, so the step benchmarks rebuild it
// (outside the timed region) with the next seed whenever that happens; the time per
// iteration is then the average over whole plans, early (small tree) and late alike.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench_main.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan {
namespace {

/// Everything needed to build a fresh planner of one kind for one problem.
struct PlannerCase {
  PlannerEntry entry;
  ParamSet params;
  PlanningProblem problem;

  std::unique_ptr<Planner> make(std::uint64_t seed) const {
    return entry.factory(problem, params, Rng(seed));
  }
};

void addCounters(PlannerCounters& total, const PlannerCounters& c) {
  total.iterations += c.iterations;
  total.collisionChecks += c.collisionChecks;
  total.neighborQueries += c.neighborQueries;
}

void stepBench(benchmark::State& state, const PlannerCase& planner) {
  std::uint64_t seed = 1;
  std::unique_ptr<Planner> current = planner.make(seed);
  PlannerCounters total;
  std::uint64_t plans = 0;
  for (auto _ : state) {
    if (current->iterate() == IterationResult::kIdle) {
      state.PauseTiming();
      addCounters(total, current->counters());
      ++plans;
      current = planner.make(++seed);
      state.ResumeTiming();
      benchmark::DoNotOptimize(current->iterate());  // this benchmark iteration still does work
    }
  }
  addCounters(total, current->counters());
  const auto perIteration = [&](std::uint64_t value) {
    return benchmark::Counter(static_cast<double>(value), benchmark::Counter::kAvgIterations);
  };
  state.counters["collision_checks"] = perIteration(total.collisionChecks);
  state.counters["neighbor_queries"] = perIteration(total.neighborQueries);
  state.counters["plans_completed"] = static_cast<double>(plans);
}

void setupBench(benchmark::State& state, const PlannerCase& planner) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    std::unique_ptr<Planner> built = planner.make(seed++);
    benchmark::DoNotOptimize(built.get());
    state.PauseTiming();
    built.reset();  // freeing the tree is not set-up
    state.ResumeTiming();
  }
}

void trialBench(benchmark::State& state, const Scenario& scenario, const PlannerEntry& entry,
                const TrialConfig& config) {
  double ticks = 0.0;
  double tickP99 = 0.0;
  double reached = 0.0;
  for (auto _ : state) {
    const TrialResult result = runTrial(scenario, entry, config);
    ticks += static_cast<double>(result.record.ticks);
    tickP99 += result.record.tickCpuP99Us;
    reached += result.record.status == TrialStatus::kReachedGoal ? 1.0 : 0.0;
    benchmark::DoNotOptimize(result.record.executedCost);
  }
  state.counters["ticks"] = benchmark::Counter(ticks, benchmark::Counter::kAvgIterations);
  state.counters["tick_cpu_p99_us"] =
      benchmark::Counter(tickP99, benchmark::Counter::kAvgIterations);
  state.counters["reached_goal"] = benchmark::Counter(reached, benchmark::Counter::kAvgIterations);
}

void registerBenchmarks(const Registries& registries) {
  constexpr std::size_t kStepSamples = 4500;
  for (const std::string plannerName : {"fmt_star", "rrt_star"}) {
    const PlannerEntry& entry = registries.planners.get(plannerName);
    for (const std::string envName : {"maze", "mine"}) {
      const Scenario scenario = environments::resolveScenario(registries.environments, envName);
      const PlannerCase planner{entry, ParamSet::resolve(entry.schema, {}, plannerName),
                                planningProblem(scenario, kStepSamples)};
      benchmark::RegisterBenchmark(
          fmt::format("planner_step/{}/env={}/samples={}", plannerName, envName, kStepSamples)
              .c_str(),
          [planner](benchmark::State& state) { stepBench(state, planner); });
      if (plannerName == "fmt_star") {  // RRT* sets up nothing but an empty tree
        benchmark::RegisterBenchmark(
            fmt::format("planner_setup/{}/env={}/samples={}", plannerName, envName, kStepSamples)
                .c_str(),
            [planner](benchmark::State& state) { setupBench(state, planner); })
            ->Unit(benchmark::kMicrosecond);
      }
    }
  }

  TrialConfig config;
  config.experiment = Experiment::kWaitForGlobalPath;
  config.samples = 1500;
  config.seed = 1;
  const Scenario maze = environments::resolveScenario(registries.environments, "maze");
  const PlannerEntry& fmtStar = registries.planners.get("fmt_star");
  benchmark::RegisterBenchmark(
      fmt::format("trial/fmt_star/env=maze/experiment=1/samples={}", config.samples).c_str(),
      [maze, fmtStar, config](benchmark::State& state) {
        trialBench(state, maze, fmtStar, config);
      })
      ->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  rtplan::registerBenchmarks(registries);
  return rtplan::bench::runRegisteredBenchmarks(argc, argv);
}
