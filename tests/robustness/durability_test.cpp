// The unit side of tests/robustness: the durable-file primitives, the loaders' limits, a record
// with bytes that are not UTF-8, the wall-clock cap, and the scenario loader's round trip on
// every scenario it accepts (robustness_test.sh replays the CLI cases).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/experiments/runner.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Json = nlohmann::json;

fs::path freshDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("rtplan_robustness_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(DurableFile, TornTailsAreCutJustAfterTheLastNewline) {
  const fs::path path = freshDir("torn") / "records.jsonl";
  writeText(path, "{\"a\":1}\n{\"b\":2}\n{\"c\":");
  EXPECT_EQ(truncateAfterLastNewline(path.string()), 5U);
  EXPECT_EQ(readAll(path), "{\"a\":1}\n{\"b\":2}\n");
  EXPECT_EQ(truncateAfterLastNewline(path.string()), 0U);  // idempotent: a rerun changes nothing
  EXPECT_EQ(readLastLine(path.string()), "{\"b\":2}");
  EXPECT_EQ(truncateLastLine(path.string()), 8U);
  EXPECT_EQ(readAll(path), "{\"a\":1}\n");
  writeText(path, "no newline at all");
  EXPECT_EQ(truncateAfterLastNewline(path.string()), 17U);
  EXPECT_EQ(readAll(path), "");
  EXPECT_EQ(truncateAfterLastNewline((path.parent_path() / "missing").string()), 0U);
}

TEST(DurableFile, RepairCutsAnUnterminatedTailAndThenATerminatedTornLine) {
  const fs::path path = freshDir("repair") / "trials.jsonl";
  writeText(path, "{\"a\":1}\n{\"key\": \"to\n{\"b\"");
  EXPECT_EQ(experiments::repairTrialsFile(path.string()), 16U);
  EXPECT_EQ(readAll(path), "{\"a\":1}\n");
  EXPECT_EQ(experiments::repairTrialsFile(path.string()), 0U);
}

TEST(DurableFile, AppendsAndAtomicWritesAreChecked) {
  const fs::path dir = freshDir("append");
  {
    AppendFile file((dir / "log").string());
    file.append("one\n");
    file.append("two\n");
    file.close();
  }
  EXPECT_EQ(readAll(dir / "log"), "one\ntwo\n");
  writeFileAtomically((dir / "report").string(), "new");
  writeFileAtomically((dir / "report").string(), "newer");
  EXPECT_EQ(readAll(dir / "report"), "newer");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // no temp
  EXPECT_THAT([] { writeFileAtomically("/dev/full", "x"); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr("/dev/full: cannot write: No space left on device")));
  EXPECT_THAT([&] { writeFileAtomically((dir / "no" / "such").string(), "x"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("cannot write")));
}

TEST(DurableFile, OnlyOneLockHolderPerFolder) {
  const fs::path dir = freshDir("lock");
  {
    const DirectoryLock first(dir.string(), "--out");
    EXPECT_THAT([&] { const DirectoryLock second(dir.string(), "--out"); },
                ::testing::ThrowsMessage<ConfigError>(HasSubstr("in use by another rtplan")));
  }
  EXPECT_NO_THROW(const DirectoryLock again(dir.string(), "--out"));  // released with the first
}

TEST(InputFiles, RegularFilesOfBoundedSizeOnly) {
  const fs::path dir = freshDir("inputs");
  EXPECT_THAT([] { readRegularFile("/dev/zero", "the suite file"); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr("/dev/zero: cannot read the suite file: not a regular file")));
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT([&] { readRegularFile(fifo.string(), "the scenario file"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("not a regular file (a FIFO)")));
  writeText(dir / "big", std::string(100, 'x'));
  EXPECT_THAT([&] { readRegularFile((dir / "big").string(), "the suite file", 99); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("100 bytes, more than the limit")));
  EXPECT_EQ(readRegularFile((dir / "big").string(), "the suite file", 100).size(), 100U);
}

TEST(Records, BytesThatAreNotUtf8NeverEndTheSweep) {
  EXPECT_EQ(toValidUtf8("ok \xff\xfe end"), "ok \xEF\xBF\xBD\xEF\xBF\xBD end");
  EXPECT_EQ(toValidUtf8("caf\xC3\xA9"), "caf\xC3\xA9");  // valid text is kept as it is

  Registries registries = makeBuiltinRegistries();
  PlannerEntry broken;
  broken.name = "latin1";
  broken.summary = "throws a message that is not UTF-8";
  broken.factory = [](const PlanningProblem&, const ParamSet&, Rng) -> std::unique_ptr<Planner> {
    throw std::runtime_error("caf\xE9 au lait");
  };
  registries.planners.add(broken);
  const experiments::Suite suite = experiments::parseSuite(
      R"({"format": "rtplan-suite/1", "name": "u", "scenarios": ["wall"], "experiments": [1],
          "samples": [200], "repetitions": 2, "planners": [{"planner": "latin1"}]})",
      "u.json", registries);
  const fs::path dir = freshDir("utf8");
  experiments::RunOptions options;
  options.writeReports = true;
  const experiments::RunStats stats =
      experiments::runSuite(suite, registries, dir.string(), options);
  EXPECT_EQ(stats.errors, 2U);
  const std::vector<experiments::StoredTrial> trials =
      experiments::readTrials((dir / "trials.jsonl").string());
  ASSERT_EQ(trials.size(), 2U);
  EXPECT_EQ(trials[0].json["error"], "caf\xEF\xBF\xBD au lait");
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(Trial, TheWallClockCapEndsARunawayTrialAsTimeout) {
  const Scenario scenario = environments::resolveScenario(testing::builtins().environments, "maze");
  TrialConfig config;
  config.samples = 2000;
  config.wallClockCapS = 1.0;
  double now = 0.0;
  config.wallClock = [&now] { return now += 0.01; };  // a fake clock: 10 ms per reading
  const TrialResult result =
      runTrial(scenario, testing::builtins().planners.get("rrt_star"), config);
  EXPECT_EQ(result.record.status, TrialStatus::kTimeout);
  EXPECT_EQ(result.record.failureReason, "wall-clock cap of 1 s reached");
  EXPECT_LT(result.record.ticks, 120);  // ~100 readings of the fake clock, one per tick
}

/// The loader's round-trip oracle: whatever it accepts, it writes out so that it reads back the
/// same scenario.
TEST(Scenarios, EveryAcceptedScenarioRoundTrips) {
  std::size_t accepted = 0;
  for (const char* folder : {"scenarios", "tests/robustness/inputs"}) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".json") {
        continue;
      }
      Scenario scenario;
      try {
        scenario = environments::loadScenarioFile(entry.path().string());
      } catch (const ConfigError&) {
        continue;  // a suite, or one of the bad inputs
      }
      ++accepted;
      const Json written = environments::toJson(scenario);
      const Scenario again = environments::parseScenario(written.dump(), "written");
      EXPECT_EQ(environments::toJson(again), written) << entry.path();
    }
  }
  EXPECT_GE(accepted, 6U);  // the four built-in scenes and the inputs' copies
}

}  // namespace
}  // namespace rtplan
