#include "rt_fmt_safe_claims.hpp"

#include <cmath>
#include <cstddef>
#include <string_view>

#include <fmt/format.h>

#include "claim_kit.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/metrics/statistics.hpp"

namespace rtplan::experiments {
namespace {

using claim_kit::bootPair;
using claim_kit::claimJson;
using claim_kit::GroupFinder;
using claim_kit::num;
using claim_kit::pairedClaim;
using claim_kit::testText;
using metrics::Group;
using metrics::PairedTest;
using metrics::Summary;
using nlohmann::json;

constexpr std::string_view kSafe = "rt_fmt_safe";
constexpr std::string_view kReferenceConfig = "rt_fmt";
constexpr double kMinSuccess = 0.99;
constexpr double kMaxCostExcess = 0.05;
// The targets (docs/rt-fmt-safe.md): Exp 3 at 4500 samples, 50 repetitions, maze and mine.
constexpr std::string_view kSuccessTarget =
    "target: at least 99 % in Exp 3 at 4500 samples, 50 repetitions (docs/rt-fmt-safe.md)";
constexpr std::string_view kCostTarget =
    "target: within 5 % of RT-FMT's Exp 2 cost at 4500 samples (docs/rt-fmt-safe.md)";
constexpr std::string_view kCollisionTarget =
    "target: no avoidable collision in Exp 3 at 4500 samples (docs/rt-fmt-safe.md)";

class TargetChecker : public GroupFinder {
 public:
  using GroupFinder::GroupFinder;

  /// The safe preset's Exp 3 group at 4500 samples, else at its largest Exp 3 count.
  const Group* exp3(const std::string& scenario) const {
    const auto samples = at4500OrLargest(scenario, 3, kSafe, 3, kSafe);
    return samples ? find(scenario, 3, kSafe, *samples) : nullptr;
  }

  static std::string missing(std::string_view what) {
    return fmt::format("data missing: the suite has no {} for this scenario", what);
  }

  static std::string atSamples(std::size_t samples) {
    return samples == 4500
               ? std::string("at 4500 samples")
               : fmt::format("at {} samples (4500 not in the suite: the largest)", samples);
  }

  json success(const std::string& scenario) const {
    json c = claimJson("safe_exp3_success", scenario,
                       "Exp 3 (dynamic obstacles): RT-FMT safe reaches the goal in at least 99 % "
                       "of the trials",
                       kSuccessTarget);
    const Group* g = exp3(scenario);
    if (g == nullptr) {
      c["note"] = missing("Exp 3 group of rt_fmt_safe");
      return c;
    }
    const double rate = g->successRate();
    c["samples"] = g->key.samples;
    c["measured"] =
        fmt::format("{} {:.0f} % ({}/{})", g->label, 100.0 * rate, g->successes, g->trials.size());
    c["interval"] = fmt::format("Wilson 95 %: [{:.0f}, {:.0f}] %", 100.0 * g->wilson95.lo,
                                100.0 * g->wilson95.hi);
    c["holds"] = rate >= kMinSuccess;
    c["note"] = fmt::format(
        "{}; success = reached_goal over all trials (errors included); holds = the rate is at "
        "least 99 % (with 50 trials: every one)",
        atSamples(g->key.samples));
    return c;
  }

