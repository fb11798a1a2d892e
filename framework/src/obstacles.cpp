#include "rtplan/framework/obstacles.hpp"

#include <algorithm>
#include <array>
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
  } else if (const auto* path = std::get_if<WaypointMotion>(&spec_.motion)) {
    route_ = path->points;
    routeLoops_ = path->loop;
    if (path->randomPhase) {
      placeOnRoute(path->loop);
    }
  } else if (const auto* pingPong = std::get_if<PingPongMotion>(&spec_.motion)) {
    // Toward b first, then a, then b again: a loop through the two ends.
    route_ = {pingPong->b, pingPong->a};
    routeLoops_ = true;
    if (pingPong->randomPhase) {
      placeOnRoute(true);
    }
  } else if (std::holds_alternative<PedestrianMotion>(spec_.motion)) {
    heading_ = rng_.uniform(0.0, 2.0 * kPi);
  }
}

void DynamicObstacle::placeOnRoute(bool closed) {
  // Segment j ends at route_[next(j)]: the closed loop is route_[j] -> route_[j + 1], the open
  // route starts at the obstacle's start.
  const std::size_t count = route_.size();
  std::vector<std::pair<Vec2, std::size_t>> ends;  // (segment start, index of its end)
  if (closed) {
    for (std::size_t j = 0; j < count; ++j) {
      ends.emplace_back(route_[j], (j + 1) % count);
    }
  } else {
    ends.emplace_back(position_, 0);
    for (std::size_t j = 1; j < count; ++j) {
      ends.emplace_back(route_[j - 1], j);
    }
  }
  double total = 0.0;
  for (const auto& [from, to] : ends) {
    total += (route_[to] - from).norm();
  }
  double s = rng_.uniform(0.0, total);
  for (const auto& [from, to] : ends) {
    const double length = (route_[to] - from).norm();
    if (s <= length && length > 0.0) {
      position_ = from + (route_[to] - from) * (s / length);
      nextWaypoint_ = to;
      return;
    }
    s -= length;
  }
  position_ = route_.front();  // a route of zero length
  nextWaypoint_ = closed ? (count > 1 ? 1 : 0) : count;
}

Vec2 DynamicObstacle::followRoute(double speed, double dt) {
  // Walk speed * dt along the polyline, passing as many waypoints as the step covers, so the
  // obstacle neither overshoots a corner nor loses time at it.
  const std::size_t count = route_.size();
  Vec2 target = position_;
  double budget = speed * dt;
  // Bounds the loop when consecutive waypoints coincide (zero-length legs).
  for (std::size_t legs = 0; budget > 0.0 && nextWaypoint_ < count && legs <= 2 * count; ++legs) {
    const Vec2& next = route_[nextWaypoint_];
    const double gap = (next - target).norm();
    if (gap > budget) {
      target += (next - target) * (budget / gap);
      break;
    }
    target = next;
    budget -= gap;
    ++nextWaypoint_;
    if (nextWaypoint_ == count && routeLoops_) {
      nextWaypoint_ = 0;
    }
  }
  return (target - position_) / dt;
}

Vec2 DynamicObstacle::desiredVelocity(double dt, bool redraw) {
  if (auto* walk = std::get_if<RandomWalkMotion>(&spec_.motion)) {
    if (!redraw) {
      return memory_;
    }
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
  if (const auto* walker = std::get_if<PedestrianMotion>(&spec_.motion)) {
    // Brownian heading: variance 2 dt / tau per step gives E[cos(dtheta)] = exp(-t / tau).
    heading_ += std::sqrt(2.0 * dt / walker->timeConstantS) * rng_.normal();
    return walker->speed * Vec2(std::cos(heading_), std::sin(heading_));
  }
  if (const auto* pingPong = std::get_if<PingPongMotion>(&spec_.motion)) {
    return followRoute(pingPong->speed, dt);
  }
  return followRoute(std::get<WaypointMotion>(spec_.motion).speed, dt);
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
  const auto* walk = std::get_if<RandomWalkMotion>(&spec_.motion);
  if (walk == nullptr || !(walk->rateHz > 0.0)) {
    move(dt, world);
    return;
  }
  // The walk's k-th update falls at k / rateHz; this tick holds those in (t, t + dt].
  const auto updatesUpTo = [&](std::int64_t tick) {
    return static_cast<std::int64_t>(
        std::floor(static_cast<double>(tick) * dt * walk->rateHz + 1e-9));
  };
  const std::int64_t updates = updatesUpTo(tick_ + 1) - updatesUpTo(tick_);
  ++tick_;
  if (updates == 0) {
    move(dt, world, /*redraw=*/false);  // no update in this tick: coast, walls as usual
    return;
  }
  for (std::int64_t i = 0; i < updates; ++i) {
    move(dt / static_cast<double>(updates), world);
  }
}

void DynamicObstacle::move(double h, const StaticWorld& world, bool redraw) {
  const std::size_t waypointBefore = nextWaypoint_;
  const Vec2 old = position_;
  const Vec2 desired = desiredVelocity(h, redraw);
  const Vec2 step = desired * h;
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
      if (std::holds_alternative<PedestrianMotion>(spec_.motion)) {
        heading_ += kPi;  // a walker in a corner turns round
      }
    }
    // horizontalMotion flips on every contact with static geometry.
    if (std::holds_alternative<BackAndForthMotion>(spec_.motion)) {
      sign_ = -sign_;
    }
    // A blocked waypoint follower has not reached the waypoints this step planned to pass.
    nextWaypoint_ = waypointBefore;
    position_ = next;
    velocity_ = (next - old) / h;
    return;
  }
  // Unobstructed: report the commanded velocity itself, free of the rounding in (next - old).
  position_ = next;
  velocity_ = desired;
}

std::string_view motionModelName(const MotionModel& motion) {
  static constexpr std::array<std::string_view, std::variant_size_v<MotionModel>> kNames = {
      "random_walk", "straight_line", "back_and_forth", "waypoints", "ping_pong", "pedestrian"};
  return kNames[motion.index()];
}

std::string_view shapeName(const ObstacleShape& shape) {
  return std::holds_alternative<DiscShape>(shape) ? "disc" : "box";
}

double DynamicObstacle::surfaceDistance(const Vec2& p) const {
  if (const auto* disc = std::get_if<DiscShape>(&spec_.shape)) {
    return (p - position_).norm() - disc->radius;
  }
  return signedDistanceToBox(p, position_, std::get<BoxShape>(spec_.shape).size);
}

}  // namespace rtplan
