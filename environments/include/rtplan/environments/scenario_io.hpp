#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"

namespace rtplan::environments {

/// Parses and validates a scenario document (docs/scenario-format.md). `source` names the
/// document in error messages (a file path, or "builtin:maze"). Every problem is a
/// ConfigError of the form "<source>: <field>: <problem>". The scenarioWarnings of a valid
/// document go to stderr, one line each.
Scenario parseScenario(std::string_view jsonText, std::string_view source);

/// What is valid but likely not meant, as "<source>: <field>: warning: <problem>" lines: a
/// dynamic obstacle whose footprint reaches further from its centre than the blocking radius
/// r_b (a box's half-diagonal, a disc's radius), so that planners blocking the nodes within
/// r_b of the centre leave nodes under the obstacle unblocked.
std::vector<std::string> scenarioWarnings(const Scenario& scenario, std::string_view source);

/// Reads and parses a scenario file.
Scenario loadScenarioFile(const std::string& path);

/// The scenario as a JSON document that parseScenario reads back to an equal scenario.
nlohmann::json toJson(const Scenario& scenario);

/// Registers the built-in scenes (maze, mine, wall, dynamic; shipped as scenarios/*.json and
/// compiled in) and the generators.
void registerAll(EnvironmentRegistry& registry);

/// A registered name with parameters in brackets, "maze[walk_rate_hz=200]" (keys separated by
/// commas): the name and its overrides. Nothing for a text without brackets or whose base is
/// not registered (it may be a file name); a ConfigError for a registered base with malformed
/// brackets.
std::optional<std::pair<std::string, ParamOverrides>> splitScenarioName(
    const EnvironmentRegistry& registry, std::string_view text);

/// A registered name (with bracketed parameters, see splitScenarioName), or else a path to a
/// scenario file. `overrides` are added to the bracketed ones (a key in both is an error).
Scenario resolveScenario(const EnvironmentRegistry& registry, std::string_view nameOrPath,
                         const ParamOverrides& overrides = {});

}  // namespace rtplan::environments
