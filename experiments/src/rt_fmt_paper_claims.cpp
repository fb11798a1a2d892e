#include "rt_fmt_paper_claims.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "claim_kit.hpp"

namespace rtplan::experiments {
namespace {

using claim_kit::bootPair;
using claim_kit::claimJson;
using claim_kit::GroupFinder;
using claim_kit::isVariantScene;
using claim_kit::meanText;
using claim_kit::num;
using claim_kit::pairedClaim;
using claim_kit::testText;
using metrics::Group;
using metrics::Interval;
using metrics::kMinPairs;
using metrics::PairedTest;
using metrics::SuiteSummary;
using metrics::Summary;
using nlohmann::json;

constexpr std::string_view kRtFmt = "rt_fmt";
constexpr std::string_view kRtRrtStar = "rt_rrt_star";
constexpr double kAlpha = 0.05;
constexpr double kCostTolerance = 0.05;

class ClaimChecker : public GroupFinder {
 public:
  using GroupFinder::GroupFinder;

  std::string labelFor(std::string_view config) const {
    return GroupFinder::labelFor(config, config == kRtFmt       ? "RT-FMT"
                                         : config == kRtRrtStar ? "RT-RRT*"
                                                                : config);
  }

  /// Claims 1 and 2: RT-FMT lower than RT-RRT* in Exp 1 on `metric`.
  json lowerInExp1(std::string_view id, const std::string& scenario, std::string_view metric,
                   std::string_view unit, std::string_view claim, std::string_view paper) const {
    json c = claimJson(id, scenario, claim, paper);
    const auto samples = largestCommon(scenario, 1, kRtFmt, 1, kRtRrtStar);
    if (!samples) {
      c["note"] =
          "data missing: the suite has no Exp 1 groups of both rt_fmt and rt_rrt_star "
          "for this scenario";
      return c;
    }
    const Group& a = *find(scenario, 1, kRtFmt, *samples);
    const Group& b = *find(scenario, 1, kRtRrtStar, *samples);
    const PairedTest t = pairedClaim(c, *samples, a, b, metric);
    c["measured"] = fmt::format("means {}, {}; {}", meanText(a, metric, unit),
                                meanText(b, metric, unit), testText(t, unit));
    c["interval"] = bootPair(a.label, a.metrics.at(std::string(metric)), b.label,
                             b.metrics.at(std::string(metric)));
    std::string note = fmt::format(
        "at {} samples, the largest count with both planners; paired by repetition over the "
        "trials where both values are defined; holds = p < {} and median difference < 0",
        *samples, kAlpha);
    if (t.result) {
      c["holds"] = t.result->p < kAlpha && t.result->medianDifference < 0.0;
    } else {
      note += fmt::format("; undecided: {} pairs, at least {} needed", t.pairs, kMinPairs);
    }
    c["note"] = note;
    return c;
  }

  /// Claim 3: RT-FMT's Exp 2 executed cost matches its Exp 1 cost.
  json costMatches(const std::string& scenario) const {
    json c = claimJson("exp2_cost_matches_exp1", scenario,
                       "RT-FMT's executed cost in Exp 2 (real-time) matches its Exp 1 cost",
                       "Exp 2 executed costs of RT-FMT match Exp 1 almost exactly");
    const auto samples = largestCommon(scenario, 1, kRtFmt, 2, kRtFmt);
    if (!samples) {
      c["note"] =
          "data missing: the suite has no rt_fmt groups in both Exp 1 and Exp 2 for this "
          "scenario";
      return c;
    }
    const Group& e1 = *find(scenario, 1, kRtFmt, *samples);
    const Group& e2 = *find(scenario, 2, kRtFmt, *samples);
    const Summary& s1 = e1.metrics.at("executed_cost");
    const Summary& s2 = e2.metrics.at("executed_cost");
    const PairedTest t = pairedClaim(c, *samples, e2, e1, "executed_cost");
    c["interval"] = bootPair("Exp 1", s1, "Exp 2", s2);
    std::string note = fmt::format(
        "at {} samples; holds = |mean Exp 2 - mean Exp 1| / mean Exp 1 <= {:g} %; the paired "
        "test (Exp 2 - Exp 1) is reported, not used",
        *samples, 100.0 * kCostTolerance);
    if (s1.n == 0 || s2.n == 0 || s1.mean == 0.0) {
      c["measured"] = fmt::format("Exp 1 n = {}, Exp 2 n = {}", s1.n, s2.n);
      c["note"] = note + "; undecided: no trial reached the goal in one of the experiments";
      return c;
    }
    const double relative = (s2.mean - s1.mean) / s1.mean;
    c["measured"] =
        fmt::format("mean Exp 1 {} m (n = {}), Exp 2 {} m (n = {}): {:+.2f} %; {}", num(s1.mean),
                    s1.n, num(s2.mean), s2.n, 100.0 * relative, testText(t, "m"));
    c["holds"] = std::abs(relative) <= kCostTolerance;
    c["note"] = note;
    return c;
  }

