#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/experiments/outputs.hpp"
#include "rtplan/experiments/runner.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"
#include "test_support.hpp"

namespace rtplan::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Json = nlohmann::json;

const char* kSmallSuite = R"({
  "format": "rtplan-suite/1", "name": "small", "seed": 7,
  "scenarios": ["wall"], "experiments": [1, 2], "samples": [300], "repetitions": 3,
  "planners": [
    {"config": "fmt", "label": "FMT*", "planner": "fmt_star"},
    {"config": "rtfmt", "label": "RT-FMT", "planner": "rt_fmt", "params": {"preset": "reference_code"}}
  ],
  "trial": {"time_limit_s": 60}
})";

Suite smallSuite() { return parseSuite(kSmallSuite, "small.json", testing::builtins()); }

using testing::freshTempDir;

RunOptions quietOptions(std::size_t jobs) {
  RunOptions options;
  options.jobs = jobs;
  options.writeReports = false;
  return options;
}

/// The trials of a directory, sorted by key, without the CPU-time fields (the only ones that
/// may differ between two runs of the same trial).
std::vector<Json> comparable(const fs::path& dir) {
  std::vector<Json> trials;
  for (const StoredTrial& stored : readTrials((dir / "trials.jsonl").string())) {
    trials.push_back(withoutCpuFields(stored.json));
  }
  std::sort(trials.begin(), trials.end(),
            [](const Json& a, const Json& b) { return a["key"] < b["key"]; });
  return trials;
}

std::string suiteError(const std::string& text) {
  try {
    parseSuite(text, "s.json", testing::builtins());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, BadSuitesNameTheFieldAndTheProblem) {
  const std::string base = R"("format": "rtplan-suite/1", "name": "x", "scenarios": ["wall"],
      "experiments": [1], "samples": [100], "repetitions": 1)";
  const std::string fmtPlanner = R"("planners": [{"planner": "fmt_star"}])";
  EXPECT_THAT(suiteError("{"), HasSubstr("s.json: /: malformed JSON"));
  EXPECT_THAT(suiteError("{" + base + ", " + fmtPlanner + R"(, "extra": 1})"),
              HasSubstr("/extra: unknown key"));
  EXPECT_THAT(suiteError("{" + base + R"(, "planners": [{"planner": "fmt"}]})"),
              HasSubstr("/planners/0/planner: unknown planner 'fmt'"));
  EXPECT_THAT(suiteError("{" + base +
                         R"(, "planners": [{"planner": "fmt_star", "params": {"gama_s": 1}}]})"),
              HasSubstr("/planners/0/params"));
  EXPECT_THAT(suiteError(R"({"format": "rtplan-suite/1", "name": "x", "scenarios": ["nowhere"],
      "experiments": [1], "samples": [100], "repetitions": 1, )" +
                         fmtPlanner + "}"),
              HasSubstr("/scenarios/0: 'nowhere' is neither a registered scenario"));
  // A name too long for a file system path is an error too, not a filesystem_error (found by
  // the suite fuzzer; fuzz/regressions/suite/long-scenario-name.json).
  const std::string tooLong(5000, 'a');
  EXPECT_THAT(suiteError(R"({"format": "rtplan-suite/1", "name": "x", "scenarios": [")" + tooLong +
                         R"("], "experiments": [1], "samples": [100], "repetitions": 1, )" +
                         fmtPlanner + "}"),
              HasSubstr("is neither a registered scenario"));
  EXPECT_THAT(suiteError(R"({"format": "rtplan-suite/1", "name": "x", "scenarios": ["wall"],
      "experiments": [4], "samples": [100], "repetitions": 1, )" +
                         fmtPlanner + "}"),
              HasSubstr("/experiments/0: must be in [1, 3]"));
  EXPECT_THAT(suiteError(R"({"format": "rtplan-suite/1", "name": "x", "scenarios": ["wall"],
      "experiments": [1], "samples": [], "repetitions": 1, )" +
                         fmtPlanner + "}"),
              HasSubstr("/samples: must not be empty"));
  EXPECT_THAT(suiteError("{" + base +
                         R"(, "planners": [{"planner": "fmt_star"}, {"planner": "fmt_star"}]})"),
              HasSubstr("duplicate configuration name 'fmt_star'"));
  EXPECT_THAT(suiteError(R"({"format": "rtplan-suite/2"})"), HasSubstr("/format"));
  EXPECT_THAT(suiteError("{" + base + ", " + fmtPlanner + R"(, "claims": ["rt_fmt_papr"]})"),
              HasSubstr("s.json: /claims/0: unknown claim set 'rt_fmt_papr'; known: rt_fmt_paper"));
  EXPECT_THAT(suiteError("{" + base + ", " + fmtPlanner + R"(, "claims": "rt_fmt_paper"})"),
              HasSubstr("s.json: /claims: expected an array, found string"));
  EXPECT_THAT(suiteError("{" + base + ", " + fmtPlanner + R"(, "claims": [1]})"),
              HasSubstr("s.json: /claims/0: expected a string"));
  EXPECT_THAT(suiteError("{" + base + ", " + fmtPlanner +
                         R"(, "claims": ["rt_fmt_paper", "rt_fmt_paper"]})"),
              HasSubstr("s.json: /claims/1: claim set 'rt_fmt_paper' is named twice"));
  EXPECT_THROW(parseShard("3/3"), ConfigError);
  EXPECT_THROW(parseShard("a/b"), ConfigError);
  EXPECT_EQ(parseShard("2/5").index, 2U);
}

