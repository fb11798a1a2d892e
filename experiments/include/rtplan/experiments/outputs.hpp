#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rtplan::experiments {

/// One row per trial, one column per scalar record field (tidy data); parameters as
/// `param.<key>` columns, resolved settings as `resolved.<key>`; null as an empty cell.
void writeTrialsCsv(const std::string& path, const std::vector<nlohmann::json>& trials);

/// OMPL benchmark logs (benchmarking-landscape.md 1.2), one file per (scenario, experiment,
/// samples) in `dir`, one planner block per configuration, so that
/// ompl_benchmark_statistics.py and Planner Arena can read them. Returns the file paths.
std::vector<std::string> writeOmplLogs(const std::string& dir,
                                       const std::vector<nlohmann::json>& trials);

}  // namespace rtplan::experiments
