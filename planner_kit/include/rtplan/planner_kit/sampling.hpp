#pragma once

#include <cstdint>
#include <vector>

#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan::planner_kit {

/// The outcome of SampleFree(n): rejection sampling of disc positions in the world bounds,
/// x drawn before y, with the counts that estimate mu(X_free) (rt-fmt.md 3.3-3.4).
struct FreeSamples {
  std::vector<Vec2> points;
  std::uint64_t trials = 0;
  bool complete = false;  ///< false when the attempt cap was hit before n samples
};

/// Draws until `n` free samples exist or `maxTrials` candidates were tried.
FreeSamples sampleFree(const StaticWorld& world, double robotRadius, std::size_t n,
                       std::uint64_t maxTrials, Rng& rng);

/// The density rule of RT-RRT* (Naderi et al. 2015, Algorithm 2) applied to a drawn sample
/// set: in draw order, a point is kept only while fewer than `kMax` kept points lie closer
/// than `radius` to it. The kept points stay in draw order. It bounds the number of points
/// per disc of that radius, whatever the number drawn. kMax = 0 or radius <= 0 keeps all.
std::vector<Vec2> thinToDensity(const std::vector<Vec2>& points, double radius, std::size_t kMax);

}  // namespace rtplan::planner_kit
