#include "bench_growth.hpp"

#include <algorithm>
#include <cstddef>
#include <map>
#include <regex>

#include <fmt/format.h>

namespace rtplan::cli {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<std::string> growthLines(const std::vector<BenchValue>& values) {
  // Case names are <planner>/<family>/env=<scenario>/samples=<n>[/...]: the same name with
  // another n is the same case at another budget.
  static const std::regex kSamples("/samples=([0-9]+)");
  std::map<std::string, std::map<long long, std::vector<double>>> groups;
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
    groups[group][std::stoll(match[1].str())].push_back(value.microseconds);
  }
  struct Row {
    std::string group;
    std::string budgets;
    std::string change;
    std::string ratio;
  };
  std::vector<Row> rows;
  for (const std::string& group : order) {
    const auto& budgets = groups.at(group);
    if (budgets.size() < 2) {
      continue;
    }
    const auto& [small, smallValues] = *budgets.begin();
    const auto& [large, largeValues] = *budgets.rbegin();
    const double from = median(smallValues);
    const double to = median(largeValues);
    rows.push_back({group, fmt::format("{} -> {}", small, large),
                    fmt::format("{:.4g} -> {:.4g} us", from, to),
                    from > 0.0 ? fmt::format("{:.2f}x", to / from) : "-"});
  }
  std::vector<std::string> lines;
  if (rows.empty()) {
    return lines;
  }
  std::size_t width[3] = {0, 0, 0};
  for (const Row& row : rows) {
    width[0] = std::max(width[0], row.group.size());
    width[1] = std::max(width[1], row.budgets.size());
    width[2] = std::max(width[2], row.change.size());
  }
  lines.emplace_back(
      "Growth from the smallest sample budget to the largest (tick cases: tick_p50_us; the "
      "others: time per iteration; the median of repetitions):");
  for (const Row& row : rows) {
    lines.push_back(fmt::format("  {:<{}}  {:>{}}  {:>{}}  {}", row.group, width[0], row.budgets,
                                width[1], row.change, width[2], row.ratio));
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
    const double microseconds =
        p50 != run.counters.end()
            ? p50->second.value
            : run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e6;
    values_.push_back({run.benchmark_name(), microseconds});
  }
  display_->ReportRuns(runs);
}

void GrowthCollector::Finalize() { display_->Finalize(); }

}  // namespace rtplan::cli
