// Scenario entries that keep only some cells of the matrix (docs/experiment-suites.md,
// "Scenario entries"): parsing, errors, expansion, and the runner's resume, shards and merge
// on such a matrix.
#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/experiments/runner.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"
#include "test_support.hpp"

namespace rtplan::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

/// A suite around the given "scenarios" value: Exp 1 and 2, 300 and 600 samples, two
/// repetitions; `fmt` (FMT*) only in Exp 1, `rtfmt` (RT-FMT) in both.
std::string suiteText(const std::string& scenarios, const std::string& name = "cells") {
  return R"({"format": "rtplan-suite/1", "name": ")" + name + R"(", "seed": 3,
    "scenarios": )" +
         scenarios +
         R"(, "experiments": [1, 2], "samples": [300, 600], "repetitions": 2,
    "planners": [
      {"config": "fmt", "planner": "fmt_star", "experiments": [1]},
      {"config": "rtfmt", "planner": "rt_fmt", "params": {"preset": "reference_code"}}
    ],
    "trial": {"time_limit_s": 60}})";
}

Suite parse(const std::string& scenarios) {
  return parseSuite(suiteText(scenarios), "c.json", testing::builtins());
}

std::string parseError(const std::string& scenarios) {
  try {
    parse(scenarios);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> keysOf(const std::vector<TrialSpec>& matrix) {
  std::vector<std::string> keys;
  keys.reserve(matrix.size());
  for (const TrialSpec& spec : matrix) {
    keys.push_back(spec.key);
  }
  return keys;
}

/// The matrix as it was before scenario entries could keep cells: the full product, in the
/// same order, with the configurations' own restrictions.
std::vector<std::string> fullProductKeys(const Suite& suite) {
  std::vector<std::string> keys;
  for (const std::string& scenario : suite.scenarios) {
    for (const int e : suite.experiments) {
      for (const PlannerConfig& c : suite.planners) {
        if (!c.experiments.empty() &&
            std::find(c.experiments.begin(), c.experiments.end(), e) == c.experiments.end()) {
          continue;
        }
        for (const std::size_t n : c.samples.empty() ? suite.samples : c.samples) {
          for (int rep = 0; rep < suite.repetitions; ++rep) {
            keys.push_back(scenarioKey(scenario) + "/" + c.config + "/exp" + std::to_string(e) +
                           "/n" + std::to_string(n) + "/rep" + std::to_string(rep));
          }
        }
      }
    }
  }
  return keys;
}

TEST(SuiteCells, StringEntriesGiveTheFullProductAsBefore) {
  const Suite suite = parse(R"(["wall", "maze"])");
  const std::vector<TrialSpec> matrix = expandMatrix(suite);
  // Per scene: fmt 1 exp x 2 samples + rtfmt 2 exps x 2 samples, x 2 repetitions.
  EXPECT_EQ(matrix.size(), 2U * (2U + 4U) * 2U);
  EXPECT_EQ(matrixSize(suite), matrix.size());
  EXPECT_EQ(keysOf(matrix), fullProductKeys(suite));
  // An object naming only the scenario is the same as the string.
  const Suite same = parse(R"([{"scenario": "wall"}, "maze"])");
  EXPECT_EQ(keysOf(expandMatrix(same)), keysOf(matrix));
}

TEST(SuiteCells, ObjectEntriesKeepOnlyTheirCellsInTheSameOrder) {
  const Suite suite = parse(R"(["wall",
      {"scenario": "maze", "experiments": [2], "samples": [600]},
      {"scenario": "maze[walk_rate_hz=200]", "configs": ["fmt"], "samples": [300]}])");
  const std::vector<TrialSpec> matrix = expandMatrix(suite);
  EXPECT_EQ(matrixSize(suite), matrix.size());
  ASSERT_EQ(matrix.size(), 12U + 2U + 2U);
  // The string entry keeps every cell, exactly as in a suite of it alone.
  const std::vector<std::string> all = keysOf(matrix);
  const std::vector<std::string> wall(all.begin(), all.begin() + 12);
  EXPECT_EQ(wall, fullProductKeys(parse(R"(["wall"])")));
  EXPECT_THAT(std::vector<std::string>(all.begin() + 12, all.end()),
              ElementsAre("maze/rtfmt/exp2/n600/rep0", "maze/rtfmt/exp2/n600/rep1",
                          "maze[walk_rate_hz=200]/fmt/exp1/n300/rep0",
                          "maze[walk_rate_hz=200]/fmt/exp1/n300/rep1"));
  // Seeds depend on the repetition only, as for every trial: paired across scenes.
  EXPECT_EQ(matrix[12].seed, matrix[0].seed);
  EXPECT_EQ(matrix[13].seed, matrix[1].seed);
  EXPECT_EQ(matrix[14].scenarioIndex, 2U);
  EXPECT_TRUE(runsCell(suite, 1, 2, suite.planners[1], 600));
  EXPECT_FALSE(runsCell(suite, 1, 2, suite.planners[1], 300));
  EXPECT_FALSE(runsCell(suite, 1, 1, suite.planners[1], 600));
  EXPECT_FALSE(runsCell(suite, 2, 1, suite.planners[1], 300));
}

TEST(SuiteCells, MatrixSizeAgreesWithExpansionForEveryRestriction) {
  for (const char* entry :
       {R"({"scenario": "wall", "experiments": [1]})",
        R"({"scenario": "wall", "experiments": [2]})", R"({"scenario": "wall", "samples": [600]})",
        R"({"scenario": "wall", "configs": ["rtfmt"]})",
        R"({"scenario": "wall", "experiments": [1], "configs": ["fmt", "rtfmt"]})",
        R"({"scenario": "wall", "experiments": [2, 1], "samples": [600, 300]})"}) {
    const Suite suite = parse(std::string("[\"maze\", ") + entry + "]");
    const std::vector<TrialSpec> matrix = expandMatrix(suite);
    EXPECT_EQ(matrixSize(suite), matrix.size()) << entry;
    std::set<std::string> keys;
    for (const TrialSpec& spec : matrix) {
      EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
      EXPECT_TRUE(runsCell(suite, spec.scenarioIndex, spec.experiment, *spec.config, spec.samples));
    }
  }
}

TEST(SuiteCells, BadEntriesNameTheFieldAndTheProblem) {
  EXPECT_THAT(
      parseError(R"(["wall", 3])"),
      HasSubstr("c.json: /scenarios/1: expected a scenario name or an object, found number"));
  EXPECT_THAT(parseError(R"([{"experiments": [1]}])"),
              HasSubstr("c.json: /scenarios/0/scenario: missing"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "sample": [300]}])"),
              HasSubstr("c.json: /scenarios/0/sample: unknown key; allowed: scenario, "
                        "experiments, samples, configs"));
  EXPECT_THAT(parseError(R"([{"scenario": 1}])"),
              HasSubstr("c.json: /scenarios/0/scenario: expected a string, found number"));
  EXPECT_THAT(
      parseError(R"([{"scenario": "nowhere"}])"),
      HasSubstr("c.json: /scenarios/0/scenario: 'nowhere' is neither a registered scenario"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "experiments": 1}])"),
              HasSubstr("c.json: /scenarios/0/experiments: expected an array, found number"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "experiments": []}])"),
              HasSubstr("c.json: /scenarios/0/experiments: must not be empty"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "experiments": [3]}])"),
              HasSubstr("c.json: /scenarios/0/experiments/0: experiment 3 is not one of the "
                        "suite's experiments (1, 2)"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "samples": ["300"]}])"),
              HasSubstr("c.json: /scenarios/0/samples/0: expected an integer"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "samples": [300, 450]}])"),
              HasSubstr("c.json: /scenarios/0/samples/1: 450 samples is a sample count of "
                        "neither the suite nor any configuration"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "configs": "fmt"}])"),
              HasSubstr("c.json: /scenarios/0/configs: expected an array, found string"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "configs": ["fmt", "rt_fmt"]}])"),
              HasSubstr("c.json: /scenarios/0/configs/1: unknown configuration 'rt_fmt'; the "
                        "suite's: fmt, rtfmt"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "configs": ["fmt", "fmt"]}])"),
              HasSubstr("c.json: /scenarios/0/configs/1: configuration 'fmt' is listed twice"));
  EXPECT_THAT(parseError(R"([{"scenario": "wall", "experiments": [2], "configs": ["fmt"]}])"),
              HasSubstr("c.json: /scenarios/0: the entry selects no trial"));
  // Two entries still may not give the same trial keys.
  EXPECT_THAT(parseError(R"(["wall", {"scenario": "wall", "experiments": [2]}])"),
              HasSubstr("c.json: /scenarios/1/scenario: 'wall' gives the trial keys of "
                        "/scenarios/0"));
}

