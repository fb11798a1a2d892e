#pragma once
// `rtplan bench`: Google Benchmark cases for any registered planner, plugins included
// (rtplan/bench/planner_benchmarks.hpp; docs/benchmarks.md, "Any planner: rtplan bench").

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rtplan/framework/registry.hpp"

namespace rtplan::cli {

struct BenchOptions {
  /// NAME or NAME:key=value,key=value (that configuration's parameters).
  std::vector<std::string> planners;
  std::vector<std::string> scenarios;
  std::vector<std::size_t> samples{4500};
  int experiment = 0;  ///< of the tick cases; 0: 3 for real-time planners, 1 for the others
  std::vector<std::string> plannerSets;  ///< --set key=value, for every planner
  std::vector<std::string> families{"setup", "iterate", "tick"};
  std::uint64_t seed = 1;  ///< the first seed of every case
  std::int64_t iterationsPerTick = 32;
  double dt = 0.02;
  /// Google Benchmark's own flags (--benchmark_filter=..., --benchmark_out=..., ...).
  std::vector<std::string> benchmarkFlags;
};

/// Validates every case (planner, scenario, parameters, experiment: a ConfigError names the
/// problem before anything runs), registers them and runs Google Benchmark. Returns the exit
/// code: 0, or 1 if a case ended with an error.
int bench(const Registries& registries, const BenchOptions& options);

}  // namespace rtplan::cli
