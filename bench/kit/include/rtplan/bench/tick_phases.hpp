#pragma once

// Where a tick's time goes: TrialSimulation's per-call timings (setPhaseTiming) summed over the
// measured ticks and reported as benchmark counters, the mean per tick in microseconds.

#include <cstddef>
#include <string>

#include <benchmark/benchmark.h>

#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::bench {

struct PhaseTotals {
  TickPhases sum;
  std::size_t ticks = 0;

  void add(const TickPhases& p) {
    sum.handOverS += p.handOverS;
    sum.contextS += p.contextS;
    sum.iterationsS += p.iterationsS;
    sum.pathS += p.pathS;
    ++ticks;
  }

  /// Counters <prefix>handover_us, context_us, iterations_us and path_us.
  void report(benchmark::State& state, const std::string& prefix) const {
    if (ticks == 0) {
      return;
    }
    const double toMeanUs = 1e6 / static_cast<double>(ticks);
    state.counters[prefix + "handover_us"] = sum.handOverS * toMeanUs;
    state.counters[prefix + "context_us"] = sum.contextS * toMeanUs;
    state.counters[prefix + "iterations_us"] = sum.iterationsS * toMeanUs;
    state.counters[prefix + "path_us"] = sum.pathS * toMeanUs;
  }
};

}  // namespace rtplan::bench
