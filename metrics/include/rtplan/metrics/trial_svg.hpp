#pragma once

#include <string>

#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::metrics {

/// One trial drawn as a standalone SVG: bounds, static obstacles, the final tree, the first
/// complete global path (blue), the executed path (red), dynamic obstacle tracks (orange),
/// start and goal.
std::string renderTrialSvg(const Scenario& scenario, const TrialResult& result);

}  // namespace rtplan::metrics