TEST(Suite, ShippedSuitesLoad) {
  for (const char* name : {"bench/suites/paper.json", "bench/suites/quick.json",
                           "bench/suites/hard_cases.json", "bench/suites/walk_rate.json",
                           "bench/suites/scale.json", "bench/suites/safe_targets.json"}) {
    if (!testing::builtins().planners.contains("rt_rrt_star")) {
      GTEST_SKIP() << "rt_rrt_star is not registered in this build";
    }
    const Suite suite = loadSuiteFile(name, testing::builtins());
    EXPECT_FALSE(expandMatrix(suite).empty()) << name;
  }
  const Suite paper = loadSuiteFile("bench/suites/paper.json", testing::builtins());
  // 2 scenes x (3 experiments x 2 real-time planners + 2 x RT-FMT safe + 1 x 2 static
  // ones), x 5 sample counts x 50; + 2 walk-rate variants x 3 configurations in Exp 3 at one
  // sample count x 50 (suite_cells_test.cpp).
  EXPECT_EQ(expandMatrix(paper).size(),
            (2U * 3U * 2U + 2U * 2U + 2U * 1U * 2U) * 5U * 50U + 2U * 3U * 50U);
  // 6 scenes x 4 real-time configurations, Exp 3 at 4500 samples, x 20.
  EXPECT_EQ(expandMatrix(loadSuiteFile("bench/suites/hard_cases.json", testing::builtins())).size(),
            6U * 4U * 20U);
  // 2 scenes x 2 experiments x 2 sample counts x 4 configurations x 50.
  EXPECT_EQ(expandMatrix(loadSuiteFile("bench/suites/scale.json", testing::builtins())).size(),
            2U * 2U * 2U * 4U * 50U);
  // 2 scenes x 2 experiments x 2 configurations x 1000, one sample count.
  const Suite targets = loadSuiteFile("bench/suites/safe_targets.json", testing::builtins());
  EXPECT_EQ(expandMatrix(targets).size(), 2U * 2U * 2U * 1000U);
  EXPECT_EQ(targets.claimSets, std::vector<std::string>{"rt_fmt_safe_targets"});
  EXPECT_EQ(paper.claimSets, (std::vector<std::string>{"rt_fmt_paper", "rt_fmt_safe_targets"}));
  EXPECT_EQ(loadSuiteFile("bench/suites/quick.json", testing::builtins()).claimSets,
            std::vector<std::string>{"rt_fmt_paper"});
  EXPECT_TRUE(smallSuite().claimSets.empty());
}

