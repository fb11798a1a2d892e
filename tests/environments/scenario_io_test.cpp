#include "rtplan/environments/scenario_io.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan::environments {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using Json = nlohmann::json;

constexpr const char* kSource = "test.json";

// Small but uses every feature; each rejection test breaks exactly one thing in it.
Json validDocument() {
  return Json::parse(R"({
    "format": "rtplan-scenario/1",
    "name": "tiny", "description": "a test world",
    "bounds": {"x": [-10, 10], "y": [-5, 5]},
    "start": [-8, -3], "goal": [8, 3],
    "robot": {"radius": 0.5, "speed": 2.0},
    "goal_tolerance": 0.25, "blocking_radius": 2.0, "sensing_range": 10.0,
    "optimal_cost": 17.5,
    "obstacles": {
      "boxes": [{"name": "Block", "min": [-1, -2], "max": [1, 2]},
                {"center": [5, -3], "size": [1, 1]}],
      "circles": [{"name": "Rock", "center": [-5, 3], "radius": 1.0}],
      "box_grids": [{"centers_x": [3, 6], "centers_y": [2], "size": [0.5, 0.5]}]
    },
    "dynamic_obstacles": [
      {"name": "Walker", "shape": {"type": "disc", "radius": 0.5}, "start": [-6, 0], "seed": 7,
       "motion": {"model": "random_walk", "speed": 1.0, "smoothing": 0.6}},
      {"shape": {"type": "box", "size": [1, 2]}, "start": [7, -4],
       "start_choices": [[7, -4], [7, 4]],
       "motion": {"model": "straight_line", "speed": 2.0, "direction": [0, 1], "cross_center": true},
       "collides_with_static": false},
      {"shape": {"type": "disc", "radius": 0.3}, "start": [0, 4],
       "motion": {"model": "back_and_forth", "speed": 1.5, "direction": [1, 0], "toward_center": false}},
      {"shape": {"type": "disc", "radius": 0.3}, "start": [-3, -4],
       "motion": {"model": "waypoints", "speed": 1.0, "points": [[-3, 4], [3, 4]], "loop": false}}
    ]
  })");
}

/// The message of the ConfigError that parsing `text` throws.
std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, kSource);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "parseScenario accepted: " << text;
  return {};
}
std::string errorOf(const Json& doc) { return errorOf(doc.dump()); }

TEST(ScenarioIo, ParsesEveryField) {
  const Scenario s = parseScenario(validDocument().dump(), kSource);
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.description, "a test world");
  ASSERT_NE(s.world, nullptr);
  EXPECT_EQ(s.world->bounds().min, Vec2(-10, -5));
  EXPECT_EQ(s.world->bounds().max, Vec2(10, 5));
  ASSERT_EQ(s.world->boxes().size(), 4U);  // 2 boxes + a 2 x 1 grid
  EXPECT_EQ(s.world->boxes()[1].min, Vec2(4.5, -3.5));
  EXPECT_EQ(s.world->boxes()[3].max, Vec2(6.25, 2.25));
  ASSERT_EQ(s.world->circles().size(), 1U);
  EXPECT_EQ(s.start, Vec2(-8, -3));
  EXPECT_EQ(s.goal, Vec2(8, 3));
  EXPECT_EQ(s.robot.radius, 0.5);
  EXPECT_EQ(s.robot.speed, 2.0);
  EXPECT_EQ(s.goalTolerance, 0.25);
  EXPECT_EQ(s.blockingRadius, 2.0);
  EXPECT_EQ(s.sensingRange, 10.0);
  EXPECT_EQ(s.optimalCost, 17.5);
  ASSERT_EQ(s.dynamicObstacles.size(), 4U);
  EXPECT_EQ(s.dynamicObstacles[0].name, "Walker");
  EXPECT_EQ(s.dynamicObstacles[0].seed, 7U);
  EXPECT_EQ(std::get<RandomWalkMotion>(s.dynamicObstacles[0].motion).smoothing, 0.6);
  EXPECT_EQ(s.dynamicObstacles[1].name, "obstacle 1");
  EXPECT_EQ(s.dynamicObstacles[1].startChoices.size(), 2U);
  EXPECT_FALSE(s.dynamicObstacles[1].collidesWithStatic);
  EXPECT_EQ(std::get<BoxShape>(s.dynamicObstacles[1].shape).size, Vec2(1, 2));
  EXPECT_TRUE(std::get<StraightLineMotion>(s.dynamicObstacles[1].motion).crossCenter);
  EXPECT_FALSE(std::get<BackAndForthMotion>(s.dynamicObstacles[2].motion).towardCenter);
  EXPECT_EQ(std::get<WaypointMotion>(s.dynamicObstacles[3].motion).points.size(), 2U);
  EXPECT_FALSE(std::get<WaypointMotion>(s.dynamicObstacles[3].motion).loop);
}

