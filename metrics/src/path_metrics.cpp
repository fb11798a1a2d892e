#include "rtplan/metrics/path_metrics.hpp"

#include <algorithm>
#include <limits>

namespace rtplan::metrics {

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    length += (path[i] - path[i - 1]).norm();
  }
  return length;
}

double minStaticClearance(const std::vector<Vec2>& path, const StaticWorld& world,
                          double robotRadius) {
  double best = std::numeric_limits<double>::infinity();
  const auto segmentClearance = [&](const Vec2& a, const Vec2& b) {
    for (const Box& box : world.boxes()) {
      best = std::min(best, distanceSegmentToBox(a, b, box) - robotRadius);
    }
    for (const Circle& circle : world.circles()) {
      best = std::min(best, distanceToSegment(circle.center, a, b) - circle.radius - robotRadius);
    }
  };
  if (path.size() == 1) {
    segmentClearance(path[0], path[0]);
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    segmentClearance(path[i - 1], path[i]);
  }
  return best;
}

}  // namespace rtplan::metrics
