#include "rtplan/metrics/summary.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "synthetic_trials.hpp"

namespace rtplan::metrics {
namespace {

using nlohmann::json;
using testing::syntheticTrial;
using testing::syntheticTrials;

const json& group(const json& summary, int experiment, const std::string& config, int samples) {
  for (const json& g : summary["groups"]) {
    if (g["scenario"] == "maze" && g["experiment"] == experiment && g["config"] == config &&
        g["samples"] == samples) {
      return g;
    }
  }
  throw std::runtime_error("group not found");
}

json summaryJson(std::vector<SuiteTrial> trials, std::uint64_t seed) {
  return SuiteSummary(std::move(trials), seed).toJson();
}

TEST(SuiteSummary, GroupsAndCountsEveryTrial) {
  const json s = summaryJson(syntheticTrials(), 1);
  EXPECT_EQ(s["format"], "rtplan-summary/2");
  EXPECT_FALSE(s.contains("claims"));  // claims are claim sets' business (experiments/)
  // maze: Exp 1 x 2 configs x 2 counts, Exp 2 x 1, Exp 3 x 2.
  ASSERT_EQ(s["groups"].size(), 7U);

  const json& fmt = group(s, 1, "rt_fmt", 4500);
  EXPECT_EQ(fmt["label"], "RT-FMT");
  EXPECT_EQ(fmt["planner"], "rt_fmt");
  EXPECT_EQ(fmt["trials"], 11);
  EXPECT_EQ(fmt["status_counts"], json({{"reached_goal", 10}, {"error", 1}}));
  // The error counts against the success rate: 10 of 11.
  EXPECT_EQ(fmt["success"]["k"], 10);
  EXPECT_EQ(fmt["success"]["n"], 11);
  EXPECT_NEAR(fmt["success"]["rate"].get<double>(), 10.0 / 11.0, 1e-12);
  const Interval w = wilson(10, 11);
  EXPECT_EQ(fmt["success"]["wilson95"], json::array({w.lo, w.hi}));
  // ...and is excluded from every metric, even tick_cpu_p99_us.
  for (const char* metric : {"executed_cost", "planning_time_s", "tick_cpu_p99_us"}) {
    EXPECT_EQ(fmt["metrics"][metric]["n"], 10) << metric;
    EXPECT_EQ(fmt["metrics"][metric]["excluded"], 1) << metric;
  }
  EXPECT_NEAR(fmt["metrics"]["executed_cost"]["mean"].get<double>(), 10.45, 1e-12);
  EXPECT_NEAR(fmt["metrics"]["executed_cost"]["median"].get<double>(), 10.45, 1e-12);
  const json& boot = fmt["metrics"]["executed_cost"]["boot95"];
  EXPECT_LT(boot[0].get<double>(), 10.45);
  EXPECT_GT(boot[1].get<double>(), 10.45);

  const json& rrt = group(s, 1, "rt_rrt_star", 4500);
  EXPECT_EQ(rrt["status_counts"], json({{"reached_goal", 9}, {"collision", 1}}));
  // The collision: out of cost and arrival, but its planning time and tick time count.
  EXPECT_EQ(rrt["metrics"]["executed_cost"]["n"], 9);
  EXPECT_EQ(rrt["metrics"]["executed_cost"]["excluded"], 1);
  EXPECT_EQ(rrt["metrics"]["arrival_time_s"]["excluded"], 1);
  EXPECT_EQ(rrt["metrics"]["planning_time_s"]["n"], 10);
  EXPECT_EQ(rrt["metrics"]["tick_cpu_p99_us"]["excluded"], 0);

  // Fig. 3's points: (planning time, cost) of the 10 arrivals; their mean and ellipse.
  EXPECT_EQ(fmt["planning_time_vs_cost"]["n"], 10);
  EXPECT_NEAR(fmt["planning_time_vs_cost"]["mean"][0].get<double>(), 1.045, 1e-12);
  EXPECT_NEAR(fmt["planning_time_vs_cost"]["mean"][1].get<double>(), 10.45, 1e-12);
  const json& ellipse = fmt["ellipse90"];
  ASSERT_TRUE(ellipse.is_object());
  EXPECT_EQ(ellipse["n"], 10);
  EXPECT_EQ(ellipse["level"], 0.9);
  EXPECT_NEAR(ellipse["center"][0].get<double>(), 1.045, 1e-12);
  EXPECT_NEAR(ellipse["center"][1].get<double>(), 10.45, 1e-12);
  // The points lie on a line of slope 10: a degenerate ellipse along it.
  EXPECT_NEAR(ellipse["angle_rad"].get<double>(), std::atan(10.0), 1e-9);
  EXPECT_NEAR(ellipse["semi_minor"].get<double>(), 0.0, 1e-6);

  const json& exp3rrt = group(s, 3, "rt_rrt_star", 4500);
  EXPECT_EQ(exp3rrt["success"]["k"], 2);
  EXPECT_EQ(exp3rrt["planning_time_vs_cost"]["n"], 2);
  EXPECT_TRUE(exp3rrt["ellipse90"].is_null());  // two arrivals: too few for an ellipse
}

TEST(SuiteSummary, EmptyMetricIsNullNotDropped) {
  const json s = summaryJson({syntheticTrial("wall", 3, "rt_fmt", 500, 0, "collision", 3.0, 1.0, 0),
                              syntheticTrial("wall", 3, "rt_fmt", 500, 1, "error", 0, 0, 0)},
                             5);
  ASSERT_EQ(s["groups"].size(), 1U);
  const json& cost = s["groups"][0]["metrics"]["executed_cost"];
  EXPECT_EQ(cost["n"], 0);
  EXPECT_EQ(cost["excluded"], 2);
  EXPECT_TRUE(cost["mean"].is_null());
  EXPECT_TRUE(cost["boot95"][0].is_null());
  EXPECT_EQ(s["groups"][0]["success"]["k"], 0);
  EXPECT_EQ(s["groups"][0]["success"]["wilson95"][0], 0.0);
  EXPECT_TRUE(s["groups"][0]["planning_time_vs_cost"]["mean"].is_null());
}

TEST(SuiteSummary, IsDeterministicForASeed) {
  EXPECT_EQ(summaryJson(syntheticTrials(), 42).dump(), summaryJson(syntheticTrials(), 42).dump());
  EXPECT_NE(summaryJson(syntheticTrials(), 42).dump(), summaryJson(syntheticTrials(), 43).dump());
}

TEST(SuiteSummary, ShuffledInputGivesAByteIdenticalSummary) {
  // The order of trials.jsonl is the order in which trials finished (it varies with --jobs);
  // the bootstrap, the ellipse's sums and the "first" label all would follow it, were the
  // summary not computed in the canonical order.
  const std::string reference = summaryJson(syntheticTrials(), 1).dump(2);
  std::vector<SuiteTrial> trials = syntheticTrials();
  std::reverse(trials.begin(), trials.end());
  EXPECT_EQ(summaryJson(trials, 1).dump(2), reference);
  std::mt19937_64 shuffler(7);
  for (int round = 0; round < 5; ++round) {
    std::shuffle(trials.begin(), trials.end(), shuffler);
    EXPECT_EQ(summaryJson(trials, 1).dump(2), reference) << "shuffle " << round;
  }
}

TEST(SuiteSummary, CanonicalOrderIsByKey) {
  std::vector<SuiteTrial> trials = syntheticTrials();
  std::mt19937_64 shuffler(3);
  std::shuffle(trials.begin(), trials.end(), shuffler);
  sortCanonically(trials);
  for (std::size_t i = 1; i < trials.size(); ++i) {
    EXPECT_LT(trials[i - 1].identity->key, trials[i].identity->key);
  }
}

TEST(SuiteSummary, ComparisonsArePairedByRepetition) {
  const json s = summaryJson(syntheticTrials(), 1);
  const auto find = [&](int experiment, int samples, const std::string& metric) -> json {
    for (const json& c : s["comparisons"]) {
      if (c["experiment"] == experiment && c["samples"] == samples && c["metric"] == metric) {
        return c;
      }
    }
    return nullptr;
  };
  // Exp 1 at 4500, cost: repetition 9 collided for RT-RRT* and RT-FMT's 10 has no partner.
  const json cost = find(1, 4500, "executed_cost");
  ASSERT_TRUE(cost.is_object());
  EXPECT_EQ(cost["a"], "rt_fmt");
  EXPECT_EQ(cost["b"], "rt_rrt_star");
  EXPECT_EQ(cost["pairs"], 9);
  EXPECT_EQ(cost["n_pairs"], 9);
  EXPECT_EQ(cost["w_plus"], 0.0);
  EXPECT_EQ(cost["w_minus"], 45.0);
  EXPECT_LT(cost["z"].get<double>(), 0.0);
  EXPECT_LT(cost["p"].get<double>(), 0.01);
  EXPECT_EQ(cost["rank_biserial"], -1.0);
  EXPECT_NEAR(cost["median_difference"].get<double>(), -2.4, 1e-9);  // -(2 + 0.1 * 4)
  // The collision has a planning time, so that comparison keeps 10 pairs.
  EXPECT_EQ(find(1, 4500, "planning_time_s")["n_pairs"], 10);
  // Exp 3: only two arrivals for RT-RRT*, so fewer than 5 pairs: skipped.
  EXPECT_TRUE(find(3, 4500, "executed_cost").is_null());
  EXPECT_FALSE(find(3, 4500, "planning_time_s").is_null());
  // Exp 2 has a single configuration: nothing to compare.
  EXPECT_TRUE(find(2, 4500, "executed_cost").is_null());
}

TEST(SuiteSummary, Exp3GroupsGetTheirConfigurationsExp2ForComparison) {
  const json s = summaryJson(syntheticTrials(), 1);
  const json* rtFmt = nullptr;
  for (const json& g : s["groups"]) {
    if (g["experiment"] != 3) {
      EXPECT_TRUE(g["vs_exp2"].is_null()) << g["config"] << " Exp " << g["experiment"];
    } else if (g["config"] == "rt_fmt") {
      rtFmt = &g;
    } else {
      // RT-RRT* ran no Exp 2 in the synthetic suite.
      EXPECT_TRUE(g["vs_exp2"].is_null()) << g["config"];
    }
  }
  ASSERT_NE(rtFmt, nullptr);
  const json& cost = (*rtFmt)["vs_exp2"]["executed_cost"];
  // Exp 2 costs 10.2 + 0.1 r, Exp 3 14.0 + 0.3 r (r = 0..9): means 10.65 and 15.35.
  EXPECT_NEAR(cost["exp2_mean"].get<double>(), 10.65, 1e-9);
  EXPECT_EQ(cost["exp2_n"], 10);
  EXPECT_NEAR(cost["relative"].get<double>(), (15.35 - 10.65) / 10.65, 1e-9);
  // Every repetition is dearer in Exp 3: the paired test (Exp 3 - Exp 2) says so.
  EXPECT_EQ(cost["test"]["pairs"], 10);
  EXPECT_GT(cost["test"]["median_difference"].get<double>(), 0.0);
  EXPECT_LT(cost["test"]["p"].get<double>(), 0.01);
  const json& arrival = (*rtFmt)["vs_exp2"]["arrival_time_s"];
  // Arrival 15.0 + 0.1 r against 18.0 + 0.2 r: means 15.45 and 18.9.
  EXPECT_NEAR(arrival["relative"].get<double>(), (18.9 - 15.45) / 15.45, 1e-9);
}

TEST(SuiteSummary, MetricValueFollowsTheRules) {
  const SuiteTrial arrived = syntheticTrial("maze", 1, "a", 500, 0, "reached_goal", 10, 1, 20);
  const SuiteTrial collided = syntheticTrial("maze", 1, "a", 500, 0, "collision", 10, 1, 20);
  const SuiteTrial threw = syntheticTrial("maze", 1, "a", 500, 0, "error", 0, 0, 0);
  EXPECT_EQ(metricValue(arrived, "executed_cost"), 10.0);
  EXPECT_EQ(metricValue(collided, "executed_cost"), std::nullopt);  // a cut-short drive
  EXPECT_EQ(metricValue(collided, "planning_time_s"), 1.0);         // planning succeeded
  EXPECT_EQ(metricValue(threw, "tick_cpu_p99_us"), std::nullopt);
  SuiteTrial infinite = arrived;
  infinite.record.planningTimeS = std::numeric_limits<double>::infinity();
  EXPECT_EQ(metricValue(infinite, "planning_time_s"), std::nullopt);
  EXPECT_THROW(metricValue(arrived, "speed"), std::invalid_argument);
  EXPECT_EQ(summarizedMetrics().size(), 7U);
}

TEST(SuiteSummary, ConfigsSayWhereTheirPlannerCameFrom) {
  std::vector<SuiteTrial> trials;
  // The plugin configuration's first trial (in key order) threw: an error record does not
  // name the origin, so the next trial's is taken.
  trials.push_back(syntheticTrial("maze", 1, "mine_planner", 500, 0, "error", 0, 0, 0));
  for (int rep = 1; rep < 3; ++rep) {
    SuiteTrial t = syntheticTrial("maze", 1, "mine_planner", 500, rep, "reached_goal", 5, 1, 9);
    t.record.plannerOrigin = "acme_plugin";
    t.record.plannerVersion = "1.4.0";
    trials.push_back(t);
  }
  trials.push_back(syntheticTrial("maze", 1, "rt_fmt", 500, 0, "reached_goal", 5, 1, 9));
  const json configs = SuiteSummary(trials, 1).toJson()["configs"];
  ASSERT_EQ(configs.size(), 2U);
  EXPECT_EQ(configs[0]["config"], "mine_planner");
  EXPECT_EQ(configs[0]["planner_origin"], "acme_plugin");
  EXPECT_EQ(configs[0]["planner_version"], "1.4.0");
  EXPECT_EQ(configs[0]["trials"], 3);
  EXPECT_EQ(configs[1]["config"], "rt_fmt");
  EXPECT_EQ(configs[1]["label"], "RT-FMT");
  EXPECT_EQ(configs[1]["planner_origin"], "builtin");
  EXPECT_EQ(configs[1]["planner_version"], "");
}

TEST(SuiteSummary, StandaloneRecordsAreTheirPlannersConfigAndAreNeverPaired) {
  std::vector<SuiteTrial> trials;
  for (int rep = 0; rep < 6; ++rep) {
    for (const char* planner : {"fmt_star", "rrt_star"}) {
      SuiteTrial t = syntheticTrial("wall", 1, planner, 500, rep, "reached_goal", 30 + rep, 1, 9);
      t.identity.reset();  // as `rtplan run --json` writes it
      trials.push_back(t);
    }
  }
  const json s = SuiteSummary(trials, 1).toJson();
  ASSERT_EQ(s["groups"].size(), 2U);
  EXPECT_EQ(s["groups"][0]["config"], "fmt_star");
  EXPECT_EQ(s["groups"][0]["label"], "fmt_star");
  EXPECT_EQ(s["groups"][0]["trials"], 6);
  // Without repetitions there is no pairing: no comparison.
  EXPECT_TRUE(s["comparisons"].empty());
}

}  // namespace
}  // namespace rtplan::metrics

