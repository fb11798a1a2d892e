#include "rtplan/planner_kit/sampling.hpp"

#include <algorithm>
#include <cstdint>

#include "rtplan/framework/cell_ordered_points.hpp"
#include "rtplan/framework/scratch_vector.hpp"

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
  // Every drawn point in the shared grid; a point's hits that are already kept are the kept
  // points drawn before it (the later ones are not marked yet).
  const CellOrderedPoints grid(points, radius);
  std::vector<std::uint8_t> isKept(points.size(), 0);
  ScratchVector<CellOrderedPoints::Id> hits;
  std::vector<Vec2> kept;
  kept.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto self = static_cast<CellOrderedPoints::Id>(i);
    hits.clear();
    grid.appendWithinRadius(points[i], radius, hits, grid.cellOrderId(self));
    const auto close = std::count_if(hits.begin(), hits.end(), [&](CellOrderedPoints::Id h) {
      return isKept[grid.originalId(h)] != 0;
    });
    if (static_cast<std::size_t>(close) < kMax) {
      isKept[i] = 1;
      kept.push_back(points[i]);
    }
  }
  return kept;
}

}  // namespace rtplan::planner_kit
