#pragma once

#include <string>

#include "rtplan/builtin.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::testing {

/// The built-in registries, built once per test process.
const Registries& builtins();

/// A built-in scenario by name.
Scenario scenario(const std::string& name);

/// Runs one trial of a built-in planner on a built-in scenario.
TrialResult runBuiltin(const std::string& scenarioName, const std::string& plannerName,
                       const TrialConfig& config);

}  // namespace rtplan::testing