  /// Claim 4: Exp 2 arrives earlier than Exp 1, for one planner.
  json arrivesEarlier(const std::string& scenario, std::string_view config) const {
    json c = claimJson(fmt::format("exp2_arrival_{}", config), scenario,
                       fmt::format("{}: Exp 2 (real-time) arrives earlier than Exp 1 at the "
                                   "highest sample count",
                                   labelFor(config)),
                       "at higher sample counts, the real-time runs of both planners arrive "
                       "earlier than Exp 1");
    c["config"] = config;
    const auto samples = largestCommon(scenario, 1, config, 2, config);
    if (!samples) {
      c["note"] = fmt::format(
          "data missing: the suite has no {} groups in both Exp 1 and Exp 2 for this scenario",
          config);
      return c;
    }
    const Group& e1 = *find(scenario, 1, config, *samples);
    const Group& e2 = *find(scenario, 2, config, *samples);
    const Summary& s1 = e1.metrics.at("arrival_time_s");
    const Summary& s2 = e2.metrics.at("arrival_time_s");
    const PairedTest t = pairedClaim(c, *samples, e2, e1, "arrival_time_s");
    c["measured"] = fmt::format("mean arrival Exp 1 {} s (n = {}), Exp 2 {} s (n = {}); {}",
                                num(s1.mean), s1.n, num(s2.mean), s2.n, testText(t, "s"));
    c["interval"] = bootPair("Exp 1", s1, "Exp 2", s2);
    std::string note = fmt::format(
        "at {} samples, the largest count with both experiments; arrival over trials that "
        "reached the goal, paired by repetition; holds = mean Exp 2 < mean Exp 1 and paired "
        "Wilcoxon (Exp 2 - Exp 1) p < {}",
        *samples, kAlpha);
    if (t.result) {
      c["holds"] = s2.mean < s1.mean && t.result->p < kAlpha;
    } else {
      note += fmt::format("; undecided: {} pairs, at least {} needed", t.pairs, kMinPairs);
    }
    c["note"] = note;
    return c;
  }

