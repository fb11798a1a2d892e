#include "rtplan/metrics/summary.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "rtplan/framework/numbers.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/stats.hpp"

namespace rtplan::metrics {
namespace {

using nlohmann::json;

constexpr std::size_t kMinEllipsePoints = 3;
constexpr double kEllipseLevel = 0.90;
constexpr const char* kComparedMetrics[] = {"executed_cost", "arrival_time_s", "planning_time_s",
                                            "planning_cpu_s"};

/// Which trials a metric is summarised over (see metricValue).
struct MetricRule {
  const char* name;
  bool reachedGoalOnly;
  std::optional<double> (*value)(const TrialRecord&);
};

const std::vector<MetricRule>& metricRules() {
  static const std::vector<MetricRule> rules = {
      {"planning_time_s", false, [](const TrialRecord& r) { return r.planningTimeS; }},
      {"planning_cpu_s", false, [](const TrialRecord& r) { return r.planningCpuS; }},
      {"executed_cost", true,
       [](const TrialRecord& r) { return std::optional<double>(r.executedCost); }},
      {"arrival_time_s", true, [](const TrialRecord& r) { return r.arrivalTimeS; }},
      {"first_motion_s", false, [](const TrialRecord& r) { return r.firstMotionS; }},
      {"tick_cpu_p99_us", false,
       [](const TrialRecord& r) { return std::optional<double>(r.tickCpuP99Us); }},
      {"planned_cost", false, [](const TrialRecord& r) { return r.plannedCost; }},
  };
  return rules;
}

const MetricRule& rule(std::string_view name) {
  for (const MetricRule& m : metricRules()) {
    if (name == m.name) {
      return m;
    }
  }
  throw std::invalid_argument(fmt::format("unknown summary metric '{}'", name));
}

std::optional<double> valueOf(const SuiteTrial& trial, const MetricRule& m) {
  if (trial.error || (m.reachedGoalOnly && trial.record.status != TrialStatus::kReachedGoal)) {
    return std::nullopt;
  }
  const std::optional<double> v = m.value(trial.record);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

std::uint64_t bootstrapSeed(std::uint64_t seed, const GroupKey& k, std::string_view metric) {
  return deriveSeed(seed, fmt::format("bootstrap/{}/{}/{}/{}/{}", k.scenario, k.experiment,
                                      k.config, k.samples, metric));
}

void summarizeGroup(Group& g, std::uint64_t seed) {
  for (const SuiteTrial& t : g.trials) {
    ++g.statusCounts[std::string(t.status())];
    if (!t.error && t.record.status == TrialStatus::kReachedGoal) {
      ++g.successes;
    }
  }
  g.wilson95 = wilson(g.successes, g.trials.size());
  for (const MetricRule& m : metricRules()) {
    std::vector<double> values;
    for (const SuiteTrial& t : g.trials) {
      if (const auto v = valueOf(t, m)) {
        values.push_back(*v);
      }
    }
    g.metrics[m.name] =
        summarize(values, bootstrapSeed(seed, g.key, m.name), SuiteSummary::kResamples);
  }
  std::vector<Vec2> points;
  for (const SuiteTrial& t : g.trials) {
    const auto time = valueOf(t, rule("planning_time_s"));
    const auto cost = valueOf(t, rule("executed_cost"));
    if (time && cost) {
      points.emplace_back(*time, *cost);
    }
  }
  const Ellipse e = confidenceEllipse(points, kEllipseLevel);
  g.timeCostPoints = points.size();
  g.timeCostMean = e.center;
  if (points.size() >= kMinEllipsePoints) {
    g.ellipse90 = e;
  }
}

json pair(double a, double b) { return json::array({finiteOrNull(a), finiteOrNull(b)}); }

json collisionsJson(const Group& g) {
  const CollisionCounts c = collisionCounts(g);
  return {{"avoidable", c.avoidable}, {"unavoidable", c.unavoidable}};
}

/// Per leg of a goal sequence: how many trials were given that goal, reached it and kept
/// their tree for it, and the planning time and iterations of the leg (n, mean, median).
/// The second leg against the first is the report's tree-reuse measure.
json legSummaries(const Group& g) {
  std::size_t legs = 0;
  for (const SuiteTrial& t : g.trials) {
    legs = std::max(legs, t.error ? 0 : t.record.legs.size());
  }
  const auto describe = [](const std::vector<double>& values) {
    if (values.empty()) {
      return json{{"n", 0}, {"mean", nullptr}, {"median", nullptr}};
    }
    double sum = 0.0;
    for (const double v : values) {
      sum += v;
    }
    return json{{"n", values.size()},
                {"mean", finiteOrNull(sum / static_cast<double>(values.size()))},
                {"median", finiteOrNull(quantile(values, 0.5))}};
  };
  json out = json::array();
  for (std::size_t i = 0; i < legs; ++i) {
    std::size_t given = 0;
    std::size_t reached = 0;
    std::size_t kept = 0;
    std::vector<double> times;
    std::vector<double> iterations;
    for (const SuiteTrial& t : g.trials) {
      if (t.error || t.record.legs.size() <= i) {
        continue;
      }
      const LegRecord& leg = t.record.legs[i];
      ++given;
      reached += leg.arrivalTimeS ? 1U : 0U;
      kept += leg.treeKept ? 1U : 0U;
      if (leg.planningTimeS) {
        times.push_back(*leg.planningTimeS);
      }
      if (leg.planningIterations) {
        iterations.push_back(static_cast<double>(*leg.planningIterations));
      }
    }
    out.push_back({{"leg", i + 1},
                   {"given", given},
                   {"reached", reached},
                   {"tree_kept", kept},
                   {"planning_time_s", describe(times)},
                   {"planning_iterations", describe(iterations)}});
  }
  return out;
}

json groupJson(const Group& g) {
  const std::size_t n = g.trials.size();
  json metrics = json::object();
  for (const MetricRule& m : metricRules()) {
    const Summary& s = g.metrics.at(m.name);
    metrics[m.name] = {{"n", s.n},
                       {"excluded", n - s.n},
                       {"mean", finiteOrNull(s.mean)},
                       {"sd", s.n > 0 ? finiteOrNull(s.sd) : json(nullptr)},
                       {"median", finiteOrNull(s.median)},
                       {"boot95", pair(s.bootstrap95.lo, s.bootstrap95.hi)}};
  }
  json ellipse = nullptr;
  if (g.ellipse90) {
    const Ellipse& e = *g.ellipse90;
    ellipse = {{"center", pair(e.center.x(), e.center.y())},
               {"semi_major", e.semiMajor},
               {"semi_minor", e.semiMinor},
               {"angle_rad", e.angleRad},
               {"level", kEllipseLevel},
               {"n", e.n}};
  }
  return {{"scenario", g.key.scenario},
          {"experiment", g.key.experiment},
          {"config", g.key.config},
          {"label", g.label},
          {"planner", g.planner},
          {"samples", g.key.samples},
          {"trials", n},
          {"status_counts", g.statusCounts},
          {"success",
           {{"k", g.successes},
            {"n", n},
            {"rate", finiteOrNull(g.successRate())},
            {"wilson95", pair(g.wilson95.lo, g.wilson95.hi)}}},
          {"metrics", metrics},
          {"planning_time_vs_cost",
           {{"n", g.timeCostPoints},
            {"mean",
             g.timeCostPoints > 0 ? pair(g.timeCostMean.x(), g.timeCostMean.y()) : json(nullptr)}}},
          {"ellipse90", ellipse},
          {"collisions", collisionsJson(g)},
          {"legs", legSummaries(g)}};
}

json comparisons(const std::map<GroupKey, Group>& groups) {
  // Configurations present in each (scenario, experiment, samples) slice, in name order.
  std::map<std::tuple<std::string, int, std::size_t>, std::vector<const Group*>> slices;
  for (const auto& [key, g] : groups) {
    slices[{key.scenario, key.experiment, key.samples}].push_back(&g);
  }
  json out = json::array();
  for (const auto& [slice, members] : slices) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        for (const char* metric : kComparedMetrics) {
          const PairedTest t = pairedTest(*members[i], *members[j], metric);
          if (!t.result) {
            continue;
          }
          json c = {{"scenario", std::get<0>(slice)}, {"experiment", std::get<1>(slice)},
                    {"samples", std::get<2>(slice)},  {"metric", metric},
                    {"a", members[i]->key.config},    {"b", members[j]->key.config}};
          c.update(pairedTestJson(t));
          out.push_back(std::move(c));
        }
      }
    }
  }
  return out;
}