TEST(SuiteCells, ThePaperSuiteRunsItsWalkRateVariantsInExp3Only) {
  if (!testing::builtins().planners.contains("rt_rrt_star")) {
    GTEST_SKIP() << "rt_rrt_star is not registered in this build";
  }
  const Suite paper = loadSuiteFile("bench/suites/paper.json", testing::builtins());
  const std::vector<TrialSpec> matrix = expandMatrix(paper);
  EXPECT_EQ(matrixSize(paper), matrix.size());
  // maze and mine as before (5000 trials), + 2 variants x 3 configurations x 50.
  EXPECT_EQ(matrix.size(), 5000U + 2U * 3U * 50U);
  std::set<std::string> variantConfigs;
  for (const TrialSpec& spec : matrix) {
    if (spec.scenarioIndex >= 2) {
      EXPECT_EQ(spec.experiment, 3) << spec.key;
      EXPECT_EQ(spec.samples, 4500U) << spec.key;
      variantConfigs.insert(spec.config->config);
    }
  }
  EXPECT_EQ(variantConfigs, (std::set<std::string>{"rt_fmt", "rt_fmt_safe", "rt_rrt_star"}));
  EXPECT_EQ(matrix[5000].key, "maze[walk_rate_hz=200]/rt_fmt/exp3/n4500/rep0");
  // The maze's and the mine's trials are those of the full product, in its order.
  std::vector<std::string> plain;
  for (const std::string& key : fullProductKeys(paper)) {
    if (key.rfind("maze/", 0) == 0 || key.rfind("mine/", 0) == 0) {
      plain.push_back(key);
    }
  }
  const std::vector<std::string> keys = keysOf(matrix);
  EXPECT_EQ(std::vector<std::string>(keys.begin(), keys.begin() + 5000), plain);
}