namespace rtplan::metrics {
namespace {

TEST(SuiteSummary, CountsCollisionsByClassAndSummarisesEveryLeg) {
  std::vector<SuiteTrial> trials;
  for (int rep = 0; rep < 4; ++rep) {
    SuiteTrial t =
        testing::syntheticTrial("maze", 3, "rt_fmt", 500, rep, "reached_goal", 60.0, 1.0, 30.0);
    LegRecord out;
    out.planningTimeS = 2.0 + rep;
    out.planningIterations = 1000;
    out.arrivalTimeS = 30.0;
    LegRecord back;
    back.planningTimeS = 0.02;
    back.planningIterations = 10;
    back.arrivalTimeS = rep == 3 ? std::nullopt : std::optional<double>(29.0);
    t.record.legs = {out, back};
    if (rep == 3) {
      t.record.status = TrialStatus::kCollision;
      CollisionRecord c;
      c.classification = "avoidable";
      t.record.collision = c;
    }
    trials.push_back(t);
  }
  SuiteTrial hitFromBehind =
      testing::syntheticTrial("maze", 3, "rt_fmt", 500, 4, "collision", 10.0, 1.0, 0.0);
  CollisionRecord c;
  c.classification = "unavoidable";
  hitFromBehind.record.collision = c;
  trials.push_back(hitFromBehind);

  const json g = group(SuiteSummary(trials, 1).toJson(), 3, "rt_fmt", 500);
  EXPECT_EQ(g["collisions"], (json{{"avoidable", 1}, {"unavoidable", 1}}));
  ASSERT_EQ(g["legs"].size(), 2U);
  EXPECT_EQ(g["legs"][0]["given"], 4);  // the synthetic trial without legs has none
  EXPECT_EQ(g["legs"][0]["reached"], 4);
  EXPECT_EQ(g["legs"][1]["reached"], 3);
  EXPECT_EQ(g["legs"][1]["tree_kept"], 4);
  EXPECT_DOUBLE_EQ(g["legs"][0]["planning_time_s"]["mean"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(g["legs"][0]["planning_time_s"]["median"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(g["legs"][1]["planning_iterations"]["mean"].get<double>(), 10.0);
}

}  // namespace
}  // namespace rtplan::metrics
