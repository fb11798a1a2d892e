#include "collision_analysis.hpp"

#include <cmath>
#include <variant>

namespace rtplan::detail {
namespace {

/// Distance from the segment [a, b] to the obstacle's surface (0 when they touch).
double segmentClearance(const Vec2& a, const Vec2& b, const DynamicObstacle& obstacle) {
  if (const auto* disc = std::get_if<DiscShape>(&obstacle.shape())) {
    return std::max(0.0, distanceToSegment(obstacle.position(), a, b) - disc->radius);
  }
  const Box box = Box::fromCenter(obstacle.position(), std::get<BoxShape>(obstacle.shape()).size);
  return distanceSegmentToBox(a, b, box);
}

/// Whether the path the robot follows (from where it stood through the waypoints it drives)
/// comes within the robot's radius of the obstacle.
bool pathMeetsObstacle(const Vec2& robot, const Plan& plan, double robotRadius,
                       const DynamicObstacle& obstacle) {
  Vec2 from = robot;
  for (const Vec2* to = plan.driveBegin(); to != plan.driveEnd(); ++to) {
    if (segmentClearance(from, *to, obstacle) <= robotRadius) {
      return true;
    }
    from = *to;
  }
  return false;
}

}  // namespace

CollisionRecord analyseCollision(const DynamicObstacle& obstacle, std::size_t index,
                                 const ImpactTick& impact, const Plan& plan,
                                 const TreeSnapshot& tree) {
  CollisionRecord c;
  c.obstacle = obstacle.name();
  c.obstacleIndex = index;
  c.shape = std::string(shapeName(obstacle.shape()));
  c.motion = std::string(motionModelName(obstacle.motion()));
  if (impact.firstSensedTime) {
    c.sensedForS = impact.time - *impact.firstSensedTime;
  }
  const Vec2 motion = impact.robotAfter - impact.robotBefore;
  c.robotSpeed = motion.norm() / impact.dt;
  c.obstacleSpeed = obstacle.velocity().norm();
  c.robotMovingToward =
      motion.norm() > 0.0 && motion.dot(obstacle.position() - impact.robotBefore) > 0.0;
  c.pathBlocked = pathMeetsObstacle(impact.robotBefore, plan, impact.robotRadius, obstacle);
  c.rootBlocked = tree.root >= 0 && static_cast<std::size_t>(tree.root) < tree.costs.size() &&
                  !std::isfinite(tree.costs[static_cast<std::size_t>(tree.root)]);
  const bool sensedInTime =
      c.sensedForS.has_value() && *c.sensedForS >= CollisionRecord::kAvoidableAfterS;
  c.classification = sensedInTime && c.robotMovingToward ? "avoidable" : "unavoidable";
  return c;
}

}  // namespace rtplan::detail
