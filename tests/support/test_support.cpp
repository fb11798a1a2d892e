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

bool planUntilGlobalPath(Planner& planner, const PlannerContext& context, std::int64_t maxTicks) {
  for (std::int64_t tick = 0; tick < maxTicks && !reachesGoal(generate(planner).status); ++tick) {
    planner.updateContext(context);
    for (int i = 0; i < 32; ++i) {
      planner.iterate();
    }
  }
  return reachesGoal(planner.currentPlan().status);
}

}  // namespace rtplan::testing
