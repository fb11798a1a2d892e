// rtplan's FMT* and RRT* against OMPL's (1.5, Debian 12's libompl-dev) on the built-in maze at
// 4500 and 45 000 samples, in thread CPU time (UseManualTime with CLOCK_THREAD_CPUTIME_ID), one
// benchmark iteration = one whole plan for seed 1, 2, 3, ... (the same seeds for both sides).
//
// FMT*: both sides get the SAME free samples (OMPL's state sampler replays rtplan's draw), the
// same r_n (OMPL's radius multiplier is chosen so that its eq. gives rtplan's radius for its own
// n = samples + start + goal; the `radius` counters show both) and the same collision checks
// (the state validity checker and the motion validator call rtplan's world). OMPL runs in radius
// mode (setNearestK(false)) with its default nearest-neighbour structure (GNAT, no thread
// safety), collision-check caching on, heuristics off. The time covers everything from the
// problem to the path: rtplan's construction (rejection sampling, index build) and iterations;
// OMPL's setup and solve (its sampler replays points that are already free, so OMPL does not
// pay for rejected candidates: this favours OMPL).
//
// RRT*: k-nearest on both sides, k = ceil(k_rrt log(n + 1)) with OMPL's k_rrt and the same
// rewire factor (1.1), range (0.2 x the bounds diagonal), goal bias 0.05 and sample budget
// (OMPL stops after that many iterations). The samples differ (each side its own random
// stream; OMPL's seeded once per process), so the costs agree only statistically. OMPL's default
// delayCC stays on.
//
// The counter `path_cost` is the mean cost of the plans (so "same cost" is visible). After the
// table, one line per planner and sample count gives rtplan's thread CPU over OMPL's:
//   ratio rtplan/OMPL thread CPU fmt_star/env=maze/samples=4500: 0.123
// The checkers are the bench's own minimal ones (the world's exact tests, nothing else): the
// bridge's (ompl_bridge/) also test the sensed obstacles and count atomically, work that
// rtplan's planners do not do in a static world.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "fmt_star/fmt_star.hpp"
#include "rrt_star/rrt_star.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/free_space.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/planner_kit/sampling.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rtplan {
namespace {

double threadCpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Vec2 toVec(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

/// Hands out the given points in order (then wraps), so OMPL's FMT* sees rtplan's samples.
class ReplaySampler final : public ob::StateSampler {
 public:
  ReplaySampler(const ob::StateSpace* space, std::shared_ptr<const std::vector<Vec2>> points)
      : ob::StateSampler(space), points_(std::move(points)) {}
  void sampleUniform(ob::State* state) override {
    const Vec2& p = (*points_)[next_++ % points_->size()];
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    s->values[0] = p.x();
    s->values[1] = p.y();
  }
  void sampleUniformNear(ob::State* state, const ob::State* /*near*/, double /*d*/) override {
    sampleUniform(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* /*mean*/, double /*sd*/) override {
    sampleUniform(state);
  }

 private:
  std::shared_ptr<const std::vector<Vec2>> points_;
  std::size_t next_ = 0;
};

class DiscValidity final : public ob::StateValidityChecker {
 public:
  DiscValidity(const ob::SpaceInformationPtr& si, const PlanningProblem& problem)
      : ob::StateValidityChecker(si), problem_(problem) {}
  bool isValid(const ob::State* state) const override {
    return problem_.world->isDiscFree(toVec(state), problem_.robotRadius);
  }

 private:
  PlanningProblem problem_;
};

class SweptDiscMotion final : public ob::MotionValidator {
 public:
  SweptDiscMotion(const ob::SpaceInformationPtr& si, const PlanningProblem& problem)
      : ob::MotionValidator(si), problem_(problem) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool free = problem_.world->isSegmentFree(toVec(a), toVec(b), problem_.robotRadius);
    free ? ++valid_ : ++invalid_;
    return free;
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& lastValid) const override {
    const bool free = checkMotion(a, b);
    if (!free) {
      if (lastValid.first != nullptr) {
        si_->copyState(lastValid.first, a);
      }
      lastValid.second = 0.0;
    }
    return free;
  }

 private:
  PlanningProblem problem_;
};

/// OMPL's FMT* with its radius readable (NNr_ and calculateRadius are protected).
class FmtProbe final : public og::FMT {
 public:
  using og::FMT::FMT;
  double radius() const { return NNr_; }
  double radiusFor(unsigned int n) const { return calculateRadius(2, n); }
};

struct OmplSetup {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
};

OmplSetup omplSetup(const PlanningProblem& problem,
                    std::shared_ptr<const std::vector<Vec2>> replay) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  const Box& bounds = problem.world->bounds();
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.min.x());
  b.setLow(1, bounds.min.y());
  b.setHigh(0, bounds.max.x());
  b.setHigh(1, bounds.max.y());
  space->setBounds(b);
  if (replay) {
    space->setStateSamplerAllocator([replay](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<ReplaySampler>(s, replay);
    });
  }
  OmplSetup setup;
  setup.si = std::make_shared<ob::SpaceInformation>(space);
  setup.si->setStateValidityChecker(std::make_shared<DiscValidity>(setup.si, problem));
  setup.si->setMotionValidator(std::make_shared<SweptDiscMotion>(setup.si, problem));
  setup.si->setup();
  setup.pdef = std::make_shared<ob::ProblemDefinition>(setup.si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space);
  ob::ScopedState<ob::RealVectorStateSpace> goal(space);
  start[0] = problem.start.x();
  start[1] = problem.start.y();
  goal[0] = problem.goal.x();
  goal[1] = problem.goal.y();
  setup.pdef->setStartAndGoalStates(start, goal, 1e-9);  // the goal state itself, as rtplan
  setup.pdef->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(setup.si));
  return setup;
}

