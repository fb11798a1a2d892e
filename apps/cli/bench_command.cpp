#include "bench_command.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>  // mkstemp
#include <filesystem>
#include <iostream>
#include <regex>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>  // close

#include "bench_growth.hpp"
#include "commands.hpp"
#include "rtplan/bench/planner_benchmarks.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::cli {
namespace {

/// Builds one case and checks it as a trial would: the planner's set-up on this scene with these
/// parameters, as a whole trial's set-up (experiment included) when the tick cases run.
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
    if (std::find(options.families.begin(), options.families.end(), "tick") !=
        options.families.end()) {
      const TrialSimulation check(scenario, c.planner, c.trial);  // sets the planner up too
    } else {
      makePlanner(c.planner, scenario, samples, options.seed, spec.params);
    }
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", where, e.what()));
  }
  return c;
}

/// --benchmark_out=FILE, written through rtplan's checked, atomic file writer: Google
/// Benchmark writes into a temporary file (it does not check its writes), which is read back,
/// checked (a JSON file must parse) and then written to FILE.
class BenchmarkOutput {
 public:
  /// Takes --benchmark_out=FILE out of `flags` and puts the temporary file in its place.
  explicit BenchmarkOutput(std::vector<std::string>& flags) {
    const std::string outFlag = "--benchmark_out=";
    const std::string formatFlag = "--benchmark_out_format=";
    std::string* out = nullptr;
    for (std::string& flag : flags) {
      if (flag.rfind(formatFlag, 0) == 0) {
        json_ = flag.substr(formatFlag.size()) == "json";
      } else if (flag.rfind(outFlag, 0) == 0) {
        if (out != nullptr) {
          throw ConfigError("--benchmark_out is given twice");
        }
        out = &flag;
        target_ = flag.substr(outFlag.size());
      }
    }
    if (out == nullptr) {
      return;
    }
    // Fail before the run, not after it.
    const std::filesystem::path folder = std::filesystem::path(target_).parent_path().empty()
                                             ? std::filesystem::path(".")
                                             : std::filesystem::path(target_).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
      throw ConfigError(
          fmt::format("--benchmark_out: {}: no such folder '{}'", target_, folder.string()));
    }
    temporary_ = makeTemporaryFile();
    *out = outFlag + temporary_;
  }
  ~BenchmarkOutput() {
    if (!temporary_.empty()) {
      std::error_code ec;
      std::filesystem::remove(temporary_, ec);
    }
  }
  BenchmarkOutput(const BenchmarkOutput&) = delete;
  BenchmarkOutput& operator=(const BenchmarkOutput&) = delete;

  /// Google Benchmark writes a value that is not finite as NaN, Infinity or -Infinity (the
  /// coefficient of variation of a counter whose mean is 0, with --benchmark_repetitions),
  /// which is not JSON. For the completeness check only, such values read as null; the file
  /// is copied as Google Benchmark wrote it.
  static std::string withoutNonFinite(const std::string& content) {
    static const std::regex kNonFinite(R"((:\s*)-?(NaN|Infinity)(\s*[,}\]]))");
    return std::regex_replace(content, kNonFinite, "$1null$3");
  }

  /// A new, empty file of ours (mkstemp: created exclusively, mode 0600), so that no other
  /// user's file or link can stand at the name Google Benchmark then opens.
  static std::string makeTemporaryFile() {
    std::string name = (std::filesystem::temp_directory_path() / "rtplan-bench-XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
      throw ConfigError(fmt::format("--benchmark_out: cannot create a temporary file in {}",
                                    std::filesystem::temp_directory_path().string()));
    }
    ::close(fd);
    return name;
  }

  /// After the run: the checked copy to FILE.
  void finish() const {
    if (target_.empty()) {
      return;
    }
    std::string content;
    try {
      content = readRegularFile(temporary_, "Google Benchmark's output");
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("--benchmark_out: {}: {}", target_, e.what()));
    }
    const bool complete = json_ ? nlohmann::json::accept(withoutNonFinite(content))
                                : !content.empty() && content.back() == '\n';
    if (!complete) {
      throw ConfigError(fmt::format(
          "--benchmark_out: {}: Google Benchmark's output is incomplete (a full disk in {}?)",
          target_, std::filesystem::temp_directory_path().string()));
    }
    writeFileAtomically(target_, content);
  }

 private:
  std::string target_;
  std::string temporary_;
  bool json_ = true;  // Google Benchmark's default --benchmark_out_format
};

}  // namespace

int bench(const Registries& registries, const BenchOptions& options) {
  for (const std::string& family : options.families) {
    const auto& known = bench::familyNames();
    if (std::find(known.begin(), known.end(), family) == known.end()) {
      throw ConfigError(
          fmt::format("--benchmarks: unknown family '{}' ({})", family, fmt::join(known, ", ")));
    }
  }
  // Google Benchmark answers a bad value of these with its usage text and exit code 0.
  const std::vector<std::pair<std::string, std::vector<std::string>>> choices = {
      {"--benchmark_format", {"console", "json", "csv"}},
      {"--benchmark_out_format", {"console", "json", "csv"}},
      {"--benchmark_time_unit", {"ns", "us", "ms", "s"}}};
  for (const std::string& flag : options.benchmarkFlags) {
    if (flag.rfind("--benchmark_", 0) != 0) {
      throw ConfigError(fmt::format(
          "bench: unknown option '{}' (Google Benchmark's flags start with --benchmark_)", flag));
    }
    for (const auto& [name, values] : choices) {
      if (flag.rfind(name + "=", 0) == 0) {
        const std::string value = flag.substr(name.size() + 1);
        if (std::find(values.begin(), values.end(), value) == values.end()) {
          throw ConfigError(
              fmt::format("{}: '{}' is not one of {}", name, value, fmt::join(values, ", ")));
        }
      }
    }
  }
  const std::vector<PlannerSpec> specs = parsePlannerSpecs(options.planners, options.plannerSets);
  const std::vector<Scenario> scenarios = resolveScenarios(registries, options.scenarios);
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
  std::vector<std::string> flags = options.benchmarkFlags;
  const BenchmarkOutput output(flags);
  std::vector<std::string> args{"rtplan bench"};
  args.insert(args.end(), flags.begin(), flags.end());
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
  GrowthCollector collector;  // shows what the default display reporter would
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  output.finish();
  // The growth table follows the console table only: JSON or CSV on stdout stays parseable.
  const bool console = std::none_of(flags.begin(), flags.end(), [](const std::string& flag) {
    return flag.rfind("--benchmark_format=", 0) == 0 && flag != "--benchmark_format=console";
  });
  if (console) {
    for (const std::string& line : growthLines(collector.values())) {
      std::cout << line << '\n';
    }
    std::cout.flush();
  }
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