/// An Exp 3 group against the same configuration's Exp 2 group (same scene and samples): what
/// the moving obstacles cost, per metric, as the relative difference of the means and the
/// paired test of Exp 3 - Exp 2. Null for other groups and without an Exp 2 group.
json versusExp2(const Group& g, const std::map<GroupKey, Group>& groups) {
  if (g.key.experiment != 3) {
    return nullptr;
  }
  const auto it = groups.find({g.key.scenario, 2, g.key.config, g.key.samples});
  if (it == groups.end()) {
    return nullptr;
  }
  const Group& base = it->second;
  json out = json::object();
  for (const char* metric : {"executed_cost", "arrival_time_s"}) {
    const Summary& now = g.metrics.at(metric);
    const Summary& before = base.metrics.at(metric);
    const bool defined = now.n > 0 && before.n > 0 && before.mean > 0.0;
    const PairedTest t = pairedTest(g, base, metric);
    out[metric] = {{"exp2_mean", before.n > 0 ? finiteOrNull(before.mean) : json(nullptr)},
                   {"exp2_n", before.n},
                   {"relative",
                    defined ? finiteOrNull((now.mean - before.mean) / before.mean) : json(nullptr)},
                   {"test", pairedTestJson(t)}};
  }
  return out;
}

}  // namespace

