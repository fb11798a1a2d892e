#pragma once

#include <string>

#include "ompl_planners.hpp"
#include "rtplan/framework/registry.hpp"

namespace rtplan::ompl_bridge {

/// The registry entry of one planner: "ompl.<Name>", its schema and capabilities.
PlannerEntry plannerEntry(const OmplPlannerSpec& spec);
/// The entry of `ompl.<name>`; ConfigError when the table has no such planner.
PlannerEntry plannerEntry(const std::string& name);
/// Adds every planner of the table; silences OMPL's console output (it would mix its
/// messages into rtplan's JSON on stdout).
void registerPlanners(Registries& registries);

}  // namespace rtplan::ompl_bridge
