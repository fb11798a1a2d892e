#include "rtplan/experiments/claims.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rt_fmt_paper_claims.hpp"
#include "rt_fmt_safe_claims.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::experiments {

const std::vector<ClaimSet>& claimSets() {
  // One line per claim set; keep them in name order.
  static const std::vector<ClaimSet> sets = {
      {"rt_fmt_paper", rtFmtPaperTitle(), rtFmtPaperCaveats(), &checkRtFmtPaperClaims},
      {"rt_fmt_safe_targets", rtFmtSafeTargetsTitle(), rtFmtSafeTargetsCaveats(),
       &checkRtFmtSafeTargets},
  };
  return sets;
}

std::vector<std::string> claimSetNames() {
  std::vector<std::string> names;
  for (const ClaimSet& set : claimSets()) {
    names.push_back(set.name);
  }
  return names;
}

const ClaimSet* findClaimSet(std::string_view name) {
  const auto& sets = claimSets();
  const auto it =
      std::find_if(sets.begin(), sets.end(), [&](const ClaimSet& s) { return s.name == name; });
  return it == sets.end() ? nullptr : &*it;
}

nlohmann::json summaryDocument(const metrics::SuiteSummary& summary,
                               const std::vector<std::string>& names) {
  nlohmann::json document = summary.toJson();
  nlohmann::json sets = nlohmann::json::array();
  nlohmann::json claims = nlohmann::json::array();
  for (const std::string& name : names) {
    const ClaimSet* set = findClaimSet(name);
    if (set == nullptr) {
      throw ConfigError(
          fmt::format("unknown claim set '{}'; known: {}", name, fmt::join(claimSetNames(), ", ")));
    }
    sets.push_back({{"name", set->name}, {"title", set->title}, {"caveats", set->caveats}});
    for (nlohmann::json& claim : set->check(summary)) {
      claim["claim_set"] = set->name;
      claims.push_back(std::move(claim));
    }
  }
  document["claim_sets"] = std::move(sets);
  document["claims"] = std::move(claims);
  return document;
}

}  // namespace rtplan::experiments