const std::vector<std::string>& summarizedMetrics() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MetricRule& m : metricRules()) {
      out.emplace_back(m.name);
    }
    return out;
  }();
  return names;
}

std::optional<double> metricValue(const SuiteTrial& trial, std::string_view metric) {
  return valueOf(trial, rule(metric));
}

bool GroupKey::operator<(const GroupKey& o) const {
  return std::tie(scenario, experiment, config, samples) <
         std::tie(o.scenario, o.experiment, o.config, o.samples);
}

bool GroupKey::operator==(const GroupKey& o) const {
  return std::tie(scenario, experiment, config, samples) ==
         std::tie(o.scenario, o.experiment, o.config, o.samples);
}

CollisionCounts collisionCounts(const Group& g) {
  CollisionCounts counts;
  for (const SuiteTrial& t : g.trials) {
    if (!t.error && t.record.collision) {
      (t.record.collision->classification == "avoidable" ? counts.avoidable : counts.unavoidable) +=
          1;
    }
  }
  return counts;
}

double Group::successRate() const {
  return trials.empty() ? kNaN
                        : static_cast<double>(successes) / static_cast<double>(trials.size());
}

PairedValues pairedValues(const Group& a, const Group& b, std::string_view metric) {
  const MetricRule& m = rule(metric);
  const auto byRepetition = [&](const Group& g) {
    std::map<int, double> values;
    for (const SuiteTrial& t : g.trials) {
      const auto v = valueOf(t, m);
      if (t.identity && v) {
        values.emplace(t.identity->repetition, *v);  // a duplicate keeps the canonical first
      }
    }
    return values;
  };
  const auto va = byRepetition(a);
  const auto vb = byRepetition(b);
  PairedValues pairs;
  for (const auto& [rep, value] : va) {
    if (const auto it = vb.find(rep); it != vb.end()) {
      pairs.a.push_back(value);
      pairs.b.push_back(it->second);
    }
  }
  return pairs;
}