  /// Claim 5: Exp 3 success rates.
  json exp3Success(const std::string& scenario) const {
    // The paper's rates at 4500 samples (rt-fmt.md §4.8), per scene.
    std::optional<std::pair<double, double>> paperRates;
    if (scenario == "maze") {
      paperRates = {{1.00, 0.46}};
    } else if (scenario == "mine") {
      paperRates = {{0.84, 0.50}};
    }
    const std::string paper =
        paperRates ? fmt::format("{}: RT-FMT {:.0f} %, RT-RRT* {:.0f} % at 4500 samples", scenario,
                                 100.0 * paperRates->first, 100.0 * paperRates->second)
                   : std::string("not reported for this scene (the paper gives maze and mine)");
    json c = claimJson("exp3_success", scenario,
                       "Exp 3 (dynamic obstacles): RT-FMT reaches the goal more often than "
                       "RT-RRT*",
                       paper);
    const auto samples = at4500OrLargest(scenario, 3, kRtFmt, 3, kRtRrtStar);
    if (!samples) {
      c["note"] =
          "data missing: the suite has no Exp 3 groups of both rt_fmt and rt_rrt_star "
          "for this scenario";
      return c;
    }
    const Group& a = *find(scenario, 3, kRtFmt, *samples);
    const Group& b = *find(scenario, 3, kRtRrtStar, *samples);
    c["samples"] = *samples;
    c["measured"] = fmt::format("{} {:.0f} % ({}/{}), {} {:.0f} % ({}/{})", a.label,
                                100.0 * a.successRate(), a.successes, a.trials.size(), b.label,
                                100.0 * b.successRate(), b.successes, b.trials.size());
    c["interval"] = fmt::format("Wilson 95 %: {} [{:.0f}, {:.0f}] %, {} [{:.0f}, {:.0f}] %",
                                a.label, 100.0 * a.wilson95.lo, 100.0 * a.wilson95.hi, b.label,
                                100.0 * b.wilson95.lo, 100.0 * b.wilson95.hi);
    c["holds"] = a.wilson95.lo > b.wilson95.hi;
    std::string note = fmt::format(
        "at {} samples{}; success = reached_goal over all trials (errors included); holds = the "
        "Wilson intervals do not overlap, RT-FMT's above",
        *samples, *samples == 4500 ? "" : " (4500 not in the suite: the largest common count)");
    if (paperRates) {
      const auto inside = [](double p, const Interval& i) {
        return p >= i.lo && p <= i.hi ? "inside" : "outside";
      };
      note += fmt::format("; the paper's rates lie {} (RT-FMT) and {} (RT-RRT*) our intervals",
                          inside(paperRates->first, a.wilson95),
                          inside(paperRates->second, b.wilson95));
    }
    c["note"] = note;
    return c;
  }
};

}  // namespace

std::string rtFmtPaperTitle() { return "The RT-FMT paper's claims (Silveira et al., ICRA 2023)"; }

std::vector<std::string> rtFmtPaperCaveats() {
  // What is known to separate this reproduction from the paper's runs (rt-fmt.md 4.7, 4.9;
  // docs/design.md). Each item is a documented fact, not a fitted explanation.
  return {
      "Time. The paper's planning and arrival times are wall-clock times in the Unity Editor "
      "with an uncapped frame rate, 32 planner iterations per rendered frame. Here a tick is "
      "0.02 s of simulated time with N_e = 32 iterations, so simulated planning time counts "
      "iterations: RT-RRT*'s Exp 1 planning time is k / N_e ticks by definition. The compute "
      "claim is therefore judged on planning CPU time (exp1_planning_cpu).",
      // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one caveat, a literal split over lines
      "Obstacles. The maze spheres' random walk advanced once per rendered frame (frame-rate "
      "dependent) and the mine trucks' start rows came from the generator shared with the "
      "planners; here every obstacle has its own seeded stream, advances once per tick, and "
      "all planners see the same obstacle motion in repetition r (paired comparisons).",
      "Geometry. The mine uses one 2-D clearance, 1.5 m, for both planners; the authors' RT-FMT "
      "scenes gave RT-FMT 1.414 m and 1 m pillars. Distances are 2-D, in double precision.",
      "Success. The paper does not say how its Exp 3 success rate was derived; here it is "
      "reaching the goal without collision (status reached_goal), counted over all trials.",
      "Harness quirks not reproduced: the RT-FMT driver's sample-count off-by-one and its stale "
      "fields after a collision (rt-fmt.md 4.7).",
      "Sample size. 50 runs per cell, as in the paper, but with different random streams, so the "
      "paper's rates are one draw from intervals like ours.",
  };
}

json checkRtFmtPaperClaims(const SuiteSummary& summary) {
  // The paper's scenes always get their claims (null when the suite lacks them), plus every
  // other scene on which either planner of the paper ran. A scene with bracketed parameters
  // ("maze[walk_rate_hz=200]") is a sensitivity variant of another scene, not a scene the
  // paper's claims are about: the report shows it in its own table.
  std::set<std::string> scenarios = {"maze", "mine"};
  for (const auto& [key, g] : summary.groups()) {
    if (!isVariantScene(key.scenario) && (key.config == kRtFmt || key.config == kRtRrtStar)) {
      scenarios.insert(key.scenario);
    }
  }
  const ClaimChecker check(summary);
  json out = json::array();
  for (const std::string& s : scenarios) {
    out.push_back(check.lowerInExp1(
        "exp1_cost", s, "executed_cost", "m",
        "Exp 1: RT-FMT's executed cost is lower than RT-RRT*'s",
        "Exp 1: RT-FMT has lower executed cost than RT-RRT* at equal sample counts"));
    out.push_back(check.lowerInExp1(
        "exp1_planning_time", s, "planning_time_s", "s",
        "Exp 1: RT-FMT's planning time (simulated time to the first complete path) is lower "
        "than RT-RRT*'s",
        "Exp 1: RT-FMT has lower planning time than RT-RRT* at equal sample counts"));
    // The paper's planTime is wall-clock time with an uncapped frame rate, i.e. compute time;
    // in our fixed-iteration ticks RT-RRT*'s simulated planning time is k / N_e ticks by
    // definition, so the compute claim is judged on planning CPU time.
    out.push_back(check.lowerInExp1(
        "exp1_planning_cpu", s, "planning_cpu_s", "s",
        "Exp 1: RT-FMT's planning CPU time (to the first complete path; the analogue of the "
        "paper's wall-clock planTime) is lower than RT-RRT*'s",
        "Exp 1: RT-FMT has lower planning time than RT-RRT* at equal sample counts"));
    out.push_back(check.costMatches(s));
    out.push_back(check.arrivesEarlier(s, kRtFmt));
    out.push_back(check.arrivesEarlier(s, kRtRrtStar));
    out.push_back(check.exp3Success(s));
  }
  return out;
}

}  // namespace rtplan::experiments
