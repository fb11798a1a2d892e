// RT-FMT's ticks in Experiment 3 on the built-in maze and mine at 4500 and 45000 samples, as
// TrialSimulation runs them (obstacles, updateContext, N_e = 32 iterations, generatePath,
// robot step, handOverRoot), split by phase:
//   rt_fmt/tick/.../phase=expansion: ticks that start before the goal is in the tree;
//   rt_fmt/tick/.../phase=steady: the ticks after it (rewiring, root changes, blocking).
// The time of a benchmark iteration is the planner's thread CPU time in that tick (manual
// time, the value the trial record's tick_cpu_* percentiles are made of); ticks of the other
// phase are run in between and not counted. A trial that ends (or, for the expansion ticks,
// whose goal is in the tree) is replaced by the next seed's.
// Counters: tick_p50_us, tick_p99_us, tick_max_us over the measured ticks, and
// node_updates_per_tick_max, the most cost-bookkeeping work (PlannerCounters::nodeUpdates) in
// one measured tick: a count that does not depend on the machine's load, but on which ticks
// were measured; Google Benchmark runs for a fixed time, so a faster build measures more
// ticks and reaches later seeds (compare builds with a short --benchmark_min_time, which
// covers the first seed only). handover_us,
// context_us, iterations_us and path_us: the mean time of each planner call of a measured
// tick (TrialSimulation::setPhaseTiming, monotonic clock), where a tick's time goes.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"
#include "tick_phases.hpp"

namespace rtplan {
namespace {

enum class Phase { kExpansion, kSteady };

double percentile(std::vector<double> values, double q) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

void tickBench(benchmark::State& state, const PlannerEntry& entry, const Scenario& scenario,
               std::size_t samples, Phase phase) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = samples;
  auto simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
  simulation->setPhaseTiming(true);
  std::vector<double> tickUs;
  std::uint64_t maxUpdates = 0;
  bench::PhaseTotals phases;
  for (auto _ : state) {
    for (;;) {  // run ticks until one of the wanted phase has been measured
      const bool expansionOver =
          phase == Phase::kExpansion && reachesGoal(simulation->planner().currentPlan().status);
      if (simulation->finished() || expansionOver) {
        ++config.seed;
        simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
        simulation->setPhaseTiming(true);
      }
      const bool steady = reachesGoal(simulation->planner().currentPlan().status);
      const std::uint64_t updatesBefore = simulation->planner().counters().nodeUpdates;
      simulation->step();
      if (steady == (phase == Phase::kSteady)) {
        const double seconds = simulation->lastTickCpuS();
        state.SetIterationTime(seconds);
        tickUs.push_back(seconds * 1e6);
        maxUpdates =
            std::max(maxUpdates, simulation->planner().counters().nodeUpdates - updatesBefore);
        phases.add(simulation->lastTickPhases());
        break;
      }
    }
  }
  state.counters["tick_p50_us"] = percentile(tickUs, 0.50);
  state.counters["tick_p99_us"] = percentile(tickUs, 0.99);
  state.counters["tick_max_us"] = percentile(tickUs, 1.0);
  state.counters["node_updates_per_tick_max"] = static_cast<double>(maxUpdates);
  phases.report(state, "");
  state.counters["tree_nodes"] = static_cast<double>(simulation->planner().treeSize());
  state.counters["trials"] = static_cast<double>(config.seed);
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  static const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  static const rtplan::Scenario maze =
      rtplan::environments::resolveScenario(registries.environments, "maze");
  static const rtplan::Scenario mine =
      rtplan::environments::resolveScenario(registries.environments, "mine");
  for (const rtplan::Scenario* scenario : {&maze, &mine}) {
    for (const std::size_t samples : {4500UL, 45000UL}) {
      for (const auto& [phase, phaseName] : {std::pair{rtplan::Phase::kExpansion, "expansion"},
                                             std::pair{rtplan::Phase::kSteady, "steady"}}) {
        benchmark::RegisterBenchmark(fmt::format("rt_fmt/tick/env={}/samples={}/phase={}",
                                                 scenario->name, samples, phaseName)
                                         .c_str(),
                                     [scenario, samples, phase = phase](benchmark::State& state) {
                                       rtplan::tickBench(state, registries.planners.get("rt_fmt"),
                                                         *scenario, samples, phase);
                                     })
            ->UseManualTime()
            ->Unit(benchmark::kMicrosecond);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
