#include "register.hpp"

#include <memory>

#include <fmt/format.h>
#include <ompl/util/Console.h>

#include "bridge_params.hpp"
#include "ompl_planner.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::ompl_bridge {

PlannerEntry plannerEntry(const OmplPlannerSpec& spec) {
  ompl::msg::noOutputHandler();
  PlannerEntry e;
  e.name = "ompl." + spec.name;
  e.summary = fmt::format("OMPL {}: {}{}", RTPLAN_OMPL_VERSION, spec.summary,
                          spec.threaded ? " (threaded; not deterministic)" : "");
  // A batch planner: it plans, then the robot follows its path (replanning when blocked).
  e.capabilities.realTime = false;
  e.capabilities.anytime = false;
  e.capabilities.boundedIteration = false;  // an iteration's work grows with the graph
  e.capabilities.deterministic = spec.deterministic;
  e.schema = omplSchema(spec);
  const OmplPlannerSpec* specPtr = &spec;  // the table is static: the pointer stays valid
  e.factory = [specPtr](const PlanningProblem& problem, const ParamSet& params, Rng rng) {
    return std::make_unique<OmplPlanner>(problem, *specPtr, params, rng);
  };
  return e;
}

PlannerEntry plannerEntry(const std::string& name) {
  for (const OmplPlannerSpec& spec : omplPlannerSpecs()) {
    if ("ompl." + spec.name == name) {
      return plannerEntry(spec);
    }
  }
  throw ConfigError(fmt::format("no OMPL planner '{}' in the bridge", name));
}

void registerPlanners(Registries& registries) {
  ompl::msg::noOutputHandler();
  for (const OmplPlannerSpec& spec : omplPlannerSpecs()) {
    registries.planners.add(plannerEntry(spec));
  }
}

}  // namespace rtplan::ompl_bridge
