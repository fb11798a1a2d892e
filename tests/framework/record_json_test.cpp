// The trial record's JSON form read back: rtplan::fromJson against rtplan::toJson.
#include "rtplan/framework/record_json.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

/// Every field of two records equal; `resolved` as a set, since JSON objects keep it in key
/// order (docs/trial-record.md).
void expectSameRecord(const TrialRecord& a, const TrialRecord& b) {
#define RTPLAN_EXPECT_FIELD(field) EXPECT_EQ(a.field, b.field) << #field
  RTPLAN_EXPECT_FIELD(scenario);
  RTPLAN_EXPECT_FIELD(planner);
  RTPLAN_EXPECT_FIELD(plannerOrigin);
  RTPLAN_EXPECT_FIELD(plannerVersion);
  RTPLAN_EXPECT_FIELD(experiment);
  RTPLAN_EXPECT_FIELD(samples);
  RTPLAN_EXPECT_FIELD(seed);
  RTPLAN_EXPECT_FIELD(plannerSeed);
  RTPLAN_EXPECT_FIELD(obstacleSeeds);
  RTPLAN_EXPECT_FIELD(status);
  RTPLAN_EXPECT_FIELD(failureReason);
  RTPLAN_EXPECT_FIELD(plannedCost);
  RTPLAN_EXPECT_FIELD(executedCost);
  RTPLAN_EXPECT_FIELD(planningTimeS);
  RTPLAN_EXPECT_FIELD(planningCpuS);
  RTPLAN_EXPECT_FIELD(planningIterations);
  RTPLAN_EXPECT_FIELD(arrivalTimeS);
  RTPLAN_EXPECT_FIELD(firstMotionS);
  RTPLAN_EXPECT_FIELD(durationS);
  RTPLAN_EXPECT_FIELD(treeNodes);
  RTPLAN_EXPECT_FIELD(ticks);
  RTPLAN_EXPECT_FIELD(iterations);
  RTPLAN_EXPECT_FIELD(collisionChecks);
  RTPLAN_EXPECT_FIELD(staticContacts);
  RTPLAN_EXPECT_FIELD(setupCpuS);
  RTPLAN_EXPECT_FIELD(totalCpuS);
  RTPLAN_EXPECT_FIELD(tickCpuP50Us);
  RTPLAN_EXPECT_FIELD(tickCpuP99Us);
  RTPLAN_EXPECT_FIELD(tickCpuMaxUs);
  RTPLAN_EXPECT_FIELD(tickClock);
  RTPLAN_EXPECT_FIELD(threadCpuShare);
  RTPLAN_EXPECT_FIELD(minClearance);
  RTPLAN_EXPECT_FIELD(dt);
  RTPLAN_EXPECT_FIELD(budgetMode);
  RTPLAN_EXPECT_FIELD(iterationsPerTick);
  RTPLAN_EXPECT_FIELD(tickBudgetUs);
  RTPLAN_EXPECT_FIELD(timeLimitS);
  RTPLAN_EXPECT_FIELD(params);
#undef RTPLAN_EXPECT_FIELD
  auto sorted = [](std::vector<std::pair<std::string, std::string>> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(a.resolved), sorted(b.resolved));
}

/// A record in which no field has its default value, with the awkward values: seeds above
/// 2^63, an integral real parameter, numbers that need 17 digits.
TrialRecord everyFieldSet() {
  TrialRecord r;
  r.scenario = "mine";
  r.planner = "acme_planner";
  r.plannerOrigin = "acme_plugin";
  r.plannerVersion = "2.1.0-rc1";
  r.experiment = 3;
  r.samples = 4500;
  r.seed = 18446744073709551557ULL;
  r.plannerSeed = 9223372036854775809ULL;
  r.obstacleSeeds = {1, 18446744073709551615ULL};
  r.status = TrialStatus::kPlannerFailed;
  r.failureReason = "V_open is empty";
  r.plannedCost = 0.1 + 0.2;
  r.executedCost = 5.0600000000000005;
  r.planningTimeS = 1.02;
  r.planningCpuS = 1e-7;
  r.planningIterations = 123456789012ULL;
  r.arrivalTimeS = 44.5;
  r.firstMotionS = 0.02;
  r.durationS = 44.54;
  r.treeNodes = 4321;
  r.ticks = 2227;
  r.iterations = 71264;
  r.collisionChecks = 99999;
  r.staticContacts = 12;
  r.setupCpuS = 0.003;
  r.totalCpuS = 0.75;
  r.tickCpuP50Us = 12.5;
  r.tickCpuP99Us = 80.25;
  r.tickCpuMaxUs = 1234.0;
  r.tickClock = "monotonic";
  r.threadCpuShare = 0.875;
  r.minClearance = -0.125;
  r.dt = 0.01;
  r.budgetMode = "wall_clock";
  r.iterationsPerTick = 64;
  r.tickBudgetUs = 500.0;
  r.timeLimitS = 120.0;
  r.params = {{"flag", true},
              {"count", std::int64_t{-3}},
              {"gamma_s", 2.0},
              {"radius", 0.30000000000000004},
              {"preset", std::string("paper")}};
  r.resolved = {{"index", "kd_tree"}, {"r_n", "3.25"}};
  LegRecord first;
  first.goal = {1.5, -2.0};
  first.planningTimeS = 0.5;
  first.planningCpuS = 0.001;
  first.planningIterations = 77;
  first.arrivalTimeS = 20.25;
  first.executedCost = 40.5;
  LegRecord second;
  second.goal = {3.0, 4.0};
  second.startS = 21.25;
  second.treeKept = false;
  r.legs = {first, second};
  CollisionRecord c;
  c.obstacle = "Target2";
  c.obstacleIndex = 2;
  c.shape = "disc";
  c.motion = "random_walk";
  c.sensedForS = 6.5;
  c.robotSpeed = 2.0;
  c.obstacleSpeed = 1.0;
  c.robotMovingToward = true;
  c.pathBlocked = true;
  c.rootBlocked = true;
  c.classification = "avoidable";
  r.collision = c;
  return r;
}

