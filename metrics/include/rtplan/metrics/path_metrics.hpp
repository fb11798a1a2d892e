#pragma once

#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan::metrics {

/// Sum of the segment lengths.
double pathLength(const std::vector<Vec2>& path);

/// Smallest distance between the path's segments and any static obstacle, minus the robot
/// radius: negative when the swept disc would touch an obstacle. Infinite for an empty world.
double minStaticClearance(const std::vector<Vec2>& path, const StaticWorld& world,
                          double robotRadius);

}  // namespace rtplan::metrics
