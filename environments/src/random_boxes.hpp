#pragma once

#include "rtplan/framework/registry.hpp"

namespace rtplan::environments::detail {

/// The `random_boxes` generator: its parameters and its factory.
EnvironmentEntry randomBoxesEntry();

}  // namespace rtplan::environments::detail
