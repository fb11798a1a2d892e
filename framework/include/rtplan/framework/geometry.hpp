#pragma once

#include <Eigen/Core>

#include "rtplan/framework/numbers.hpp"

namespace rtplan {

/// A point or vector of the planning plane. Coordinates are (x, z) of the authors' Unity
/// scenes, in metres; we call the second one `y()` as Eigen does.
using Vec2 = Eigen::Vector2d;

/// An axis-aligned box [min.x, max.x] x [min.y, max.y].
struct Box {
  Vec2 min;
  Vec2 max;

  Vec2 center() const { return 0.5 * (min + max); }
  Vec2 size() const { return max - min; }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  double area() const { return size().x() * size().y(); }
  static Box fromCenter(const Vec2& center, const Vec2& size) {
    return Box{center - 0.5 * size, center + 0.5 * size};
  }
};

struct Circle {
  Vec2 center;
  double radius = 0.0;
};

/// Euclidean distance from a point to a box (0 when the point is inside).
double distance(const Vec2& p, const Box& box);
/// Euclidean distance from a point to the segment [a, b].
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);
/// True when the segment [a, b] has a point inside or on the box (slab test).
bool segmentIntersectsBox(const Vec2& a, const Vec2& b, const Box& box);
/// Exact minimum distance between the segment [a, b] and a box (0 when they touch). For a
/// disjoint segment and box the minimum is reached at an endpoint of the segment or at a
/// corner of the box, so four corner distances and two endpoint distances decide it.
double distanceSegmentToBox(const Vec2& a, const Vec2& b, const Box& box);
/// Minimum distance between two boxes (0 when they overlap).
double distance(const Box& a, const Box& b);

}  // namespace rtplan
