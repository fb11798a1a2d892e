// Micro-benchmarks of RT-RRT* (planners/rt_rrt_star), at 4500 and 45 000 samples:
//   rt_rrt_star_iterate: one iterate() call once the sample budget is spent (a sample that only
//     seeds Q_r, a Q_r slice and a Q_s slice over the full tree), the robot at the start;
//   rt_rrt_star_tick: one whole tick of Experiment 3 as a trial runs it (TrialSimulation:
//     obstacles, updateContext, N_e = 32 iterations, generatePath(), robot step, the root
//     hand-over), trials from their start: expansion and steady state mixed, so the counters
//     split them (steady = the sample budget spent);
//   rt_rrt_star_steady_tick: the steady state only: the tree grown with the robot at the start,
//     then ticks of Experiment 3 driven by hand (the same calls as TrialSimulation) while the
//     robot follows the plans.
// Tick counters: p50/p99/max thread CPU per tick [us] over all the ticks run; rt_rrt_star_tick
// also the mean time of each planner call per tick (rtplan/bench/tick_phases.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench_main.hpp"
#include "rt_rrt_star/rt_rrt_star.hpp"
#include "rtplan/bench/tick_phases.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/cpu_clock.hpp"
#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/robot_motion.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/stats.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan {
namespace {

constexpr int kIterationsPerTick = 32;

/// Thread-CPU quantiles of ticks as counters.
void tickCounters(benchmark::State& state, const std::string& prefix, std::vector<double> us) {
  if (us.empty()) {
    return;
  }
  state.counters[prefix + "p50_us"] = quantile(us, 0.50);
  state.counters[prefix + "p99_us"] = quantile(us, 0.99);
  state.counters[prefix + "max_us"] = *std::max_element(us.begin(), us.end());
  state.counters[prefix + "ticks"] = static_cast<double>(us.size());
}

/// A planner whose k = `samples` attempts are spent, the robot still at the start.
std::unique_ptr<Planner> grownPlanner(const Scenario& scenario, const ParamOverrides& params,
                                      std::size_t samples) {
  std::unique_ptr<Planner> planner =
      makePlanner(planners::RtRrtStar::entry(), scenario, samples, 1, params);
  PlannerContext context;
  context.goal = scenario.goal;
  const auto ticks = static_cast<int>(samples / kIterationsPerTick) + 2;
  for (int t = 0; t < ticks; ++t) {
    planner->updateContext(context);
    for (int i = 0; i < kIterationsPerTick; ++i) {
      planner->iterate();
    }
    planner->generatePath();
  }
  return planner;
}

void iterationBench(benchmark::State& state, const Scenario& scenario, const std::string& preset,
                    std::size_t samples) {
  std::unique_ptr<Planner> planner = grownPlanner(scenario, {{"preset", preset}}, samples);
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
void tickBench(benchmark::State& state, const Scenario& scenario, const std::string& preset,
               std::size_t samples) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = samples;
  config.iterationsPerTick = kIterationsPerTick;
  config.plannerParams = {{"preset", preset}};
  const PlannerEntry entry = planners::RtRrtStar::entry();
  auto simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
  simulation->setPhaseTiming(true);
  std::size_t ticksWithoutGoalPath = 0;
  std::vector<double> expansionUs;
  std::vector<double> steadyUs;
  bench::PhaseTotals expansionPhases;
  bench::PhaseTotals steadyPhases;
  for (auto _ : state) {
    if (simulation->finished()) {
      state.PauseTiming();
      ++config.seed;
      simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
      simulation->setPhaseTiming(true);
      state.ResumeTiming();
    }
    simulation->step();
    state.PauseTiming();
    const auto& planner = dynamic_cast<const planners::RtRrtStar&>(simulation->planner());
    const bool steady = planner.attempts() >= samples;
    (steady ? steadyUs : expansionUs).push_back(1e6 * simulation->lastTickCpuS());
    (steady ? steadyPhases : expansionPhases).add(simulation->lastTickPhases());
    ticksWithoutGoalPath += reachesGoal(planner.currentPlan().status) ? 0U : 1U;
    state.ResumeTiming();
  }
  state.counters["ticks_without_goal_path"] = static_cast<double>(ticksWithoutGoalPath);
  state.counters["tree_nodes"] = static_cast<double>(simulation->planner().treeSize());
  tickCounters(state, "expansion_", std::move(expansionUs));
  tickCounters(state, "steady_", std::move(steadyUs));
  expansionPhases.report(state, "expansion_");
  steadyPhases.report(state, "steady_");
}

/// Steady-state ticks of Experiment 3: the tree grown first (robot at the start), then the
/// calls of TrialSimulation::step() by hand: obstacles, context, N_e iterations, GeneratePath,
/// the robot's step and the root hand-over; per-tick thread CPU covers the planner's calls.
void steadyTickBench(benchmark::State& state, const Scenario& scenario,
                     const ParamOverrides& params, std::size_t samples) {
  std::unique_ptr<Planner> planner = grownPlanner(scenario, params, samples);
  std::vector<DynamicObstacle> obstacles;
  for (std::size_t i = 0; i < scenario.dynamicObstacles.size(); ++i) {
    const DynamicObstacleSpec& spec = scenario.dynamicObstacles[i];
    obstacles.emplace_back(spec, obstacleStreamSeed(1, i, spec.seed), *scenario.world);
  }
  const double dt = 0.02;
  Vec2 robot = scenario.start;
  std::vector<double> tickUs;
  for (auto _ : state) {
    PlannerContext context;
    context.goal = scenario.goal;
    for (DynamicObstacle& obstacle : obstacles) {
      obstacle.advance(dt, *scenario.world);
      if ((obstacle.position() - robot).norm() < scenario.sensingRange) {
        context.obstacles.push_back(obstacle.observe());
      }
    }
    const double start = threadCpuSeconds();
    planner->updateContext(context);
    for (int i = 0; i < kIterationsPerTick; ++i) {
      planner->iterate();
    }
    planner->generatePath();
    const Plan& plan = planner->currentPlan();
    if (!plan.waypoints.empty()) {
      robot =
          steerRobot(robot, plan.waypoints.front(), scenario.robot, dt, *scenario.world).position;
    }
    planner->handOverRoot(robot);
    tickUs.push_back(1e6 * (threadCpuSeconds() - start));
  }
  state.counters["tree_nodes"] = static_cast<double>(planner->treeSize());
  state.counters["goal_distance"] = (robot - scenario.goal).norm();
  tickCounters(state, "", std::move(tickUs));
}

void registerBenchmarks(const Registries& registries) {
  for (const std::size_t samples : {std::size_t{4500}, std::size_t{45000}}) {
    for (const std::string preset : {"rtfmt_baseline", "paper"}) {
      for (const std::string envName : {"maze", "mine"}) {
        const Scenario scenario = environments::resolveScenario(registries.environments, envName);
        benchmark::RegisterBenchmark(
            fmt::format("rt_rrt_star_iterate/preset={}/env={}/samples={}", preset, envName, samples)
                .c_str(),
            [scenario, preset, samples](benchmark::State& state) {
              iterationBench(state, scenario, preset, samples);
            });
        benchmark::RegisterBenchmark(
            fmt::format("rt_rrt_star_tick/preset={}/env={}/samples={}/n_e={}", preset, envName,
                        samples, kIterationsPerTick)
                .c_str(),
            [scenario, preset, samples](benchmark::State& state) {
              tickBench(state, scenario, preset, samples);
            })
            ->Unit(benchmark::kMicrosecond);
        // A fixed number of ticks: the robot is still on its way after 400 (8 s).
        benchmark::RegisterBenchmark(
            fmt::format("rt_rrt_star_steady_tick/preset={}/env={}/samples={}/n_e={}", preset,
                        envName, samples, kIterationsPerTick)
                .c_str(),
            [scenario, preset, samples](benchmark::State& state) {
              steadyTickBench(state, scenario, {{"preset", preset}}, samples);
            })
            ->Iterations(400)
            ->Unit(benchmark::kMicrosecond);
      }
    }
    // The declared faster variant (docs/rt-rrt-star.md, "search_ball_floor"): eq. (2)'s ball
    // without the robot-radius floor, so |X_near| stays about k_max as the density grows. At
    // 4500 samples the floor does not bind (the same ticks as rtfmt_baseline): 45 000 only.
    if (samples != 45000) {
      continue;
    }
    const std::string envName = "maze";
    const Scenario scenario = environments::resolveScenario(registries.environments, envName);
    benchmark::RegisterBenchmark(
        fmt::format("rt_rrt_star_steady_tick/preset=rtfmt_baseline/search_ball_floor=0.01/"
                    "env={}/samples={}/n_e={}",
                    envName, samples, kIterationsPerTick)
            .c_str(),
        [scenario, samples](benchmark::State& state) {
          steadyTickBench(state, scenario,
                          {{"preset", "rtfmt_baseline"}, {"search_ball_floor", "0.01"}}, samples);
        })
        ->Iterations(400)
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  rtplan::registerBenchmarks(registries);
  return rtplan::bench::runRegisteredBenchmarks(argc, argv);
}
