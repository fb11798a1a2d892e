#include "rtplan/experiments/claims.hpp"

#include <string>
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
                  HasSubstr("unknown claim set 'nope'; known: rt_fmt_paper")));
  EXPECT_EQ(findClaimSet("nope"), nullptr);
  ASSERT_NE(findClaimSet("rt_fmt_paper"), nullptr);
  EXPECT_EQ(claimSetNames(), std::vector<std::string>{"rt_fmt_paper"});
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

}  // namespace
}  // namespace rtplan::experiments
