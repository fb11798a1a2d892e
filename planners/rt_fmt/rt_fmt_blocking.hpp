#pragma once

// Which points a sensed obstacle obstructs under blocking_shape and predictive_blocking
// (docs/rt-fmt.md, "Blocking shape" and "Safe preset"). Shared by UpdateContext, which
// queries the node grid with blockingQueryRadius and filters with obstructs(), and by
// checkInvariants, which applies obstructs() to every tree node.

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "rt_fmt/rt_fmt_params.hpp"
#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/obstacles.hpp"

namespace rtplan::planners {

/// Predicted positions are at most this many per obstacle and context (bounded work).
inline constexpr int kMaxPredictionSteps = 64;

/// Radius of the smallest disc about the obstacle's centre that holds its footprint.
inline double circumradius(const ObstacleShape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    return 0.5 * box->size.norm();
  }
  return std::get<DiscShape>(shape).radius;
}

/// Distance from p to the footprint of `shape` centred at `centre` (0 inside it).
inline double distanceToFootprint(const Vec2& p, const Vec2& centre, const ObstacleShape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    return distance(p, Box::fromCenter(centre, box->size));
  }
  return std::max(0.0, (p - centre).norm() - std::get<DiscShape>(shape).radius);
}

/// Distance from the segment [a, b] to the footprint of `shape` centred at `centre`.
inline double segmentDistanceToFootprint(const Vec2& a, const Vec2& b, const Vec2& centre,
                                         const ObstacleShape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    return distanceSegmentToBox(a, b, Box::fromCenter(centre, box->size));
  }
  return std::max(0.0, distanceToSegment(centre, a, b) - std::get<DiscShape>(shape).radius);
}

/// The centres the obstacle blocks around: where it is, and when `extrapolate` (predictive
/// blocking) its predicted positions centre + velocity * t, t = H k / m for k = 1..m, spaced
/// at most r_b / 2 apart (so the blocked discs overlap into a sweep) and at most
/// kMaxPredictionSteps of them.
inline void blockingCentres(const ObstacleObservation& obstacle, const RtFmtParams& params,
                            double rb, bool extrapolate, std::vector<Vec2>& centres) {
  centres.clear();
  centres.push_back(obstacle.center);
  if (!extrapolate) {
    return;
  }
  const double travel = params.predictionHorizonS * obstacle.velocity.norm();
  if (!(travel > 0.0)) {
    return;
  }
  const int steps =
      static_cast<int>(std::min<double>(kMaxPredictionSteps, std::ceil(travel / (0.5 * rb))));
  for (int k = 1; k <= steps; ++k) {
    const double t = params.predictionHorizonS * k / steps;
    centres.emplace_back(obstacle.center + obstacle.velocity * t);
  }
}

/// The grid query radius about a blocking centre: r_b, plus the circumradius for footprints.
inline double blockingQueryRadius(const ObstacleShape& shape, const RtFmtParams& params,
                                  double rb) {
  return params.blockingShape == BlockingShape::kFootprint ? rb + circumradius(shape) : rb;
}

/// Whether the obstacle's shape at `centre` obstructs the point p, for this obstacle's r_b.
inline bool obstructs(const Vec2& p, const Vec2& centre, const ObstacleShape& shape,
                      const RtFmtParams& params, double rb) {
  if (params.blockingShape == BlockingShape::kFootprint) {
    return distanceToFootprint(p, centre, shape) < rb;
  }
  return (p - centre).squaredNorm() < rb * rb;
}

}  // namespace rtplan::planners
