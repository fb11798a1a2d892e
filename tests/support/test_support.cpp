#include "test_support.hpp"

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial_simulation.hpp"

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

TrialResult runTicked(const Scenario& scenario, const PlannerEntry& planner,
                      const TrialConfig& config,
                      const std::function<void(const Planner&, std::int64_t)>& afterTick) {
  TrialSimulation simulation(scenario, planner, config);
  while (!simulation.finished()) {
    simulation.step();
    afterTick(simulation.planner(), simulation.ticks());
  }
  return simulation.result();
}

const Plan& generate(Planner& planner) {
  planner.generatePath();
  return planner.currentPlan();
}

}  // namespace rtplan::testing
