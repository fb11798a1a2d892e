#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/metrics/statistics.hpp"
#include "rtplan/metrics/suite_trial.hpp"

/// The suite summary (docs/statistics.md): per-group descriptive statistics and paired
/// comparisons between planner configurations, over typed trials. It is the one place where
/// trials are aggregated: summary.json, `rtplan compare` and, through summary.json, the report
/// take their numbers from here. Claims about particular planners (a paper's, say) are not
/// part of it; they are claim sets in experiments/ that read a SuiteSummary.
namespace rtplan::metrics {

/// The summarised metrics, in output order: planning_time_s, planning_cpu_s, executed_cost,
/// arrival_time_s, first_motion_s, tick_cpu_p99_us, planned_cost.
const std::vector<std::string>& summarizedMetrics();

/// The value of a summarised metric for one trial, or nothing when the trial does not count
/// for that metric: a trial that threw never counts; executed_cost and arrival_time_s count
/// only trials that reached the goal (a cut-short drive would look cheap); the others count
/// every trial where the value is defined and finite. Throws std::invalid_argument for a
/// metric not in summarizedMetrics().
std::optional<double> metricValue(const SuiteTrial& trial, std::string_view metric);

/// Trials are grouped by (scenario, experiment, config, samples).
struct GroupKey {
  std::string scenario;
  int experiment = 0;
  std::string config;
  std::size_t samples = 0;
  bool operator<(const GroupKey& other) const;
  bool operator==(const GroupKey& other) const;
};

/// One group's statistics. No trial is dropped: every trial counts in `trials`,
/// `statusCounts` and the success rate; a metric leaves out only the trials where
/// metricValue() has nothing (its `excluded` = trials.size() - n).
struct Group {
  GroupKey key;
  std::string label;
  std::string planner;
  std::vector<SuiteTrial> trials;  ///< in canonical order (sortCanonically)
  std::map<std::string, std::size_t> statusCounts;
  std::size_t successes = 0;  ///< trials that reached the goal
  Interval wilson95;          ///< of successes / trials
  std::map<std::string, Summary> metrics;
  /// The (planning_time_s, executed_cost) points of the trials that have both (the paper's
  /// Fig. 3): how many, their mean (NaN without any) and their 90 % data ellipse (with 3 or
  /// more points).
  std::size_t timeCostPoints = 0;
  Vec2 timeCostMean = Vec2::Zero();
  std::optional<Ellipse> ellipse90;

  double successRate() const;  ///< NaN for an empty group
};

/// A group's collisions by their classification (CollisionRecord::classification), over the
/// trials that did not throw.
struct CollisionCounts {
  std::size_t avoidable = 0;
  std::size_t unavoidable = 0;
};
CollisionCounts collisionCounts(const Group& g);

/// A paired test of two groups on one metric: the values of the repetitions where both have a
/// value (pairing by repetition is sound because a suite derives each trial's seed from its
/// repetition only, so both saw the same obstacle motion). The test is run only with at least
/// kMinPairs pairs: below that even a perfect ordering cannot reach p < 0.05.
struct PairedTest {
  std::size_t pairs = 0;  ///< repetitions with both values (zero differences included)
  std::optional<WilcoxonResult> result;
};
inline constexpr std::size_t kMinPairs = 5;
/// The values of `metric` in the repetitions that both groups have a value for, in repetition
/// order: a[i] and b[i] come from one repetition. Trials without a repetition (standalone
/// records) are never paired.
struct PairedValues {
  std::vector<double> a;
  std::vector<double> b;
};
PairedValues pairedValues(const Group& a, const Group& b, std::string_view metric);
/// Wilcoxon of a - b over pairedValues.
PairedTest pairedTest(const Group& a, const Group& b, std::string_view metric);
/// The test's statistics as written in summary.json (plus `pairs`), null without a result.
nlohmann::json pairedTestJson(const PairedTest& test);

/// A planner configuration of the summarised trials.
struct ConfigSummary {
  std::string config;
  std::string label;
  std::string planner;
  std::string plannerOrigin;  ///< "builtin" or the plugin's name
  std::string plannerVersion;
  std::size_t trials = 0;
};

/// All groups of a set of trials, computed in the canonical order of the trials so that the
/// result is a pure function of the set of trials and the seed, whatever their input order.
class SuiteSummary {
 public:
  static constexpr std::string_view kFormat = "rtplan-summary/2";
  static constexpr int kResamples = 2000;

  /// `seed` drives the bootstrap intervals (a stream per group and metric, so adding a group
  /// or a metric leaves every other interval unchanged).
  SuiteSummary(std::vector<SuiteTrial> trials, std::uint64_t seed);

  const std::map<GroupKey, Group>& groups() const { return groups_; }
  const Group* find(const GroupKey& key) const;
  const std::vector<ConfigSummary>& configs() const { return configs_; }
  std::uint64_t seed() const { return seed_; }

  /// summary.json without claims: format, seed, bootstrap_resamples, configs, groups and
  /// comparisons (docs/statistics.md).
  nlohmann::json toJson() const;

 private:
  void summarizeGroups();

  std::uint64_t seed_;
  std::map<GroupKey, Group> groups_;
  std::vector<ConfigSummary> configs_;
};

/// NaN and infinities as null: JSON has no representation for them.
nlohmann::json finiteOrNull(double value);

}  // namespace rtplan::metrics
