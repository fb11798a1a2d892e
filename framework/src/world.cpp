#include "rtplan/framework/world.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "box_grid_index.hpp"

namespace rtplan {
namespace {

/// Below this many boxes a linear scan is as fast as the grid (the built-in scenes have a
/// few dozen), and a world without an index stays as cheap to copy as before.
constexpr std::size_t kIndexFromBoxes = 32;

}  // namespace

StaticWorld::StaticWorld(Box bounds, std::vector<Box> boxes, std::vector<Circle> circles,
                         std::optional<double> freeArea)
    : bounds_(std::move(bounds)),
      boxes_(std::move(boxes)),
      circles_(std::move(circles)),
      freeArea_(freeArea) {
  if (boxes_.size() >= kIndexFromBoxes) {
    index_ = std::make_shared<const detail::BoxGridIndex>(boxes_);
  }
}

double StaticWorld::clearance(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (index_) {
    index_->nearestRings(p, best,
                         [&](std::uint32_t i) { best = std::min(best, distance(p, boxes_[i])); });
  } else {
    for (const Box& box : boxes_) {
      best = std::min(best, distance(p, box));
    }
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
  if (index_) {
    // The linear scan keeps the first box at the least distance; the grid visits boxes out
    // of order, so ties go to the lowest index explicitly.
    std::size_t bestBox = boxes_.size();
    index_->nearestRings(p, bestDistance, [&](std::uint32_t i) {
      const Vec2 q = p.cwiseMax(boxes_[i].min).cwiseMin(boxes_[i].max);
      const double d = (q - p).norm();
      if (d < bestDistance || (d == bestDistance && i < bestBox)) {
        bestDistance = d;
        bestBox = i;
        best = q;
      }
    });
  } else {
    for (const Box& box : boxes_) {
      consider(p.cwiseMax(box.min).cwiseMin(box.max));
    }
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
  const auto hits = [&](const Box& box) { return distance(p, box) <= radius; };
  if (index_) {
    const Vec2 lo = p.array() - radius;
    const Vec2 hi = p.array() + radius;
    if (index_->anyInRange(lo, hi, [&](std::uint32_t i) { return hits(boxes_[i]); })) {
      return false;
    }
  } else if (std::any_of(boxes_.begin(), boxes_.end(), hits)) {
    return false;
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
  const auto hits = [&](const Box& box) {
    if (box.max.x() < lo.x() || box.min.x() > hi.x() || box.max.y() < lo.y() ||
        box.min.y() > hi.y()) {
      return false;
    }
    return distanceSegmentToBox(a, b, box) <= radius;
  };
  if (index_) {
    if (index_->anyInRange(lo, hi, [&](std::uint32_t i) { return hits(boxes_[i]); })) {
      return false;
    }
  } else if (std::any_of(boxes_.begin(), boxes_.end(), hits)) {
    return false;
  }
  for (const Circle& circle : circles_) {
    if (distanceToSegment(circle.center, a, b) <= radius + circle.radius) {
      return false;
    }
  }
  return true;
}

bool StaticWorld::isBoxFree(const Box& box) const {
  const auto hits = [&](const Box& other) { return distance(box, other) <= 0.0; };
  if (index_) {
    if (index_->anyInRange(box.min, box.max, [&](std::uint32_t i) { return hits(boxes_[i]); })) {
      return false;
    }
  } else if (std::any_of(boxes_.begin(), boxes_.end(), hits)) {
    return false;
  }
  for (const Circle& circle : circles_) {
    if (distance(circle.center, box) <= circle.radius) {
      return false;
    }
  }
  return true;
}

}  // namespace rtplan
