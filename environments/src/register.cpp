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

}  // namespace

void registerAll(EnvironmentRegistry& registry) {
  for (const detail::BuiltinScenarioText& text : detail::builtinScenarioTexts()) {
    // Parsed once here, so that a broken built-in fails at start-up rather than mid-suite;
    // every trial then gets a copy sharing the immutable world.
    auto scenario = std::make_shared<const Scenario>(
        parseScenario(text.json, fmt::format("builtin:{}", text.name)));
    registry.add(EnvironmentEntry{std::string(text.name), firstSentence(scenario->description),
                                  ParamSchema{}, [scenario](const ParamSet&) { return *scenario; },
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