PairedTest pairedTest(const Group& a, const Group& b, std::string_view metric) {
  const PairedValues pairs = pairedValues(a, b, metric);
  PairedTest t;
  t.pairs = pairs.a.size();
  if (t.pairs >= kMinPairs) {
    t.result = wilcoxonSignedRank(pairs.a, pairs.b);
  }
  return t;
}

json pairedTestJson(const PairedTest& t) {
  if (!t.result) {
    return nullptr;
  }
  const WilcoxonResult& w = *t.result;
  return {{"pairs", t.pairs},
          {"n_pairs", w.nPairs},
          {"w_plus", w.wPlus},
          {"w_minus", w.wMinus},
          {"statistic", w.statistic},
          {"z", w.z},
          {"p", w.p},
          {"effect_r", w.effectR},
          {"rank_biserial", w.rankBiserial},
          {"median_difference", finiteOrNull(w.medianDifference)}};
}

SuiteSummary::SuiteSummary(std::vector<SuiteTrial> trials, std::uint64_t seed) : seed_(seed) {
  sortCanonically(trials);
  std::map<std::string, ConfigSummary> configs;
  std::set<std::string> configsThatRan;
  for (SuiteTrial& t : trials) {
    const GroupKey key{t.record.scenario, t.record.experiment, t.config(), t.record.samples};
    Group& g = groups_[key];
    if (g.trials.empty()) {  // the first trial in canonical order names the group
      g.key = key;
      g.label = t.label();
      g.planner = t.record.planner;
    }
    ConfigSummary& c = configs[key.config];
    if (c.trials++ == 0) {
      c.config = key.config;
      c.label = t.label();
      c.planner = t.record.planner;
    }
    // A trial that threw does not say where its planner came from; the first that ran does.
    if (!t.error && configsThatRan.insert(key.config).second) {
      c.plannerOrigin = t.record.plannerOrigin;
      c.plannerVersion = t.record.plannerVersion;
    }
    g.trials.push_back(std::move(t));
  }
  summarizeGroups();
  for (auto& [name, c] : configs) {
    configs_.push_back(std::move(c));
  }
}

void SuiteSummary::summarizeGroups() {
  // The bootstrap dominates a large sweep's summary (2000 resamples per metric and group), and
  // each group draws from its own seeded stream: the groups are shared among the cores, and
  // the result does not depend on how.
  std::vector<Group*> pending;
  for (auto& [key, g] : groups_) {
    pending.push_back(&g);
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto worker = [&] {
    try {
      for (std::size_t i = next++; i < pending.size(); i = next++) {
        summarizeGroup(*pending[i], seed_);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failureMutex);
      failure = std::current_exception();
      next = pending.size();
    }
  };
  const std::size_t threads = std::min<std::size_t>(
      pending.size(), std::max<std::size_t>(1, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < threads; ++j) {
    pool.emplace_back(worker);
  }
  worker();
  for (std::thread& t : pool) {
    t.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
}

const Group* SuiteSummary::find(const GroupKey& key) const {
  const auto it = groups_.find(key);
  return it == groups_.end() ? nullptr : &it->second;
}

json SuiteSummary::toJson() const {
  json configs = json::array();
  for (const ConfigSummary& c : configs_) {
    configs.push_back({{"config", c.config},
                       {"label", c.label},
                       {"planner", c.planner},
                       {"planner_origin", c.plannerOrigin},
                       {"planner_version", c.plannerVersion},
                       {"trials", c.trials}});
  }
  json groups = json::array();
  for (const auto& [key, g] : groups_) {
    json entry = groupJson(g);
    entry["vs_exp2"] = versusExp2(g, groups_);
    groups.push_back(std::move(entry));
  }
  return {{"format", kFormat},  {"seed", seed_},    {"bootstrap_resamples", kResamples},
          {"configs", configs}, {"groups", groups}, {"comparisons", comparisons(groups_)}};
}

json finiteOrNull(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

}  // namespace rtplan::metrics
