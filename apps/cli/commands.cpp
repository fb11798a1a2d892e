#include "commands.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "describe_files.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/experiments/records_diff.hpp"
#include "rtplan/experiments/runner.hpp"
#include "rtplan/experiments/slurm_script.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/metrics/summary.hpp"
#include "rtplan/metrics/svg_png.hpp"
#include "rtplan/metrics/trial_replay.hpp"
#include "rtplan/metrics/trial_svg.hpp"

namespace rtplan::cli {
namespace {

std::string_view typeName(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kReal:
      return "real";
    case ParamType::kChoice:
      return "choice";
  }
  return "?";
}

void printSchema(const ParamSchema& schema, std::ostream& out) {
  if (schema.specs().empty()) {
    out << "  (no parameters)\n";
    return;
  }
  for (const ParamSpec& spec : schema.specs()) {
    std::string range;
    if (spec.type == ParamType::kChoice) {
      range = fmt::format("{{{}}}", fmt::join(spec.choices, ", "));
    } else if (spec.type != ParamType::kBool) {
      range = fmt::format("[{}, {}]", spec.min, spec.max);
    }
    fmt::print(out, "  {:<24} {:<6} default {:<12} {:<22} {}\n", spec.key, typeName(spec.type),
               spec.defaultValue, range, spec.doc);
  }
}

}  // namespace

ParamOverrides parseSets(const std::vector<std::string>& sets) {
  ParamOverrides overrides;
  for (const std::string& text : sets) {
    auto [key, value] = parseAssignment(text);
    if (!overrides.emplace(key, value).second) {
      throw ConfigError(fmt::format("parameter '{}' is set twice", key));
    }
  }
  return overrides;
}

/// "NAME" or "NAME:key=value,key=value", merged with the --set assignments.
PlannerSpec parsePlannerSpec(const std::string& text, const std::vector<std::string>& sets) {
  PlannerSpec spec;
  const std::size_t colon = text.find(':');
  spec.name = text.substr(0, colon);
  std::vector<std::string> assignments = sets;
  if (colon != std::string::npos) {
    const std::string list = text.substr(colon + 1);
    if (list.empty()) {
      throw ConfigError(fmt::format("--planner '{}': no parameters after ':'", text));
    }
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = list.find(',', begin);
      assignments.push_back(list.substr(begin, comma - begin));
      if (comma == std::string::npos) {
        break;
      }
      begin = comma + 1;
    }
  }
  try {
    spec.params = parseSets(assignments);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("--planner '{}': {}", text, e.what()));
  }
  spec.label = spec.name;
  const char* separator = ":";
  for (const auto& [key, value] : spec.params) {
    spec.label += fmt::format("{}{}={}", separator, key, value);
    separator = ",";
  }
  return spec;
}

std::vector<PlannerSpec> parsePlannerSpecs(const std::vector<std::string>& texts,
                                           const std::vector<std::string>& sets) {
  std::vector<PlannerSpec> specs;
  for (const std::string& text : texts) {
    specs.push_back(parsePlannerSpec(text, sets));
    for (std::size_t j = 0; j + 1 < specs.size(); ++j) {
      if (specs[j].label == specs.back().label) {
        throw ConfigError(fmt::format("--planner: '{}' is given twice", specs.back().label));
      }
    }
  }
  return specs;
}

std::vector<Scenario> resolveScenarios(const Registries& registries,
                                       const std::vector<std::string>& names) {
  std::vector<Scenario> scenarios;
  for (const std::string& name : names) {
    scenarios.push_back(environments::resolveScenario(registries.environments, name));
    for (std::size_t j = 0; j + 1 < scenarios.size(); ++j) {
      if (scenarios[j].name == scenarios.back().name) {
        throw ConfigError(fmt::format("--scenario: '{}' is given twice", scenarios.back().name));
      }
    }
  }
  return scenarios;
}

namespace {

/// "builtin 0.1.0" or "plugin <name> <version>, <library>".
std::string originText(const Provenance& provenance) {
  return provenance.library.empty() ? fmt::format("{} {}", provenance.origin, provenance.version)
                                    : fmt::format("plugin {} {}, {}", provenance.origin,
                                                  provenance.version, provenance.library);
}

std::string formatOptional(const std::optional<double>& value, std::string_view unit) {
  return value ? fmt::format("{:.3f}{}", *value, unit) : std::string("-");
}

bool hasExtension(const std::string& name, std::initializer_list<std::string_view> extensions) {
  const std::string extension = std::filesystem::path(name).extension().string();
  return std::find(extensions.begin(), extensions.end(), extension) != extensions.end();
}

}  // namespace

