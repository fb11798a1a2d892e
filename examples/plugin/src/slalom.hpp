#pragma once

#include "rtplan/framework/registry.hpp"

namespace example {

/// The scenario generator "slalom": a corridor crossed by `gates` walls that leave a gap
/// alternately at the top and at the bottom, the start at the left end and the goal at the
/// right end, and, for Experiment 3, one random-walk obstacle per gate between the walls.
rtplan::EnvironmentEntry slalomEntry();

}  // namespace example
