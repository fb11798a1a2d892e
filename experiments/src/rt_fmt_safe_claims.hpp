#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/metrics/summary.hpp"

/// The claim set "rt_fmt_safe_targets": the targets of RT-FMT's safe preset (ours,
/// docs/rt-fmt-safe.md) in the paper's scenes, checked on the configurations named
/// `rt_fmt_safe` (the safe preset) and `rt_fmt` (the authors' RT-FMT, whose Experiment 2 cost
/// is the reference), docs/statistics.md, "The rt_fmt_safe_targets claim set".
namespace rtplan::experiments {

std::string rtFmtSafeTargetsTitle();
std::vector<std::string> rtFmtSafeTargetsCaveats();
nlohmann::json checkRtFmtSafeTargets(const metrics::SuiteSummary& summary);

}  // namespace rtplan::experiments