TEST(ScenarioIo, AppliesDocumentedDefaults) {
  Json doc = validDocument();
  doc.erase("name");
  doc.erase("goal_tolerance");
  doc.erase("optimal_cost");
  doc["dynamic_obstacles"] = Json::parse(R"([
    {"shape": {"type": "disc", "radius": 0.5}, "start": [-6, 0], "motion": {"model": "random_walk"}},
    {"shape": {"type": "disc", "radius": 0.5}, "start": [-6, 0], "motion": {"model": "straight_line"}},
    {"shape": {"type": "disc", "radius": 0.5}, "start": [-6, 0], "motion": {"model": "back_and_forth"}},
    {"shape": {"type": "disc", "radius": 0.5}, "start": [-6, 0],
     "motion": {"model": "waypoints", "points": [[0, 4]]}}
  ])");
  const Scenario s = parseScenario(doc.dump(), "some/dir/my_world.json");
  EXPECT_EQ(s.name, "my_world");
  EXPECT_EQ(s.goalTolerance, s.robot.radius);
  EXPECT_FALSE(s.optimalCost.has_value());
  const auto& d = s.dynamicObstacles;
  EXPECT_EQ(d[0].seed, 0U);
  EXPECT_TRUE(d[0].collidesWithStatic);
  EXPECT_TRUE(d[0].startChoices.empty());
  EXPECT_EQ(std::get<RandomWalkMotion>(d[0].motion).speed, 1.0);
  EXPECT_EQ(std::get<RandomWalkMotion>(d[0].motion).smoothing, 0.6);
  EXPECT_EQ(std::get<StraightLineMotion>(d[1].motion).direction, Vec2(0, 1));
  EXPECT_FALSE(std::get<StraightLineMotion>(d[1].motion).crossCenter);
  EXPECT_EQ(std::get<BackAndForthMotion>(d[2].motion).direction, Vec2(1, 0));
  EXPECT_TRUE(std::get<BackAndForthMotion>(d[2].motion).towardCenter);
  EXPECT_TRUE(std::get<WaypointMotion>(d[3].motion).loop);
  EXPECT_EQ(std::get<WaypointMotion>(d[3].motion).speed, 1.0);
}

TEST(ScenarioIo, RejectsMalformedJson) {
  const std::string text = R"({"format": "rtplan-scenario/1", "bounds": {"x": [1, 2})";
  EXPECT_THAT(errorOf(text), AllOf(HasSubstr("test.json: /bounds/x/1: "),
                                   HasSubstr("malformed JSON"), HasSubstr("line 1, column")));
}

TEST(ScenarioIo, RejectsDuplicateKey) {
  const std::string text =
      R"({"format": "rtplan-scenario/1", "robot": {"radius": 1, "radius": 2}})";
  EXPECT_THAT(errorOf(text), HasSubstr("test.json: /robot/radius: duplicate key 'radius'"));
}

TEST(ScenarioIo, RejectsMissingKey) {
  Json doc = validDocument();
  doc["robot"].erase("radius");
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /robot/radius: missing required key"));
}

// A box whose corners round together could not be written as min/max and read back (the
// round-trip oracle of fuzz/scenario_fuzzer.cpp found the grid case).
TEST(ScenarioIo, RejectsCenteredBoxesTooSmallForTheirPosition) {
  Json doc = validDocument();
  doc["obstacles"]["boxes"][1]["center"] = {5, 1e9};
  doc["obstacles"]["boxes"][1]["size"] = {1, 1e-8};
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /obstacles/boxes/1/size: a box of size "
                                      "[1, 1e-08] at [5, 1000000000] is too small to represent"));
  doc = validDocument();
  doc["obstacles"]["box_grids"][0]["centers_y"] = {2, 1e9};
  doc["obstacles"]["box_grids"][0]["size"] = {0.5, 1e-8};
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /obstacles/box_grids/0"));
  EXPECT_THAT(errorOf(doc), HasSubstr("too small to represent"));
  // Corners past the largest double are out of the coordinate range before that.
  doc = validDocument();
  doc["obstacles"]["boxes"][1]["center"] = {1.7e308, -3};
  doc["obstacles"]["boxes"][1]["size"] = {1e308, 1};
  EXPECT_THAT(errorOf(doc), HasSubstr("/obstacles/boxes/1/"));
}

