// rtplan: list plugins, describe them, run one trial, compare planners, run suites, time them.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_command.hpp"
#include "commands.hpp"
#include "data_dir.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/plugin.hpp"
#include "rtplan/framework/plugin_loader.hpp"

namespace {

int fail(const std::string& message) {
  // One line whatever the message quotes (a parser's "last read" may hold a raw newline).
  std::string line;
  for (const char c : message) {
    line += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : std::string(1, c);
  }
  std::cerr << "rtplan: error: " << line << '\n';
  return 2;
}

/// Whole unsigned 64-bit integers only: CLI11 would take "-1" as 2^64 - 1 and saturate
/// anything larger than 2^64 - 1.
const CLI::Validator kUnsigned64(
    [](const std::string& text) -> std::string {
      std::uint64_t value = 0;
      const char* end = text.data() + text.size();
      const auto parsed = std::from_chars(text.data(), end, value);
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
          parsed.ec != std::errc() || parsed.ptr != end) {
        return fmt::format("expected an integer in [0, 18446744073709551615], got '{}'", text);
      }
      return {};
    },
    "UINT");

/// A finite number: "nan", "inf" and overflowing literals such as 1e999 are errors (NaN passes
/// every range check, as all its comparisons are false).
const CLI::Validator kFinite(
    [](const std::string& text) -> std::string {
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
          !std::isfinite(value)) {
        return fmt::format("expected a finite number, got '{}'", text);
      }
      return {};
    },
    "NUMBER");

std::string versionText() {
  const std::filesystem::path data = rtplan::cli::dataDir();
  std::error_code ec;
  const std::filesystem::path plugins = rtplan::cli::defaultPluginDir();
  const bool pluginsFound = !plugins.empty() && std::filesystem::is_directory(plugins, ec);
  return fmt::format("rtplan {} (plugin ABI version {}; default plugins {}{}; data {}{})",
                     RTPLAN_VERSION_STRING, rtplan::kPluginAbiVersion,
                     plugins.empty() ? "off" : plugins.string(),
                     plugins.empty() || pluginsFound ? "" : ", not found", data.string(),
                     std::filesystem::is_directory(data, ec) ? "" : ", not found");
}

/// The default plugin folder first, then RTPLAN_PLUGIN_PATH, then every --plugin, then the plugins
/// the suite names: a name defined twice is an error whichever two of them define it.
void loadPlugins(rtplan::PluginLoader& loader, const std::vector<std::string>& plugins,
                 const std::string& suitePath) {
  const std::filesystem::path defaults = rtplan::cli::defaultPluginDir();
  std::error_code ec;
  if (!defaults.empty() && std::filesystem::is_directory(defaults, ec)) {
    try {
      loader.loadSearchPath(defaults.string());
    } catch (const rtplan::ConfigError& e) {
      throw rtplan::ConfigError(
          fmt::format("default plugins ({}): {}", defaults.string(), e.what()));
    }
  }
  const char* searchPath = std::getenv("RTPLAN_PLUGIN_PATH");
  if (searchPath != nullptr) {
    try {
      loader.loadSearchPath(searchPath);
    } catch (const rtplan::ConfigError& e) {
      throw rtplan::ConfigError(fmt::format("RTPLAN_PLUGIN_PATH: {}", e.what()));
    }
  }
  for (const std::string& plugin : plugins) {
    loader.load(plugin);
  }
  if (!suitePath.empty()) {
    for (const std::string& plugin : rtplan::experiments::readSuitePlugins(suitePath)) {
      try {
        loader.load(plugin);
      } catch (const rtplan::ConfigError& e) {
        throw rtplan::ConfigError(fmt::format("{}: /plugins: {}", suitePath, e.what()));
      }
    }
  }
}

