// runTrial: one trial to its end, run config.cpuRuns times when asked, keeping the least CPU
// times. A trial in iterations mode does the same work in every run (the seed decides
// everything but the clock), so what one run's tick has on top of another's is the machine's:
// another process, an interrupt, or a virtual CPU stalled by its host, which the guest charges
// to the thread as CPU time. Each tick's least time over the runs is the planner's own work,
// on memory that the first run touched (so the least also hides page faults in ticks).
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/stats.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan {
namespace {

TrialResult runOnce(const Scenario& scenario, const PlannerEntry& planner,
                    const TrialConfig& config) {
  TrialSimulation simulation(scenario, planner, config);
  while (simulation.step()) {
  }
  return simulation.result();
}

/// The first field in which two records (CPU fields stripped) differ, for the error message.
std::string firstDifference(const nlohmann::json& first, const nlohmann::json& other) {
  constexpr std::size_t kShown = 80;
  const auto shown = [](const nlohmann::json& value) {
    std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return text.size() > kShown ? text.substr(0, kShown) + "..." : text;
  };
  for (const auto& item : first.items()) {
    const auto it = other.find(item.key());
    if (it == other.end()) {
      return fmt::format("'{}' is missing", item.key());
    }
    if (*it != item.value()) {
      return fmt::format("'{}' is {} against {}", item.key(), shown(*it), shown(item.value()));
    }
  }
  return "a field is added";
}

/// `into` keeps the least of its CPU times and `other`'s (the same trial, another run).
void keepLeastCpu(TrialResult& into, const TrialResult& other) {
  TrialRecord& r = into.record;
  const TrialRecord& o = other.record;
  r.setupCpuS = std::min(r.setupCpuS, o.setupCpuS);
  r.totalCpuS = std::min(r.totalCpuS, o.totalCpuS);
  if (r.planningCpuS && o.planningCpuS) {
    r.planningCpuS = std::min(*r.planningCpuS, *o.planningCpuS);
  }
  for (std::size_t i = 0; i < r.legs.size() && i < o.legs.size(); ++i) {
    if (r.legs[i].planningCpuS && o.legs[i].planningCpuS) {
      r.legs[i].planningCpuS = std::min(*r.legs[i].planningCpuS, *o.legs[i].planningCpuS);
    }
  }
  r.threadCpuShare = std::max(r.threadCpuShare, o.threadCpuShare);  // the least disturbed run
  for (std::size_t i = 0; i < into.tickCpuUs.size() && i < other.tickCpuUs.size(); ++i) {
    into.tickCpuUs[i] = std::min(into.tickCpuUs[i], other.tickCpuUs[i]);
  }
}

}  // namespace

TrialResult runTrial(const Scenario& scenario, const PlannerEntry& planner,
                     const TrialConfig& config) {
  validate(config);
  TrialResult result = runOnce(scenario, planner, config);
  if (config.cpuRuns == 1) {
    return result;
  }
  const nlohmann::json reference = withoutCpuFields(toJson(result.record));
  for (std::int64_t run = 2; run <= config.cpuRuns; ++run) {
    const TrialResult again = runOnce(scenario, planner, config);
    const nlohmann::json record = withoutCpuFields(toJson(again.record));
    if (record != reference) {
      throw std::runtime_error(fmt::format(
          "cpu_runs: run {} of {} on {} (seed {}) differs from run 1 beyond its CPU times: {}; "
          "the planner is not deterministic for this seed",
          run, result.record.planner, result.record.scenario, result.record.seed,
          firstDifference(reference, record)));
    }
    keepLeastCpu(result, again);
  }
  TrialRecord& r = result.record;
  const std::vector<double>& ticks = result.tickCpuUs;
  r.tickCpuP50Us = quantile(ticks, 0.50);
  r.tickCpuP99Us = quantile(ticks, 0.99);
  r.tickCpuMaxUs = ticks.empty() ? 0.0 : *std::max_element(ticks.begin(), ticks.end());
  r.minCpuOfRuns = config.cpuRuns;
  return result;
}

}  // namespace rtplan