/// Runs a planner to its plan; returns the plan's cost (NaN when it failed).
double runToPlan(Planner& planner) {
  while (planner.iterate() != IterationResult::kIdle) {
  }
  planner.generatePath();
  const Plan& plan = planner.currentPlan();
  return plan.status == PlanStatus::kSolved ? plan.cost : std::nan("");
}

double omplCost(const OmplSetup& setup, const ob::PlannerStatus& status) {
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    return std::nan("");
  }
  return setup.pdef->getSolutionPath()->as<og::PathGeometric>()->length();
}

void reportCosts(benchmark::State& state, double costSum, double radiusSum, int failures) {
  state.counters["path_cost"] = benchmark::Counter(costSum, benchmark::Counter::kAvgIterations);
  if (radiusSum > 0.0) {
    state.counters["radius"] = benchmark::Counter(radiusSum, benchmark::Counter::kAvgIterations);
  }
  state.counters["failures"] = failures;
}

void rtplanFmtBench(benchmark::State& state, const PlanningProblem& problem) {
  std::uint64_t seed = 0;
  double costSum = 0.0;
  double radiusSum = 0.0;
  int failures = 0;
  for (auto _ : state) {
    ++seed;
    const double start = threadCpuNow();
    planners::FmtStar planner(problem, planners::FmtStarParams{}, Rng(seed));
    const double cost = runToPlan(planner);
    state.SetIterationTime(threadCpuNow() - start);
    failures += std::isnan(cost) ? 1 : 0;
    costSum += std::isnan(cost) ? 0.0 : cost;
    radiusSum += planner.radius();
  }
  reportCosts(state, costSum, radiusSum, failures);
}

void omplFmtBench(benchmark::State& state, const PlanningProblem& problem) {
  std::uint64_t seed = 0;
  double costSum = 0.0;
  double radiusSum = 0.0;
  int failures = 0;
  const planners::FmtStarParams params;
  for (auto _ : state) {
    ++seed;
    // rtplan's samples and radius for this seed, outside the timing.
    Rng rng(seed);
    const auto maxTrials = static_cast<std::uint64_t>(problem.samples) *
                           static_cast<std::uint64_t>(params.maxTrialsPerSample);
    planner_kit::FreeSamples samples = planner_kit::sampleFree(*problem.world, problem.robotRadius,
                                                               problem.samples, maxTrials, rng);
    const double freeMeasure = estimateFreeMeasure(
        samples.trials, samples.points.size(), problem.world->bounds().area(), params.freeMeasure);
    const double radius =
        prmStarRadius(samples.points.size(), freeMeasure, params.gammaS, params.radiusLog);
    const auto nodes = static_cast<unsigned int>(samples.points.size() + 2);  // + start, goal
    auto replay = std::make_shared<const std::vector<Vec2>>(std::move(samples.points));

    const double start = threadCpuNow();
    OmplSetup setup = omplSetup(problem, replay);
    auto fmtPlanner = std::make_shared<FmtProbe>(setup.si);
    fmtPlanner->setNumSamples(static_cast<unsigned int>(replay->size()));
    fmtPlanner->setNearestK(false);
    fmtPlanner->setCacheCC(true);
    fmtPlanner->setHeuristics(false);
    fmtPlanner->setProblemDefinition(setup.pdef);
    fmtPlanner->setup();
    // OMPL's sampleFree() re-estimates the free volume as the space's measure times the
    // fraction of valid samples, which is 1 here (the replayed samples are free): the radius
    // multiplier absorbs the difference, so that OMPL's r for its n = samples + start + goal
    // is rtplan's r_n.
    fmtPlanner->setFreeSpaceVolume(setup.si->getStateSpace()->getMeasure());
    fmtPlanner->setRadiusMultiplier(1.0);
    fmtPlanner->setRadiusMultiplier(radius / fmtPlanner->radiusFor(nodes));
    const ob::PlannerStatus status = fmtPlanner->solve(ob::plannerNonTerminatingCondition());
    state.SetIterationTime(threadCpuNow() - start);
    const double cost = omplCost(setup, status);
    failures += std::isnan(cost) ? 1 : 0;
    costSum += std::isnan(cost) ? 0.0 : cost;
    radiusSum += fmtPlanner->radius();
  }
  reportCosts(state, costSum, radiusSum, failures);
}

