#include "rtplan/planner_kit/sampling.hpp"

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

}  // namespace rtplan::planner_kit
