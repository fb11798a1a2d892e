#pragma once

#include "rtplan/framework/registry.hpp"

namespace rtplan {

/// Fills the registries with every built-in planner and environment. The CLI, the
/// benchmarks and the tests call this explicitly; there is no global registry.
void registerBuiltins(Registries& registries);

/// A fresh set of registries with the built-ins.
Registries makeBuiltinRegistries();

}  // namespace rtplan