/// The capabilities beyond the kind (real-time or batch), e.g. "anytime, bounded".
std::string capabilityFlags(const PlannerCapabilities& c) {
  std::vector<std::string> words;
  if (c.anytime) {
    words.emplace_back("anytime");
  }
  if (c.boundedIteration) {
    words.emplace_back("bounded");
  }
  if (c.supportsGoalChange) {
    words.emplace_back("goal changes");
  }
  if (!c.deterministic) {
    words.emplace_back("non-deterministic");
  }
  return fmt::format("{}", fmt::join(words, ", "));
}

std::string_view kindText(const PlannerCapabilities& c) {
  return c.realTime ? "real-time" : "batch";
}

void listPlugins(const Registries& registries, const std::vector<LoadedPlugin>& plugins,
                 std::ostream& out) {
  out << "planners:\n";
  for (const std::string& name : registries.planners.names()) {
    const PlannerEntry& entry = registries.planners.get(name);
    const std::string flags = capabilityFlags(entry.capabilities);
    fmt::print(out, "  {:<16} {:<9} {:<14} {}{}\n", name, kindText(entry.capabilities),
               entry.provenance.origin, entry.summary, flags.empty() ? "" : " [" + flags + "]");
  }
  out << "scenarios:\n";
  for (const std::string& name : registries.environments.names()) {
    const EnvironmentEntry& entry = registries.environments.get(name);
    fmt::print(out, "  {:<16} {:<14} {}\n", name, entry.provenance.origin, entry.summary);
  }
  if (!plugins.empty()) {
    out << "plugins:\n";
    for (const LoadedPlugin& plugin : plugins) {
      fmt::print(out, "  {:<16} {:<9} {} (built against rtplan {})\n", plugin.name, plugin.version,
                 plugin.library, plugin.rtplanVersion);
    }
  }
}

void describe(const Registries& registries, const std::string& name, std::ostream& out) {
  if (registries.planners.contains(name)) {
    const PlannerEntry& entry = registries.planners.get(name);
    const std::string flags = capabilityFlags(entry.capabilities);
    fmt::print(out,
               "planner {} ({}, {})\n  {}\n  capabilities: {}{}\nparameters (--set key=value):\n",
               name, kindText(entry.capabilities), originText(entry.provenance), entry.summary,
               kindText(entry.capabilities), flags.empty() ? "" : ", " + flags);
    printSchema(entry.schema, out);
  } else if (registries.environments.contains(name)) {
    const EnvironmentEntry& entry = registries.environments.get(name);
    fmt::print(out, "scenario {} ({})\n  {}\nparameters (--scenario-set key=value):\n", name,
               originText(entry.provenance), entry.summary);
    printSchema(entry.schema, out);
  } else if (hasExtension(name, {".yaml", ".yml"})) {
    describeMapFile(name, out);
  } else if (hasExtension(name, {".json"})) {
    describeScenarioFile(name, out);
  } else {
    throw ConfigError(fmt::format("unknown planner or scenario '{}'; planners: {}; scenarios: {}",
                                  name, fmt::join(registries.planners.names(), ", "),
                                  fmt::join(registries.environments.names(), ", ")));
  }
}