/// The command line itself: parse, then run the chosen command. main() catches what escapes.
int runCommandLine(int argc, char** argv) {
  using rtplan::cli::CompareOptions;
  using rtplan::cli::RunOptions;

  CLI::App app{"rtplan: benchmark real-time sampling-based motion planners in 2-D worlds"};
  app.require_subcommand(1);
  // Global options may also follow the subcommand ("rtplan run --plugin x.so ...").
  app.fallthrough();
  app.set_version_flag("--version", versionText);
  std::vector<std::string> plugins;
  const auto addPluginOption = [&plugins](CLI::App& command) {
    command
        .add_option(
            "--plugin", plugins,
            "load a plugin library (repeatable; also RTPLAN_PLUGIN_PATH, docs/packaging.md)")
        ->type_name("LIB");
  };
  addPluginOption(app);
  // The options that run, compare and bench share, with one set of checks.
  const auto addSamplesOption = [](CLI::App& command, auto& samples, const std::string& help) {
    command.add_option("--samples", samples, help)
        ->check(kUnsigned64)
        ->check(CLI::Range(1, 10000000));
  };
  const auto addTickOptions = [](CLI::App& command, auto& iterationsPerTick, auto& dt) {
    command.add_option("--n-e", iterationsPerTick, "planner iterations per tick (N_e)")
        ->check(CLI::Range(1, 1000000));
    command.add_option("--dt", dt, "tick length [s]")->check(kFinite)->check(CLI::Range(1e-4, 1.0));
  };

  app.add_subcommand("list", "list the registered planners and scenarios");

  std::string describeName;
  auto* describeCmd = app.add_subcommand(
      "describe", "print a planner's or scenario's parameters, or describe a map or scenario file");
  describeCmd
      ->add_option("name", describeName,
                   "planner or scenario name, a ROS map_server map (.yaml: prints a scenario "
                   "template on it) or a scenario file (.json)")
      ->required();

  RunOptions run;
  auto* runCmd = app.add_subcommand("run", "run one trial and print its record");
  runCmd->add_option("--scenario", run.scenario, "built-in scenario name or scenario file")
      ->required();
  runCmd
      ->add_option("--planner", run.planner,
                   "planner, or planner:key=value,key=value as compare and bench take it (see "
                   "'rtplan list')")
      ->required();
  addSamplesOption(*runCmd, run.samples, "sample budget");
  runCmd->add_option("--seed", run.seed, "trial seed")->check(kUnsigned64);
  runCmd->add_option("--experiment", run.experiment, "1, 2 or 3")->check(CLI::Range(1, 3));
  runCmd->add_option("--set", run.plannerSets, "planner parameter key=value (repeatable)");
  runCmd->add_option("--scenario-set", run.scenarioSets,
                     "generator parameter key=value (repeatable)");
  addTickOptions(*runCmd, run.iterationsPerTick, run.dt);
  runCmd->add_option("--time-limit", run.timeLimitS, "simulated time limit [s]")
      ->check(kFinite)
      ->check(CLI::Range(1e-3, 1e6));
  runCmd
      ->add_option("--tick-budget-us", run.tickBudgetUs,
                   "real-time mode: wall-clock planning budget per tick [us]")
      ->check(kFinite)
      ->check(CLI::Range(1.0, 1e7));
  runCmd
      ->add_option("--tick-clock", run.tickClock,
                   "clock of the CPU-time fields: thread_cpu (default; unaffected by load) or "
                   "monotonic (cheaper to read; counts waits for a core)")
      ->check(CLI::IsMember({"thread_cpu", "monotonic"}));
  runCmd
      ->add_option("--wall-clock-cap-s", run.wallClockCapS,
                   "end the trial as timeout after this much wall-clock time (not reproducible)")
      ->check(kFinite)
      ->check(CLI::Range(0.0, 1e7));
  runCmd
      ->add_option("--cpu-runs", run.cpuRuns,
                   "run the trial N times and keep the least CPU times (each tick's least for "
                   "the tick percentiles); the runs' records must agree otherwise (docs/cli.md)")
      ->check(CLI::Range(1, 1000));
  runCmd->add_flag("--json", run.json, "print the trial record as one JSON object");
  runCmd->add_option("--svg", run.svgPath, "draw the trial to this SVG file");
  runCmd->add_option("--replay", run.replayPath,
                     "write the trial's replay, one self-contained HTML page (docs/replay.md)");
  runCmd->add_option("--png", run.pngPath,
                     "draw the trial to this PNG file too (the SVG rendered by librsvg)");
  runCmd->add_option("--tick-trace", run.tickTracePath,
                     "write each tick's planner CPU time to this CSV file (tick,time_s,cpu_us)");

  CompareOptions compare;
  auto* compareCmd =
      app.add_subcommand("compare", "run planners on scenarios and print a comparison table");
  compareCmd->add_option("--scenarios", compare.scenarios, "scenario names")->delimiter(',');
  compareCmd->add_option("--planners", compare.planners, "planner names")->delimiter(',');
  // As bench takes them: one per flag, so that a planner's parameters may hold commas.
  std::vector<std::string> comparePlanners;
  std::vector<std::string> compareScenarios;
  compareCmd->add_option("--planner", comparePlanners,
                         "planner, or planner:key=value,key=value (repeatable; with --planners: "
                         "after them)");
  compareCmd->add_option("--scenario", compareScenarios,
                         "scenario name or file (repeatable; with --scenarios: after them)");
  addSamplesOption(*compareCmd, compare.samples, "sample budget");
  compareCmd->add_option("--experiment", compare.experiment, "1, 2 or 3")->check(CLI::Range(1, 3));
  compareCmd->add_option("--seeds", compare.seeds, "trials per cell (seeds 1..N)")
      ->check(kUnsigned64)
      ->check(CLI::Range(1, 100000));
  compareCmd
      ->add_option("--cpu-runs", compare.cpuRuns,
                   "run each trial N times and keep the least CPU times (as run --cpu-runs)")
      ->check(CLI::Range(1, 1000));

  rtplan::cli::BenchOptions bench;
  auto* benchCmd = app.add_subcommand(
      "bench",
      "time planners with Google Benchmark: set-up, one iteration, one tick, expansion and "
      "steady state apart (docs/benchmarks.md); Google Benchmark's --benchmark_* flags pass "
      "through");
  benchCmd
      ->add_option("--planner", bench.planners,
                   "planner, or planner:key=value,key=value (repeatable; see 'rtplan list')")
      ->required();
  benchCmd->add_option("--scenario", bench.scenarios, "scenario name or file (repeatable)")
      ->required();
  addSamplesOption(*benchCmd, bench.samples, "sample budget (repeatable; default 4500)");
  benchCmd
      ->add_option("--experiment", bench.experiment,
                   "experiment of the tick cases, 1, 2 or 3 (default: 3 for real-time planners, "
                   "1 for the others)")
      ->check(CLI::Range(1, 3));
  benchCmd->add_option("--set", bench.plannerSets,
                       "parameter key=value for every planner (repeatable)");
  benchCmd
      ->add_option("--benchmarks", bench.families,
                   "the families to run: setup, iterate, tick (comma-separated; default all)")
      ->delimiter(',');
  benchCmd->add_option("--seed", bench.seed, "first trial seed of every case")->check(kUnsigned64);
  addTickOptions(*benchCmd, bench.iterationsPerTick, bench.dt);
  // Google Benchmark's flags stay with the command (which checks them) instead of falling
  // through to the global options, so the global --plugin is repeated here.
  benchCmd->allow_extras()->fallthrough(false);
  addPluginOption(*benchCmd);

  std::string suitePath;
  std::string outDir;
  std::size_t jobs = std::max(1U, std::thread::hardware_concurrency());
  std::string shard = "0/1";
  bool quiet = false;
  auto* experimentCmd = app.add_subcommand(
      "experiment",
      "run an experiment suite: trials.jsonl, trials.csv, summary.json, OMPL logs, report");
  experimentCmd->add_option("suite", suitePath, "suite file (docs/experiment-suites.md)")
      ->required();
  experimentCmd->add_option("--out", outDir, "output directory (resumed if it exists)")->required();
  experimentCmd->add_option("--jobs", jobs, "parallel trials (default: all cores)")
      ->check(kUnsigned64)
      ->check(CLI::Range(1, 1024));
  experimentCmd->add_option("--shard", shard, "run only shard I of N (0-based), e.g. 3/16");
  experimentCmd->add_flag("--quiet", quiet, "no progress bar");
  bool noReplays = false;
  experimentCmd->add_flag("--no-replays", noReplays,
                          "write no replay pages (replays/: failed trials and one success per "
                          "group, docs/reports.md)");
  rtplan::cli::TrialOverrides experimentOverrides;
  experimentCmd
      ->add_option("--tick-clock", experimentOverrides.tickClock,
                   "override the suite's trial.tick_clock: thread_cpu or monotonic")
      ->check(CLI::IsMember({"thread_cpu", "monotonic"}));
  experimentCmd
      ->add_option("--cpu-runs", experimentOverrides.cpuRuns,
                   "override the suite's trial.cpu_runs: run each trial N times and keep the "
                   "least CPU times (docs/trial-record.md)")
      ->check(CLI::Range(1, 1000));
  experimentCmd
      ->add_option("--repetitions", experimentOverrides.repetitions,
                   "override the suite's repetitions (a resume with more adds repetitions; the "
                   "first ones keep their seeds)")
      ->check(CLI::Range(1, 1000000));
  std::string emit;
  std::size_t emitShards = 0;
  experimentCmd
      ->add_option("--emit", emit,
                   "write a cluster job script instead of running (slurm: a job array into "
                   "--out, docs/cluster.md)")
      ->check(CLI::IsMember({"slurm"}));
  auto* shardsOption =
      experimentCmd
          ->add_option("--shards", emitShards, "with --emit: the number of shards (array tasks)")
          ->check(CLI::Range(1, 100000));

  std::vector<std::string> mergeInputs;
  std::string mergeOut;
  auto* mergeCmd = app.add_subcommand("merge", "combine shard outputs into one directory");
  mergeCmd->add_option("--out", mergeOut, "output directory")->required();
  mergeCmd->add_option("dirs", mergeInputs, "shard output directories")->required();

  std::string diffBefore;
  std::string diffAfter;
  std::vector<std::string> diffIgnored;
  auto* diffCmd = app.add_subcommand(
      "diff",
      "compare the trials of two record files (trials.jsonl, or rtplan run --json lines), "
      "CPU-time fields aside: exit 0 the same, 1 different (docs/cli.md)");
  diffCmd->add_option("before", diffBefore, "records before the change")->required();
  diffCmd->add_option("after", diffAfter, "records after it")->required();
  diffCmd->add_option("--ignore", diffIgnored,
                      "also leave out this top-level field (repeatable), e.g. planner_version");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }

  int exitCode = 0;  // diff and bench may end with 1 (docs/cli.md, "Exit codes")
  try {
    rtplan::Registries registries = rtplan::makeBuiltinRegistries();
    rtplan::PluginLoader loader(registries);
    if (!mergeCmd->parsed() && !diffCmd->parsed()) {  // merge and diff read records only
      loadPlugins(loader, plugins, experimentCmd->parsed() ? suitePath : std::string());
    }
    // The renderer ships in share/rtplan; the runner is told where, nothing is compiled in.
    const std::string reportScript = (rtplan::cli::dataDir() / "scripts" / "report.py").string();
    if (app.got_subcommand("list")) {
      rtplan::cli::listPlugins(registries, loader.plugins(), std::cout);
    } else if (describeCmd->parsed()) {
      rtplan::cli::describe(registries, describeName, std::cout);
    } else if (runCmd->parsed()) {
      rtplan::cli::run(registries, run, std::cout);
    } else if (compareCmd->parsed()) {
      // --planner and --scenario add to --planners and --scenarios, or replace the defaults.
      const auto merge = [&](const char* listFlag, std::vector<std::string>& list,
                             const std::vector<std::string>& more) {
        if (!more.empty() && compareCmd->count(listFlag) == 0) {
          list.clear();
        }
        list.insert(list.end(), more.begin(), more.end());
      };
      merge("--planners", compare.planners, comparePlanners);
      merge("--scenarios", compare.scenarios, compareScenarios);
      rtplan::cli::compare(registries, compare, std::cout);
    } else if (experimentCmd->parsed() && !emit.empty()) {
      if (experimentCmd->count("--shard") != 0) {
        throw rtplan::ConfigError("--emit writes a script for every shard; drop --shard");
      }
      if (!experimentOverrides.tickClock.empty()) {  // every shard must measure alike
        throw rtplan::ConfigError(
            "--tick-clock does not reach the shards of --emit; set trial.tick_clock in the suite");
      }
      if (experimentOverrides.cpuRuns > 0) {
        throw rtplan::ConfigError(
            "--cpu-runs does not reach the shards of --emit; set trial.cpu_runs in the suite");
      }
      if (experimentOverrides.repetitions > 0) {
        throw rtplan::ConfigError(
            "--repetitions does not reach the shards of --emit; set repetitions in the suite");
      }
      rtplan::cli::emitSlurm(registries, suitePath, outDir, emitShards,
                             experimentCmd->count("--jobs") != 0 ? jobs : 1, plugins, std::cout);
    } else if (experimentCmd->parsed()) {
      if (shardsOption->count() != 0) {
        throw rtplan::ConfigError("--shards goes with --emit; to run one shard use --shard I/N");
      }
      rtplan::cli::experiment(registries, suitePath, outDir, jobs, shard, quiet, reportScript,
                              !noReplays, experimentOverrides);
    } else if (mergeCmd->parsed()) {
      rtplan::cli::merge(mergeInputs, mergeOut, reportScript);
    } else if (diffCmd->parsed()) {
      exitCode = rtplan::cli::diff(diffBefore, diffAfter, diffIgnored, std::cout);
    } else if (benchCmd->parsed()) {
      bench.benchmarkFlags = benchCmd->remaining();
      exitCode = rtplan::cli::bench(registries, bench);
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  // A result that did not reach its destination (a full disk behind a redirection) is a
  // failure, not "done".
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    return fail("cannot write the standard output");
  }
  return exitCode;
}

}  // namespace

int main(int argc, char** argv) {
  // The commands' own errors are caught in runCommandLine. This catches what is thrown outside
  // that handler, which would otherwise end in std::terminate (an abort, not one line and exit
  // 2): building the command line (CLI11's ConstructionError, std::bad_alloc) and anything other
  // than a ParseError thrown inside parse (the --version text is built there).
  try {
    return runCommandLine(argc, argv);
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("unknown internal error");
  }
}
