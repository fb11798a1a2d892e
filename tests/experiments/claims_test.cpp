#include "rtplan/experiments/claims.hpp"

#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"
#include "synthetic_trials.hpp"

namespace rtplan::experiments {
namespace {

using metrics::SuiteSummary;
using metrics::SuiteTrial;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::syntheticTrial;
using testing::syntheticTrials;

json paperSummary(std::vector<SuiteTrial> trials, std::uint64_t seed = 1) {
  return summaryDocument(SuiteSummary(std::move(trials), seed), {"rt_fmt_paper"});
}

const json& claim(const json& summary, const std::string& id, const std::string& scenario) {
  for (const json& c : summary["claims"]) {
    if (c["id"] == id && c["scenario"] == scenario) {
      return c;
    }
  }
  throw std::runtime_error("claim not found: " + id + " " + scenario);
}

TEST(ClaimSets, ASummaryWithoutClaimSetsHasNoClaims) {
  const SuiteSummary summary(syntheticTrials(), 1);
  const json doc = summaryDocument(summary, {});
  EXPECT_TRUE(doc["claims"].empty());
  EXPECT_TRUE(doc["claim_sets"].empty());
  // Everything else is the generic summary, unchanged.
  json generic = doc;
  generic.erase("claims");
  generic.erase("claim_sets");
  EXPECT_EQ(generic, summary.toJson());
}

TEST(ClaimSets, UnknownClaimSetIsAConfigError) {
  const SuiteSummary summary(syntheticTrials(), 1);
  EXPECT_THAT([&] { summaryDocument(summary, {"nope"}); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr("unknown claim set 'nope'; known: rt_fmt_paper, rt_fmt_safe_targets")));
  EXPECT_EQ(findClaimSet("nope"), nullptr);
  ASSERT_NE(findClaimSet("rt_fmt_paper"), nullptr);
  ASSERT_NE(findClaimSet("rt_fmt_safe_targets"), nullptr);
  EXPECT_EQ(claimSetNames(), (std::vector<std::string>{"rt_fmt_paper", "rt_fmt_safe_targets"}));
}

TEST(ClaimSets, TheSetIsDescribedAndEveryClaimNamesIt) {
  const json s = paperSummary(syntheticTrials());
  ASSERT_EQ(s["claim_sets"].size(), 1U);
  EXPECT_EQ(s["claim_sets"][0]["name"], "rt_fmt_paper");
  EXPECT_THAT(s["claim_sets"][0]["title"].get<std::string>(), HasSubstr("RT-FMT"));
  EXPECT_GE(s["claim_sets"][0]["caveats"].size(), 5U);
  // 7 claims for each of the paper's scenes, maze and mine.
  EXPECT_EQ(s["claims"].size(), 14U);
  for (const json& c : s["claims"]) {
    EXPECT_EQ(c["claim_set"], "rt_fmt_paper");
  }
}

TEST(RtFmtPaperClaims, OnTheSyntheticSuite) {
  const json s = paperSummary(syntheticTrials());

  const json& cost = claim(s, "exp1_cost", "maze");
  EXPECT_EQ(cost["holds"], true);
  EXPECT_EQ(cost["samples"], 4500);  // the largest count with both planners
  EXPECT_THAT(cost["measured"].get<std::string>(), HasSubstr("RT-FMT 10.45 m"));
  EXPECT_THAT(cost["interval"].get<std::string>(), HasSubstr("boot95"));
  EXPECT_EQ(cost["test"]["pairs"], 9);
  EXPECT_EQ(claim(s, "exp1_planning_time", "maze")["holds"], true);

  const json& matches = claim(s, "exp2_cost_matches_exp1", "maze");
  EXPECT_EQ(matches["holds"], true);  // (10.65 - 10.45) / 10.45 = 1.9 %
  EXPECT_THAT(matches["measured"].get<std::string>(), HasSubstr("+1.91 %"));

  EXPECT_EQ(claim(s, "exp2_arrival_rt_fmt", "maze")["holds"], true);
  // No Exp 2 for RT-RRT*: undecided, and the note says why.
  const json& rrtArrival = claim(s, "exp2_arrival_rt_rrt_star", "maze");
  EXPECT_TRUE(rrtArrival["holds"].is_null());
  EXPECT_THAT(rrtArrival["note"].get<std::string>(), HasSubstr("data missing"));

  // 10/10 (Wilson [0.72, 1]) against 2/10 ([0.06, 0.51]): no overlap.
  const json& success = claim(s, "exp3_success", "maze");
  EXPECT_EQ(success["holds"], true);
  EXPECT_EQ(success["samples"], 4500);
  EXPECT_THAT(success["measured"].get<std::string>(), HasSubstr("100 % (10/10)"));
  EXPECT_THAT(success["paper"].get<std::string>(), HasSubstr("46 %"));

  // The paper's other scene is absent from this suite: every mine claim is undecided.
  for (const char* id : {"exp1_cost", "exp1_planning_time", "exp2_cost_matches_exp1",
                         "exp2_arrival_rt_fmt", "exp2_arrival_rt_rrt_star", "exp3_success"}) {
    const json& c = claim(s, id, "mine");
    EXPECT_TRUE(c["holds"].is_null()) << id;
    EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("data missing")) << id;
  }
}

TEST(RtFmtPaperClaims, FailWhenTheDataContradictThem) {
  // Exp 3 where RT-RRT* does better: the claim is decided, and false.
  std::vector<SuiteTrial> trials;
  for (int rep = 0; rep < 20; ++rep) {
    trials.push_back(syntheticTrial("mine", 3, "rt_fmt", 4500, rep,
                                    rep < 8 ? "reached_goal" : "collision", 50.0, 3.0, 40.0));
    trials.push_back(
        syntheticTrial("mine", 3, "rt_rrt_star", 4500, rep, "reached_goal", 50.0, 3.0, 40.0));
  }
  const json s = paperSummary(trials, 3);
  const json& success = claim(s, "exp3_success", "mine");
  EXPECT_EQ(success["holds"], false);
  EXPECT_THAT(success["note"].get<std::string>(), HasSubstr("outside"));
}

TEST(RtFmtPaperClaims, OtherScenesOfThePapersPlannersGetClaims) {
  std::vector<SuiteTrial> trials;
  trials.reserve(6);
  for (int rep = 0; rep < 6; ++rep) {
    trials.push_back(syntheticTrial("wall", 1, "rt_fmt", 500, rep, "reached_goal", 30, 1, 9));
  }
  const json s = paperSummary(trials);
  EXPECT_EQ(s["claims"].size(), 21U);  // maze, mine and wall
  EXPECT_THAT(claim(s, "exp1_cost", "wall")["note"].get<std::string>(), HasSubstr("data missing"));
}

TEST(RtFmtPaperClaims, ParameterVariantsOfASceneGetNoClaims) {
  // The paper suite runs maze[walk_rate_hz=...] in Exp 3 beside the maze: the claims stay on
  // the paper's scenes, and the maze's Exp 3 claim is computed from the maze's own trials.
  std::vector<SuiteTrial> trials;
  for (int rep = 0; rep < 6; ++rep) {
    for (const char* scene : {"maze", "maze[walk_rate_hz=200]", "maze[walk_rate_hz=500]"}) {
      const bool variant = std::string(scene) != "maze";
      trials.push_back(syntheticTrial(scene, 3, "rt_fmt", 4500, rep,
                                      variant ? "collision" : "reached_goal", 50, 3, 40));
      trials.push_back(
          syntheticTrial(scene, 3, "rt_rrt_star", 4500, rep, "reached_goal", 50, 3, 40));
    }
  }
  const json s = paperSummary(trials);
  EXPECT_EQ(s["claims"].size(), 14U);  // 7 claims each for maze and mine
  for (const json& c : s["claims"]) {
    EXPECT_TRUE(c["scenario"] == "maze" || c["scenario"] == "mine") << c["scenario"];
  }
  EXPECT_THAT(claim(s, "exp3_success", "maze")["measured"].get<std::string>(),
              HasSubstr("RT-FMT 100 % (6/6)"));
}

// ---------------------------------------------------------------------------------------------
// rt_fmt_safe_targets

/// maze at 4500 samples, 10 repetitions: rt_fmt's Exp 2 costs 10.0 m in every repetition, and
/// the safe preset's Exp 2 9.8 m; its Exp 3 reaches the goal in every repetition at `cost`,
/// except that repetition 0 ends as `firstStatus` (with a collision of `firstClass`).
std::vector<SuiteTrial> safeTrials(double cost, const std::string& firstStatus = "reached_goal",
                                   const std::string& firstClass = "") {
  std::vector<SuiteTrial> trials;
  for (int rep = 0; rep < 10; ++rep) {
    trials.push_back(syntheticTrial("maze", 2, "rt_fmt", 4500, rep, "reached_goal", 10.0, 1, 9));
    trials.push_back(
        syntheticTrial("maze", 2, "rt_fmt_safe", 4500, rep, "reached_goal", 9.8, 1, 9));
    SuiteTrial t = syntheticTrial("maze", 3, "rt_fmt_safe", 4500, rep,
                                  rep == 0 ? firstStatus : "reached_goal", cost, 1, 9);
    if (rep == 0 && !firstClass.empty()) {
      t.record.collision = CollisionRecord{};
      t.record.collision->classification = firstClass;
    }
    trials.push_back(std::move(t));
  }
  return trials;
}

json safeSummary(std::vector<SuiteTrial> trials) {
  return summaryDocument(SuiteSummary(std::move(trials), 1), {"rt_fmt_safe_targets"});
}

TEST(RtFmtSafeTargets, HoldWhenEveryTargetIsMet) {
  const json s = safeSummary(safeTrials(10.4));
  ASSERT_EQ(s["claim_sets"].size(), 1U);
  EXPECT_EQ(s["claim_sets"][0]["name"], "rt_fmt_safe_targets");
  EXPECT_EQ(s["claims"].size(), 6U);  // three claims each for maze and mine

  const json& success = claim(s, "safe_exp3_success", "maze");
  EXPECT_EQ(success["holds"], true);
  EXPECT_EQ(success["samples"], 4500);
  EXPECT_THAT(success["measured"].get<std::string>(), HasSubstr("100 % (10/10)"));

  const json& cost = claim(s, "safe_exp3_cost", "maze");
  EXPECT_EQ(cost["holds"], true);  // (10.4 - 10) / 10 = 4 %
  EXPECT_THAT(cost["measured"].get<std::string>(), HasSubstr("+4.00 %"));
  // and over the safe preset's own Exp 2: (10.4 - 9.8) / 9.8 = 6.12 %
  EXPECT_THAT(cost["measured"].get<std::string>(),
              HasSubstr("over its own Exp 2 (9.8 m, n = 10): +6.12 %"));
  EXPECT_EQ(cost["test"]["pairs"], 10);
  // Every pair is 10.4 against 10.0: the paired interval of the excess is the point.
  EXPECT_THAT(cost["interval"].get<std::string>(),
              HasSubstr("paired boot95 of the excess: [+4.00, +4.00] % (10 pairs)"));

  const json& collisions = claim(s, "safe_exp3_no_avoidable_collision", "maze");
  EXPECT_EQ(collisions["holds"], true);
  EXPECT_THAT(collisions["measured"].get<std::string>(), HasSubstr("0 avoidable, 0 unavoidable"));

  for (const char* id :
       {"safe_exp3_success", "safe_exp3_cost", "safe_exp3_no_avoidable_collision"}) {
    const json& c = claim(s, id, "mine");  // the suite has no mine
    EXPECT_TRUE(c["holds"].is_null()) << id;
    EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("data missing")) << id;
  }
}

