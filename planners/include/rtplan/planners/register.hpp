#pragma once

#include "rtplan/framework/registry.hpp"

namespace rtplan::planners {

/// Registers every built-in planner: the plain list that the CLI, the benchmarks and the
/// tests share. A new planner is one more line here (docs/adding-a-planner.md).
void registerAll(PlannerRegistry& registry);

}  // namespace rtplan::planners
