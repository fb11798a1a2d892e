#pragma once

#include <cstdint>
#include <optional>

#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::detail {

/// The tick of a collision, as the trial loop saw it.
struct ImpactTick {
  double time = 0.0;  ///< simulated time at the end of the impact tick
  double dt = 0.02;
  Vec2 robotBefore;  ///< robot position at the start of the tick
  Vec2 robotAfter;   ///< and at its end (the impact)
  double robotRadius = 0.5;
  /// End time of the first tick in which the obstacle was sensed; none if never.
  std::optional<double> firstSensedTime;
};

/// The collision record for `obstacle`, given the plan the robot followed and the planner's
/// tree at the impact.
CollisionRecord analyseCollision(const DynamicObstacle& obstacle, std::size_t index,
                                 const ImpactTick& impact, const Plan& plan,
                                 const TreeSnapshot& tree);

}  // namespace rtplan::detail
