#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

/// The suite summary (summary.json, format "rtplan-summary/1"; docs/statistics.md): per-group
/// descriptive statistics, paired comparisons between planner configurations, and the paper's
/// claims checked against the measurements.
namespace rtplan::metrics {

/// Summarises trial records, each a trial-record object (docs/trial-record.md) plus the suite's
/// identity fields `suite`, `config`, `label`, `repetition`, and `error` with `status` "error"
/// for a trial that threw.
///
/// Trials are grouped by (scenario, experiment, config, samples). No trial is silently dropped:
/// every trial counts in its group's `trials`, `status_counts` and the `n` of its success rate,
/// and a metric that is undefined or meaningless for a trial is left out of that metric only,
/// with the number left out reported as `excluded`. `seed` drives the bootstrap intervals
/// (each group and metric gets its own derived stream), so the output is a pure function of
/// the trials and the seed.
nlohmann::json summarizeTrials(const std::vector<nlohmann::json>& trials, std::uint64_t seed);

/// The `claims` of a summary as a Markdown table (one row per claim), for the report.
std::string claimsMarkdown(const nlohmann::json& summary);

}  // namespace rtplan::metrics
