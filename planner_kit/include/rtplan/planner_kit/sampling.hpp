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

}  // namespace rtplan::planner_kit