TEST(RtFmtSafeTargets, FailWhereTheDataMissATarget) {
  // 6 % over RT-FMT's Exp 2 misses the cost target.
  EXPECT_EQ(claim(safeSummary(safeTrials(10.6)), "safe_exp3_cost", "maze")["holds"], false);

  // One avoidable collision in 10: success 90 % < 99 %, and an avoidable collision.
  const json hit = safeSummary(safeTrials(10.4, "collision", "avoidable"));
  EXPECT_EQ(claim(hit, "safe_exp3_success", "maze")["holds"], false);
  EXPECT_THAT(claim(hit, "safe_exp3_success", "maze")["measured"].get<std::string>(),
              HasSubstr("90 % (9/10)"));
  const json& avoidable = claim(hit, "safe_exp3_no_avoidable_collision", "maze");
  EXPECT_EQ(avoidable["holds"], false);
  EXPECT_THAT(avoidable["measured"].get<std::string>(), HasSubstr("1 avoidable, 0 unavoidable"));

  // An unavoidable collision fails the success target but not the collision target.
  const json bumped = safeSummary(safeTrials(10.4, "collision", "unavoidable"));
  EXPECT_EQ(claim(bumped, "safe_exp3_success", "maze")["holds"], false);
  EXPECT_EQ(claim(bumped, "safe_exp3_no_avoidable_collision", "maze")["holds"], true);
}

