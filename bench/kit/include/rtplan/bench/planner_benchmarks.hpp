#pragma once
// Google Benchmark cases for any registered planner (built-in or from a plugin), as
// `rtplan bench` and the micro-benchmark programs run them (docs/benchmarks.md, "Any planner:
// rtplan bench"). Each case builds its planners exactly as a trial does (makePlanner,
// TrialSimulation), with the case's first seed, then the next seeds as trials end.
//
// Families, named "<label>/<family>/env=<scenario>/samples=<n>[/phase=<phase>]":
//   setup                the planner factory (sampling, index build); freeing is not timed;
//   iterate, expansion   one iterate() from a fresh planner until its plan reaches the goal
//                        (or it goes idle), then the next seed's planner;
//   iterate, steady      one iterate() once the plan reaches the goal (real-time and anytime
//                        planners only); the robot stays at the start, no obstacles;
//   tick, expansion      one whole tick of a trial (obstacles, updateContext, N_e iterations,
//                        generatePath, robot step, hand-over) while the plan does not reach the
//                        goal; the time is the planner's thread CPU time in the tick;
//   tick, steady         the same for the ticks after the plan reaches the goal;
//   tick, settled        the steady ticks that add no node to the tree (real-time planners
//                        only). A real-time planner's tree may still grow after its plan
//                        first reaches the goal (RT-FMT's expansion goes on, RT-RRT* samples
//                        up to its node budget), more so with more samples: these ticks leave
//                        that growth out, so that two sample budgets compare the same work.
// The iterate cases call generatePath() every kIterationsPerPathCheck iterations (untimed) to
// see the plan's status, as a trial does after N_e iterations.
#include <cstddef>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "rtplan/framework/params.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::bench {

enum class Phase { kExpansion, kSteady, kSettled };

/// One planner configuration on one scene at one sample budget.
struct PlannerBenchCase {
  std::string label;  ///< the name's first part, e.g. "rt_fmt" or "rt_fmt:preset=safe"
  PlannerEntry planner;
  Scenario scenario;
  /// Experiment, N_e, dt, the first seed, the sample budget and the planner's parameters
  /// (plannerParams): what the tick cases run, and what the others build their planners with.
  TrialConfig trial;
};

/// How many iterations an iterate case runs between two untimed generatePath() calls.
constexpr int kIterationsPerPathCheck = 256;
/// An iterate case gives up (SkipWithError) on a seed whose plan has not reached the goal after
/// this many iterations per sample of the budget (an unreachable goal, a stalled planner).
constexpr std::size_t kIterationsPerSampleCap = 200;

void setupBench(benchmark::State& state, const PlannerBenchCase& c);
void iterateBench(benchmark::State& state, const PlannerBenchCase& c, Phase phase);
/// Counters: tick_p50_us, tick_p99_us, tick_max_us over the measured ticks (quantiles as the
/// trial records' tick_cpu_* fields take them);
/// node_updates_per_tick_max; iterations_per_tick, collision_checks_per_tick,
/// neighbor_queries_per_tick and node_updates_per_tick (the planner's PlannerCounters, the mean
/// over the measured ticks); tree_nodes_added_per_tick_max (0 in the settled case);
/// handover_us, context_us, iterations_us, path_us (the mean time
/// of each planner call of a measured tick, TrialSimulation::setPhaseTiming); tree_nodes;
/// trials (how many seeds were started).
void tickBench(benchmark::State& state, const PlannerBenchCase& c, Phase phase);

/// The families a case can register, in the order of registration.
const std::vector<std::string>& familyNames();  // {"setup", "iterate", "tick"}

/// Registers `families` (a subset of familyNames()) for the case; the steady iterate case only
/// for planners that declare realTime or anytime, the settled tick case only for realTime.
void registerPlannerBenchmarks(const PlannerBenchCase& c, const std::vector<std::string>& families);

/// How many cases of this process ended with an error (a planner that threw, a plan that never
/// reached the goal, no tick of the wanted phase in 3 trials in a row). A settled case without
/// a settled tick is not counted: it shows its message, but the tree's growth is a finding.
std::size_t failedCases();

}  // namespace rtplan::bench
