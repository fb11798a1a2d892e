#include "rtplan/metrics/suite_trial.hpp"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"
#include "synthetic_trials.hpp"

namespace rtplan::metrics {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::string readError(const json& object) {
  try {
    suiteTrialFromJson(object, "trials.jsonl:4");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SuiteTrial, RoundTripsASuiteTrial) {
  SuiteTrial t = testing::syntheticTrial("maze", 3, "rt_fmt", 4500, 7, "collision", 12.5, 1.25, 0);
  t.identity->claimSets = {"rt_fmt_paper"};
  const json j = toJson(t);
  EXPECT_EQ(j["suite"], "synthetic");
  EXPECT_EQ(j["key"], "maze/rt_fmt/exp3/n4500/rep7");
  EXPECT_EQ(j["claims"], json::array({"rt_fmt_paper"}));
  const SuiteTrial back = suiteTrialFromJson(j, "x");
  ASSERT_TRUE(back.identity);
  EXPECT_EQ(back.identity->suite, "synthetic");
  EXPECT_EQ(back.identity->key, t.identity->key);
  EXPECT_EQ(back.identity->config, "rt_fmt");
  EXPECT_EQ(back.identity->label, "RT-FMT");
  EXPECT_EQ(back.identity->repetition, 7);
  EXPECT_EQ(back.identity->claimSets, t.identity->claimSets);
  EXPECT_FALSE(back.error);
  EXPECT_EQ(back.status(), "collision");
  EXPECT_EQ(toJson(back).dump(), j.dump());
}

TEST(SuiteTrial, RoundTripsATrialThatThrew) {
  const SuiteTrial t = testing::syntheticTrial("wall", 2, "broken", 300, 1, "error", 0, 0, 0);
  const json j = toJson(t);
  // Only the identity, the five meaningful record fields, the status and the message.
  EXPECT_EQ(j.size(), 6U + 7U);
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["error"], "planner threw");
  const SuiteTrial back = suiteTrialFromJson(j, "x");
  EXPECT_EQ(back.error, std::optional<std::string>("planner threw"));
  EXPECT_EQ(back.status(), "error");
  EXPECT_EQ(back.record.scenario, "wall");
  EXPECT_EQ(back.record.planner, "broken");
  EXPECT_EQ(back.record.experiment, 2);
  EXPECT_EQ(back.record.samples, 300U);
  EXPECT_EQ(back.record.seed, 1001U);
  EXPECT_EQ(toJson(back).dump(), j.dump());
}

TEST(SuiteTrial, AStandaloneRecordHasNoIdentity) {
  SuiteTrial t = testing::syntheticTrial("wall", 1, "fmt_star", 300, 0, "reached_goal", 30, 1, 9);
  t.identity.reset();
  const json j = toJson(t);
  EXPECT_FALSE(j.contains("key"));
  const SuiteTrial back = suiteTrialFromJson(j, "x");
  EXPECT_FALSE(back.identity);
  EXPECT_EQ(back.config(), "fmt_star");
  EXPECT_EQ(back.label(), "fmt_star");
}

TEST(SuiteTrial, BadFieldsAreNamed) {
  const json good =
      toJson(testing::syntheticTrial("maze", 1, "rt_fmt", 500, 2, "reached_goal", 10, 1, 20));
  json j = good;
  j.erase("label");
  EXPECT_EQ(readError(j), "trials.jsonl:4: /label: missing");
  j = good;
  j["repetition"] = -1;
  EXPECT_THAT(readError(j), HasSubstr("trials.jsonl:4: /repetition: must be in [0, "));
  j = good;
  j["claims"] = json::array({"rt_fmt_paper", 3});
  EXPECT_THAT(readError(j), HasSubstr("trials.jsonl:4: /claims: expected an array of strings"));
  j = good;
  j.erase("claims");  // records from before claim sets existed
  EXPECT_TRUE(suiteTrialFromJson(j, "x").identity->claimSets.empty());
  j = good;
  j["executed_cost"] = "far";  // the record's own fields are checked by rtplan::fromJson
  EXPECT_EQ(readError(j), "trials.jsonl:4: /executed_cost: expected a number, found string");
  j = toJson(testing::syntheticTrial("maze", 1, "rt_fmt", 500, 2, "error", 0, 0, 0));
  j.erase("error");
  EXPECT_EQ(readError(j), "trials.jsonl:4: /error: missing");
  EXPECT_EQ(readError(json::array()),
            "trials.jsonl:4: expected a trial record object, found array");
}

}  // namespace
}  // namespace rtplan::metrics
