#include "rtplan/framework/world.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace rtplan {

StaticWorld::StaticWorld(Box bounds, std::vector<Box> boxes, std::vector<Circle> circles)
    : bounds_(std::move(bounds)), boxes_(std::move(boxes)), circles_(std::move(circles)) {}

double StaticWorld::clearance(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& box : boxes_) {
    best = std::min(best, distance(p, box));
  }
  for (const Circle& circle : circles_) {
    best = std::min(best, std::max(0.0, (p - circle.center).norm() - circle.radius));
  }
  return best;
}

std::optional<Vec2> StaticWorld::closestObstaclePoint(const Vec2& p) const {
  std::optional<Vec2> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec2& q) {
    const double d = (q - p).norm();
    if (d < bestDistance) {
      bestDistance = d;
      best = q;
    }
  };
  for (const Box& box : boxes_) {
    consider(p.cwiseMax(box.min).cwiseMin(box.max));
  }
  for (const Circle& circle : circles_) {
    const Vec2 offset = p - circle.center;
    const double d = offset.norm();
    consider(d <= circle.radius ? p : Vec2(circle.center + offset * (circle.radius / d)));
  }
  return best;
}

bool StaticWorld::isDiscFree(const Vec2& p, double radius) const {
  if (!bounds_.contains(p)) {
    return false;
  }
  // Stop at the first obstacle within `radius`; the samplers call this for every candidate.
  for (const Box& box : boxes_) {
    if (distance(p, box) <= radius) {
      return false;
    }
  }
  for (const Circle& circle : circles_) {
    if ((p - circle.center).norm() <= radius + circle.radius) {
      return false;
    }
  }
  return true;
}

bool StaticWorld::isSegmentFree(const Vec2& a, const Vec2& b, double radius) const {
  if (!bounds_.contains(a) || !bounds_.contains(b)) {
    return false;  // the bounds are convex, so the whole segment is inside iff both ends are
  }
  // Cheap reject first: the capsule's bounding box against each obstacle's.
  const Vec2 lo = a.cwiseMin(b).array() - radius;
  const Vec2 hi = a.cwiseMax(b).array() + radius;
  for (const Box& box : boxes_) {
    if (box.max.x() < lo.x() || box.min.x() > hi.x() || box.max.y() < lo.y() ||
        box.min.y() > hi.y()) {
      continue;
    }
    if (distanceSegmentToBox(a, b, box) <= radius) {
      return false;
    }
  }
  for (const Circle& circle : circles_) {
    if (distanceToSegment(circle.center, a, b) <= radius + circle.radius) {
      return false;
    }
  }
  return true;
}

bool StaticWorld::isBoxFree(const Box& box) const {
  for (const Box& other : boxes_) {
    if (distance(box, other) <= 0.0) {
      return false;
    }
  }
  for (const Circle& circle : circles_) {
    if (distance(circle.center, box) <= circle.radius) {
      return false;
    }
  }
  return true;
}

}  // namespace rtplan
