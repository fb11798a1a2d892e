#include "rtplan/builtin.hpp"

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/planners/register.hpp"

namespace rtplan {

void registerBuiltins(Registries& registries) {
  planners::registerAll(registries.planners);
  environments::registerAll(registries.environments);
}

Registries makeBuiltinRegistries() {
  Registries registries;
  registerBuiltins(registries);
  return registries;
}

}  // namespace rtplan