TEST(Suite, MatrixKeysAreUniqueAndSeedsArePairedByRepetition) {
  const Suite suite = smallSuite();
  const std::vector<TrialSpec> matrix = expandMatrix(suite);
  ASSERT_EQ(matrix.size(), 2U * 2U * 3U);
  std::set<std::string> keys;
  for (const TrialSpec& spec : matrix) {
    EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
    for (const TrialSpec& other : matrix) {
      EXPECT_EQ(spec.repetition == other.repetition, spec.seed == other.seed);
    }
  }
}

TEST(Runner, TheTickClockIsASuiteSettingAndPartOfTheFingerprint) {
  std::string text = kSmallSuite;
  text.replace(text.find(R"("time_limit_s": 60)"), 18,
               R"("time_limit_s": 60, "tick_clock": "monotonic")");
  const Suite monotonic = parseSuite(text, "small.json", testing::builtins());
  EXPECT_EQ(monotonic.trial.tickClock, TickClock::kMonotonic);
  EXPECT_EQ(smallSuite().trial.tickClock, TickClock::kThreadCpu);
  const fs::path dir = freshTempDir("rtplan_test_tick_clock");
  runSuite(monotonic, testing::builtins(), dir.string(), quietOptions(2));
  const std::vector<StoredTrial> trials = readTrials((dir / "trials.jsonl").string());
  ASSERT_EQ(trials.size(), 12U);
  for (const StoredTrial& t : trials) {
    EXPECT_EQ(t.json.at("tick_clock"), "monotonic");
  }
  // The other clock's CPU times must not be mixed into this sweep, by a resume or a merge.
  EXPECT_THAT([&] { runSuite(smallSuite(), testing::builtins(), dir.string(), quietOptions(2)); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr(R"(tick_clock was "monotonic", now "thread_cpu")")));
  const fs::path threadCpu = freshTempDir("rtplan_test_tick_clock_thread");
  runSuite(smallSuite(), testing::builtins(), threadCpu.string(), quietOptions(2));
  // Records from before the clock was a choice have no tick_clock: read as thread CPU, they
  // resume under the default clock.
  std::string older;
  for (const StoredTrial& t : readTrials((threadCpu / "trials.jsonl").string())) {
    Json record = t.json;
    record["fingerprint"].erase("tick_clock");
    older += record.dump() + "\n";
  }
  const fs::path olderDir = freshTempDir("rtplan_test_tick_clock_older");
  fs::create_directories(olderDir);
  std::ofstream(olderDir / "trials.jsonl") << older;
  EXPECT_EQ(runSuite(smallSuite(), testing::builtins(), olderDir.string(), quietOptions(2)).skipped,
            12U);
  EXPECT_THAT([&] { runSuite(monotonic, testing::builtins(), olderDir.string(), quietOptions(2)); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr(R"(tick_clock was "thread_cpu", now "monotonic")")));
  EXPECT_THAT(
      [&] {
        mergeShards({dir.string(), threadCpu.string()},
                    freshTempDir("rtplan_test_tick_clock_merged").string(), quietOptions(1));
      },
      ::testing::ThrowsMessage<ConfigError>(HasSubstr("disagree on tick_clock")));
  std::string bad = kSmallSuite;
  bad.replace(bad.find(R"("time_limit_s": 60)"), 18, R"("time_limit_s": 60, "tick_clock": "tsc")");
  EXPECT_THAT(suiteError(bad),
              HasSubstr(R"(/trial/tick_clock: expected "thread_cpu" or "monotonic", found "tsc")"));
}

