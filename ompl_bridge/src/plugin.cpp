// The `ompl` plugin: every OMPL 1.5 geometric planner of the table (ompl_planners.cpp) as
// `ompl.<Name>`. Built on rtplan's plugin interface only, as a plugin outside rtplan would be.

#include "rtplan/framework/plugin.hpp"

#include "register.hpp"

namespace {
void registerOmpl(rtplan::Registries& registries) {
  rtplan::ompl_bridge::registerPlanners(registries);
}
}  // namespace

RTPLAN_PLUGIN("ompl", RTPLAN_OMPL_BRIDGE_VERSION, registerOmpl);