TEST(ScenarioIo, RejectsUnknownTopLevelKey) {
  Json doc = validDocument();
  doc["colour"] = "red";
  EXPECT_THAT(errorOf(doc), AllOf(HasSubstr("test.json: /colour: unknown key 'colour'"),
                                  HasSubstr("allowed keys: format, name")));
}

TEST(ScenarioIo, RejectsUnknownNestedKey) {
  Json doc = validDocument();
  doc["dynamic_obstacles"][0]["motion"]["sped"] = 1.0;
  EXPECT_THAT(errorOf(doc),
              AllOf(HasSubstr("test.json: /dynamic_obstacles/0/motion/sped: unknown key 'sped'"),
                    HasSubstr("allowed keys: model, speed, smoothing")));
}

TEST(ScenarioIo, RejectsWrongType) {
  Json doc = validDocument();
  doc["robot"]["radius"] = "big";
  EXPECT_THAT(errorOf(doc),
              HasSubstr("test.json: /robot/radius: expected a number, found a string \"big\""));
  doc = validDocument();
  doc["start"] = Json::array({1, 2, 3});
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /start: expected an array of 2 numbers"));
  doc = validDocument();
  doc["dynamic_obstacles"][0]["seed"] = 1.5;
  EXPECT_THAT(errorOf(doc),
              HasSubstr("/dynamic_obstacles/0/seed: expected a non-negative integer"));
  doc = validDocument();
  doc["dynamic_obstacles"][1]["collides_with_static"] = 0;
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles/1/collides_with_static: expected a "
                                      "boolean, found an integer 0"));
}

TEST(ScenarioIo, RejectsNonFiniteNumber) {
  std::string text = validDocument().dump();
  const std::string needle = R"("radius":0.5,"speed":2.0)";
  ASSERT_NE(text.find(needle), std::string::npos);
  text.replace(text.find(needle), needle.size(), R"("radius":1e999,"speed":2.0)");
  EXPECT_THAT(errorOf(text),
              AllOf(HasSubstr("test.json: /robot/radius: "), HasSubstr("non-finite number")));
}

TEST(ScenarioIo, RejectsNegativeSize) {
  Json doc = validDocument();
  doc["obstacles"]["boxes"][1]["size"] = Json::array({-1, 1});
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /obstacles/boxes/1/size/0: must be > 0"));
  doc = validDocument();
  doc["obstacles"]["boxes"][0]["max"] = Json::array({-2, 2});
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /obstacles/boxes/0/max: must exceed min"));
}

TEST(ScenarioIo, RejectsNegativeRadius) {
  Json doc = validDocument();
  doc["robot"]["radius"] = -0.5;
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /robot/radius: must be > 0, found -0.5"));
  doc = validDocument();
  doc["dynamic_obstacles"][0]["shape"]["radius"] = 0;
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles/0/shape/radius: must be > 0"));
}

TEST(ScenarioIo, RejectsOtherBadValues) {
  Json doc = validDocument();
  doc["bounds"]["x"] = Json::array({10, -10});
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /bounds/x: min must be below max"));
  doc = validDocument();
  doc["dynamic_obstacles"][0]["motion"]["smoothing"] = 1.0;
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles/0/motion/smoothing: must be in [0, 1)"));
  doc = validDocument();
  doc["dynamic_obstacles"][1]["motion"]["direction"] = Json::array({0, 0});
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles/1/motion/direction: must be non-zero"));
  doc = validDocument();
  doc["dynamic_obstacles"][3]["motion"]["points"] = Json::array();
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles/3/motion/points: must not be empty"));
  doc = validDocument();
  doc["dynamic_obstacles"][0]["seed"] = -1;
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles/0/seed: must be >= 0"));
  doc = validDocument();
  doc["goal_tolerance"] = 0;
  EXPECT_THAT(errorOf(doc), HasSubstr("/goal_tolerance: must be > 0"));
  doc = validDocument();
  doc["sensing_range"] = -1;
  EXPECT_THAT(errorOf(doc), HasSubstr("/sensing_range: must be >= 0"));
  doc = validDocument();
  doc["obstacles"]["boxes"][0]["center"] = Json::array({0, 0});
  EXPECT_THAT(errorOf(doc), HasSubstr("/obstacles/boxes/0: give either"));
  doc = validDocument();
  doc["dynamic_obstacles"] = Json::object();
  EXPECT_THAT(errorOf(doc), HasSubstr("/dynamic_obstacles: expected an array, found an object"));
  EXPECT_THAT(errorOf(std::string("[1, 2]")), HasSubstr("test.json: /: expected an object"));
}

