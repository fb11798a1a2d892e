#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "builtin_scenarios.hpp"
#include "random_boxes.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::environments {
namespace {

/// The description's first sentence, as a one-line registry summary.
std::string firstSentence(const std::string& text) {
  const auto end = text.find(". ");
  return end == std::string::npos ? text : text.substr(0, end + 1);
}

bool hasRandomWalk(const Scenario& scenario) {
  return std::any_of(scenario.dynamicObstacles.begin(), scenario.dynamicObstacles.end(),
                     [](const DynamicObstacleSpec& spec) {
                       return std::holds_alternative<RandomWalkMotion>(spec.motion);
                     });
}

/// The scene with every random walk updated `rateHz` times a second, under its own name so
/// that its trials are never pooled with the scene's.
Scenario withWalkRate(Scenario scenario, double rateHz) {
  scenario.name = fmt::format("{}[walk_rate_hz={}]", scenario.name, rateHz);
  for (DynamicObstacleSpec& spec : scenario.dynamicObstacles) {
    if (auto* walk = std::get_if<RandomWalkMotion>(&spec.motion)) {
      walk->rateHz = rateHz;
    }
  }
  return scenario;
}

}  // namespace

void registerAll(EnvironmentRegistry& registry) {
  for (const detail::BuiltinScenarioText& text : detail::builtinScenarioTexts()) {
    // Parsed once here, so that a broken built-in fails at start-up rather than mid-suite;
    // every trial then gets a copy sharing the immutable world.
    auto scenario = std::make_shared<const Scenario>(
        parseScenario(text.json, fmt::format("builtin:{}", text.name)));
    if (!hasRandomWalk(*scenario)) {
      registry.add(EnvironmentEntry{
          std::string(text.name), firstSentence(scenario->description), ParamSchema{},
          [scenario](const ParamSet&) { return *scenario; }, Provenance{}});
      continue;
    }
    ParamSchema schema;
    schema.addReal("walk_rate_hz", 0.0, 0.0, 1e5,
                   "updates per second of the random-walk obstacles; 0 = one per tick (the "
                   "default). The authors' Unity runs updated them once per frame, several "
                   "hundred times a second");
    registry.add(EnvironmentEntry{std::string(text.name), firstSentence(scenario->description),
                                  std::move(schema),
                                  [scenario](const ParamSet& params) {
                                    const double rate = params.real("walk_rate_hz");
                                    return rate > 0.0 ? withWalkRate(*scenario, rate) : *scenario;
                                  },
                                  Provenance{}});
  }
  registry.add(detail::randomBoxesEntry());
}

Scenario resolveScenario(const EnvironmentRegistry& registry, std::string_view nameOrPath,
                         const ParamOverrides& overrides) {
  const std::string name(nameOrPath);
  if (registry.contains(name)) {
    const EnvironmentEntry& entry = registry.get(name);
    return entry.factory(
        ParamSet::resolve(entry.schema, overrides, fmt::format("scenario '{}'", name)));
  }
  std::error_code ec;
  if (std::filesystem::exists(name, ec)) {
    if (!overrides.empty()) {
      std::vector<std::string> keys;
      for (const auto& [key, value] : overrides) {
        keys.push_back(key);
      }
      throw ConfigError(fmt::format("scenario file '{}' takes no parameters; got: {}", name,
                                    fmt::join(keys, ", ")));
    }
    return loadScenarioFile(name);
  }
  throw ConfigError(fmt::format(
      "unknown scenario '{}': not a registered name (known: {}) and no such file exists", name,
      fmt::join(registry.names(), ", ")));
}

}  // namespace rtplan::environments
