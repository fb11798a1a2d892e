#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"

namespace rtplan::environments {

/// Parses and validates a scenario document (docs/scenario-format.md). `source` names the
/// document in error messages (a file path, or "builtin:maze"). Every problem is a
/// ConfigError of the form "<source>: <field>: <problem>".
Scenario parseScenario(std::string_view jsonText, std::string_view source);

/// Reads and parses a scenario file.
Scenario loadScenarioFile(const std::string& path);

/// The scenario as a JSON document that parseScenario reads back to an equal scenario.
nlohmann::json toJson(const Scenario& scenario);

/// Registers the built-in scenes (maze, mine, wall, dynamic; shipped as scenarios/*.json and
/// compiled in) and the generators.
void registerAll(EnvironmentRegistry& registry);

/// A registered name, or else a path to a scenario file.
Scenario resolveScenario(const EnvironmentRegistry& registry, std::string_view nameOrPath,
                         const ParamOverrides& overrides = {});

}  // namespace rtplan::environments
