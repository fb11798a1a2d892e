#pragma once

// The main() of rtplan's Google Benchmark programs: register, parse Google Benchmark's flags
// (an unknown flag is an error, exit 1), run the selected benchmarks.

#include <benchmark/benchmark.h>

namespace rtplan::bench {

/// Runs the benchmarks registered so far (call after registering them).
inline int runRegisteredBenchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace rtplan::bench
