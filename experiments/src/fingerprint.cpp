#include "fingerprint.hpp"

#include <cstdint>
#include <variant>

#include <fmt/format.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/version.hpp"

namespace rtplan::experiments {
using Json = nlohmann::json;
namespace {

std::string shown(const Json& value) {
  constexpr std::size_t kMaxShown = 80;
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  return text.size() > kMaxShown ? text.substr(0, kMaxShown) + "..." : text;
}

/// The key's parts a fingerprint field is shared by; see MergeConsistency.
std::string scopeOf(const std::string& field, const Json& record) {
  const std::string key = record.value("key", "");
  const std::string scenario = key.substr(0, key.find('/'));
  const std::string config = record.value("config", "");
  if (field == "scenario") {
    return "scenario " + scenario;
  }
  if (field == "planner") {
    return "configuration " + config;
  }
  if (field == "params") {
    return fmt::format("configuration {} on scenario {}", config, scenario);
  }
  if (field == "seed") {
    return fmt::format("repetition {}", record.value("repetition", -1));
  }
  if (field == "experiment" || field == "samples") {
    return "trial " + key;
  }
  return "every trial";
}

/// A stored fingerprint with the fields that records written before them lack, at the value
/// those records had: their CPU times were all thread CPU time, of one run.
Json withOlderDefaults(Json fingerprint) {
  if (!fingerprint.contains("tick_clock")) {
    fingerprint["tick_clock"] = toString(TickClock::kThreadCpu);
  }
  if (!fingerprint.contains("min_cpu_of_runs")) {
    fingerprint["min_cpu_of_runs"] = 1;
  }
  return fingerprint;
}

}  // namespace

std::string scenarioHash(const Scenario& scenario) {
  // FNV-1a over the canonical document: any change to the scene changes the document.
  const std::string text =
      environments::toJson(scenario).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return fmt::format("fnv1a64:{:016x}", hash);
}

Json trialFingerprint(const Suite& suite, const Registries& registries, const TrialSpec& spec,
                      const Scenario& scenario, const std::string& hash) {
  const PlannerEntry& planner = registries.planners.get(spec.config->planner);
  Json params = Json::object();
  try {
    const ParamSet resolved = resolvePlannerParams(planner, scenario, spec.config->params);
    for (const auto& [key, value] : resolved.values()) {
      std::visit([&params, &key = key](const auto& v) { params[key] = v; }, value);
    }
  } catch (const ConfigError&) {
    // The trial itself will fail with this error; the overrides still identify it.
    for (const auto& [key, value] : spec.config->params) {
      params[key] = value;
    }
  }
  const bool wallClock = suite.trial.tickBudgetUs > 0.0;
  Json fingerprint{
      {"rtplan", RTPLAN_VERSION_STRING},
      {"planner", fmt::format("{} ({} {})", planner.name, planner.provenance.origin,
                              planner.provenance.version)},
      {"scenario", hash},
      {"params", std::move(params)},
      {"experiment", spec.experiment},
      {"samples", spec.samples},
      {"seed", spec.seed},
      {"dt", suite.trial.dt},
      {"n_e", suite.trial.iterationsPerTick},
      {"time_limit_s", suite.trial.timeLimitS},
      {"budget_mode", wallClock ? "wall_clock" : "iterations"},
      {"tick_budget_us", wallClock ? suite.trial.tickBudgetUs : 0.0},
      {"wall_clock_cap_s", suite.trial.wallClockCapS},
      {"tick_clock", toString(suite.trial.tickClock)},
      {"min_cpu_of_runs", suite.trial.cpuRuns},
  };
  return fingerprint;
}

std::string fingerprintDifference(const Json& storedFingerprint, const Json& expected) {
  if (!storedFingerprint.is_object()) {
    return "the record has no fingerprint (written by an older rtplan)";
  }
  const Json stored = withOlderDefaults(storedFingerprint);
  for (const auto& item : expected.items()) {
    const auto it = stored.find(item.key());
    if (it == stored.end()) {
      return fmt::format("{} was not recorded, now {}", item.key(), shown(item.value()));
    }
    if (*it != item.value()) {
      if (item.value().is_object() && it->is_object()) {  // params: name the parameter
        for (const auto& param : item.value().items()) {
          const auto old = it->find(param.key());
          if (old == it->end() || *old != param.value()) {
            return fmt::format("{}/{} was {}, now {}", item.key(), param.key(),
                               old == it->end() ? std::string("unset") : shown(*old),
                               shown(param.value()));
          }
        }
      }
      return fmt::format("{} was {}, now {}", item.key(), shown(*it), shown(item.value()));
    }
  }
  for (const auto& item : stored.items()) {
    if (!expected.contains(item.key())) {
      return fmt::format("{} was {}, now not part of the fingerprint", item.key(),
                         shown(item.value()));
    }
  }
  return {};
}

void MergeConsistency::add(const Json& record, const std::string& where) {
  const auto it = record.find("fingerprint");
  if (it == record.end() || !it->is_object()) {
    throw ConfigError(fmt::format(
        "merge: {}: the record has no fingerprint (written by an older rtplan)", where));
  }
  const Json fingerprint = withOlderDefaults(*it);
  for (const auto& field : fingerprint.items()) {
    const std::string scope = scopeOf(field.key(), record);
    const auto [seen, fresh] = seen_.emplace(field.key() + "@" + scope, Seen{field.value(), where});
    if (!fresh && seen->second.value != field.value()) {
      throw ConfigError(fmt::format(
          "merge: {} and {} disagree on {} for {} ({} vs {}): they are not shards of one sweep",
          seen->second.where, where, field.key(), scope, shown(seen->second.value),
          shown(field.value())));
    }
  }
}

}  // namespace rtplan::experiments