TEST(Runner, CpuRunsAreASuiteSettingAndPartOfTheFingerprint) {
  std::string text = kSmallSuite;
  text.replace(text.find(R"("time_limit_s": 60)"), 18, R"("time_limit_s": 60, "cpu_runs": 2)");
  const Suite twice = parseSuite(text, "small.json", testing::builtins());
  EXPECT_EQ(twice.trial.cpuRuns, 2);
  EXPECT_EQ(smallSuite().trial.cpuRuns, 1);
  const fs::path dir = freshTempDir("rtplan_test_cpu_runs");
  runSuite(twice, testing::builtins(), dir.string(), quietOptions(2));
  const fs::path onceDir = freshTempDir("rtplan_test_cpu_runs_once");
  runSuite(smallSuite(), testing::builtins(), onceDir.string(), quietOptions(2));
  const std::vector<StoredTrial> trials = readTrials((dir / "trials.jsonl").string());
  ASSERT_EQ(trials.size(), 12U);
  for (const StoredTrial& t : trials) {
    EXPECT_EQ(t.json.at("min_cpu_of_runs"), 2);
    EXPECT_EQ(t.json.at("fingerprint").at("min_cpu_of_runs"), 2);
  }
  EXPECT_EQ(readTrials((onceDir / "trials.jsonl").string()).front().json.at("min_cpu_of_runs"), 1);
  // The same trials, CPU times aside (the fingerprint's run count is one of them).
  EXPECT_EQ(comparable(dir), comparable(onceDir));
  // Least times of two runs must not be mixed with single runs' times in one sweep.
  EXPECT_THAT([&] { runSuite(smallSuite(), testing::builtins(), dir.string(), quietOptions(2)); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("min_cpu_of_runs was 2, now 1")));
  EXPECT_THAT(
      [&] {
        mergeShards({dir.string(), onceDir.string()},
                    freshTempDir("rtplan_test_cpu_runs_merged").string(), quietOptions(1));
      },
      ::testing::ThrowsMessage<ConfigError>(HasSubstr("disagree on min_cpu_of_runs")));
  std::string zero = kSmallSuite;
  zero.replace(zero.find(R"("time_limit_s": 60)"), 18, R"("time_limit_s": 60, "cpu_runs": 0)");
  EXPECT_THAT(suiteError(zero), HasSubstr("/trial/cpu_runs"));
  std::string wall = kSmallSuite;
  wall.replace(wall.find(R"("time_limit_s": 60)"), 18,
               R"("time_limit_s": 60, "cpu_runs": 3, "tick_budget_us": 500)");
  EXPECT_THAT(suiteError(wall), HasSubstr("/trial/cpu_runs: more than one run needs the "
                                          "iterations budget"));
}

TEST(Runner, ResultsDoNotDependOnTheNumberOfJobs) {
  const Suite suite = smallSuite();
  const fs::path one = freshTempDir("rtplan_test_jobs1");
  const fs::path two = freshTempDir("rtplan_test_jobs2");
  EXPECT_EQ(runSuite(suite, testing::builtins(), one.string(), quietOptions(1)).ran, 12U);
  EXPECT_EQ(runSuite(suite, testing::builtins(), two.string(), quietOptions(2)).ran, 12U);
  EXPECT_EQ(comparable(one), comparable(two));
}

TEST(Runner, ResumesAfterAKillAndRunsOnlyTheMissingTrials) {
  const Suite suite = smallSuite();
  const fs::path full = freshTempDir("rtplan_test_full");
  runSuite(suite, testing::builtins(), full.string(), quietOptions(2));

  // A killed run: five complete records and half of a sixth.
  const fs::path killed = freshTempDir("rtplan_test_killed");
  fs::create_directories(killed);
  std::ifstream in(full / "trials.jsonl");
  std::ofstream out(killed / "trials.jsonl");
  std::string line;
  for (int i = 0; i < 5 && std::getline(in, line); ++i) {
    out << line << '\n';
  }
  std::getline(in, line);
  out << line.substr(0, line.size() / 2);
  out.close();

  const RunStats stats = runSuite(suite, testing::builtins(), killed.string(), quietOptions(2));
  EXPECT_EQ(stats.skipped, 5U);
  EXPECT_EQ(stats.ran, 7U);
  EXPECT_EQ(comparable(killed), comparable(full));
  // Running again finds nothing to do.
  EXPECT_EQ(runSuite(suite, testing::builtins(), killed.string(), quietOptions(2)).ran, 0U);
}