TEST(RecordJson, EveryFieldOfAFullRecordRoundTrips) {
  const TrialRecord r = everyFieldSet();
  const json j = toJson(r);
  const TrialRecord back = fromJson(j, "test");
  expectSameRecord(r, back);
  EXPECT_EQ(toJson(back).dump(), j.dump());
  // The text, too: what a line of trials.jsonl holds.
  EXPECT_EQ(toJson(fromJson(json::parse(j.dump()), "test")).dump(), j.dump());
}

TEST(RecordJson, RealRecordsRoundTripExactly) {
  struct Case {
    const char* scenario;
    const char* planner;
    int experiment;
    std::size_t samples;
    double timeLimitS;
  };
  // Arrivals, dynamic obstacles (obstacle seeds, min_clearance), a planner failure, resolved
  // settings, four planners.
  const Case cases[] = {{"wall", "fmt_star", 1, 300, 60.0},
                        {"wall", "rrt_star", 2, 300, 60.0},
                        {"dynamic", "rt_fmt", 3, 500, 20.0},
                        {"maze", "rt_rrt_star", 3, 500, 2.0}};
  for (const Case& c : cases) {
    TrialConfig config;
    config.experiment = parseExperiment(c.experiment);
    config.samples = c.samples;
    config.timeLimitS = c.timeLimitS;
    const TrialRecord r = testing::runBuiltin(c.scenario, c.planner, config).record;
    const json j = toJson(r);
    SCOPED_TRACE(j.dump());
    const TrialRecord back = fromJson(json::parse(j.dump()), "test");
    expectSameRecord(r, back);
    EXPECT_EQ(toJson(back).dump(), j.dump());
  }
}

TEST(TickClock, TheMonotonicClockChangesNoFieldButTheCpuTimes) {
  // Both clocks time the same calls: every deterministic field is the same, and the record
  // says which clock its CPU-time fields come from.
  for (const char* planner : {"rt_fmt", "rt_rrt_star"}) {
    TrialConfig config;
    config.experiment = Experiment::kDynamic;
    config.samples = 500;
    config.timeLimitS = 10.0;
    const TrialRecord threadCpu = testing::runBuiltin("maze", planner, config).record;
    config.tickClock = TickClock::kMonotonic;
    const TrialRecord monotonic = testing::runBuiltin("maze", planner, config).record;
    EXPECT_EQ(threadCpu.tickClock, "thread_cpu");
    EXPECT_EQ(monotonic.tickClock, "monotonic");
    json a = withoutCpuFields(toJson(threadCpu));
    json b = withoutCpuFields(toJson(monotonic));
    EXPECT_FALSE(a.contains("thread_cpu_share"));  // a CPU field: it differs run to run
    a.erase("tick_clock");
    b.erase("tick_clock");
    EXPECT_EQ(a, b) << planner;
    for (const TrialRecord* r : {&threadCpu, &monotonic}) {
      EXPECT_GT(r->threadCpuShare, 0.0) << planner;
      EXPECT_LE(r->threadCpuShare, 1.0) << planner;
      EXPECT_GT(r->totalCpuS, 0.0) << planner;
      EXPECT_LE(r->tickCpuP50Us, r->tickCpuMaxUs) << planner;
    }
  }
  EXPECT_EQ(parseTickClock("monotonic"), TickClock::kMonotonic);
  EXPECT_EQ(parseTickClock("thread_cpu"), TickClock::kThreadCpu);
  EXPECT_EQ(parseTickClock("Monotonic"), std::nullopt);
}

