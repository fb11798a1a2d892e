// RT-FMT's unit of work on the built-in maze and mine at 500, 4500 and 45000 samples:
//   rt_fmt/iteration/...: one iterate() (one step each of Q_o, ExpandFMT and Q_r), with an
//   obstacle circling the start so that blocking and rewiring from obstacles are measured;
//   rt_fmt/tick/...: one whole tick of Experiment 3 as TrialSimulation runs it (obstacles,
//   updateContext, N_e = 32 iterations, generatePath, robot step, handOverRoot), including the
//   root changes and their O(|T|) cost recomputation.
#include <cmath>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan {
namespace {

/// The planner alone, with an obstacle circling the robot at 1.5 r_b (one turn every 10 s) so
/// that blocking, unblocking and rewiring from obstacles are part of the measured work.
class CirclingObstacle {
 public:
  CirclingObstacle(const Scenario& scenario, std::size_t samples)
      : scenario_(scenario),
        planner_(makePlanner(planners::RtFmt::entry(), scenario, samples, 1)) {}

  PlannerContext context() const {
    PlannerContext c;
    c.goal = scenario_.goal;
    const double angle = 2.0 * 3.14159265358979 * static_cast<double>(tick_) * 0.02 / 10.0;
    const double radius = 1.5 * scenario_.blockingRadius;
    c.obstacles.push_back(
        ObstacleObservation{scenario_.start + radius * Vec2(std::cos(angle), std::sin(angle)),
                            Vec2::Zero(), DiscShape{}});
    return c;
  }
  void nextContext() {
    ++tick_;
    planner_->updateContext(context());
  }
  Planner& planner() { return *planner_; }

 private:
  const Scenario& scenario_;
  std::unique_ptr<Planner> planner_;
  std::int64_t tick_ = 0;
};

void iterationBench(benchmark::State& state, const Scenario& scenario, std::size_t samples) {
  CirclingObstacle sim(scenario, samples);
  sim.nextContext();
  int sinceContext = 0;
  for (auto _ : state) {
    if (++sinceContext == 32) {  // a new context every N_e iterations, outside the timing
      state.PauseTiming();
      sim.nextContext();
      sinceContext = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(sim.planner().iterate());
  }
  state.counters["tree_nodes"] = static_cast<double>(sim.planner().treeSize());
}

/// Whole ticks of Experiment 3 as a trial runs them (TrialSimulation): obstacles, context,
/// N_e = 32 iterations, GeneratePath, the robot's step and the root hand-over. A trial that
/// ends is replaced by the next seed's, outside the timing.
void tickBench(benchmark::State& state, const Scenario& scenario, std::size_t samples) {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = samples;
  const PlannerEntry entry = planners::RtFmt::entry();
  auto simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
  for (auto _ : state) {
    if (simulation->finished()) {
      state.PauseTiming();
      ++config.seed;
      simulation = std::make_unique<TrialSimulation>(scenario, entry, config);
      state.ResumeTiming();
    }
    simulation->step();
  }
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
    for (const std::size_t samples : {500UL, 4500UL, 45000UL}) {
      benchmark::RegisterBenchmark(
          fmt::format("rt_fmt/iteration/env={}/samples={}", scenario->name, samples).c_str(),
          [scenario, samples](benchmark::State& state) {
            rtplan::iterationBench(state, *scenario, samples);
          });
      benchmark::RegisterBenchmark(
          fmt::format("rt_fmt/tick/env={}/samples={}", scenario->name, samples).c_str(),
          [scenario, samples](benchmark::State& state) {
            rtplan::tickBench(state, *scenario, samples);
          })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