TEST(Runner, ShardsMergedEqualASingleRun) {
  const Suite suite = smallSuite();
  const fs::path single = freshTempDir("rtplan_test_single");
  runSuite(suite, testing::builtins(), single.string(), quietOptions(1));
  std::vector<std::string> shardDirs;
  std::size_t total = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const fs::path dir = freshTempDir("rtplan_test_shard" + std::to_string(i));
    RunOptions options = quietOptions(1);
    options.shard = {i, 3};
    total += runSuite(suite, testing::builtins(), dir.string(), options).ran;
    shardDirs.push_back(dir.string());
  }
  EXPECT_EQ(total, 12U);
  const fs::path merged = freshTempDir("rtplan_test_merged");
  EXPECT_EQ(mergeShards(shardDirs, merged.string(), quietOptions(1)), 12U);
  EXPECT_EQ(comparable(merged), comparable(single));
}

TEST(Runner, AThrowingTrialIsRecordedAndTheSweepGoesOn) {
  Registries registries = makeBuiltinRegistries();
  PlannerEntry broken;
  broken.name = "broken";
  broken.summary = "throws";
  broken.factory = [](const PlanningProblem&, const ParamSet&, Rng) -> std::unique_ptr<Planner> {
    throw std::runtime_error("deliberate failure");
  };
  registries.planners.add(broken);
  const Suite suite = parseSuite(R"({"format": "rtplan-suite/1", "name": "b", "scenarios": ["wall"],
      "experiments": [1], "samples": [200], "repetitions": 2,
      "planners": [{"planner": "broken"}, {"planner": "fmt_star"}]})",
                                 "b.json", registries);
  const fs::path dir = freshTempDir("rtplan_test_broken");
  const RunStats stats = runSuite(suite, registries, dir.string(), quietOptions(2));
  EXPECT_EQ(stats.ran, 4U);
  EXPECT_EQ(stats.errors, 2U);
  int errors = 0;
  for (const StoredTrial& stored : readTrials((dir / "trials.jsonl").string())) {
    const Json& t = stored.json;
    EXPECT_EQ(stored.trial.error.has_value(), t["status"] == "error");
    if (t["status"] == "error") {
      ++errors;
      EXPECT_EQ(t["error"], "deliberate failure");
      EXPECT_EQ(t["config"], "broken");
    } else {
      EXPECT_EQ(t["status"], "reached_goal");
    }
  }
  EXPECT_EQ(errors, 2);
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Options that write trials.csv, summary.json and the OMPL logs, but not the report (its
/// script does not exist), so that no Python runs here.
RunOptions reportsWithoutScript() {
  RunOptions options = quietOptions(1);
  options.writeReports = true;
  options.reportScript = "/nonexistent/report.py";
  return options;
}

TEST(Runner, ReadingRecordsNamesTheLineAndTheField) {
  const fs::path dir = freshTempDir("rtplan_test_badrecord");
  runSuite(smallSuite(), testing::builtins(), dir.string(), quietOptions(1));
  std::vector<std::string> lines;
  {
    std::ifstream in(dir / "trials.jsonl");
    for (std::string line; std::getline(in, line);) {
      lines.push_back(line);
    }
  }
  Json second = Json::parse(lines[1]);
  second["ticks"] = "many";
  lines[1] = second.dump();
  std::ofstream out(dir / "trials.jsonl", std::ios::trunc);
  for (const std::string& line : lines) {
    out << line << '\n';
  }
  out.close();
  const std::string path = (dir / "trials.jsonl").string();
  EXPECT_THAT([&] { readTrials(path); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr(path + ":2: /ticks: expected an integer, found \"many\"")));
}

TEST(Runner, SummaryDoesNotDependOnTheOrderOfTheTrials) {
  // trials.jsonl holds the trials in the order they finished, which varies with --jobs; every
  // output written from it must not. The same records in reverse order give the same bytes.
  const fs::path dir = freshTempDir("rtplan_test_order");
  runSuite(smallSuite(), testing::builtins(), dir.string(), reportsWithoutScript());
  const fs::path reversed = freshTempDir("rtplan_test_order_reversed");
  fs::create_directories(reversed);
  std::vector<StoredTrial> trials = readTrials((dir / "trials.jsonl").string());
  ASSERT_EQ(trials.size(), 12U);
  std::reverse(trials.begin(), trials.end());
  writeReports(reversed.string(), trials, {}, reportsWithoutScript());
  for (const char* file : {"summary.json", "trials.csv", "ompl/small_wall_exp1_n300.log",
                           "ompl/small_wall_exp2_n300.log"}) {
    const std::string text = readFile(dir / file);
    EXPECT_FALSE(text.empty()) << file;
    EXPECT_EQ(readFile(reversed / file), text) << file;
  }
}

TEST(Runner, ClaimSetsComeFromTheSuiteAndSurviveAMerge) {
  const fs::path plain = freshTempDir("rtplan_test_noclaims");
  runSuite(smallSuite(), testing::builtins(), plain.string(), reportsWithoutScript());
  const Json none = Json::parse(readFile(plain / "summary.json"));
  EXPECT_EQ(none["format"], "rtplan-summary/2");
  EXPECT_TRUE(none["claims"].empty());  // the suite names no claim set

  Suite suite = smallSuite();
  suite.claimSets = {"rt_fmt_paper"};
  std::vector<std::string> shardDirs;
  for (std::size_t i = 0; i < 2; ++i) {
    const fs::path dir = freshTempDir("rtplan_test_claims_shard" + std::to_string(i));
    RunOptions options = reportsWithoutScript();
    options.shard = {i, 2};
    runSuite(suite, testing::builtins(), dir.string(), options);
    shardDirs.push_back(dir.string());
    const Json shard = Json::parse(readFile(dir / "summary.json"));
    EXPECT_EQ(shard["claim_sets"][0]["name"], "rt_fmt_paper");
  }
  // The records carry the claim sets, so the merge checks them without the suite file.
  const fs::path merged = freshTempDir("rtplan_test_claims_merged");
  mergeShards(shardDirs, merged.string(), reportsWithoutScript());
  const Json summary = Json::parse(readFile(merged / "summary.json"));
  ASSERT_EQ(summary["claim_sets"].size(), 1U);
  EXPECT_EQ(summary["claim_sets"][0]["name"], "rt_fmt_paper");
  EXPECT_FALSE(summary["claims"].empty());
  for (const StoredTrial& stored : readTrials((merged / "trials.jsonl").string())) {
    EXPECT_EQ(stored.json["claims"], Json::array({"rt_fmt_paper"}));
  }
}

/// A reader of the OMPL log grammar (benchmarking-landscape.md 1.2), strict where
/// ompl_benchmark_statistics.py relies on the layout.
struct OmplLog {
  std::string experiment;
  std::map<std::string, std::vector<std::vector<std::string>>> runs;  // planner -> rows
  std::map<std::string, std::vector<std::string>> properties;
};

OmplLog readOmplLog(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  OmplLog log;
  const auto next = [&] {
    if (!std::getline(in, line)) {
      throw std::runtime_error("unexpected end of log");
    }
    return line;
  };
  const auto count = [&](const std::string& suffix) {
    next();
    if (line.size() <= suffix.size() || line.substr(line.size() - suffix.size()) != suffix) {
      throw std::runtime_error("expected '... " + suffix + "', got '" + line + "'");
    }
    return std::stoul(line);
  };
  next();  // version line
  if (next().rfind("Experiment ", 0) != 0) throw std::runtime_error("no Experiment line");
  log.experiment = line.substr(11);
  for (unsigned long n = count("experiment properties"); n > 0; --n) {
    if (next().find(" = ") == std::string::npos) throw std::runtime_error("bad property " + line);
  }
  if (next().rfind("Running on ", 0) != 0) throw std::runtime_error("no Running on");
  if (next().rfind("Starting at ", 0) != 0) throw std::runtime_error("no Starting at");
  if (next() != "<<<|") throw std::runtime_error("no setup block");
  while (next() != "|>>>") {
  }
  if (next().find(" is the random seed") == std::string::npos) throw std::runtime_error("seed");
  count("seconds per run");
  count("MB per run");
  count("runs per planner");
  count("seconds spent to collect the data");
  for (unsigned long n = count("enum type"); n > 0; --n) {
    next();
  }
  for (unsigned long p = count("planners"); p > 0; --p) {
    const std::string planner = next();
    for (unsigned long n = count("common properties"); n > 0; --n) {
      next();
    }
    std::vector<std::string>& props = log.properties[planner];
    for (unsigned long n = count("properties for each run"); n > 0; --n) {
      props.push_back(next());
    }
    for (unsigned long r = count("runs"); r > 0; --r) {
      next();
      std::vector<std::string> values;
      std::size_t start = 0;
      for (std::size_t end = line.find("; "); end != std::string::npos;
           end = line.find("; ", start)) {
        values.push_back(line.substr(start, end - start));
        start = end + 2;
      }
      if (start != line.size()) throw std::runtime_error("a value without '; ': " + line);
      if (values.size() != props.size()) throw std::runtime_error("wrong value count: " + line);
      log.runs[planner].push_back(values);
    }
    if (next() != ".") throw std::runtime_error("expected '.' after the runs, got " + line);
  }
  if (std::getline(in, line)) throw std::runtime_error("trailing content: " + line);
  return log;
}

TEST(Outputs, OmplLogsFollowTheGrammarAndCsvHasOneRowPerTrial) {
  const Suite suite = smallSuite();
  const fs::path dir = freshTempDir("rtplan_test_outputs");
  runSuite(suite, testing::builtins(), dir.string(), quietOptions(2));
  std::vector<Json> trials;
  for (const StoredTrial& stored : readTrials((dir / "trials.jsonl").string())) {
    trials.push_back(stored.json);
  }
  const std::vector<std::string> logs = writeOmplLogs((dir / "ompl").string(), trials);
  ASSERT_EQ(logs.size(), 2U);  // one per (scenario, experiment, samples)
  std::size_t runs = 0;
  for (const std::string& path : logs) {
    OmplLog log;
    ASSERT_NO_THROW(log = readOmplLog(path)) << path;
    EXPECT_THAT(log.experiment, HasSubstr("small_wall_exp"));
    ASSERT_EQ(log.runs.size(), 2U);
    for (const auto& [planner, rows] : log.runs) {
      runs += rows.size();
      EXPECT_EQ(log.properties[planner].front(), "time REAL");
      for (const auto& row : rows) {
        EXPECT_EQ(row[1], "1");  // solved
        EXPECT_FALSE(row[0].empty());
      }
    }
  }
  EXPECT_EQ(runs, trials.size());

  writeTrialsCsv((dir / "trials.csv").string(), trials);
  std::ifstream csv(dir / "trials.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("key,suite,config,label,scenario,planner,experiment,samples", 0), 0U);
  std::size_t rows = 0;
  for (std::string row; std::getline(csv, row);) {
    ++rows;
  }
  EXPECT_EQ(rows, trials.size());
}

}  // namespace
}  // namespace rtplan::experiments
