#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/metrics/summary.hpp"

/// The claim set "rt_fmt_paper": the statements of Silveira et al., "Real-Time Fast Marching
/// Tree for Mobile Robot Motion Planning in Dynamic Environments" (ICRA 2023), about RT-FMT
/// against RT-RRT*, checked on the configurations named `rt_fmt` and `rt_rrt_star`
/// (docs/statistics.md, "The rt_fmt_paper claim set").
namespace rtplan::experiments {

std::string rtFmtPaperTitle();
std::vector<std::string> rtFmtPaperCaveats();
nlohmann::json checkRtFmtPaperClaims(const metrics::SuiteSummary& summary);

}  // namespace rtplan::experiments
