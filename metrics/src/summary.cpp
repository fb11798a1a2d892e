#include "rtplan/metrics/summary.hpp"

#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "rtplan/framework/rng.hpp"
#include "rtplan/metrics/statistics.hpp"

namespace rtplan::metrics {
namespace {

using nlohmann::json;

constexpr std::string_view kFormat = "rtplan-summary/1";
constexpr std::string_view kReachedGoal = "reached_goal";
constexpr std::string_view kError = "error";
constexpr std::string_view kRtFmt = "rt_fmt";
constexpr std::string_view kRtRrtStar = "rt_rrt_star";
constexpr int kResamples = 2000;
constexpr std::size_t kMinPairs = 5;
constexpr double kAlpha = 0.05;
constexpr double kCostTolerance = 0.05;
constexpr std::size_t kMinEllipsePoints = 3;

/// Which trials a metric is summarised over. Failed trials are never dropped from a group:
/// they are counted in `trials`, `status_counts` and the success rate. A metric only leaves
/// out the trials where its value is undefined or would mislead:
/// - executed_cost and arrival_time_s: reached_goal only. A collision or a timeout cuts the
///   drive short, so its distance and time would make a failing planner look cheaper/faster.
/// - planning_time_s, planning_cpu_s, planned_cost: trials with a value (a complete global
///   path appeared), whatever the end.
/// - first_motion_s: trials with a value (the robot moved).
/// - tick_cpu_p99_us: every trial that ran (all but status "error").
/// A trial with status "error" never contributes a value. `excluded` = trials - n.
struct MetricRule {
  const char* name;
  bool reachedGoalOnly;
};
constexpr MetricRule kMetrics[] = {
    {"planning_time_s", false}, {"planning_cpu_s", false}, {"executed_cost", true},
    {"arrival_time_s", true},   {"first_motion_s", false}, {"tick_cpu_p99_us", false},
    {"planned_cost", false},
};
constexpr const char* kComparedMetrics[] = {"executed_cost", "arrival_time_s", "planning_time_s",
                                            "planning_cpu_s"};

const MetricRule& rule(std::string_view name) {
  for (const MetricRule& m : kMetrics) {
    if (name == m.name) {
      return m;
    }
  }
  throw std::logic_error("unknown metric");
}

std::string text(const json& t, const char* key, const std::string& fallback = "") {
  const auto it = t.find(key);
  return it != t.end() && it->is_string() ? it->get<std::string>() : fallback;
}

std::int64_t integer(const json& t, const char* key, std::int64_t fallback) {
  const auto it = t.find(key);
  return it != t.end() && it->is_number_integer() ? it->get<std::int64_t>() : fallback;
}

std::optional<double> number(const json& t, const char* key) {
  const auto it = t.find(key);
  if (it == t.end() || !it->is_number()) {
    return std::nullopt;
  }
  const auto v = it->get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::optional<double> metricValue(const json& trial, const MetricRule& m) {
  const std::string status = text(trial, "status");
  if (status == kError || (m.reachedGoalOnly && status != kReachedGoal)) {
    return std::nullopt;
  }
  return number(trial, m.name);
}

/// NaN and infinities become null: JSON has no representation for them.
json real(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

struct GroupKey {
  std::string scenario;
  std::int64_t experiment = 0;
  std::string config;
  std::int64_t samples = 0;
  bool operator<(const GroupKey& o) const {
    return std::tie(scenario, experiment, config, samples) <
           std::tie(o.scenario, o.experiment, o.config, o.samples);
  }
};

struct Group {
  GroupKey key;
  std::string label;
  std::string planner;
  std::vector<const json*> trials;
  std::size_t successes = 0;
  Interval wilson95;
  std::map<std::string, Summary> metrics;
};

using Groups = std::map<GroupKey, Group>;

Groups groupTrials(const std::vector<json>& trials) {
  Groups groups;
  for (const json& t : trials) {
    GroupKey key;
    key.scenario = text(t, "scenario");
    key.experiment = integer(t, "experiment", 0);
    // Records written by `rtplan run` have no config: the planner is its own configuration.
    key.config = text(t, "config", text(t, "planner"));
    key.samples = integer(t, "samples", 0);
    Group& g = groups[key];
    g.key = key;
    g.trials.push_back(&t);
    // An error record may lack the display fields; take them from any trial that has them.
    if (g.label.empty()) {
      g.label = text(t, "label");
    }
    if (g.planner.empty()) {
      g.planner = text(t, "planner");
    }
  }
  for (auto& [key, g] : groups) {
    if (g.label.empty()) {
      g.label = key.config;
    }
  }
  return groups;
}

std::uint64_t bootstrapSeed(std::uint64_t seed, const GroupKey& k, std::string_view metric) {
  // A stream per group and metric: adding a group or a metric to the suite leaves every other
  // interval unchanged.
  return deriveSeed(seed, fmt::format("bootstrap/{}/{}/{}/{}/{}", k.scenario, k.experiment,
                                      k.config, k.samples, metric));
}

json intervalJson(const Interval& i) { return json::array({real(i.lo), real(i.hi)}); }

json groupJson(Group& g, std::uint64_t seed) {
  std::map<std::string, std::size_t> statusCounts;
  for (const json* t : g.trials) {
    const std::string status = text(*t, "status", "unknown");
    ++statusCounts[status];
    if (status == kReachedGoal) {
      ++g.successes;
    }
  }
  const std::size_t n = g.trials.size();
  g.wilson95 = wilson(g.successes, n);

  json metrics = json::object();
  for (const MetricRule& m : kMetrics) {
    std::vector<double> values;
    for (const json* t : g.trials) {
      if (const auto v = metricValue(*t, m)) {
        values.push_back(*v);
      }
    }
    const Summary s = summarize(values, bootstrapSeed(seed, g.key, m.name), kResamples);
    g.metrics[m.name] = s;
    metrics[m.name] = {{"n", s.n},
                       {"excluded", n - s.n},
                       {"mean", real(s.mean)},
                       {"sd", s.n > 0 ? real(s.sd) : json(nullptr)},
                       {"median", real(s.median)},
                       {"boot95", intervalJson(s.bootstrap95)}};
  }

  std::vector<Vec2> points;
  for (const json* t : g.trials) {
    const auto time = metricValue(*t, rule("planning_time_s"));
    const auto cost = metricValue(*t, rule("executed_cost"));
    if (time && cost) {
      points.emplace_back(*time, *cost);
    }
  }
  json ellipse = nullptr;
  if (points.size() >= kMinEllipsePoints) {
    const Ellipse e = confidenceEllipse(points, 0.90);
    ellipse = {{"center", {e.center.x(), e.center.y()}},
               {"semi_major", e.semiMajor},
               {"semi_minor", e.semiMinor},
               {"angle_rad", e.angleRad},
               {"n", e.n}};
  }

  return {{"scenario", g.key.scenario},
          {"experiment", g.key.experiment},
          {"config", g.key.config},
          {"label", g.label},
          {"planner", g.planner},
          {"samples", g.key.samples},
          {"trials", n},
          {"status_counts", statusCounts},
          {"success",
           {{"k", g.successes},
            {"n", n},
            {"rate", n > 0 ? json(static_cast<double>(g.successes) / static_cast<double>(n))
                           : json(nullptr)},
            {"wilson95", intervalJson(g.wilson95)}}},
          {"metrics", metrics},
          {"ellipse90", ellipse}};
}

/// The values of `metric` in a and b, paired by repetition, over the repetitions where both are
/// defined. Pairing by repetition is meaningful because a suite derives each trial's seed from
/// its repetition only (experiments/suite.hpp): the same obstacle motion for both members.
std::pair<std::vector<double>, std::vector<double>> paired(const Group& a, const Group& b,
                                                           const MetricRule& m) {
  const auto byRepetition = [&](const Group& g) {
    std::map<std::int64_t, double> values;
    for (const json* t : g.trials) {
      const std::int64_t rep = integer(*t, "repetition", -1);
      const auto v = metricValue(*t, m);
      if (rep >= 0 && v) {
        values.emplace(rep, *v);  // a duplicated repetition keeps its first record
      }
    }
    return values;
  };
  const auto va = byRepetition(a);
  const auto vb = byRepetition(b);
  std::pair<std::vector<double>, std::vector<double>> out;
  for (const auto& [rep, value] : va) {
    if (const auto it = vb.find(rep); it != vb.end()) {
      out.first.push_back(value);
      out.second.push_back(it->second);
    }
  }
  return out;
}

/// The paired test, or nothing when fewer than kMinPairs pairs exist: below that even a
/// perfect ordering cannot reach p < 0.05 (n = 5 gives p = 0.059 at best).
struct PairedTest {
  std::size_t pairs = 0;  ///< pairs with both values defined (zero differences included)
  std::optional<WilcoxonResult> result;
};

PairedTest pairedTest(const Group& a, const Group& b, const MetricRule& m) {
  const auto [va, vb] = paired(a, b, m);
  PairedTest t;
  t.pairs = va.size();
  if (t.pairs >= kMinPairs) {
    t.result = wilcoxonSignedRank(va, vb);
  }
  return t;
}

json wilcoxonJson(const WilcoxonResult& w) {
  return {{"n_pairs", w.nPairs},
          {"w_plus", w.wPlus},
          {"w_minus", w.wMinus},
          {"statistic", w.statistic},
          {"z", w.z},
          {"p", w.p},
          {"effect_r", w.effectR},
          {"rank_biserial", w.rankBiserial},
          {"median_difference", real(w.medianDifference)}};
}

json comparisons(const Groups& groups) {
  // Configurations present in each (scenario, experiment, samples) slice, in name order.
  std::map<std::tuple<std::string, std::int64_t, std::int64_t>, std::vector<const Group*>> slices;
  for (const auto& [key, g] : groups) {
    slices[{key.scenario, key.experiment, key.samples}].push_back(&g);
  }
  json out = json::array();
  for (const auto& [slice, members] : slices) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        for (const char* metric : kComparedMetrics) {
          const PairedTest t = pairedTest(*members[i], *members[j], rule(metric));
          if (!t.result) {
            continue;
          }
          json c = {{"scenario", std::get<0>(slice)},
                    {"experiment", std::get<1>(slice)},
                    {"samples", std::get<2>(slice)},
                    {"metric", metric},
                    {"a", members[i]->key.config},
                    {"b", members[j]->key.config},
                    {"pairs", t.pairs}};
          c.update(wilcoxonJson(*t.result));
          out.push_back(std::move(c));
        }
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Claims

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "n/a"; }

std::string meanText(const Group& g, std::string_view metric, std::string_view unit) {
  const Summary& s = g.metrics.at(std::string(metric));
  return fmt::format("{} {} {} (n = {})", g.label, num(s.mean), unit, s.n);
}

std::string bootText(const Group& g, std::string_view metric) {
  const Interval& i = g.metrics.at(std::string(metric)).bootstrap95;
  return fmt::format("{} [{}, {}]", g.label, num(i.lo), num(i.hi));
}

std::string testText(const PairedTest& t, std::string_view unit) {
  if (!t.result) {
    return fmt::format("{} pairs, too few for the test", t.pairs);
  }
  const WilcoxonResult& w = *t.result;
  return fmt::format("median paired difference {} {}, Wilcoxon p = {}, r = {} ({} pairs)",
                     num(w.medianDifference), unit, num(w.p), num(w.effectR), t.pairs);
}

json testJson(const PairedTest& t) {
  if (!t.result) {
    return nullptr;
  }
  json j = wilcoxonJson(*t.result);
  j["pairs"] = t.pairs;
  return j;
}

json claimJson(std::string_view id, const std::string& scenario, std::string_view claim,
               std::string_view paper) {
  return {{"id", id},           {"scenario", scenario}, {"claim", claim},   {"paper", paper},
          {"measured", ""},     {"interval", ""},       {"holds", nullptr}, {"note", ""},
          {"samples", nullptr}, {"test", nullptr}};
}

class ClaimChecker {
 public:
  explicit ClaimChecker(const Groups& groups) : groups_(groups) {}

  const Group* find(const std::string& scenario, std::int64_t experiment, std::string_view config,
                    std::int64_t samples) const {
    const auto it = groups_.find({scenario, experiment, std::string(config), samples});
    return it == groups_.end() ? nullptr : &it->second;
  }

  /// The display label of a configuration (its trials' `label`), else the paper's name.
  std::string labelFor(std::string_view config) const {
    for (const auto& [key, g] : groups_) {
      if (key.config == config) {
        return g.label;
      }
    }
    return config == kRtFmt ? "RT-FMT" : config == kRtRrtStar ? "RT-RRT*" : std::string(config);
  }

  /// The largest sample count at which both (experiment, config) groups exist.
  std::optional<std::int64_t> largestCommon(const std::string& scenario, std::int64_t expA,
                                            std::string_view configA, std::int64_t expB,
                                            std::string_view configB) const {
    std::optional<std::int64_t> best;
    for (const auto& [key, g] : groups_) {
      if (key.scenario == scenario && key.experiment == expA && key.config == configA &&
          find(scenario, expB, configB, key.samples) != nullptr) {
        best = key.samples;  // the map is ordered by samples within a config
      }
    }
    return best;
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
    const PairedTest t = pairedTest(a, b, rule(metric));
    c["samples"] = *samples;
    c["test"] = testJson(t);
    c["measured"] = fmt::format("means {}, {}; {}", meanText(a, metric, unit),
                                meanText(b, metric, unit), testText(t, unit));
    c["interval"] =
        fmt::format("boot95 of the mean: {}, {}", bootText(a, metric), bootText(b, metric));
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
    const PairedTest t = pairedTest(e2, e1, rule("executed_cost"));
    c["samples"] = *samples;
    c["test"] = testJson(t);
    c["interval"] =
        fmt::format("boot95 of the mean: Exp 1 [{}, {}], Exp 2 [{}, {}]", num(s1.bootstrap95.lo),
                    num(s1.bootstrap95.hi), num(s2.bootstrap95.lo), num(s2.bootstrap95.hi));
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
    const PairedTest t = pairedTest(e2, e1, rule("arrival_time_s"));
    c["samples"] = *samples;
    c["test"] = testJson(t);
    c["measured"] = fmt::format("mean arrival Exp 1 {} s (n = {}), Exp 2 {} s (n = {}); {}",
                                num(s1.mean), s1.n, num(s2.mean), s2.n, testText(t, "s"));
    c["interval"] =
        fmt::format("boot95 of the mean: Exp 1 [{}, {}], Exp 2 [{}, {}]", num(s1.bootstrap95.lo),
                    num(s1.bootstrap95.hi), num(s2.bootstrap95.lo), num(s2.bootstrap95.hi));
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
    std::optional<std::int64_t> samples;
    if (find(scenario, 3, kRtFmt, 4500) && find(scenario, 3, kRtRrtStar, 4500)) {
      samples = 4500;
    } else {
      samples = largestCommon(scenario, 3, kRtFmt, 3, kRtRrtStar);
    }
    if (!samples) {
      c["note"] =
          "data missing: the suite has no Exp 3 groups of both rt_fmt and rt_rrt_star "
          "for this scenario";
      return c;
    }
    const Group& a = *find(scenario, 3, kRtFmt, *samples);
    const Group& b = *find(scenario, 3, kRtRrtStar, *samples);
    const auto rate = [](const Group& g) {
      return g.trials.empty()
                 ? 0.0
                 : static_cast<double>(g.successes) / static_cast<double>(g.trials.size());
    };
    c["samples"] = *samples;
    c["measured"] = fmt::format("{} {:.0f} % ({}/{}), {} {:.0f} % ({}/{})", a.label,
                                100.0 * rate(a), a.successes, a.trials.size(), b.label,
                                100.0 * rate(b), b.successes, b.trials.size());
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

 private:
  const Groups& groups_;
};

json claims(const Groups& groups) {
  // The paper's scenes always get their claims (null when the suite lacks them), plus every
  // other scene on which either planner of the paper ran.
  std::set<std::string> scenarios = {"maze", "mine"};
  for (const auto& [key, g] : groups) {
    if (key.config == kRtFmt || key.config == kRtRrtStar) {
      scenarios.insert(key.scenario);
    }
  }
  const ClaimChecker check(groups);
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

std::string cell(const json& v) {
  std::string s = v.is_string() ? v.get<std::string>() : v.is_null() ? "" : v.dump();
  std::string escaped;
  for (const char ch : s) {
    if (ch == '|') {
      escaped += "\\|";
    } else if (ch == '\n') {
      escaped += ' ';
    } else {
      escaped += ch;
    }
  }
  return escaped;
}

}  // namespace

json summarizeTrials(const std::vector<json>& trials, std::uint64_t seed) {
  Groups groups = groupTrials(trials);
  json groupArray = json::array();
  for (auto& [key, g] : groups) {
    groupArray.push_back(groupJson(g, seed));
  }
  return {{"format", kFormat},
          {"seed", seed},
          {"bootstrap_resamples", kResamples},
          {"groups", groupArray},
          {"comparisons", comparisons(groups)},
          {"claims", claims(groups)}};
}

std::string claimsMarkdown(const json& summary) {
  std::string out =
      "| Claim | Scene | Samples | Paper | Measured | Interval | Holds | Note |\n"
      "|---|---|---|---|---|---|---|---|\n";
  const auto it = summary.find("claims");
  if (it == summary.end() || !it->is_array()) {
    return out;
  }
  for (const json& c : *it) {
    const json holds = c.value("holds", json(nullptr));
    const std::string verdict = holds.is_boolean() ? (holds.get<bool>() ? "yes" : "no") : "n/a";
    out +=
        fmt::format("| {}: {} | {} | {} | {} | {} | {} | {} | {} |\n",
                    cell(c.value("id", json(""))), cell(c.value("claim", json(""))),
                    cell(c.value("scenario", json(""))), cell(c.value("samples", json(nullptr))),
                    cell(c.value("paper", json(""))), cell(c.value("measured", json(""))),
                    cell(c.value("interval", json(""))), verdict, cell(c.value("note", json(""))));
  }
  return out;
}

}  // namespace rtplan::metrics
