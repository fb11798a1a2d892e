// RT-FMT's ticks in Experiment 3 on the built-in maze and mine at 4500 and 45000 samples, as
// TrialSimulation runs them (obstacles, updateContext, N_e = 32 iterations, generatePath,
// robot step, handOverRoot), split by phase:
//   rt_fmt/tick/.../phase=expansion: ticks that start before the goal is in the tree;
//   rt_fmt/tick/.../phase=steady: the ticks after it (rewiring, root changes, blocking);
//   rt_fmt/tick/.../phase=settled: the steady ticks that add no node to the tree.
// The time of a benchmark iteration is the planner's thread CPU time in that tick (manual
// time, the value the trial record's tick_cpu_* percentiles are made of); ticks of the other
// phase are run in between and not counted. A trial that ends (or, for the expansion ticks,
// whose goal is in the tree) is replaced by the next seed's.
// Counters: tick_p50_us, tick_p99_us, tick_max_us over the measured ticks, and
// node_updates_per_tick_max, the most cost-bookkeeping work (PlannerCounters::nodeUpdates) in
// one measured tick: a count that does not depend on the machine's load, but on which ticks
// were measured; Google Benchmark runs for a fixed time, so a faster build measures more
// ticks and reaches later seeds (compare builds with a short --benchmark_min_time, which
// covers the first seed only); iterations_per_tick, collision_checks_per_tick,
// neighbor_queries_per_tick and node_updates_per_tick, the planner's counters per measured
// tick (means). handover_us,
// context_us, iterations_us and path_us: the mean time of each planner call of a measured
// tick (TrialSimulation::setPhaseTiming, monotonic clock), where a tick's time goes.
// The cases are the benchmark kit's tick family (rtplan/bench/planner_benchmarks.hpp), the
// same that `rtplan bench --planner rt_fmt --benchmarks tick` runs.
#include <cstddef>

#include "bench_main.hpp"
#include "rtplan/bench/planner_benchmarks.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"

int main(int argc, char** argv) {
  const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  for (const char* scene : {"maze", "mine"}) {
    for (const std::size_t samples : {4500UL, 45000UL}) {
      rtplan::bench::PlannerBenchCase c{
          "rt_fmt",
          registries.planners.get("rt_fmt"),
          rtplan::environments::resolveScenario(registries.environments, scene),
          {}};
      c.trial.experiment = rtplan::Experiment::kDynamic;
      c.trial.samples = samples;
      rtplan::bench::registerPlannerBenchmarks(c, {"tick"});
    }
  }
  return rtplan::bench::runRegisteredBenchmarks(argc, argv);
}
