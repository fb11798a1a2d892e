#include "rtplan/planner_kit/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace rtplan::planner_kit {

FreeSamples sampleFree(const StaticWorld& world, double robotRadius, std::size_t n,
                       std::uint64_t maxTrials, Rng& rng) {
  FreeSamples out;
  out.points.reserve(n);
  const Box& bounds = world.bounds();
  while (out.points.size() < n && out.trials < maxTrials) {
    const double x = rng.uniform(bounds.min.x(), bounds.max.x());
    const double y = rng.uniform(bounds.min.y(), bounds.max.y());
    ++out.trials;
    const Vec2 candidate(x, y);
    if (world.isDiscFree(candidate, robotRadius)) {
      out.points.push_back(candidate);
    }
  }
  out.complete = out.points.size() == n;
  return out;
}

std::vector<Vec2> thinToDensity(const std::vector<Vec2>& points, double radius, std::size_t kMax) {
  if (kMax == 0 || radius <= 0.0) {
    return points;
  }
  std::vector<Vec2> kept;
  kept.reserve(points.size());
  // Kept points by cell of side at least `radius`: every point closer than `radius` to p lies
  // in p's cell or one of its eight neighbours. Keys pack the two cell coordinates; cells are
  // never so small that a coordinate overflows 31 bits (a tiny radius stays correct).
  double extent = 0.0;
  for (const Vec2& p : points) {
    extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
  }
  const double cell = std::max(radius, extent / static_cast<double>(1U << 30U));
  const auto cellOf = [cell](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
  const auto key = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32U) ^ static_cast<std::uint32_t>(cy);
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  const double r2 = radius * radius;
  for (const Vec2& p : points) {
    const std::int64_t cx = cellOf(p.x());
    const std::int64_t cy = cellOf(p.y());
    std::size_t close = 0;
    for (std::int64_t dx = -1; dx <= 1 && close < kMax; ++dx) {
      for (std::int64_t dy = -1; dy <= 1 && close < kMax; ++dy) {
        const auto found = cells.find(key(cx + dx, cy + dy));
        if (found == cells.end()) {
          continue;
        }
        for (const std::uint32_t k : found->second) {
          close += (kept[k] - p).squaredNorm() < r2 ? 1U : 0U;
        }
      }
    }
    if (close < kMax) {
      cells[key(cx, cy)].push_back(static_cast<std::uint32_t>(kept.size()));
      kept.push_back(p);
    }
  }
  return kept;
}

}  // namespace rtplan::planner_kit