void run(const Registries& registries, const RunOptions& options, std::ostream& out) {
  // The spec as compare and bench take it; its parameters and --set's are one set.
  const PlannerSpec spec = parsePlannerSpec(options.planner, options.plannerSets);
  const PlannerEntry& planner = registries.planners.get(spec.name);
  const Scenario scenario = environments::resolveScenario(registries.environments, options.scenario,
                                                          parseSets(options.scenarioSets));
  TickSettings ticks;
  ticks.dt = options.dt;
  ticks.iterationsPerTick = options.iterationsPerTick;
  ticks.timeLimitS = options.timeLimitS;
  ticks.tickBudgetUs = options.tickBudgetUs;
  ticks.tickClock = parseTickClock(options.tickClock).value();  // CLI11 checked the name
  ticks.wallClockCapS = options.wallClockCapS;
  ticks.cpuRuns = options.cpuRuns;
  TrialConfig config = trialConfigWith(ticks);
  config.experiment = parseExperiment(options.experiment);
  config.samples = options.samples;
  config.seed = options.seed;
  config.plannerParams = spec.params;

  // The replay observes the trial after every tick; without --replay nothing watches it.
  TrialResult result;
  if (options.replayPath.empty()) {
    result = runTrial(scenario, planner, config);
  } else {
    metrics::ReplayedTrial replayed = metrics::runTrialWithReplay(scenario, planner, config);
    try {
      writeFileAtomically(options.replayPath, replayed.page);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("--replay: {}", e.what()));
    }
    result = std::move(replayed.result);
    if (config.cpuRuns > 1) {
      result = runTrial(scenario, planner, config);  // the record's runs, after the replay's
    }
  }
  if (!options.svgPath.empty() || !options.pngPath.empty()) {
    const std::string svg = metrics::renderTrialSvg(scenario, result);
    if (!options.svgPath.empty()) {
      try {
        writeFileAtomically(options.svgPath, svg);
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("--svg: {}", e.what()));
      }
    }
    if (!options.pngPath.empty()) {
      try {
        writeFileAtomically(options.pngPath, metrics::renderSvgToPng(svg));
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("--png: {}", e.what()));
      }
    }
  }
  if (!options.tickTracePath.empty()) {
    // One row per tick: which ticks were slow, for a plot or a spreadsheet.
    std::string csv = "tick,time_s,cpu_us\n";
    for (std::size_t i = 0; i < result.tickCpuUs.size(); ++i) {
      csv += fmt::format("{},{:.6g},{:.3f}\n", i + 1, static_cast<double>(i + 1) * config.dt,
                         result.tickCpuUs[i]);
    }
    try {
      writeFileAtomically(options.tickTracePath, csv);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("--tick-trace: {}", e.what()));
    }
  }
  const TrialRecord& r = result.record;
  if (options.json) {
    out << toJson(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    return;
  }
  fmt::print(out,
             "{} on {} (experiment {}, {} samples, seed {}): {}\n"
             "  planned cost   {}\n  executed cost  {:.3f} m\n  planning time  {} (cpu {})\n"
             "  arrival time   {}\n  tree nodes     {}\n  ticks          {}\n"
             "  tick cpu       p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us{}\n",
             r.planner, r.scenario, r.experiment, r.samples, r.seed, toString(r.status),
             formatOptional(r.plannedCost, " m"), r.executedCost,
             formatOptional(r.planningTimeS, " s"), formatOptional(r.planningCpuS, " s"),
             formatOptional(r.arrivalTimeS, " s"), r.treeNodes, r.ticks, r.tickCpuP50Us,
             r.tickCpuP99Us, r.tickCpuMaxUs,
             r.minCpuOfRuns > 1 ? fmt::format(" (each tick's least over {} runs)", r.minCpuOfRuns)
                                : std::string());
  if (!r.failureReason.empty()) {
    fmt::print(out, "  failure        {}\n", r.failureReason);
  }
}

