#include "rtplan/framework/record_json.hpp"

#include <cstdint>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "record_json_parts.hpp"
#include "record_reader.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan {
namespace {

using nlohmann::json;

template <typename T>
nlohmann::json orNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

bool isCpuField(std::string_view key) { return key.find("_cpu_") != std::string_view::npos; }

using detail::RecordReader;

TrialStatus parseStatus(const RecordReader& in) {
  const std::string text = in.string("status");
  if (const std::optional<TrialStatus> status = findEnum(kTrialStatusNames, text)) {
    return *status;
  }
  in.fail("status", fmt::format("unknown status '{}'; expected one of {}", text,
                                fmt::join(enumChoices(kTrialStatusNames), ", ")));
}

/// A parameter value keeps its JSON type: boolean, integer, number (a real, even when it is
/// integral: toJson writes 2.0 as "2.0") or string.
ParamValue paramValue(const RecordReader& in, const std::string& key, const json& v) {
  const std::string field = "params/" + key;
  if (v.is_boolean()) {
    return v.get<bool>();
  }
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
      in.fail(field, fmt::format("integer {} does not fit a 64-bit signed integer",
                                 v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
    }
    return v.get<std::int64_t>();
  }
  if (v.is_number_float()) {
    return v.get<double>();
  }
  if (v.is_string()) {
    return v.get<std::string>();
  }
  in.fail(field, fmt::format("expected a boolean, number or string, found {}", v.type_name()));
}

}  // namespace

std::string toValidUtf8(std::string_view text) {
  // nlohmann's own UTF-8 decoder decides, so that whatever it accepts here it will also write.
  const nlohmann::json value = std::string(text);
  const std::string quoted = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return nlohmann::json::parse(quoted).get<std::string>();
}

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
      {"scenario", toValidUtf8(r.scenario)},
      {"planner", r.planner},
      {"planner_origin", r.plannerOrigin},
      {"planner_version", r.plannerVersion},
      {"experiment", r.experiment},
      {"samples", r.samples},
      {"seed", r.seed},
      {"planner_seed", r.plannerSeed},
      {"obstacle_seeds", r.obstacleSeeds},
      {"status", toString(r.status)},
      {"failure_reason", toValidUtf8(r.failureReason)},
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
      {"tick_clock", r.tickClock},
      {"thread_cpu_share", r.threadCpuShare},
      {"min_cpu_of_runs", r.minCpuOfRuns},
      {"min_clearance", orNull(r.minClearance)},
      {"legs", detail::legsJson(r.legs)},
      {"collision", detail::collisionJson(r.collision)},
      {"dt", r.dt},
      {"budget_mode", r.budgetMode},
      {"n_e", r.iterationsPerTick},
      {"tick_budget_us", r.tickBudgetUs},
      {"time_limit_s", r.timeLimitS},
      {"params", params},
      {"resolved", resolved},
  };
}

TrialRecord fromJson(const json& object, std::string_view source) {
  if (!object.is_object()) {
    throw ConfigError(
        fmt::format("{}: expected a trial record object, found {}", source, object.type_name()));
  }
  const RecordReader in(object, source);
  TrialRecord r;
  r.scenario = in.string("scenario");
  r.planner = in.string("planner");
  r.plannerOrigin = in.optionalString("planner_origin", "builtin");
  r.plannerVersion = in.optionalString("planner_version", "");
  r.experiment = static_cast<int>(in.integer("experiment", 1, 3));
  r.samples = static_cast<std::size_t>(in.unsignedInteger("samples"));
  r.seed = in.unsignedInteger("seed");
  r.plannerSeed = in.unsignedInteger("planner_seed");
  r.obstacleSeeds = in.unsignedArray("obstacle_seeds");
  r.status = parseStatus(in);
  r.failureReason = in.string("failure_reason");
  r.plannedCost = in.numberOrNull("planned_cost");
  r.executedCost = in.number("executed_cost");
  r.planningTimeS = in.numberOrNull("planning_time_s");
  r.planningCpuS = in.numberOrNull("planning_cpu_s");
  r.planningIterations = in.unsignedOrNull("planning_iterations");
  r.arrivalTimeS = in.numberOrNull("arrival_time_s");
  r.firstMotionS = in.numberOrNull("first_motion_s");
  r.durationS = in.number("duration_s");
  r.treeNodes = static_cast<std::size_t>(in.unsignedInteger("tree_nodes"));
  r.ticks = in.integer("ticks", 0, INT64_MAX);
  r.iterations = in.unsignedInteger("iterations");
  r.collisionChecks = in.unsignedInteger("collision_checks");
  r.staticContacts = in.integer("static_contacts", 0, INT64_MAX);
  r.setupCpuS = in.number("setup_cpu_s");
  r.totalCpuS = in.number("total_cpu_s");
  r.tickCpuP50Us = in.number("tick_cpu_p50_us");
  r.tickCpuP99Us = in.number("tick_cpu_p99_us");
  r.tickCpuMaxUs = in.number("tick_cpu_max_us");
  // Both optional when read: records written before the tick clock was a choice.
  r.tickClock = in.optionalString("tick_clock", "thread_cpu");
  if (!parseTickClock(r.tickClock)) {
    in.fail("tick_clock",
            fmt::format(R"(expected "thread_cpu" or "monotonic", found "{}")", r.tickClock));
  }
  r.threadCpuShare = object.contains("thread_cpu_share") ? in.number("thread_cpu_share") : 1.0;
  // Optional when read: records written before a trial could be run more than once.
  r.minCpuOfRuns =
      object.contains("min_cpu_of_runs") ? in.integer("min_cpu_of_runs", 1, INT64_MAX) : 1;
  r.minClearance = in.numberOrNull("min_clearance");
  r.legs = detail::legsFromJson(object, source);
  r.collision = detail::collisionFromJson(object, source);
  r.dt = in.number("dt");
  r.budgetMode = in.string("budget_mode");
  r.iterationsPerTick = in.integer("n_e", INT64_MIN, INT64_MAX);
  r.tickBudgetUs = in.number("tick_budget_us");
  r.timeLimitS = in.number("time_limit_s");
  for (const auto& [key, value] : in.object("params").items()) {
    r.params.emplace(key, paramValue(in, key, value));
  }
  for (const auto& [key, value] : in.object("resolved").items()) {
    if (!value.is_string()) {
      in.fail("resolved/" + key, fmt::format("expected a string, found {}", value.type_name()));
    }
    r.resolved.emplace_back(key, value.get<std::string>());
  }
  return r;
}

nlohmann::json withoutCpuFields(nlohmann::json record) {
  // Nested objects too: each leg has its own planning CPU time.
  if (record.is_array()) {
    for (json& item : record) {
      item = withoutCpuFields(std::move(item));
    }
    return record;
  }
  if (!record.is_object()) {
    return record;
  }
  for (auto it = record.begin(); it != record.end();) {
    if (isCpuField(it.key())) {
      it = record.erase(it);
    } else {
      *it = withoutCpuFields(std::move(*it));
      ++it;
    }
  }
  return record;
}

}  // namespace rtplan