TEST(ScenarioIo, RejectsStartInCollision) {
  Json doc = validDocument();
  doc["start"] = Json::array({0.0, 2.3});  // 0.3 above the box "Block", radius 0.5
  EXPECT_THAT(errorOf(doc),
              AllOf(HasSubstr("test.json: /start: start (0, 2.3) is in collision with box "
                              "'Block' (/obstacles/boxes/0)"),
                    HasSubstr("radius 0.5")));
  doc = validDocument();
  doc["goal"] = Json::array({-5, 3});
  EXPECT_THAT(errorOf(doc), HasSubstr("/goal: goal (-5, 3) is in collision with circle 'Rock'"));
  doc = validDocument();
  doc["goal"] = Json::array({6, 2});
  EXPECT_THAT(errorOf(doc), HasSubstr("/goal: goal (6, 2) is in collision with box_grid "
                                      "/obstacles/box_grids/0 cell (6, 2)"));
}

TEST(ScenarioIo, RejectsGoalOutOfBounds) {
  Json doc = validDocument();
  doc["goal"] = Json::array({100, 0});
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /goal: goal (100, 0) is outside the bounds "
                                      "x in [-10, 10], y in [-5, 5]"));
}

TEST(ScenarioIo, RejectsUnknownMotionModel) {
  Json doc = validDocument();
  doc["dynamic_obstacles"][2]["motion"]["model"] = "teleport";
  EXPECT_THAT(errorOf(doc), AllOf(HasSubstr("test.json: /dynamic_obstacles/2/motion/model: "
                                            "unknown motion model 'teleport'"),
                                  HasSubstr("known: random_walk, straight_line")));
}

TEST(ScenarioIo, RejectsUnknownShapeType) {
  Json doc = validDocument();
  doc["dynamic_obstacles"][0]["shape"]["type"] = "triangle";
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /dynamic_obstacles/0/shape/type: unknown "
                                      "shape type 'triangle'; known: disc, box"));
}

TEST(ScenarioIo, RejectsBadFormatVersion) {
  Json doc = validDocument();
  doc["format"] = "rtplan-scenario/2";
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /format: unsupported format "
                                      "'rtplan-scenario/2'; expected 'rtplan-scenario/1'"));
  doc.erase("format");
  EXPECT_THAT(errorOf(doc), HasSubstr("test.json: /format: missing required key"));
}

TEST(ScenarioIo, RejectsUnreadableFile) {
  const std::string path = "/nonexistent-rtplan-dir/world.json";
  try {
    loadScenarioFile(path);
    FAIL() << "loaded a file that does not exist";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr(path + ": cannot read the scenario file: No such file or directory"));
  }
  EXPECT_THROW(loadScenarioFile(std::filesystem::temp_directory_path().string()), ConfigError);
}

TEST(ScenarioIo, LoadsFileAndNamesItInErrors) {
  const auto path = std::filesystem::temp_directory_path() / "rtplan_scenario_io_test.json";
  Json doc = validDocument();
  doc.erase("name");
  { std::ofstream(path) << doc.dump(2); }
  EXPECT_EQ(loadScenarioFile(path.string()).name, "rtplan_scenario_io_test");
  doc["robot"]["speed"] = 0;
  { std::ofstream(path) << doc.dump(2); }
  try {
    loadScenarioFile(path.string());
    ADD_FAILURE() << "accepted robot speed 0";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": /robot/speed: must be > 0"));
  }
  std::filesystem::remove(path);
}

