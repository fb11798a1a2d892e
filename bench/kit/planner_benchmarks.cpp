#include "rtplan/bench/planner_benchmarks.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>

#include <fmt/format.h>

#include "rtplan/bench/tick_phases.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/stats.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::bench {
namespace {

/// A tick case gives up after this many trials in a row without a tick of its phase.
constexpr int kTrialsWithoutPhase = 3;

std::atomic<std::size_t> failed{0};

/// Ends a case with an error (Google Benchmark prints it; failedCases() counts it).
void fail(benchmark::State& state, const std::string& message) {
  ++failed;
  state.SkipWithError(message.c_str());
}

/// The phases in the order of registration, with the names the cases carry.
constexpr EnumTable<Phase, 3> kPhaseNames{
    {{Phase::kExpansion, "expansion"}, {Phase::kSteady, "steady"}, {Phase::kSettled, "settled"}}};

/// Whether a tick belongs to `phase`: `steady` = the plan reached the goal before the tick,
/// `grew` = the tick added tree nodes.
bool inPhase(Phase phase, bool steady, bool grew) {
  switch (phase) {
    case Phase::kExpansion:
      return !steady;
    case Phase::kSteady:
      return steady;
    case Phase::kSettled:
      return steady && !grew;
  }
  return false;
}

void addCounters(PlannerCounters& total, const PlannerCounters& now, const PlannerCounters& base) {
  total.iterations += now.iterations - base.iterations;
  total.collisionChecks += now.collisionChecks - base.collisionChecks;
  total.neighborQueries += now.neighborQueries - base.neighborQueries;
  total.nodeUpdates += now.nodeUpdates - base.nodeUpdates;
}

/// The planner of an iterate case: built as a trial builds it, told the goal, and for the
/// steady phase grown (untimed) until its plan reaches the goal.
class IterateDriver {
 public:
  IterateDriver(const PlannerBenchCase& c, Phase phase) : case_(c), phase_(phase) {}

  /// A fresh planner for `seed`. False (with the reason in `error`) if the steady phase's plan
  /// never reached the goal.
  bool start(std::uint64_t seed, std::string& error) {
    planner_ = makePlanner(case_.planner, case_.scenario, case_.trial.samples, seed,
                           case_.trial.plannerParams);
    planner_->updateContext(PlannerContext{case_.scenario.goal, {}});
    iterations_ = 0;
    if (phase_ == Phase::kSteady) {
      while (!reachesGoal(planner_->currentPlan().status)) {
        for (std::int64_t i = 0; i < case_.trial.iterationsPerTick; ++i) {
          planner_->iterate();
        }
        iterations_ += static_cast<std::size_t>(case_.trial.iterationsPerTick);
        planner_->generatePath();
        if (planner_->currentPlan().status == PlanStatus::kFailed || overCap()) {
          error = fmt::format("seed {}: the plan did not reach the goal in {} iterations ({})",
                              seed, iterations_, toString(planner_->currentPlan().status));
          return false;
        }
      }
    }
    base_ = planner_->counters();
    return true;
  }

  Planner& planner() { return *planner_; }
  const PlannerCounters& base() const { return base_; }

  /// After `n` more measured iterations (the last one's result `last`): whether the phase is
  /// over for this planner (untimed: it calls generatePath()).
  bool phaseOver(int n, IterationResult last) {
    iterations_ += static_cast<std::size_t>(n);
    planner_->generatePath();
    const PlanStatus status = planner_->currentPlan().status;
    if (status == PlanStatus::kFailed) {
      return true;
    }
    return phase_ == Phase::kExpansion &&
           (reachesGoal(status) || last == IterationResult::kIdle || overCap());
  }

 private:
  bool overCap() const {
    return iterations_ > kIterationsPerSampleCap * std::max<std::size_t>(1, case_.trial.samples);
  }

  const PlannerBenchCase& case_;
  Phase phase_;
  std::unique_ptr<Planner> planner_;
  PlannerCounters base_;
  std::size_t iterations_ = 0;
};

}  // namespace

