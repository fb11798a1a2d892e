#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/metrics/summary.hpp"

/// Claim sets: statements about particular planner configurations (a paper's results, say)
/// that a suite asks to have checked against its measurements, by naming the set in its
/// `claims` field (docs/experiment-suites.md). The generic statistics stay in metrics/; a claim
/// set only reads a SuiteSummary. docs/statistics.md gives each claim's rule.
namespace rtplan::experiments {

struct ClaimSet {
  std::string name;   ///< what a suite writes in `claims`, e.g. "rt_fmt_paper"
  std::string title;  ///< the report's heading for the set
  /// Known reasons why measurements may differ from the claims' source, each a documented
  /// fact; the report lists them under the set's claims.
  std::vector<std::string> caveats;
  /// The claims checked on a summary: an array of objects with `id`, `scenario`, `claim`,
  /// `paper`, `measured`, `interval`, `holds` (true, false, or null when the data do not
  /// decide), `note`, `samples` and `test`.
  nlohmann::json (*check)(const metrics::SuiteSummary& summary);
};

/// Every claim set, in name order.
const std::vector<ClaimSet>& claimSets();
std::vector<std::string> claimSetNames();
/// The set of that name, or nullptr.
const ClaimSet* findClaimSet(std::string_view name);

/// The whole summary.json document: summary.toJson() plus `claim_sets` (name, title and
/// caveats of each named set) and `claims` (every set's claims, each with its `claim_set`).
/// No names, no claims. Throws ConfigError for an unknown name.
nlohmann::json summaryDocument(const metrics::SuiteSummary& summary,
                               const std::vector<std::string>& claimSetNames);

}  // namespace rtplan::experiments