TEST(ScenarioIo, RoundTripsThroughToJson) {
  const Scenario a = parseScenario(validDocument().dump(), kSource);
  const Scenario b = parseScenario(toJson(a).dump(), "roundtrip");
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.description, a.description);
  EXPECT_EQ(b.world->bounds().min, a.world->bounds().min);
  EXPECT_EQ(b.world->bounds().max, a.world->bounds().max);
  ASSERT_EQ(b.world->boxes().size(), a.world->boxes().size());
  for (std::size_t i = 0; i < a.world->boxes().size(); ++i) {
    EXPECT_EQ(b.world->boxes()[i].min, a.world->boxes()[i].min);
    EXPECT_EQ(b.world->boxes()[i].max, a.world->boxes()[i].max);
  }
  ASSERT_EQ(b.world->circles().size(), 1U);
  EXPECT_EQ(b.world->circles()[0].center, a.world->circles()[0].center);
  EXPECT_EQ(b.world->circles()[0].radius, a.world->circles()[0].radius);
  EXPECT_EQ(b.start, a.start);
  EXPECT_EQ(b.goal, a.goal);
  EXPECT_EQ(b.robot.radius, a.robot.radius);
  EXPECT_EQ(b.robot.speed, a.robot.speed);
  EXPECT_EQ(b.goalTolerance, a.goalTolerance);
  EXPECT_EQ(b.blockingRadius, a.blockingRadius);
  EXPECT_EQ(b.sensingRange, a.sensingRange);
  EXPECT_EQ(b.optimalCost, a.optimalCost);
  ASSERT_EQ(b.dynamicObstacles.size(), a.dynamicObstacles.size());
  for (std::size_t i = 0; i < a.dynamicObstacles.size(); ++i) {
    const auto& x = a.dynamicObstacles[i];
    const auto& y = b.dynamicObstacles[i];
    EXPECT_EQ(y.name, x.name);
    EXPECT_EQ(y.start, x.start);
    EXPECT_EQ(y.startChoices, x.startChoices);
    EXPECT_EQ(y.seed, x.seed);
    EXPECT_EQ(y.collidesWithStatic, x.collidesWithStatic);
    EXPECT_EQ(y.shape.index(), x.shape.index());
    EXPECT_EQ(y.motion.index(), x.motion.index());
  }
  // Writing the re-read scenario gives the same document: nothing was lost or rounded.
  EXPECT_EQ(toJson(b), toJson(a));
}

TEST(ScenarioIo, EveryTruncationIsAConfigError) {
  const std::string text = validDocument().dump();
  int accepted = 0;
  int otherErrors = 0;
  for (std::size_t length = 0; length < text.size(); ++length) {
    try {
      parseScenario(std::string_view(text).substr(0, length), kSource);
      ++accepted;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("test.json: "));
    } catch (...) {
      ++otherErrors;
    }
  }
  EXPECT_EQ(accepted, 0);
  EXPECT_EQ(otherErrors, 0);
}

}  // namespace
}  // namespace rtplan::environments

