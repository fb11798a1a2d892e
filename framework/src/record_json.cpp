#include "rtplan/framework/record_json.hpp"

#include <string_view>

namespace rtplan {
namespace {

template <typename T>
nlohmann::json orNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

bool isCpuField(std::string_view key) { return key.find("_cpu_") != std::string_view::npos; }

}  // namespace

nlohmann::json toJson(const TrialRecord& r) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [key, value] : r.params) {
    std::visit([&, k = key](const auto& v) { params[k] = v; }, value);
  }
  nlohmann::json resolved = nlohmann::json::object();
  for (const auto& [key, value] : r.resolved) {
    resolved[key] = value;
  }
  return {
      {"scenario", r.scenario},
      {"planner", r.planner},
      {"planner_origin", r.plannerOrigin},
      {"planner_version", r.plannerVersion},
      {"experiment", r.experiment},
      {"samples", r.samples},
      {"seed", r.seed},
      {"planner_seed", r.plannerSeed},
      {"obstacle_seeds", r.obstacleSeeds},
      {"status", toString(r.status)},
      {"failure_reason", r.failureReason},
      {"planned_cost", orNull(r.plannedCost)},
      {"executed_cost", r.executedCost},
      {"planning_time_s", orNull(r.planningTimeS)},
      {"planning_cpu_s", orNull(r.planningCpuS)},
      {"planning_iterations", orNull(r.planningIterations)},
      {"arrival_time_s", orNull(r.arrivalTimeS)},
      {"first_motion_s", orNull(r.firstMotionS)},
      {"duration_s", r.durationS},
      {"tree_nodes", r.treeNodes},
      {"ticks", r.ticks},
      {"iterations", r.iterations},
      {"collision_checks", r.collisionChecks},
      {"static_contacts", r.staticContacts},
      {"setup_cpu_s", r.setupCpuS},
      {"total_cpu_s", r.totalCpuS},
      {"tick_cpu_p50_us", r.tickCpuP50Us},
      {"tick_cpu_p99_us", r.tickCpuP99Us},
      {"tick_cpu_max_us", r.tickCpuMaxUs},
      {"min_clearance", orNull(r.minClearance)},
      {"dt", r.dt},
      {"budget_mode", r.budgetMode},
      {"n_e", r.iterationsPerTick},
      {"tick_budget_us", r.tickBudgetUs},
      {"time_limit_s", r.timeLimitS},
      {"params", params},
      {"resolved", resolved},
  };
}

nlohmann::json withoutCpuFields(nlohmann::json record) {
  for (auto it = record.begin(); it != record.end();) {
    it = isCpuField(it.key()) ? record.erase(it) : std::next(it);
  }
  return record;
}

}  // namespace rtplan