void compare(const Registries& registries, const CompareOptions& options, std::ostream& out) {
  // Resolve every scene, planner and parameter before printing anything, so a typo fails at
  // once.
  const std::vector<Scenario> scenarios = resolveScenarios(registries, options.scenarios);
  const std::vector<PlannerSpec> specs = parsePlannerSpecs(options.planners, {});
  for (const PlannerSpec& spec : specs) {
    const PlannerEntry& entry = registries.planners.get(spec.name);
    for (const Scenario& scenario : scenarios) {
      try {
        makePlanner(entry, scenario, options.samples, 1, spec.params);
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("{} on {}: {}", spec.label, scenario.name, e.what()));
      }
    }
  }
  const Experiment experiment = parseExperiment(options.experiment);
  std::size_t sceneWidth = 8;
  for (const std::string& name : options.scenarios) {
    sceneWidth = std::max(sceneWidth, name.size());
  }
  std::size_t plannerWidth = 10;
  for (const PlannerSpec& spec : specs) {
    plannerWidth = std::max(plannerWidth, spec.label.size());
  }
  fmt::print(out,
             "experiment {}, {} samples, seeds 1..{} (costs in m, times in s; means as in "
             "summary.json: executed cost over the trials that reached the goal, planned cost and "
             "planning times over the trials that found a complete path)\n\n",
             options.experiment, options.samples, options.seeds);
  fmt::print(out, "| {:<{}} | {:<{}} | {:>7} | {:>12} | {:>13} | {:>13} | {:>12} | {:>15} |\n",
             "scenario", sceneWidth, "planner", plannerWidth, "reached", "planned cost",
             "executed cost", "planning time", "planning cpu", "tick cpu p99 us");
  fmt::print(out, "|{:-<{}}|{:-<{}}|{:->9}|{:->14}|{:->15}|{:->15}|{:->14}|{:->17}|\n", "",
             sceneWidth + 2, "", plannerWidth + 2, "", "", "", "", "", "");
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    for (const PlannerSpec& spec : specs) {
      const PlannerEntry& planner = registries.planners.get(spec.name);
      // One cell is one summary group: the trials go through the summary code of
      // summary.json, as standalone records (the planner is the configuration).
      std::vector<metrics::SuiteTrial> trials;
      for (std::uint64_t seed = 1; seed <= options.seeds; ++seed) {
        TrialConfig config;
        config.experiment = experiment;
        config.samples = options.samples;
        config.seed = seed;
        config.plannerParams = spec.params;
        config.cpuRuns = options.cpuRuns;
        metrics::SuiteTrial trial;
        trial.record = runTrial(scenarios[s], planner, config).record;
        trials.push_back(std::move(trial));
      }
      const metrics::SuiteSummary summary(std::move(trials), 1);
      const metrics::Group& g = summary.groups().begin()->second;
      const auto mean = [&](const char* metric) {
        const metrics::Summary& m = g.metrics.at(metric);
        return m.n == 0 ? std::string("-") : fmt::format("{:.3f}", m.mean);
      };
      fmt::print(out,
                 "| {:<{}} | {:<{}} | {:>7} | {:>12} | {:>13} | {:>13} | {:>12} | {:>15.1f} |\n",
                 options.scenarios[s], sceneWidth, spec.label, plannerWidth,
                 fmt::format("{}/{}", g.successes, g.trials.size()), mean("planned_cost"),
                 mean("executed_cost"), mean("planning_time_s"), mean("planning_cpu_s"),
                 g.metrics.at("tick_cpu_p99_us").median);
    }
  }
  out << "\ntick cpu p99: the median over trials of each trial's 99th-percentile tick CPU time"
      << (options.cpuRuns > 1 ? fmt::format(" (each tick's least over {} runs)", options.cpuRuns)
                              : std::string())
      << ".\n";
}

void experiment(const Registries& registries, const std::string& suitePath,
                const std::string& outDir, std::size_t jobs, const std::string& shard, bool quiet,
                const std::string& reportScript, bool replays, const TrialOverrides& overrides) {
  experiments::Suite suite = experiments::loadSuiteFile(suitePath, registries);
  // Before the sweep: the records' fingerprints carry both, so a resume notices a change.
  if (!overrides.tickClock.empty()) {
    suite.trial.tickClock = parseTickClock(overrides.tickClock).value();  // CLI11 checked it
  }
  if (overrides.cpuRuns > 0) {
    suite.trial.cpuRuns = overrides.cpuRuns;
    const std::string problem = cpuRunsProblem(trialConfigWith(suite.trial));
    if (!problem.empty()) {
      throw ConfigError(fmt::format("--cpu-runs: {}: {}", suitePath, problem));
    }
  }
  if (overrides.repetitions > 0) {
    // A repetition's seed depends on the suite's seed and the trial's key, not on how many
    // repetitions there are: a resume with more grows the sweep, one with fewer is refused
    // (its extra records are not in the matrix).
    suite.repetitions = static_cast<int>(overrides.repetitions);
    if (const std::string problem = experiments::matrixSizeProblem(suite); !problem.empty()) {
      throw ConfigError(fmt::format("--repetitions: {}: {}", suitePath, problem));
    }
  }
  experiments::RunOptions options;
  options.reportScript = reportScript;
  options.writeReplays = replays;
  options.jobs = jobs;
  options.shard = experiments::parseShard(shard);
  options.progress = quiet ? nullptr : &std::cerr;
  const experiments::RunStats stats = experiments::runSuite(suite, registries, outDir, options);
  fmt::print(
      "suite {}: {} trials in this shard, {} already done, {} run now, {} errors; "
      "results in {}\n",
      suite.name, stats.matrix, stats.skipped, stats.ran, stats.errors, outDir);
}