TEST(RtFmtSafeTargets, TakeTheLargestCountWithout4500AndSayWhy) {
  std::vector<SuiteTrial> trials;
  for (int rep = 0; rep < 6; ++rep) {
    for (const std::size_t samples : {std::size_t{500}, std::size_t{1500}}) {
      trials.push_back(syntheticTrial("maze", 2, "rt_fmt", samples, rep, "reached_goal", 10, 1, 9));
      trials.push_back(
          syntheticTrial("maze", 3, "rt_fmt_safe", samples, rep, "reached_goal", 10.2, 1, 9));
    }
  }
  const json s = safeSummary(trials);
  for (const char* id :
       {"safe_exp3_success", "safe_exp3_cost", "safe_exp3_no_avoidable_collision"}) {
    const json& c = claim(s, id, "maze");
    EXPECT_EQ(c["samples"], 1500) << id;
    EXPECT_THAT(c["note"].get<std::string>(), HasSubstr("4500 not in the suite")) << id;
  }
  // Without rt_fmt's Exp 2 the cost target is undecided; the others are not.
  std::vector<SuiteTrial> noReference;
  for (const SuiteTrial& t : trials) {
    if (t.record.planner != "rt_fmt") {
      noReference.push_back(t);
    }
  }
  const json u = safeSummary(noReference);
  EXPECT_TRUE(claim(u, "safe_exp3_cost", "maze")["holds"].is_null());
  EXPECT_THAT(claim(u, "safe_exp3_cost", "maze")["note"].get<std::string>(),
              HasSubstr("data missing"));
  EXPECT_EQ(claim(u, "safe_exp3_success", "maze")["holds"], true);
}

}  // namespace
}  // namespace rtplan::experiments
