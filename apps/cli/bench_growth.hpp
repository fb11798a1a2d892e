#pragma once

// The growth table of `rtplan bench`: with two or more sample budgets, how much each case's
// cost grows from the smallest budget to the largest (issue 10's "steady-state tick cost from
// 4500 to 45 000 samples"), printed after Google Benchmark's own table.

#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace rtplan::cli {

/// One measured case: its name, and the value the growth compares (a tick case's median tick
/// in µs, or any other case's real time per iteration in µs); for a tick case also the
/// planner's node updates per tick (its own count of cost bookkeeping, which does not depend
/// on the machine), negative for the other cases.
struct BenchValue {
  std::string name;
  double microseconds = 0.0;
  double nodeUpdatesPerTick = -1.0;
};

/// The lines of the growth table (empty when no case ran at two sample budgets). Cases are
/// grouped by their name without its `samples=N` part; repetitions of a case give their median.
/// A tick case's line ends with the growth of its node updates per tick.
std::vector<std::string> growthLines(const std::vector<BenchValue>& values);

/// A display reporter that shows what Google Benchmark's default one would (console, JSON or
/// CSV, by --benchmark_format) and keeps each successful run's BenchValue.
class GrowthCollector : public benchmark::BenchmarkReporter {
 public:
  GrowthCollector();
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;
  const std::vector<BenchValue>& values() const { return values_; }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> display_;
  std::vector<BenchValue> values_;
};

}  // namespace rtplan::cli
