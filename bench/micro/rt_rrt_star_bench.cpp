// Micro-benchmarks of RT-RRT* (planners/rt_rrt_star): one iterate() call once the sample
// budget is spent (the steady state: a sample that only seeds Q_r, a Q_r slice and a Q_s slice
// over the full tree), and one whole tick (updateContext with an obstacle circling the robot,
// N_e = 32 iterations, plan(), handOverRoot()) on the maze and the mine at 4500 samples, for
// both presets.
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

namespace rtplan {
namespace {

constexpr std::size_t kSamples = 4500;
constexpr int kIterationsPerTick = 32;

/// A planner whose k = 4500 attempts are spent, the robot still at the start.
std::unique_ptr<Planner> grownPlanner(const Scenario& scenario, const std::string& preset) {
  const PlannerEntry entry = planners::RtRrtStar::entry();
  const ParamSet params = ParamSet::resolve(entry.schema, {{"preset", preset}}, entry.name);
  std::unique_ptr<Planner> planner =
      entry.factory(planningProblem(scenario, kSamples), params, Rng(1));
  PlannerContext context;
  context.robot = scenario.start;
  context.goal = scenario.goal;
  const auto ticks = static_cast<int>(kSamples / kIterationsPerTick) + 2;
  for (int t = 0; t < ticks; ++t) {
    planner->updateContext(context);
    for (int i = 0; i < kIterationsPerTick; ++i) {
      planner->iterate();
    }
    planner->plan();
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

void tickBench(benchmark::State& state, const Scenario& scenario, const std::string& preset) {
  std::unique_ptr<Planner> planner = grownPlanner(scenario, preset);
  // A disc obstacle circling the start at a distance inside r_b + a few metres, so that nodes
  // are blocked and unblocked every tick; the robot stays at the start (no hand-over), which
  // keeps every benchmark iteration comparable.
  const double orbit = 0.5 * scenario.blockingRadius + 2.0 * scenario.robot.radius;
  const double angularSpeed = 1.0 / orbit;  // 1 m/s along the orbit
  double time = 0.0;
  PlannerContext context;
  context.robot = scenario.start;
  context.goal = scenario.goal;
  std::size_t blockedTicks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const double angle = angularSpeed * time;
    context.obstacles = {
        ObstacleObservation{scenario.start + orbit * Vec2(std::cos(angle), std::sin(angle)),
                            Vec2(-std::sin(angle), std::cos(angle)), DiscShape{0.5}}};
    context.time = time;
    time += 0.02;
    state.ResumeTiming();
    planner->updateContext(context);
    for (int i = 0; i < kIterationsPerTick; ++i) {
      planner->iterate();
    }
    const Plan& plan = planner->plan();
    benchmark::DoNotOptimize(plan.waypoints.data());
    planner->handOverRoot(scenario.start + Vec2(100.0, 100.0));  // far away: no hand-over
    blockedTicks += plan.reachesGoal ? 0 : 1;
  }
  state.counters["ticks_without_goal_path"] = static_cast<double>(blockedTicks);
  state.counters["tree_nodes"] = static_cast<double>(planner->treeSize());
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
