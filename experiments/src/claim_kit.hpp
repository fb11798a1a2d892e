#pragma once

// What the claim sets share (rt_fmt_paper_claims.cpp, rt_fmt_safe_claims.cpp): finding groups
// in a summary, the claim's JSON skeleton, and the wording of means, intervals and paired
// tests in a claim's `measured` text.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rtplan/metrics/summary.hpp"

namespace rtplan::experiments::claim_kit {

/// A number in 4 significant digits, "n/a" when not finite.
std::string num(double v);
/// "LABEL MEAN UNIT (n = N)" of one group's metric.
std::string meanText(const metrics::Group& g, std::string_view metric, std::string_view unit);
/// "boot95 of the mean: NAME_A [LO, HI], NAME_B [LO, HI]", two means' bootstrap 95 % intervals.
std::string bootPair(std::string_view nameA, const metrics::Summary& a, std::string_view nameB,
                     const metrics::Summary& b);
/// The paired test's median difference, p, r and pairs, or why it was not run.
std::string testText(const metrics::PairedTest& t, std::string_view unit);

/// The paired test of a - b on `metric` (by repetition), written into the claim's `test`
/// with the sample count the claim used in `samples`.
metrics::PairedTest pairedClaim(nlohmann::json& claim, std::size_t samples, const metrics::Group& a,
                                const metrics::Group& b, std::string_view metric);

/// A claim with every field a claim set writes, undecided (`holds` null) until checked.
nlohmann::json claimJson(std::string_view id, const std::string& scenario, std::string_view claim,
                         std::string_view source);

/// Whether the scene is a parameter variant of another ("maze[walk_rate_hz=200]").
bool isVariantScene(const std::string& scenario);

class GroupFinder {
 public:
  explicit GroupFinder(const metrics::SuiteSummary& summary) : summary_(summary) {}

  const metrics::Group* find(const std::string& scenario, int experiment, std::string_view config,
                             std::size_t samples) const;
  /// The largest sample count at which both (experiment, config) groups exist.
  std::optional<std::size_t> largestCommon(const std::string& scenario, int expA,
                                           std::string_view configA, int expB,
                                           std::string_view configB) const;
  /// 4500 samples when both groups have it (the paper's and the targets' count), else the
  /// largest common count.
  std::optional<std::size_t> at4500OrLargest(const std::string& scenario, int expA,
                                             std::string_view configA, int expB,
                                             std::string_view configB) const;
  /// The seed of the summary's bootstrap intervals.
  std::uint64_t seed() const { return summary_.seed(); }
  /// The display label of a configuration (its trials' `label`), else `fallback`.
  std::string labelFor(std::string_view config, std::string_view fallback) const;

 private:
  const metrics::SuiteSummary& summary_;
};

}  // namespace rtplan::experiments::claim_kit
