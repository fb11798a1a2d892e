#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan {
namespace detail {
class BoxGridIndex;
}

/// The static part of a world: the bounds the robot centre must stay in (the sampling
/// region) and the fixed obstacles. Every test is exact and analytic for a disc robot.
/// With many boxes (an occupancy map's merged cells) the queries go through a uniform grid
/// over the boxes; it gives the same answers as scanning every box, only faster.
class StaticWorld {
 public:
  /// `freeArea`, when given, is the known measure of the free space (an occupancy map's
  /// free cells); planners use it instead of estimating it by sampling (free_space.hpp).
  StaticWorld(Box bounds, std::vector<Box> boxes, std::vector<Circle> circles,
              std::optional<double> freeArea = std::nullopt);

  const Box& bounds() const { return bounds_; }
  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<Circle>& circles() const { return circles_; }
  const std::optional<double>& freeArea() const { return freeArea_; }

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
  std::optional<double> freeArea_;
  /// Shared by copies of the world; null for a world of few boxes, which scans them all.
  std::shared_ptr<const detail::BoxGridIndex> index_;
};

}  // namespace rtplan