void setupBench(benchmark::State& state, const PlannerBenchCase& c) {
  std::uint64_t seed = c.trial.seed;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the loop variable
    std::unique_ptr<Planner> built =
        makePlanner(c.planner, c.scenario, c.trial.samples, seed++, c.trial.plannerParams);
    benchmark::DoNotOptimize(built.get());
    state.PauseTiming();
    built.reset();  // freeing the tree is not set-up
    state.ResumeTiming();
  }
}

void iterateBench(benchmark::State& state, const PlannerBenchCase& c, Phase phase) {
  IterateDriver driver(c, phase);
  std::uint64_t seed = c.trial.seed;
  std::string error;
  if (!driver.start(seed, error)) {
    fail(state, error);
    return;
  }
  PlannerCounters total;
  std::uint64_t planners = 1;
  int sinceCheck = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the loop variable
    const IterationResult result = driver.planner().iterate();
    if (++sinceCheck < kIterationsPerPathCheck && result != IterationResult::kIdle) {
      continue;
    }
    state.PauseTiming();
    if (driver.phaseOver(sinceCheck, result)) {
      addCounters(total, driver.planner().counters(), driver.base());
      ++planners;
      if (!driver.start(++seed, error)) {
        fail(state, error);
        state.ResumeTiming();
        break;
      }
    }
    sinceCheck = 0;
    state.ResumeTiming();
  }
  addCounters(total, driver.planner().counters(), driver.base());
  const auto perIteration = [](std::uint64_t value) {
    return benchmark::Counter(static_cast<double>(value), benchmark::Counter::kAvgIterations);
  };
  state.counters["collision_checks"] = perIteration(total.collisionChecks);
  state.counters["neighbor_queries"] = perIteration(total.neighborQueries);
  state.counters["node_updates"] = perIteration(total.nodeUpdates);
  state.counters["planners"] = static_cast<double>(planners);
  state.counters["tree_nodes"] = static_cast<double>(driver.planner().treeSize());
}

void tickBench(benchmark::State& state, const PlannerBenchCase& c, Phase phase) {
  TrialConfig config = c.trial;
  auto simulation = std::make_unique<TrialSimulation>(c.scenario, c.planner, config);
  simulation->setPhaseTiming(true);
  std::vector<double> tickUs;
  std::uint64_t maxUpdates = 0;
  std::size_t maxAdded = 0;
  bench::PhaseTotals phases;
  PlannerCounters work;  // summed over the measured ticks
  int trialsWithoutPhase = 0;
  bool measuredThisTrial = false;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the loop variable
    for (;;) {            // run ticks until one of the wanted phase has been measured
      const bool expansionOver =
          phase == Phase::kExpansion && reachesGoal(simulation->planner().currentPlan().status);
      if (simulation->finished() || expansionOver) {
        trialsWithoutPhase = measuredThisTrial ? 0 : trialsWithoutPhase + 1;
        if (trialsWithoutPhase == kTrialsWithoutPhase) {
          break;
        }
        measuredThisTrial = false;
        ++config.seed;
        simulation = std::make_unique<TrialSimulation>(c.scenario, c.planner, config);
        simulation->setPhaseTiming(true);
      }
      const bool steady = reachesGoal(simulation->planner().currentPlan().status);
      const PlannerCounters before = simulation->planner().counters();
      const std::size_t treeBefore = simulation->planner().treeSize();
      simulation->step();
      const std::size_t treeAfter = simulation->planner().treeSize();
      if (inPhase(phase, steady, treeAfter != treeBefore)) {
        const double seconds = simulation->lastTickCpuS();
        state.SetIterationTime(seconds);
        tickUs.push_back(seconds * 1e6);
        const PlannerCounters after = simulation->planner().counters();
        maxUpdates = std::max(maxUpdates, after.nodeUpdates - before.nodeUpdates);
        addCounters(work, after, before);
        maxAdded = std::max(maxAdded, treeAfter > treeBefore ? treeAfter - treeBefore : 0);
        phases.add(simulation->lastTickPhases());
        measuredThisTrial = true;
        break;
      }
    }
    if (trialsWithoutPhase == kTrialsWithoutPhase) {
      const std::string message =
          fmt::format("{} trials in a row (seeds up to {}) had no {} tick", kTrialsWithoutPhase,
                      config.seed, enumName(kPhaseNames, phase));
      if (phase == Phase::kSettled) {
        // A finding, not a failure: the tree grew in every steady tick of these trials.
        state.SkipWithError((message + ": the tree grew in every steady tick").c_str());
      } else {
        fail(state, message);
      }
      break;
    }
  }
  state.counters["tick_p50_us"] = quantile(tickUs, 0.50);
  state.counters["tick_p99_us"] = quantile(tickUs, 0.99);
  state.counters["tick_max_us"] = quantile(tickUs, 1.0);
  state.counters["node_updates_per_tick_max"] = static_cast<double>(maxUpdates);
  // The planner's own counts, per measured tick: work that does not depend on the machine.
  const auto perTick = [&](std::uint64_t total) {
    return tickUs.empty() ? 0.0 : static_cast<double>(total) / static_cast<double>(tickUs.size());
  };
  state.counters["iterations_per_tick"] = perTick(work.iterations);
  state.counters["collision_checks_per_tick"] = perTick(work.collisionChecks);
  state.counters["neighbor_queries_per_tick"] = perTick(work.neighborQueries);
  state.counters["node_updates_per_tick"] = perTick(work.nodeUpdates);
  state.counters["tree_nodes_added_per_tick_max"] = static_cast<double>(maxAdded);
  phases.report(state, "");
  state.counters["tree_nodes"] = static_cast<double>(simulation->planner().treeSize());
  state.counters["trials"] = static_cast<double>(config.seed - c.trial.seed + 1);
}

