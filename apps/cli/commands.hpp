#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "rtplan/framework/params.hpp"
#include "rtplan/framework/plugin_loader.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"

namespace rtplan::cli {

struct RunOptions {
  std::string scenario;
  std::string planner;  ///< a planner spec (parsePlannerSpec), merged with plannerSets
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  int experiment = 1;
  std::vector<std::string> plannerSets;   ///< --set key=value
  std::vector<std::string> scenarioSets;  ///< --scenario-set key=value (generators)
  std::int64_t iterationsPerTick = 32;
  double dt = 0.02;
  double timeLimitS = 300.0;
  double tickBudgetUs = 0.0;             ///< > 0 selects real-time (wall-clock) mode
  std::string tickClock = "thread_cpu";  ///< TickClock name
  double wallClockCapS = 0.0;  ///< > 0: end the trial as timeout after this wall-clock time
  std::int64_t cpuRuns = 1;    ///< > 1: the least CPU times of this many runs (TrialConfig)
  bool json = false;
  std::string svgPath;
  std::string replayPath;     ///< --replay: the trial's replay page (docs/replay.md)
  std::string pngPath;        ///< --png: the same drawing as a bitmap
  std::string tickTracePath;  ///< --tick-trace: each tick's CPU time, as CSV
};

struct CompareOptions {
  std::vector<std::string> scenarios{"maze", "mine", "wall"};
  /// Planner specs (parsePlannerSpec): "NAME" or "NAME:key=value,key=value".
  std::vector<std::string> planners{"fmt_star", "rrt_star"};
  std::size_t samples = 1500;
  int experiment = 1;
  std::uint64_t seeds = 3;
  std::int64_t cpuRuns = 1;  ///< runs of each trial whose least CPU times count (TrialConfig)
};

/// key=value assignments (--set, --scenario-set); a key given twice is a ConfigError.
ParamOverrides parseSets(const std::vector<std::string>& sets);

/// A planner with parameters, as `bench --planner` and `compare --planner` take it.
struct PlannerSpec {
  std::string name;
  ParamOverrides params;
  std::string label;  ///< NAME, or NAME:key=value,... with the keys in order
};
/// "NAME" or "NAME:key=value,key=value", merged with the --set assignments `sets`.
PlannerSpec parsePlannerSpec(const std::string& text, const std::vector<std::string>& sets);
/// Every --planner of a command; two specs with the same label are a ConfigError (their
/// results would carry one name).
std::vector<PlannerSpec> parsePlannerSpecs(const std::vector<std::string>& texts,
                                           const std::vector<std::string>& sets);
/// Every --scenario of a command, resolved; a scene named twice is a ConfigError.
std::vector<Scenario> resolveScenarios(const Registries& registries,
                                       const std::vector<std::string>& names);

void listPlugins(const Registries& registries, const std::vector<LoadedPlugin>& plugins,
                 std::ostream& out);
void describe(const Registries& registries, const std::string& name, std::ostream& out);
void run(const Registries& registries, const RunOptions& options, std::ostream& out);
void compare(const Registries& registries, const CompareOptions& options, std::ostream& out);
/// `rtplan experiment`'s overrides of the suite's trial settings (empty / 0: the suite's).
struct TrialOverrides {
  std::string tickClock;         ///< trial.tick_clock: "thread_cpu" or "monotonic"
  std::int64_t cpuRuns = 0;      ///< trial.cpu_runs
  std::int64_t repetitions = 0;  ///< the suite's repetitions (not a trial setting: the matrix)
};
void experiment(const Registries& registries, const std::string& suitePath,
                const std::string& outDir, std::size_t jobs, const std::string& shard, bool quiet,
                const std::string& reportScript, bool replays, const TrialOverrides& overrides);
/// `experiment --emit slurm`: the Slurm job array, merge job and submit script of a sharded
/// sweep (experiments/slurm_script.hpp), written into outDir; `shards` 0 = min(8, trials).
void emitSlurm(const Registries& registries, const std::string& suitePath,
               const std::string& outDir, std::size_t shards, std::size_t cpusPerTask,
               const std::vector<std::string>& plugins, std::ostream& out);
void merge(const std::vector<std::string>& dirs, const std::string& outDir,
           const std::string& reportScript);
/// `rtplan diff`: the trials of two record files compared, measurements aside; returns the exit
/// code (0 the same trials with the same records, 1 not).
int diff(const std::string& before, const std::string& after,
         const std::vector<std::string>& ignoredFields, std::ostream& out);

}  // namespace rtplan::cli
