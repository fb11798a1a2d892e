#include "bench_command.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "commands.hpp"
#include "rtplan/bench/planner_benchmarks.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::cli {
namespace {

struct PlannerSpec {
  std::string name;
  ParamOverrides params;
  std::string label;  ///< NAME, or NAME:key=value,... with the keys in order
};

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

/// Builds one case and checks it as a trial would: the planner's parameters on this scene, and
/// for the tick cases the experiment (a trial set-up, planner included).
bench::PlannerBenchCase makeCase(const Registries& registries, const PlannerSpec& spec,
                                 const Scenario& scenario, std::size_t samples,
                                 const BenchOptions& options) {
  bench::PlannerBenchCase c{spec.label, registries.planners.get(spec.name), scenario, {}};
  c.trial.samples = samples;
  c.trial.seed = options.seed;
  c.trial.iterationsPerTick = options.iterationsPerTick;
  c.trial.dt = options.dt;
  c.trial.plannerParams = spec.params;
  const int experiment = options.experiment != 0           ? options.experiment
                         : c.planner.capabilities.realTime ? 3
                                                           : 1;
  c.trial.experiment = parseExperiment(experiment);
  const std::string where =
      fmt::format("{} on {} at {} samples", spec.label, scenario.name, samples);
  try {
    makePlanner(c.planner, scenario, samples, options.seed, spec.params);  // its factory's checks
    if (std::find(options.families.begin(), options.families.end(), "tick") !=
        options.families.end()) {
      const TrialSimulation check(scenario, c.planner, c.trial);
    }
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", where, e.what()));
  }
  return c;
}

}  // namespace

int bench(const Registries& registries, const BenchOptions& options) {
  for (const std::string& family : options.families) {
    const auto& known = bench::familyNames();
    if (std::find(known.begin(), known.end(), family) == known.end()) {
      throw ConfigError(
          fmt::format("--benchmarks: unknown family '{}' (setup, iterate, tick)", family));
    }
  }
  for (const std::string& flag : options.benchmarkFlags) {
    if (flag.rfind("--benchmark_", 0) != 0) {
      throw ConfigError(fmt::format(
          "bench: unknown option '{}' (Google Benchmark's flags start with --benchmark_)", flag));
    }
  }
  std::vector<PlannerSpec> specs;
  for (const std::string& text : options.planners) {
    specs.push_back(parsePlannerSpec(text, options.plannerSets));
  }
  std::vector<Scenario> scenarios;
  for (const std::string& name : options.scenarios) {
    scenarios.push_back(environments::resolveScenario(registries.environments, name));
  }
  // Two equal cases would get one name.
  for (std::size_t i = 0; i < specs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (specs[i].label == specs[j].label) {
        throw ConfigError(fmt::format("--planner: '{}' is given twice", specs[i].label));
      }
    }
  }
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (scenarios[i].name == scenarios[j].name) {
        throw ConfigError(fmt::format("--scenario: '{}' is given twice", scenarios[i].name));
      }
    }
  }
  std::vector<std::size_t> budgets = options.samples;
  std::sort(budgets.begin(), budgets.end());
  if (std::adjacent_find(budgets.begin(), budgets.end()) != budgets.end()) {
    throw ConfigError("--samples: a sample budget is given twice");
  }
  std::vector<bench::PlannerBenchCase> cases;  // every case checked before any runs
  for (const PlannerSpec& spec : specs) {
    for (const Scenario& scenario : scenarios) {
      for (const std::size_t samples : options.samples) {
        cases.push_back(makeCase(registries, spec, scenario, samples, options));
      }
    }
  }
  for (const bench::PlannerBenchCase& c : cases) {
    bench::registerPlannerBenchmarks(c, options.families);
  }

  // Google Benchmark parses its own flags from an argv of its own.
  std::vector<std::string> args{"rtplan bench"};
  args.insert(args.end(), options.benchmarkFlags.begin(), options.benchmarkFlags.end());
  std::vector<char*> argv;
  argv.reserve(args.size());
  for (std::string& arg : args) {
    argv.push_back(arg.data());
  }
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (argc > 1) {
    throw ConfigError(fmt::format("bench: Google Benchmark does not know '{}'", argv[1]));
  }
  std::fflush(stdout);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (bench::failedCases() != 0) {
    std::cerr << fmt::format(
        "rtplan: error: {} benchmark case(s) ended with an error (ERROR "
        "OCCURRED above)\n",
        bench::failedCases());
    return 1;
  }
  return 0;
}

}  // namespace rtplan::cli