/// Runs a case's body; an exception (a plugin's planner that throws) fails the case, not the
/// program.
template <typename Body>
void guarded(benchmark::State& state, const Body& body) {
  try {
    body();
  } catch (const std::exception& e) {
    fail(state, e.what());
  }
}

std::size_t failedCases() { return failed.load(); }

const std::vector<std::string>& familyNames() {
  static const std::vector<std::string> names{"setup", "iterate", "tick"};
  return names;
}

void registerPlannerBenchmarks(const PlannerBenchCase& c,
                               const std::vector<std::string>& families) {
  const auto wanted = [&](const char* family) {
    return std::find(families.begin(), families.end(), family) != families.end();
  };
  const std::string base =
      fmt::format("env={}/samples={}", c.scenario.name, static_cast<std::size_t>(c.trial.samples));
  if (wanted("setup")) {
    benchmark::RegisterBenchmark(
        fmt::format("{}/setup/{}", c.label, base).c_str(),
        [c](benchmark::State& state) { guarded(state, [&] { setupBench(state, c); }); })
        ->Unit(benchmark::kMicrosecond);
  }
  const bool keepsPlanning = c.planner.capabilities.realTime || c.planner.capabilities.anytime;
  for (const auto& [phase, name] : kPhaseNames) {
    const bool iterated = phase == Phase::kExpansion || (phase == Phase::kSteady && keepsPlanning);
    if (wanted("iterate") && iterated) {
      benchmark::RegisterBenchmark(
          fmt::format("{}/iterate/{}/phase={}", c.label, base, name).c_str(),
          [c, phase = phase](benchmark::State& state) {
            guarded(state, [&] { iterateBench(state, c, phase); });
          });
    }
  }
  for (const auto& [phase, name] : kPhaseNames) {
    if (wanted("tick") && (phase != Phase::kSettled || c.planner.capabilities.realTime)) {
      benchmark::RegisterBenchmark(fmt::format("{}/tick/{}/phase={}", c.label, base, name).c_str(),
                                   [c, phase = phase](benchmark::State& state) {
                                     guarded(state, [&] { tickBench(state, c, phase); });
                                   })
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace rtplan::bench