void emitSlurm(const Registries& registries, const std::string& suitePath,
               const std::string& outDir, std::size_t shards, std::size_t cpusPerTask,
               const std::vector<std::string>& plugins, std::ostream& out) {
  namespace fs = std::filesystem;
  // Loading the suite here catches its errors before anything is queued.
  const experiments::Suite suite = experiments::loadSuiteFile(suitePath, registries);
  const std::size_t trials = experiments::expandMatrix(suite).size();
  if (shards == 0) {
    shards = std::max<std::size_t>(1, std::min<std::size_t>(8, trials));
  } else if (shards > trials) {
    throw ConfigError(fmt::format("--shards: {} shards for {} trials; at most one shard per trial",
                                  shards, trials));
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    throw ConfigError("--emit: cannot find the rtplan executable (/proc/self/exe)");
  }
  const auto absolute = [](const std::string& path) {
    return fs::absolute(path).lexically_normal().string();
  };
  experiments::SlurmSweep sweep;
  sweep.rtplan = self.string();
  sweep.suite = absolute(suitePath);
  sweep.outDir = absolute(outDir);
  sweep.suiteName = suite.name;
  sweep.shards = shards;
  sweep.cpusPerTask = cpusPerTask;
  for (const std::string& plugin : plugins) {
    sweep.plugins.push_back(absolute(plugin));
  }
  for (const std::string& path : experiments::writeSlurmScripts(sweep)) {
    fmt::print(out, "wrote {}\n", path);
  }
  fmt::print(
      out, "suite {}: {} trials in {} shards; submit with: bash {}\n", suite.name, trials, shards,
      experiments::shellQuote((fs::path(sweep.outDir) / experiments::kSlurmSubmitFile).string()));
}

void merge(const std::vector<std::string>& dirs, const std::string& outDir,
           const std::string& reportScript) {
  experiments::RunOptions options;
  options.reportScript = reportScript;
  options.progress = &std::cerr;
  const std::size_t n = experiments::mergeShards(dirs, outDir, options);
  fmt::print("merged {} trials from {} directories into {}\n", n, dirs.size(), outDir);
}

int diff(const std::string& before, const std::string& after,
         const std::vector<std::string>& ignoredFields, std::ostream& out) {
  experiments::RecordsDiffOptions options;
  options.ignoredFields = ignoredFields;
  const experiments::RecordsDiff d = experiments::diffRecords(before, after, options);
  fmt::print(out, "{}: {} records; {}: {} records\n", before, d.before, after, d.after);
  fmt::print(out,
             "{} trials identical, {} differ, {} only in the first file, {} only in the second "
             "(CPU-time fields aside{})\n",
             d.identical, d.differing, d.onlyBefore.size(), d.onlyAfter.size(),
             ignoredFields.empty() ? "" : fmt::format(", and {}", fmt::join(ignoredFields, ", ")));
  for (const experiments::TrialDifference& trial : d.shown) {
    fmt::print(out, "differs: {} ({} fields)\n", trial.trial, trial.fieldsDiffering);
    for (const experiments::FieldDifference& field : trial.fields) {
      fmt::print(out, "  {}: {} -> {}\n", field.pointer, field.before, field.after);
    }
  }
  if (d.differing > d.shown.size()) {
    fmt::print(out, "... and {} more that differ\n", d.differing - d.shown.size());
  }
  constexpr std::size_t kKeysShown = 10;
  const auto listKeys = [&](const std::vector<std::string>& keys, const std::string& where) {
    for (std::size_t i = 0; i < keys.size() && i < kKeysShown; ++i) {
      fmt::print(out, "only in {}: {}\n", where, keys[i]);
    }
    if (keys.size() > kKeysShown) {
      fmt::print(out, "... and {} more only in {}\n", keys.size() - kKeysShown, where);
    }
  };
  listKeys(d.onlyBefore, before);
  listKeys(d.onlyAfter, after);
  return d.same() ? 0 : 1;
}

}  // namespace rtplan::cli
