#include "test_support.hpp"

#include "rtplan/environments/scenario_io.hpp"

namespace rtplan::testing {

const Registries& builtins() {
  static const Registries registries = makeBuiltinRegistries();
  return registries;
}

Scenario scenario(const std::string& name) {
  return environments::resolveScenario(builtins().environments, name);
}

TrialResult runBuiltin(const std::string& scenarioName, const std::string& plannerName,
                       const TrialConfig& config) {
  return runTrial(scenario(scenarioName), builtins().planners.get(plannerName), config);
}

}  // namespace rtplan::testing
