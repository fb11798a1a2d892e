#include "bench_growth.hpp"

#include <algorithm>
#include <cstddef>
#include <map>
#include <regex>
#include <utility>

#include <fmt/format.h>

#include "rtplan/framework/stats.hpp"

namespace rtplan::cli {

std::vector<std::string> growthLines(const std::vector<BenchValue>& values) {
  // Case names are <planner>/<family>/env=<scenario>/samples=<n>[/...]: the same name with
  // another n is the same case at another budget.
  static const std::regex kSamples("/samples=([0-9]+)");
  std::map<std::string, std::map<long long, std::vector<BenchValue>>> groups;
  std::vector<std::string> order;  // the groups in the order their first case ran
  for (const BenchValue& value : values) {
    std::smatch match;
    if (!std::regex_search(value.name, match, kSamples)) {
      continue;
    }
    const std::string group =
        std::string(match.prefix()) + "/samples=*" + std::string(match.suffix());
    if (groups.find(group) == groups.end()) {
      order.push_back(group);
    }
    groups[group][std::stoll(match[1].str())].push_back(value);
  }
  struct Row {
    std::string group;
    std::string budgets;
    std::string change;
    std::string ratio;
    std::string work;  // a tick case's node updates per tick, or empty
  };
  const auto ratio = [](double from, double to) {
    return from > 0.0 ? fmt::format("{:.2f}x", to / from) : std::string("-");
  };
  const auto medianOf = [](const std::vector<BenchValue>& runs, double BenchValue::*field) {
    std::vector<double> v;
    v.reserve(runs.size());
    for (const BenchValue& run : runs) {
      v.push_back(run.*field);
    }
    return quantile(std::move(v), 0.5);  // the median
  };
  std::vector<Row> rows;
  for (const std::string& group : order) {
    const auto& budgets = groups.at(group);
    if (budgets.size() < 2) {
      continue;
    }
    const auto& [small, smallRuns] = *budgets.begin();
    const auto& [large, largeRuns] = *budgets.rbegin();
    const double from = medianOf(smallRuns, &BenchValue::microseconds);
    const double to = medianOf(largeRuns, &BenchValue::microseconds);
    Row row{group, fmt::format("{} -> {}", small, large),
            fmt::format("{:.4g} -> {:.4g} us", from, to), ratio(from, to), ""};
    const double workFrom = medianOf(smallRuns, &BenchValue::nodeUpdatesPerTick);
    const double workTo = medianOf(largeRuns, &BenchValue::nodeUpdatesPerTick);
    if (workFrom >= 0.0 && workTo >= 0.0) {
      row.work = fmt::format("node updates/tick {:.4g} -> {:.4g}  {}", workFrom, workTo,
                             ratio(workFrom, workTo));
    }
    rows.push_back(row);
  }
  std::vector<std::string> lines;
  if (rows.empty()) {
    return lines;
  }
  std::size_t width[4] = {0, 0, 0, 0};
  for (const Row& row : rows) {
    width[0] = std::max(width[0], row.group.size());
    width[1] = std::max(width[1], row.budgets.size());
    width[2] = std::max(width[2], row.change.size());
    width[3] = std::max(width[3], row.ratio.size());
  }
  lines.emplace_back(
      "Growth from the smallest sample budget to the largest (tick cases: tick_p50_us, and the "
      "planner's node updates per tick; the others: time per iteration; the median of "
      "repetitions):");
  for (const Row& row : rows) {
    std::string line =
        fmt::format("  {:<{}}  {:>{}}  {:>{}}  {:>{}}", row.group, width[0], row.budgets, width[1],
                    row.change, width[2], row.ratio, width[3]);
    if (!row.work.empty()) {
      line += "  " + row.work;
    }
    lines.push_back(line);
  }
  return lines;
}

GrowthCollector::GrowthCollector() : display_(benchmark::CreateDefaultDisplayReporter()) {}

bool GrowthCollector::ReportContext(const Context& context) {
  display_->SetOutputStream(&GetOutputStream());
  display_->SetErrorStream(&GetErrorStream());
  return display_->ReportContext(context);
}

void GrowthCollector::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& run : runs) {
    if (run.error_occurred || run.run_type != Run::RT_Iteration) {
      continue;
    }
    const auto p50 = run.counters.find("tick_p50_us");
    const auto work = run.counters.find("node_updates_per_tick");
    const double microseconds =
        p50 != run.counters.end()
            ? p50->second.value
            : run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e6;
    values_.push_back({run.benchmark_name(), microseconds,
                       work != run.counters.end() ? work->second.value : -1.0});
  }
  display_->ReportRuns(runs);
}

void GrowthCollector::Finalize() { display_->Finalize(); }

}  // namespace rtplan::cli
