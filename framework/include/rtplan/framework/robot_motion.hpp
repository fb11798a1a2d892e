#pragma once

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {

/// One tick of the robot's motion.
struct RobotStep {
  Vec2 position;
  bool blocked = false;  ///< a static wall stopped part of the motion
};

/// How close to its target the robot stops: r/2 (rt-fmt.md 3.14). Planners that choose the
/// point to steer to (RT-FMT's shortcuts) read it here.
inline double steerStopDistance(double robotRadius) { return 0.5 * robotRadius; }

/// The robot motion model: a holonomic disc at constant speed toward `target`. It stops
/// within steerStopDistance of the target and never overshoots it. Static walls stop it,
/// as the reference's physics body is stopped: a blocked step slides along the tangent of the
/// surface it touches, or else advances as far as it can along its direction.
RobotStep steerRobot(const Vec2& robot, const Vec2& target, const RobotSpec& spec, double dt,
                     const StaticWorld& world);

}  // namespace rtplan