namespace rtplan::environments {
namespace {

TEST(ScenarioGoals, AGoalSequenceIsReadWithItsDwellTimes) {
  Json doc = validDocument();
  doc.erase("goal");
  doc["goals"] = Json::parse(R"([{"position": [8, 3], "dwell_s": 1.5}, {"position": [-8, 3]}])");
  const Scenario s = parseScenario(doc.dump(), kSource);
  ASSERT_EQ(s.goals.size(), 2U);
  EXPECT_EQ(s.goal, Vec2(8, 3));
  EXPECT_EQ(s.goals[0].dwellS, 1.5);
  EXPECT_EQ(s.goals[1].position, Vec2(-8, 3));
  EXPECT_EQ(s.goals[1].dwellS, 0.0);
  EXPECT_EQ(goalSequence(s).size(), 2U);
  const Scenario back = parseScenario(toJson(s).dump(), "roundtrip");
  EXPECT_EQ(toJson(back), toJson(s));
  EXPECT_FALSE(toJson(s).contains("goal"));
}

TEST(ScenarioGoals, BadGoalSequencesNameTheField) {
  Json both = validDocument();
  both["goals"] = Json::parse(R"([{"position": [8, 3]}])");
  EXPECT_THAT(errorOf(both), HasSubstr("test.json: /goals: give either 'goal' or 'goals'"));
  Json empty = validDocument();
  empty.erase("goal");
  empty["goals"] = Json::array();
  EXPECT_THAT(errorOf(empty), HasSubstr("test.json: /goals: must not be empty"));
  Json blocked = validDocument();
  blocked.erase("goal");
  blocked["goals"] = Json::parse(R"([{"position": [8, 3]}, {"position": [80, 3]}])");
  EXPECT_THAT(errorOf(blocked),
              HasSubstr("test.json: /goals/1/position: goal 1 (80, 3) is outside"));
  Json negative = validDocument();
  negative.erase("goal");
  negative["goals"] = Json::parse(R"([{"position": [8, 3], "dwell_s": -1}])");
  EXPECT_THAT(errorOf(negative), HasSubstr("test.json: /goals/0/dwell_s:"));
  Json unknown = validDocument();
  unknown.erase("goal");
  unknown["goals"] = Json::parse(R"([{"position": [8, 3], "wait": 1}])");
  EXPECT_THAT(errorOf(unknown), HasSubstr("test.json: /goals/0/wait: unknown key 'wait'"));
}

TEST(ScenarioTraffic, TheNewMotionModelsAreReadAndWrittenBack) {
  Json doc = validDocument();
  doc["dynamic_obstacles"] = Json::parse(R"([
    {"shape": {"type": "disc", "radius": 0.5}, "seed": 3,
     "motion": {"model": "ping_pong", "speed": 1.5, "a": [-6, 0], "b": [6, 0], "random_phase": true}},
    {"shape": {"type": "disc", "radius": 0.3}, "start": [0, 4],
     "motion": {"model": "pedestrian", "speed": 1.2, "time_constant_s": 3.0}},
    {"shape": {"type": "disc", "radius": 0.5}, "start": [0, -4],
     "motion": {"model": "random_walk", "rate_hz": 500}},
    {"shape": {"type": "box", "size": [1, 2]}, "start": [-3, 4],
     "motion": {"model": "waypoints", "points": [[-3, 4], [3, 4]], "random_phase": true}}
  ])");
  const Scenario s = parseScenario(doc.dump(), kSource);
  ASSERT_EQ(s.dynamicObstacles.size(), 4U);
  const auto& pingPong = std::get<PingPongMotion>(s.dynamicObstacles[0].motion);
  EXPECT_EQ(pingPong.b, Vec2(6, 0));
  EXPECT_TRUE(pingPong.randomPhase);
  EXPECT_EQ(s.dynamicObstacles[0].start, Vec2(-6, 0));  // a shuttle starts at a
  EXPECT_EQ(std::get<PedestrianMotion>(s.dynamicObstacles[1].motion).timeConstantS, 3.0);
  EXPECT_EQ(std::get<RandomWalkMotion>(s.dynamicObstacles[2].motion).rateHz, 500.0);
  EXPECT_TRUE(std::get<WaypointMotion>(s.dynamicObstacles[3].motion).randomPhase);
  const Scenario back = parseScenario(toJson(s).dump(), "roundtrip");
  EXPECT_EQ(toJson(back), toJson(s));
  Json bad = doc;
  bad["dynamic_obstacles"][1]["motion"]["time_constant_s"] = 0;
  EXPECT_THAT(errorOf(bad),
              HasSubstr("test.json: /dynamic_obstacles/1/motion/time_constant_s: must be > 0"));
  Json noEnd = doc;
  noEnd["dynamic_obstacles"][0]["motion"].erase("b");
  EXPECT_THAT(errorOf(noEnd), HasSubstr("test.json: /dynamic_obstacles/0/motion/b: missing"));
}

TEST(ScenarioWarnings, AFootprintBeyondTheBlockingRadiusIsAWarningOnStderrNotAnError) {
  // validDocument: r_b = 2 m, a 1 x 2 m box (half-diagonal 1.118 m), discs of 0.5 and 0.3 m.
  Json doc = validDocument();
  EXPECT_TRUE(scenarioWarnings(parseScenario(doc.dump(), kSource), kSource).empty());

  doc["blocking_radius"] = 1.0;  // below the box's half-diagonal, above every disc radius
  ::testing::internal::CaptureStderr();
  const Scenario s = parseScenario(doc.dump(), kSource);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  const std::vector<std::string> warnings = scenarioWarnings(s, kSource);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_THAT(warnings[0], AllOf(HasSubstr("test.json: /dynamic_obstacles/1/shape: warning: "),
                                 HasSubstr("half-diagonal 1.11803 m exceeds blocking_radius 1 m"),
                                 HasSubstr("corners")));
  EXPECT_EQ(printed, warnings[0] + "\n");

  doc["blocking_radius"] = 0.4;  // now the 0.5 m disc too
  const std::vector<std::string> both =
      scenarioWarnings(parseScenario(doc.dump(), kSource), kSource);
  ASSERT_EQ(both.size(), 2U);
  EXPECT_THAT(both[0], HasSubstr("/dynamic_obstacles/0/shape: warning: the disc's radius 0.5 m"));
  EXPECT_THAT(both[1], HasSubstr("/dynamic_obstacles/1/shape: warning: the box's"));
}

}  // namespace
}  // namespace rtplan::environments
