#include "rtplan/framework/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rtplan {

double distance(const Vec2& p, const Box& box) {
  const double dx = std::max({box.min.x() - p.x(), 0.0, p.x() - box.max.x()});
  const double dy = std::max({box.min.y() - p.y(), 0.0, p.y() - box.max.y()});
  return std::hypot(dx, dy);
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  if (lengthSquared == 0.0) {
    return (p - a).norm();
  }
  const double t = std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

bool segmentIntersectsBox(const Vec2& a, const Vec2& b, const Box& box) {
  // Liang-Barsky: clip the parameter interval [0, 1] against both slabs.
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < box.min[axis] || a[axis] > box.max[axis]) {
        return false;
      }
      continue;
    }
    double tNear = (box.min[axis] - a[axis]) / d[axis];
    double tFar = (box.max[axis] - a[axis]) / d[axis];
    if (tNear > tFar) {
      std::swap(tNear, tFar);
    }
    t0 = std::max(t0, tNear);
    t1 = std::min(t1, tFar);
    if (t0 > t1) {
      return false;
    }
  }
  return true;
}

double distanceSegmentToBox(const Vec2& a, const Vec2& b, const Box& box) {
  if (segmentIntersectsBox(a, b, box)) {
    return 0.0;
  }
  const std::array<Vec2, 4> corners = {box.min, Vec2(box.max.x(), box.min.y()), box.max,
                                       Vec2(box.min.x(), box.max.y())};
  double best = std::min(distance(a, box), distance(b, box));
  for (const Vec2& corner : corners) {
    best = std::min(best, distanceToSegment(corner, a, b));
  }
  return best;
}

double distance(const Box& a, const Box& b) {
  const double dx = std::max({a.min.x() - b.max.x(), 0.0, b.min.x() - a.max.x()});
  const double dy = std::max({a.min.y() - b.max.y(), 0.0, b.min.y() - a.max.y()});
  return std::hypot(dx, dy);
}

}  // namespace rtplan
