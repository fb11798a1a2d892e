#include "rtplan/framework/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rtplan {
namespace {

// Which way a one-dimensional motion starts: +1 when the start lies on the negative side of
// the world centre along `direction` (so the obstacle heads for the far half), else -1.
// A start exactly on the centre counts as the positive side, as linearMotion's "z < 0" does.
double signTowardCenter(const Vec2& start, const Vec2& direction, const Box& bounds) {
  return (start - bounds.center()).dot(direction) < 0.0 ? 1.0 : -1.0;
}

Vec2 unit(const Vec2& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec2(v / n) : Vec2(Vec2::Zero());
}

// Signed distance from p to an axis-aligned box: the Euclidean distance outside, minus the
// depth (distance to the nearest face) inside.
double signedDistanceToBox(const Vec2& p, const Vec2& center, const Vec2& size) {
  const Vec2 d = (p - center).cwiseAbs() - 0.5 * size;
  const double outside = d.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(d.x(), d.y()), 0.0);
  return outside + inside;
}

}  // namespace

DynamicObstacle::DynamicObstacle(const DynamicObstacleSpec& spec, std::uint64_t streamSeed,
                                 const StaticWorld& world)
    : spec_(spec), rng_(streamSeed), position_(spec.start) {
  if (!spec_.startChoices.empty()) {
    const auto last = static_cast<std::int64_t>(spec_.startChoices.size()) - 1;
    position_ = spec_.startChoices[static_cast<std::size_t>(rng_.uniformInt(0, last))];
  }
  if (const auto* line = std::get_if<StraightLineMotion>(&spec_.motion)) {
    sign_ = line->crossCenter ? signTowardCenter(position_, line->direction, world.bounds()) : 1.0;
  } else if (const auto* shuttle = std::get_if<BackAndForthMotion>(&spec_.motion)) {
    sign_ = shuttle->towardCenter ? signTowardCenter(position_, shuttle->direction, world.bounds())
                                  : 1.0;
  }
}

Vec2 DynamicObstacle::desiredVelocity(double dt) {
  if (auto* walk = std::get_if<RandomWalkMotion>(&spec_.motion)) {
    // x is drawn before z, as in RandomMotion.cs.
    const auto nx = static_cast<double>(rng_.uniformInt(0, 1999));
    const auto nz = static_cast<double>(rng_.uniformInt(0, 1999));
    const Vec2 u((nx - 1000.0) / 1000.0, (nz - 1000.0) / 1000.0);
    memory_ = (1.0 - walk->smoothing) * u + walk->smoothing * memory_;
    const double n = memory_.norm();
    if (n > 0.0) {
      memory_ *= walk->speed / n;
    }
    return memory_;
  }
  if (const auto* line = std::get_if<StraightLineMotion>(&spec_.motion)) {
    return sign_ * line->speed * unit(line->direction);
  }
  if (const auto* shuttle = std::get_if<BackAndForthMotion>(&spec_.motion)) {
    return sign_ * shuttle->speed * unit(shuttle->direction);
  }
  // Waypoints: walk speed * dt along the polyline, passing as many waypoints as the step
  // covers, so the obstacle neither overshoots a corner nor loses time at it.
  const auto& path = std::get<WaypointMotion>(spec_.motion);
  const std::size_t count = path.points.size();
  Vec2 target = position_;
  double budget = path.speed * dt;
  // Bounds the loop when consecutive waypoints coincide (zero-length legs).
  for (std::size_t legs = 0; budget > 0.0 && nextWaypoint_ < count && legs <= 2 * count; ++legs) {
    const Vec2& next = path.points[nextWaypoint_];
    const double gap = (next - target).norm();
    if (gap > budget) {
      target += (next - target) * (budget / gap);
      break;
    }
    target = next;
    budget -= gap;
    ++nextWaypoint_;
    if (nextWaypoint_ == count && path.loop) {
      nextWaypoint_ = 0;
    }
  }
  return (target - position_) / dt;
}

bool DynamicObstacle::fits(const Vec2& center, const StaticWorld& world) const {
  if (const auto* disc = std::get_if<DiscShape>(&spec_.shape)) {
    // isDiscFree without its bounds test: obstacles may leave the map. Touching counts as
    // contact, as it does for the robot.
    return world.clearance(center) > disc->radius;
  }
  return world.isBoxFree(Box::fromCenter(center, std::get<BoxShape>(spec_.shape).size));
}

void DynamicObstacle::advance(double dt, const StaticWorld& world) {
  if (!(dt > 0.0)) {
    return;
  }
  const std::size_t waypointBefore = nextWaypoint_;
  const Vec2 old = position_;
  const Vec2 desired = desiredVelocity(dt);
  const Vec2 step = desired * dt;
  Vec2 next = old + step;
  // An obstacle that already overlaps static geometry (a badly placed start) moves freely
  // until it is clear; otherwise it could never get out.
  if (spec_.collidesWithStatic && fits(old, world) && !fits(next, world)) {
    const Vec2 alongX(old.x() + step.x(), old.y());
    const Vec2 alongY(old.x(), old.y() + step.y());
    if (fits(alongX, world)) {
      next = alongX;
    } else if (fits(alongY, world)) {
      next = alongY;
    } else {
      next = old;
    }
    // horizontalMotion flips on every contact with static geometry.
    if (std::holds_alternative<BackAndForthMotion>(spec_.motion)) {
      sign_ = -sign_;
    }
    // A blocked waypoint follower has not reached the waypoints this step planned to pass.
    nextWaypoint_ = waypointBefore;
    position_ = next;
    velocity_ = (next - old) / dt;
    return;
  }
  // Unobstructed: report the commanded velocity itself, free of the rounding in (next - old).
  position_ = next;
  velocity_ = desired;
}

double DynamicObstacle::surfaceDistance(const Vec2& p) const {
  if (const auto* disc = std::get_if<DiscShape>(&spec_.shape)) {
    return (p - position_).norm() - disc->radius;
  }
  return signedDistanceToBox(p, position_, std::get<BoxShape>(spec_.shape).size);
}

}  // namespace rtplan
