#include "rtplan/framework/robot_motion.hpp"

#include <algorithm>

namespace rtplan {

RobotStep steerRobot(const Vec2& robot, const Vec2& target, const RobotSpec& spec, double dt,
                     const StaticWorld& world) {
  const Vec2 offset = target - robot;
  const double distance = offset.norm();
  if (distance <= steerStopDistance(spec.radius)) {
    return {robot, false};
  }
  const Vec2 step = offset * (std::min(spec.speed * dt, distance) / distance);
  if (world.isSegmentFree(robot, robot + step, spec.radius)) {
    return {robot + step, false};
  }
  if (const auto contact = world.closestObstaclePoint(robot)) {
    const Vec2 away = robot - *contact;
    if (away.norm() > 0.0) {
      const Vec2 normal = away.normalized();
      const Vec2 tangent = step - std::min(0.0, step.dot(normal)) * normal;
      if (tangent.norm() > 0.0 && world.isSegmentFree(robot, robot + tangent, spec.radius)) {
        return {robot + tangent, true};
      }
    }
  }
  double lo = 0.0;  // the largest free fraction of the step, by bisection
  double hi = 1.0;
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (lo + hi);
    (world.isSegmentFree(robot, robot + mid * step, spec.radius) ? lo : hi) = mid;
  }
  return {robot + lo * step, true};
}

}  // namespace rtplan
