// A plugin that registers a planner named like a built-in ("fmt_star") and a scenario of its
// own: the loader must refuse it and register neither.
#include "rtplan/framework/plugin.hpp"

namespace {

void registerClashingPlugin(rtplan::Registries& registries) {
  rtplan::PlannerEntry planner;
  planner.name = "fmt_star";
  planner.summary = "a planner that takes a built-in's name";
  planner.factory = [](const rtplan::PlanningProblem&, const rtplan::ParamSet&, rtplan::Rng) {
    return std::unique_ptr<rtplan::Planner>();
  };
  registries.planners.add(planner);
  rtplan::EnvironmentEntry scenario;
  scenario.name = "clash_scenario";
  scenario.summary = "must not be registered: its plugin is refused";
  scenario.factory = [](const rtplan::ParamSet&) { return rtplan::Scenario{}; };
  registries.environments.add(scenario);
}

}  // namespace

RTPLAN_PLUGIN("clashing_plugin", "0.1.0", registerClashingPlugin);