// ---- the runner on a restricted matrix -----------------------------------------------------

using testing::freshTempDir;

RunOptions quiet(std::size_t jobs = 1, Shard shard = {}) {
  RunOptions options;
  options.jobs = jobs;
  options.shard = shard;
  options.writeReports = false;
  return options;
}

Suite small(const std::string& entry) {
  // FMT* on the wall in Exp 1: a few milliseconds a trial.
  return parseSuite(suiteText(std::string("[") + entry + "]", "cells_run"), "c.json",
                    testing::builtins());
}

TEST(SuiteCells, ResumeRunsWhatAWiderEntryAddsAndRejectsANarrowerOne) {
  const fs::path dir = freshTempDir("rtplan_cells_resume");
  const Suite narrow = small(R"({"scenario": "wall", "configs": ["fmt"], "samples": [300]})");
  EXPECT_EQ(runSuite(narrow, testing::builtins(), dir.string(), quiet()).ran, 2U);
  const Suite wider = small(R"({"scenario": "wall", "configs": ["fmt"]})");
  const RunStats again = runSuite(wider, testing::builtins(), dir.string(), quiet());
  EXPECT_EQ(again.skipped, 2U);
  EXPECT_EQ(again.ran, 2U);
  // Dropping cells the folder holds is a changed suite: the resume refuses it.
  const Suite narrower = small(R"({"scenario": "wall", "configs": ["fmt"], "samples": [600]})");
  EXPECT_THAT([&] { runSuite(narrower, testing::builtins(), dir.string(), quiet()); },
              ::testing::ThrowsMessage<ConfigError>(
                  HasSubstr("trial 'wall/fmt/exp1/n300/rep0' is not in the suite's matrix any "
                            "more (the suite changed)")));
  fs::remove_all(dir);
}

TEST(SuiteCells, ShardsOfARestrictedMatrixMergeToIt) {
  const Suite suite = small(R"({"scenario": "wall", "configs": ["fmt"]})");
  const fs::path a = freshTempDir("rtplan_cells_shard0");
  const fs::path b = freshTempDir("rtplan_cells_shard1");
  const fs::path merged = freshTempDir("rtplan_cells_merged");
  const RunStats first = runSuite(suite, testing::builtins(), a.string(), quiet(1, {0, 3}));
  const RunStats second = runSuite(suite, testing::builtins(), b.string(), quiet(1, {1, 3}));
  const fs::path c = freshTempDir("rtplan_cells_shard2");
  const RunStats third = runSuite(suite, testing::builtins(), c.string(), quiet(1, {2, 3}));
  EXPECT_EQ(first.matrix + second.matrix + third.matrix, matrixSize(suite));
  EXPECT_EQ(mergeShards({a.string(), b.string(), c.string()}, merged.string(), quiet()),
            matrixSize(suite));
  for (const fs::path& dir : {a, b, c, merged}) {
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace rtplan::experiments
