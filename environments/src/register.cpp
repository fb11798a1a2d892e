#include <algorithm>
#include <array>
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

/// Registers a parsed scene; one with random walks takes their update rate as a parameter.
void registerScene(EnvironmentRegistry& registry, const std::string& name,
                   std::shared_ptr<const Scenario> scenario, const std::string& summary) {
  if (!hasRandomWalk(*scenario)) {
    registry.add(EnvironmentEntry{
        name, summary, ParamSchema{},
        [scenario = std::move(scenario)](const ParamSet&) { return *scenario; }, Provenance{}});
    return;
  }
  ParamSchema schema;
  schema.addReal("walk_rate_hz", 0.0, 0.0, 1e5,
                 "updates per second of the random-walk obstacles; 0 = one per tick (the "
                 "default). The authors' Unity runs updated them once per frame, several "
                 "hundred times a second");
  registry.add(EnvironmentEntry{name, summary, std::move(schema),
                                [scenario = std::move(scenario)](const ParamSet& params) {
                                  const double rate = params.real("walk_rate_hz");
                                  return rate > 0.0 ? withWalkRate(*scenario, rate) : *scenario;
                                },
                                Provenance{}});
}

/// The scene as a round trip: to its goal, a dwell there, and back to its start.
Scenario roundTrip(Scenario scenario, double dwellS) {
  scenario.name += "_tour";
  scenario.description = fmt::format(
      "{} as a round trip: to its goal, {} s there, and back to its start; the "
      "second leg shows tree reuse. {}",
      scenario.name, dwellS, scenario.description);
  scenario.goals = {GoalStop{scenario.goal, dwellS}, GoalStop{scenario.start, 0.0}};
  scenario.optimalCost.reset();
  return scenario;
}

/// The paper's scenes that get a goal-sequence variant (<name>_tour).
constexpr std::array<std::string_view, 2> kTourScenes = {"maze", "mine"};
constexpr double kTourDwellS = 2.0;

}  // namespace

void registerAll(EnvironmentRegistry& registry) {
  for (const detail::BuiltinScenarioText& text : detail::builtinScenarioTexts()) {
    // Parsed once here, so that a broken built-in fails at start-up rather than mid-suite;
    // every trial then gets a copy sharing the immutable world.
    auto parsed = parseScenario(text.json, fmt::format("builtin:{}", text.name));
    if (std::find(kTourScenes.begin(), kTourScenes.end(), text.name) != kTourScenes.end()) {
      Scenario tour = roundTrip(parsed, kTourDwellS);
      const std::string summary = firstSentence(tour.description);
      const std::string name = tour.name;
      registerScene(registry, name, std::make_shared<const Scenario>(std::move(tour)), summary);
    }
    auto scenario = std::make_shared<const Scenario>(std::move(parsed));
    registerScene(registry, std::string(text.name), scenario, firstSentence(scenario->description));
  }
  registry.add(detail::randomBoxesEntry());
}

std::optional<std::pair<std::string, ParamOverrides>> splitScenarioName(
    const EnvironmentRegistry& registry, std::string_view text) {
  const auto open = text.find('[');
  if (open == std::string_view::npos || open == 0 || text.back() != ']') {
    return std::nullopt;
  }
  std::string base(text.substr(0, open));
  if (!registry.contains(base)) {
    return std::nullopt;
  }
  const std::string_view inside = text.substr(open + 1, text.size() - open - 2);
  ParamOverrides overrides;
  std::size_t from = 0;
  while (from <= inside.size()) {
    const std::size_t comma = std::min(inside.find(',', from), inside.size());
    const std::string_view item = inside.substr(from, comma - from);
    try {
      auto [key, value] = parseAssignment(item);
      if (!overrides.emplace(key, value).second) {
        throw ConfigError(fmt::format("'{}' is given twice", key));
      }
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("scenario '{}': {}", text, e.what()));
    }
    from = comma + 1;
  }
  return std::make_pair(std::move(base), std::move(overrides));
}

Scenario resolveScenario(const EnvironmentRegistry& registry, std::string_view nameOrPath,
                         const ParamOverrides& overrides) {
  if (auto split = splitScenarioName(registry, nameOrPath)) {
    ParamOverrides all = split->second;
    for (const auto& [key, value] : overrides) {
      if (!all.emplace(key, value).second) {
        throw ConfigError(fmt::format("scenario '{}': '{}' is given twice", nameOrPath, key));
      }
    }
    return resolveScenario(registry, split->first, all);
  }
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
