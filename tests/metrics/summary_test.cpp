#include "rtplan/metrics/summary.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rtplan::metrics {
namespace {

using nlohmann::json;

std::string labelOf(const std::string& config) { return config == "rt_fmt" ? "RT-FMT" : "RT-RRT*"; }

/// A trial record as the suite runner writes it: the record fields that matter here plus the
/// suite's identity fields.
json trial(const std::string& scenario, int experiment, const std::string& config, int samples,
           int repetition, const std::string& status, double cost, double planningTime,
           double arrival) {
  const bool arrived = status == "reached_goal";
  return {{"suite", "synthetic"},
          {"scenario", scenario},
          {"experiment", experiment},
          {"config", config},
          {"label", labelOf(config)},
          {"planner", config},
          {"samples", samples},
          {"repetition", repetition},
          {"status", status},
          {"executed_cost", cost},
          {"planned_cost", cost - 0.5},
          {"planning_time_s", planningTime},
          {"planning_cpu_s", planningTime / 10.0},
          {"arrival_time_s", arrived ? json(arrival) : json(nullptr)},
          {"first_motion_s", planningTime},
          {"tick_cpu_p99_us", 100.0 + repetition}};
}

/// What the runner writes for a trial that threw: identity fields and the message only.
json errorTrial(const std::string& scenario, int experiment, const std::string& config, int samples,
                int repetition) {
  return {{"suite", "synthetic"},     {"scenario", scenario},     {"experiment", experiment},
          {"config", config},         {"label", labelOf(config)}, {"samples", samples},
          {"repetition", repetition}, {"status", "error"},        {"error", "planner threw"}};
}

/// maze only (mine is absent on purpose):
/// - Exp 1 at 500 and 4500, both planners, 10 repetitions. RT-FMT is cheaper and plans faster
///   in every repetition. At 4500, RT-RRT*'s repetition 9 collides and RT-FMT has an extra
///   repetition 10 that threw.
/// - Exp 2 at 4500, RT-FMT only: cost within 2 % of Exp 1, arrival 5 s earlier.
/// - Exp 3 at 4500: RT-FMT 10/10 reach the goal, RT-RRT* 2/10.
std::vector<json> syntheticTrials() {
  std::vector<json> trials;
  for (const int samples : {500, 4500}) {
    for (int rep = 0; rep < 10; ++rep) {
      const double r = rep;
      trials.push_back(trial("maze", 1, "rt_fmt", samples, rep, "reached_goal", 10.0 + 0.1 * r,
                             1.0 + 0.01 * r, 20.0 + 0.1 * r));
      const bool collides = samples == 4500 && rep == 9;
      trials.push_back(trial("maze", 1, "rt_rrt_star", samples, rep,
                             collides ? "collision" : "reached_goal", 12.0 + 0.2 * r,
                             2.0 + 0.02 * r, 22.0 + 0.1 * r));
    }
  }
  trials.push_back(errorTrial("maze", 1, "rt_fmt", 4500, 10));
  for (int rep = 0; rep < 10; ++rep) {
    const double r = rep;
    trials.push_back(trial("maze", 2, "rt_fmt", 4500, rep, "reached_goal", 10.2 + 0.1 * r,
                           1.0 + 0.01 * r, 15.0 + 0.1 * r));
    trials.push_back(trial("maze", 3, "rt_fmt", 4500, rep, "reached_goal", 14.0 + 0.3 * r,
                           1.0 + 0.01 * r, 18.0 + 0.2 * r));
    trials.push_back(trial("maze", 3, "rt_rrt_star", 4500, rep,
                           rep < 2 ? "reached_goal" : "collision", 15.0 + 0.1 * r, 2.0 + 0.03 * r,
                           25.0));
  }
  return trials;
}

const json& group(const json& summary, int experiment, const std::string& config, int samples) {
  for (const json& g : summary["groups"]) {
    if (g["scenario"] == "maze" && g["experiment"] == experiment && g["config"] == config &&
        g["samples"] == samples) {
      return g;
    }
  }
  throw std::runtime_error("group not found");
}

const json& claim(const json& summary, const std::string& id, const std::string& scenario) {
  for (const json& c : summary["claims"]) {
    if (c["id"] == id && c["scenario"] == scenario) {
      return c;
    }
  }
  throw std::runtime_error("claim not found: " + id + " " + scenario);
}

TEST(SummarizeTrials, GroupsAndCountsEveryTrial) {
  const json s = summarizeTrials(syntheticTrials(), 1);
  EXPECT_EQ(s["format"], "rtplan-summary/1");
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

  const json& ellipse = fmt["ellipse90"];
  ASSERT_TRUE(ellipse.is_object());
  EXPECT_EQ(ellipse["n"], 10);
  EXPECT_NEAR(ellipse["center"][0].get<double>(), 1.045, 1e-12);
  EXPECT_NEAR(ellipse["center"][1].get<double>(), 10.45, 1e-12);

  const json& exp3rrt = group(s, 3, "rt_rrt_star", 4500);
  EXPECT_EQ(exp3rrt["success"]["k"], 2);
  EXPECT_TRUE(exp3rrt["ellipse90"].is_null());  // two arrivals: too few for an ellipse
}

TEST(SummarizeTrials, EmptyMetricIsNullNotDropped) {
  const json s = summarizeTrials({trial("wall", 3, "rt_fmt", 500, 0, "collision", 3.0, 1.0, 0),
                                  errorTrial("wall", 3, "rt_fmt", 500, 1)},
                                 5);
  ASSERT_EQ(s["groups"].size(), 1U);
  const json& cost = s["groups"][0]["metrics"]["executed_cost"];
  EXPECT_EQ(cost["n"], 0);
  EXPECT_EQ(cost["excluded"], 2);
  EXPECT_TRUE(cost["mean"].is_null());
  EXPECT_TRUE(cost["boot95"][0].is_null());
  EXPECT_EQ(s["groups"][0]["success"]["k"], 0);
  EXPECT_EQ(s["groups"][0]["success"]["wilson95"][0], 0.0);
}

TEST(SummarizeTrials, IsDeterministicForASeed) {
  const auto trials = syntheticTrials();
  EXPECT_EQ(summarizeTrials(trials, 42).dump(), summarizeTrials(trials, 42).dump());
  EXPECT_NE(summarizeTrials(trials, 42).dump(), summarizeTrials(trials, 43).dump());
}

TEST(SummarizeTrials, ComparisonsArePairedByRepetition) {
  const json s = summarizeTrials(syntheticTrials(), 1);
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

TEST(SummarizeTrials, ClaimsOnTheSyntheticSuite) {
  const json s = summarizeTrials(syntheticTrials(), 1);

  const json& cost = claim(s, "exp1_cost", "maze");
  EXPECT_EQ(cost["holds"], true);
  EXPECT_EQ(cost["samples"], 4500);  // the largest count with both planners
  EXPECT_THAT(cost["measured"].get<std::string>(), ::testing::HasSubstr("RT-FMT 10.45 m"));
  EXPECT_THAT(cost["interval"].get<std::string>(), ::testing::HasSubstr("boot95"));
  EXPECT_EQ(claim(s, "exp1_planning_time", "maze")["holds"], true);

  const json& matches = claim(s, "exp2_cost_matches_exp1", "maze");
  EXPECT_EQ(matches["holds"], true);  // (10.65 - 10.45) / 10.45 = 1.9 %
  EXPECT_THAT(matches["measured"].get<std::string>(), ::testing::HasSubstr("+1.91 %"));

  EXPECT_EQ(claim(s, "exp2_arrival_rt_fmt", "maze")["holds"], true);
  // No Exp 2 for RT-RRT*: undecided, and the note says why.
  const json& rrtArrival = claim(s, "exp2_arrival_rt_rrt_star", "maze");
  EXPECT_TRUE(rrtArrival["holds"].is_null());
  EXPECT_THAT(rrtArrival["note"].get<std::string>(), ::testing::HasSubstr("data missing"));

  // 10/10 (Wilson [0.72, 1]) against 2/10 ([0.06, 0.51]): no overlap.
  const json& success = claim(s, "exp3_success", "maze");
  EXPECT_EQ(success["holds"], true);
  EXPECT_EQ(success["samples"], 4500);
  EXPECT_THAT(success["measured"].get<std::string>(), ::testing::HasSubstr("100 % (10/10)"));
  EXPECT_THAT(success["paper"].get<std::string>(), ::testing::HasSubstr("46 %"));

  // The paper's other scene is absent from this suite: every mine claim is undecided.
  for (const char* id : {"exp1_cost", "exp1_planning_time", "exp2_cost_matches_exp1",
                         "exp2_arrival_rt_fmt", "exp2_arrival_rt_rrt_star", "exp3_success"}) {
    const json& c = claim(s, id, "mine");
    EXPECT_TRUE(c["holds"].is_null()) << id;
    EXPECT_THAT(c["note"].get<std::string>(), ::testing::HasSubstr("data missing")) << id;
  }
}

TEST(SummarizeTrials, ClaimFailsWhenTheDataContradictIt) {
  // Exp 3 where RT-RRT* does better: the claim is decided, and false.
  std::vector<json> trials;
  for (int rep = 0; rep < 20; ++rep) {
    trials.push_back(trial("mine", 3, "rt_fmt", 4500, rep, rep < 8 ? "reached_goal" : "collision",
                           50.0, 3.0, 40.0));
    trials.push_back(trial("mine", 3, "rt_rrt_star", 4500, rep, "reached_goal", 50.0, 3.0, 40.0));
  }
  const json s = summarizeTrials(trials, 3);
  const json& success = claim(s, "exp3_success", "mine");
  EXPECT_EQ(success["holds"], false);
  EXPECT_THAT(success["note"].get<std::string>(), ::testing::HasSubstr("outside"));
}

TEST(ClaimsMarkdown, OneRowPerClaim) {
  const json s = summarizeTrials(syntheticTrials(), 1);
  const std::string md = claimsMarkdown(s);
  const auto lines = static_cast<std::size_t>(std::count(md.begin(), md.end(), '\n'));
  EXPECT_EQ(lines, 2 + s["claims"].size());
  EXPECT_THAT(md, ::testing::HasSubstr("| exp1_cost: "));
  EXPECT_THAT(md, ::testing::HasSubstr("| yes |"));
  EXPECT_THAT(md, ::testing::HasSubstr("| n/a |"));
  EXPECT_EQ(claimsMarkdown(json::object()).find("exp1"), std::string::npos);
}

}  // namespace
}  // namespace rtplan::metrics