  json cost(const std::string& scenario) const {
    json c = claimJson("safe_exp3_cost", scenario,
                       "Exp 3: RT-FMT safe's executed cost is within 5 % of RT-FMT's Exp 2 cost",
                       kCostTarget);
    const auto samples = at4500OrLargest(scenario, 3, kSafe, 2, kReferenceConfig);
    if (!samples) {
      c["note"] = missing("Exp 3 group of rt_fmt_safe and Exp 2 group of rt_fmt at one count");
      return c;
    }
    const Group& e3 = *find(scenario, 3, kSafe, *samples);
    const Group& e2 = *find(scenario, 2, kReferenceConfig, *samples);
    const Summary& s3 = e3.metrics.at("executed_cost");
    const Summary& s2 = e2.metrics.at("executed_cost");
    const PairedTest t = pairedClaim(c, *samples, e3, e2, "executed_cost");
    c["interval"] = bootPair(e3.label + " Exp 3", s3, e2.label + " Exp 2", s2);
    // How sure the verdict is: the excess's own interval, resampling each repetition's pair of
    // trials together (the two means' intervals overlap far more than the excess varies).
    const metrics::PairedValues pairs = metrics::pairedValues(e3, e2, "executed_cost");
    if (pairs.a.size() >= metrics::kMinPairs) {
      const metrics::Interval ratio = metrics::ratioOfMeansBootstrap95(
          pairs.a, pairs.b, deriveSeed(seed(), "safe_exp3_cost/" + scenario),
          metrics::SuiteSummary::kResamples);
      c["interval"] =
          fmt::format("paired boot95 of the excess: [{:+.2f}, {:+.2f}] % ({} pairs); ",
                      100.0 * (ratio.lo - 1.0), 100.0 * (ratio.hi - 1.0), pairs.a.size()) +
          c["interval"].get<std::string>();
    }
    std::string note = fmt::format(
        "{}; executed cost over the trials that reached the goal; holds = (mean Exp 3 - mean "
        "Exp 2) / mean Exp 2 <= {:g} %; the paired test (Exp 3 - Exp 2) and the paired interval "
        "of the excess are reported, not used: where the interval straddles the target, other "
        "repetitions can turn the verdict",
        atSamples(*samples), 100.0 * kMaxCostExcess);
    if (s3.n == 0 || s2.n == 0 || !(s2.mean > 0.0)) {
      c["measured"] = fmt::format("Exp 3 n = {}, Exp 2 n = {}", s3.n, s2.n);
      c["note"] = note + "; undecided: no trial reached the goal in one of the groups";
      return c;
    }
    const double relative = (s3.mean - s2.mean) / s2.mean;
    std::string measured = fmt::format(
        "mean {} Exp 3 {} m (n = {}), {} Exp 2 {} m (n = {}): {:+.2f} %; {}", e3.label,
        num(s3.mean), s3.n, e2.label, num(s2.mean), s2.n, 100.0 * relative, testText(t, "m"));
    // The safe preset's own Exp 2 is cheaper than RT-FMT's (its shortcuts): what the moving
    // obstacles alone cost it is the excess over that.
    if (const Group* own = find(scenario, 2, kSafe, *samples); own != nullptr) {
      const Summary& so = own->metrics.at("executed_cost");
      if (so.n > 0 && so.mean > 0.0) {
        measured += fmt::format("; over its own Exp 2 ({} m, n = {}): {:+.2f} %", num(so.mean),
                                so.n, 100.0 * (s3.mean - so.mean) / so.mean);
      }
    }
    c["measured"] = measured;
    c["holds"] = relative <= kMaxCostExcess;
    c["note"] = note;
    return c;
  }

  json collisions(const std::string& scenario) const {
    json c = claimJson("safe_exp3_no_avoidable_collision", scenario,
                       "Exp 3: RT-FMT safe has no avoidable collision", kCollisionTarget);
    const Group* g = exp3(scenario);
    if (g == nullptr) {
      c["note"] = missing("Exp 3 group of rt_fmt_safe");
      return c;
    }
    const metrics::CollisionCounts counts = metrics::collisionCounts(*g);
    c["samples"] = g->key.samples;
    c["measured"] = fmt::format("{}: {} avoidable, {} unavoidable collisions in {} trials",
                                g->label, counts.avoidable, counts.unavoidable, g->trials.size());
    c["holds"] = counts.avoidable == 0;
    c["note"] = fmt::format(
        "{}; avoidable = sensed for at least 0.5 s and hit while driving toward it "
        "(docs/trial-record.md); holds = no avoidable collision",
        atSamples(g->key.samples));
    return c;
  }
};

}  // namespace

std::string rtFmtSafeTargetsTitle() {
  return "The targets of RT-FMT's safe preset (ours, not the paper's)";
}

std::vector<std::string> rtFmtSafeTargetsCaveats() {
  return {
      "The safe preset is a planner of this project, not the paper's: these are its design "
      "targets, checked in the paper's scenes. The paper's own claims are in their own set.",
      "The cost target compares with the authors' RT-FMT (configuration rt_fmt) in Exp 2, the "
      "same scene without moving obstacles. The safe preset's own Exp 2 cost is lower (it "
      "drives straight to farther path nodes when the way is clear), so its excess over its own "
      "Exp 2 is larger; the cost claim's measured text gives both.",
      "Sample size. The cost excess varies from one set of 50 repetitions to another by about "
      "one percentage point (docs/rt-fmt-safe.md, 'What the target misses'), so a cost claim "
      "near 5 % can go either way with other seeds; bench/suites/safe_targets.json checks the "
      "targets on 1000 repetitions.",
  };
}

json checkRtFmtSafeTargets(const metrics::SuiteSummary& summary) {
  // The targets are stated for the paper's two scenes only; they get their claims whether or
  // not the suite ran them (null when it did not).
  const TargetChecker check(summary);
  json out = json::array();
  for (const std::string scenario : {"maze", "mine"}) {
    out.push_back(check.success(scenario));
    out.push_back(check.cost(scenario));
    out.push_back(check.collisions(scenario));
  }
  return out;
}

}  // namespace rtplan::experiments
