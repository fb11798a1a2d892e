#pragma once

#include <optional>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan {

/// The static part of a world: the bounds the robot centre must stay in (the sampling
/// region) and the fixed obstacles. Every test is exact and analytic for a disc robot.
class StaticWorld {
 public:
  StaticWorld(Box bounds, std::vector<Box> boxes, std::vector<Circle> circles);

  const Box& bounds() const { return bounds_; }
  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<Circle>& circles() const { return circles_; }

  /// Distance from p to the nearest static obstacle surface (infinite in an empty world).
  double clearance(const Vec2& p) const;
  /// The point of the static obstacles nearest to p (p itself when p is inside one); the
  /// empty world has none. Used to slide a blocked body along the surface it touches.
  std::optional<Vec2> closestObstaclePoint(const Vec2& p) const;
  /// A disc of `radius` centred at p: centre inside the bounds and no obstacle closer than
  /// `radius` (touching counts as collision).
  bool isDiscFree(const Vec2& p, double radius) const;
  /// The disc swept from a to b (a capsule) touches no obstacle; both ends in bounds.
  bool isSegmentFree(const Vec2& a, const Vec2& b, double radius) const;
  /// A box touches no static obstacle (used for box-shaped dynamic obstacles).
  bool isBoxFree(const Box& box) const;

 private:
  Box bounds_;
  std::vector<Box> boxes_;
  std::vector<Circle> circles_;
};

}  // namespace rtplan
