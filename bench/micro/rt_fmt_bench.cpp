// RT-FMT's unit of work on the built-in maze and mine at 500, 4500 and 45000 samples, with
// a dynamic obstacle circling near the robot so that blocking, unblocking and rewiring from
// obstacles are part of the measured work:
//   rt_fmt/iteration/...: one iterate() (one step each of Q_o, ExpandFMT and Q_r);
//   rt_fmt/tick/...: one whole tick as the scheduler runs it (updateContext, N_e = 32
//   iterations, plan, robot step, handOverRoot), including the root changes and their
//   O(|T|) cost recomputation.
#include <cmath>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan {
namespace {

/// The robot, the circling obstacle and the planner, advanced one tick at a time.
class Simulation {
 public:
  Simulation(const Scenario& scenario, std::size_t samples)
      : scenario_(scenario),
        planner_(planningProblem(scenario, samples), planners::RtFmtParams{}, Rng(1)),
        robot_(scenario.start) {}

  PlannerContext context() const {
    PlannerContext c;
    c.robot = robot_;
    c.goal = scenario_.goal;
    // Circles the robot at 1.5 r_b, one turn every 10 s.
    const double angle = 2.0 * 3.14159265358979 * static_cast<double>(tick_) * 0.02 / 10.0;
    const double radius = 1.5 * scenario_.blockingRadius;
    c.obstacles.push_back(ObstacleObservation{
        robot_ + radius * Vec2(std::cos(angle), std::sin(angle)), Vec2::Zero(), DiscShape{}});
    return c;
  }

  void tick() {
    planner_.updateContext(context());
    for (int i = 0; i < 32; ++i) {
      planner_.iterate();
    }
    const Plan& plan = planner_.plan();
    if (!plan.waypoints.empty()) {
      const Vec2 offset = plan.waypoints.front() - robot_;
      const double d = offset.norm();
      if (d > 0.5 * scenario_.robot.radius) {
        robot_ += offset * std::min(1.0, scenario_.robot.speed * 0.02 / d);
      }
    }
    planner_.handOverRoot(robot_);
    if ((robot_ - scenario_.goal).norm() < scenario_.goalTolerance) {
      robot_ = scenario_.start;  // keep going: the benchmark may outlast one trip
    }
    ++tick_;
  }

  planners::RtFmt& planner() { return planner_; }

 private:
  const Scenario& scenario_;
  planners::RtFmt planner_;
  Vec2 robot_;
  std::int64_t tick_ = 0;
};

void iterationBench(benchmark::State& state, const Scenario& scenario, std::size_t samples) {
  Simulation sim(scenario, samples);
  int sinceContext = 0;
  for (auto _ : state) {
    if (++sinceContext == 32) {  // a new context every N_e iterations, outside the timing
      state.PauseTiming();
      sim.planner().updateContext(sim.context());
      sinceContext = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(sim.planner().iterate());
  }
  state.counters["tree_nodes"] = static_cast<double>(sim.planner().treeSize());
}

void tickBench(benchmark::State& state, const Scenario& scenario, std::size_t samples) {
  Simulation sim(scenario, samples);
  for (auto _ : state) {
    sim.tick();
  }
  state.counters["tree_nodes"] = static_cast<double>(sim.planner().treeSize());
  state.counters["blocked"] = static_cast<double>(sim.planner().blockedCount());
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