std::string readError(const json& j) {
  try {
    fromJson(j, "trials.jsonl:9");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordJson, EveryFieldIsReadAndTypeChecked) {
  // For every key toJson writes: a value of the wrong type is an error naming that key, so no
  // field can be silently skipped by fromJson (a new field must be read to pass this test).
  const json good = toJson(everyFieldSet());
  for (const auto& [key, value] : good.items()) {
    json bad = good;
    bad[key] = value.is_string() ? json(42) : json("text");
    EXPECT_THAT(readError(bad), HasSubstr("trials.jsonl:9: /" + key + ": expected")) << key;
    bad.erase(key);
    if (key == "planner_origin" || key == "planner_version" || key == "legs" ||
        key == "collision" || key == "tick_clock" || key == "thread_cpu_share" ||
        key == "min_cpu_of_runs") {
      EXPECT_EQ(readError(bad), "") << key;  // optional: records from before they existed
    } else {
      EXPECT_EQ(readError(bad), "trials.jsonl:9: /" + key + ": missing") << key;
    }
  }
}

TEST(RecordJson, LegAndCollisionFieldsAreReadAndTypeChecked) {
  const json good = toJson(everyFieldSet());
  for (const std::string part : {"/legs/1", "/collision"}) {
    const json object = good.at(json::json_pointer(part));
    for (const auto& [key, value] : object.items()) {
      const std::string field = fmt::format("{}/{}", part, key);
      json bad = good;
      bad[json::json_pointer(field)] = value.is_string() ? json(42) : json("text");
      EXPECT_THAT(readError(bad), HasSubstr(fmt::format("trials.jsonl:9: {}: expected", field)))
          << field;
      bad[json::json_pointer(part)].erase(key);
      EXPECT_EQ(readError(bad), fmt::format("trials.jsonl:9: {}: missing", field));
    }
  }
  json unknownClass = good;
  unknownClass["collision"]["classification"] = "maybe";
  EXPECT_THAT(readError(unknownClass), HasSubstr("/collision/classification: expected"));
}

TEST(RecordJson, PluginFieldsDefaultWhenAbsent) {
  json j = toJson(everyFieldSet());
  j.erase("planner_origin");
  j.erase("planner_version");
  const TrialRecord r = fromJson(j, "x");
  EXPECT_EQ(r.plannerOrigin, "builtin");
  EXPECT_EQ(r.plannerVersion, "");
}

TEST(RecordJson, TickClockFieldsDefaultWhenAbsent) {
  // Records written before the tick clock was a choice were all measured on the thread CPU.
  json j = toJson(everyFieldSet());
  j.erase("tick_clock");
  j.erase("thread_cpu_share");
  const TrialRecord r = fromJson(j, "x");
  EXPECT_EQ(r.tickClock, "thread_cpu");
  EXPECT_EQ(r.threadCpuShare, 1.0);
}

TEST(RecordJson, BadValuesNameTheFieldAndTheProblem) {
  const json good = toJson(everyFieldSet());
  const auto with = [&](const char* key, json value) {
    json j = good;
    j[key] = std::move(value);
    return readError(j);
  };
  EXPECT_EQ(with("status", "crashed"),
            "trials.jsonl:9: /status: unknown status 'crashed'; expected one of reached_goal, "
            "collision, planner_failed, timeout");
  EXPECT_EQ(with("tick_clock", "tsc"),
            "trials.jsonl:9: /tick_clock: expected \"thread_cpu\" or \"monotonic\", found "
            "\"tsc\"");
  EXPECT_EQ(with("experiment", 4), "trials.jsonl:9: /experiment: must be in [1, 3], got 4");
  EXPECT_THAT(with("seed", -1), HasSubstr("/seed: expected a non-negative integer, found -1"));
  EXPECT_THAT(with("samples", 2.5), HasSubstr("/samples: expected a non-negative integer"));
  EXPECT_THAT(with("obstacle_seeds", json::array({1, "two"})),
              HasSubstr("/obstacle_seeds: expected a non-negative integer, found \"two\""));
  EXPECT_THAT(with("planned_cost", "cheap"),
              HasSubstr("/planned_cost: expected a number or null, found string"));
  EXPECT_THAT(with("params", json{{"gamma_s", json::array()}}),
              HasSubstr("/params/gamma_s: expected a boolean, number or string, found array"));
  EXPECT_THAT(with("params", json{{"big", 18446744073709551615ULL}}),
              HasSubstr("/params/big: integer 18446744073709551615 does not fit"));
  EXPECT_THAT(with("resolved", json{{"r_n", 3.25}}),
              HasSubstr("/resolved/r_n: expected a string, found number"));
  EXPECT_EQ(readError(json::array()),
            "trials.jsonl:9: expected a trial record object, found array");
  // A parameter keeps its JSON type: an integral real stays a real.
  EXPECT_EQ(fromJson(good, "x").params.at("gamma_s"), ParamValue(2.0));
  EXPECT_EQ(fromJson(good, "x").params.at("count"), ParamValue(std::int64_t{-3}));
}

}  // namespace
}  // namespace rtplan
