#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rtplan/framework/params.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::experiments {

/// One planner configuration of a suite: a registered planner with a parameter set, under a
/// name of its own (the same planner may appear twice with different parameters).
struct PlannerConfig {
  std::string config;   ///< unique name in the suite, e.g. "rt_rrt_star_paper"
  std::string label;    ///< display name, e.g. "RT-RRT* (paper)"
  std::string planner;  ///< registry key
  ParamOverrides params;
  std::vector<int> experiments;      ///< empty: the suite's
  std::vector<std::size_t> samples;  ///< empty: the suite's
};

/// The trial cells one `scenarios` entry keeps (docs/experiment-suites.md, "Scenario
/// entries"): an empty list keeps every experiment, sample count or configuration the suite
/// and the configurations give, so a plain entry (a string) restricts nothing.
struct ScenarioCells {
  std::vector<int> experiments;
  std::vector<std::size_t> samples;
  std::vector<std::string> configs;  ///< PlannerConfig::config names
};

/// An experiment suite (docs/experiment-suites.md): scenarios x experiments x planner
/// configurations x sample counts x repetitions, each scenario restricted to its cells.
struct Suite {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  std::vector<std::string> scenarios;  ///< registered names or scenario files
  /// The scenarios as read at load time, one per entry of `scenarios`: the sweep runs these,
  /// so editing a file mid-sweep changes nothing. Empty for a hand-made Suite (the runner then
  /// reads each scenario once itself).
  std::vector<Scenario> loadedScenarios;
  /// One per entry of `scenarios`, or fewer (a hand-made Suite): a scenario without one runs
  /// every cell.
  std::vector<ScenarioCells> scenarioCells;
  std::vector<int> experiments;
  std::vector<std::size_t> samples;
  int repetitions = 1;
  std::vector<PlannerConfig> planners;
  TickSettings trial;  ///< the suite's "trial" object
  /// Claim sets checked in summary.json (experiments/claims.hpp); none unless named.
  std::vector<std::string> claimSets;
  /// The plugin libraries the suite names ("plugins"), resolved against its folder.
  std::vector<std::string> plugins;
};

/// Trials a suite may have, and ticks per trial: beyond these a suite (a typo, or a hostile
/// file) would exhaust memory before the first trial ends.
inline constexpr std::size_t kMaxMatrixTrials = 1000000;
inline constexpr std::int64_t kMaxTicks = 10000000;

/// Parses and validates a suite document against the registries: unknown keys, wrong types,
/// unknown planners or scenarios and invalid parameters are ConfigErrors naming the source
/// and the field. Scenario files are resolved relative to `baseDir`.
Suite parseSuite(std::string_view jsonText, std::string_view source, const Registries& registries,
                 const std::string& baseDir = ".");
Suite loadSuiteFile(const std::string& path, const Registries& registries);

/// The plugin libraries a suite file names in "plugins" (resolved against its folder), read
/// before the suite is parsed: its planners and scenarios may come from them, so the caller
/// loads them into the registries and then calls loadSuiteFile.
std::vector<std::string> readSuitePlugins(const std::string& path);

/// One trial of the matrix.
struct TrialSpec {
  std::string key;  ///< unique: scenario/config/exp<e>/n<samples>/rep<r>
  std::string scenario;
  std::size_t scenarioIndex = 0;  ///< in Suite::scenarios
  const PlannerConfig* config = nullptr;
  int experiment = 1;
  std::size_t samples = 0;
  int repetition = 0;
  std::uint64_t seed = 0;
};

/// Whether the matrix has the trials of (scenario, experiment, configuration, samples): the
/// configuration runs that experiment and sample count, and the scenario's entry keeps them.
bool runsCell(const Suite& suite, std::size_t scenarioIndex, int experiment,
              const PlannerConfig& config, std::size_t samples);

/// The whole matrix in a fixed order. The seed depends only on the suite seed and the
/// repetition, so every configuration, experiment and sample count of repetition r sees the
/// same obstacle motion: comparisons are paired.
std::vector<TrialSpec> expandMatrix(const Suite& suite);
/// The number of trials expandMatrix would give (SIZE_MAX when that overflows).
std::size_t matrixSize(const Suite& suite);
/// Empty when the matrix has at most kMaxMatrixTrials trials, else what is wrong with it.
std::string matrixSizeProblem(const Suite& suite);
/// The scenario part of the trial keys of a `scenarios` entry: "wall" for "wall" and for
/// "dir/wall.json".
std::string scenarioKey(const std::string& scenario);

}  // namespace rtplan::experiments