void rtplanRrtBench(benchmark::State& state, const PlanningProblem& problem) {
  std::uint64_t seed = 0;
  double costSum = 0.0;
  int failures = 0;
  planners::RrtStarParams params;
  params.useKNearest = true;
  for (auto _ : state) {
    ++seed;
    const double start = threadCpuNow();
    planners::RrtStar planner(problem, params, Rng(seed));
    const double cost = runToPlan(planner);
    state.SetIterationTime(threadCpuNow() - start);
    failures += std::isnan(cost) ? 1 : 0;
    costSum += std::isnan(cost) ? 0.0 : cost;
  }
  reportCosts(state, costSum, 0.0, failures);
}

void omplRrtBench(benchmark::State& state, const PlanningProblem& problem) {
  std::uint64_t seed = 0;
  double costSum = 0.0;
  int failures = 0;
  const planners::RrtStarParams params;
  for (auto _ : state) {
    ++seed;
    const double start = threadCpuNow();
    OmplSetup setup = omplSetup(problem, nullptr);
    auto rrt = std::make_shared<og::RRTstar>(setup.si);
    rrt->setKNearest(true);
    rrt->setRewireFactor(params.rewireFactor);
    rrt->setGoalBias(params.goalBias);
    rrt->setRange(0.2 * problem.world->bounds().size().norm());
    rrt->setProblemDefinition(setup.pdef);
    rrt->setup();
    // RRTstar evaluates the condition once per sampling iteration: the sample budget.
    ob::IterationTerminationCondition iterations(static_cast<unsigned int>(problem.samples));
    const ob::PlannerStatus status = rrt->solve(iterations);
    state.SetIterationTime(threadCpuNow() - start);
    const double cost = omplCost(setup, status);
    failures += std::isnan(cost) ? 1 : 0;
    costSum += std::isnan(cost) ? 0.0 : cost;
  }
  reportCosts(state, costSum, 0.0, failures);
}

void registerBenchmarks(const Registries& registries) {
  const Scenario maze = environments::resolveScenario(registries.environments, "maze");
  for (const std::size_t samples : {std::size_t{4500}, std::size_t{45000}}) {
    const PlanningProblem problem = planningProblem(maze, samples);
    const int fmtRuns = samples > 10000 ? 3 : 10;
    const int rrtRuns = samples > 10000 ? 2 : 5;
    const auto add = [&](const std::string& name, auto bench, int runs) {
      benchmark::RegisterBenchmark(
          fmt::format("{}/env=maze/samples={}", name, samples).c_str(),
          [problem, bench](benchmark::State& state) { bench(state, problem); })
          ->UseManualTime()
          ->Iterations(runs)
          ->Unit(benchmark::kMillisecond);
    };
    add("fmt_star/rtplan", rtplanFmtBench, fmtRuns);
    add("fmt_star/ompl", omplFmtBench, fmtRuns);
    add("rrt_star_k/rtplan", rtplanRrtBench, rrtRuns);
    add("rrt_star_k/ompl", omplRrtBench, rrtRuns);
  }
}

}  // namespace
}  // namespace rtplan

namespace rtplan {
namespace {

/// The console output, then one line per planner and sample count that ran on both sides:
/// rtplan's thread CPU per plan over OMPL's (the manual time is thread CPU), the project's
/// speed comparison with OMPL (docs/benchmarks.md).
class RatioReporter final : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
        // "fmt_star/rtplan/env=maze/samples=4500/..." -> side "rtplan", key "fmt_star ..."
        const std::string name = run.benchmark_name();
        const std::size_t first = name.find('/');
        const std::size_t second = name.find('/', first + 1);
        const std::size_t tail = name.find("/iterations");
        if (first == std::string::npos || second == std::string::npos) {
          continue;
        }
        const std::string key = name.substr(0, first) + name.substr(second, tail - second);
        const std::string side = name.substr(first + 1, second - first - 1);
        (side == "rtplan" ? rtplan_ : ompl_)[key] = run.GetAdjustedRealTime();
      }
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [key, ours] : rtplan_) {
      const auto theirs = ompl_.find(key);
      if (theirs != ompl_.end() && theirs->second > 0.0) {
        GetOutputStream() << fmt::format("ratio rtplan/OMPL thread CPU {}: {:.3f}\n", key,
                                         ours / theirs->second);
      }
    }
  }

 private:
  std::map<std::string, double> rtplan_;
  std::map<std::string, double> ompl_;
};

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);  // once, before any OMPL random stream exists: reproducible runs
  const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  rtplan::registerBenchmarks(registries);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  rtplan::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
