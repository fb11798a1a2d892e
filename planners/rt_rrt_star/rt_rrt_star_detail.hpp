#pragma once

// Small helpers shared by the RT-RRT* translation units (rt_rrt_star*.cpp); not installed.
#include <cmath>
#include <limits>

#include "rtplan/framework/geometry.hpp"

namespace rtplan::planners::rt_rrt_star_detail {

constexpr double kSamePoint = 1e-9;

/// ||a - b|| without Eigen expression templates, which dominate Debug-build profiles.
inline double dist(const Vec2& a, const Vec2& b) {
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  return std::sqrt(dx * dx + dy * dy);
}

inline bool sameCost(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) {
    return std::isinf(a) && std::isinf(b);
  }
  return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b));
}

}  // namespace rtplan::planners::rt_rrt_star_detail
