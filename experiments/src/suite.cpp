#include "rtplan/experiments/suite.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/experiments/claims.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/framework/json_document.hpp"

namespace rtplan::experiments {
using Json = nlohmann::json;
namespace {

/// Field access with errors of the form "<source>: <pointer>: <problem>".
class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw ConfigError(fmt::format("{}: {}: {}", source_, pointer.empty() ? "/" : pointer, problem));
  }

  void keys(const Json& object, const std::string& pointer,
            const std::vector<std::string>& allowed) const {
    if (!object.is_object()) {
      fail(pointer, fmt::format("expected an object, found {}", object.type_name()));
    }
    for (const auto& item : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
        fail(pointer + "/" + item.key(),
             fmt::format("unknown key; allowed: {}", fmt::join(allowed, ", ")));
      }
    }
  }

  const Json& required(const Json& object, const std::string& pointer,
                       const std::string& key) const {
    if (!object.contains(key)) {
      fail(pointer + "/" + key, "missing");
    }
    return object.at(key);
  }

  std::string string(const Json& value, const std::string& pointer) const {
    if (!value.is_string()) {
      fail(pointer, fmt::format("expected a string, found {}", value.type_name()));
    }
    return value.get<std::string>();
  }

  double number(const Json& value, const std::string& pointer, double min, double max) const {
    if (!value.is_number()) {
      fail(pointer, fmt::format("expected a number, found {}", value.type_name()));
    }
    const double x = value.get<double>();
    if (!std::isfinite(x) || x < min || x > max) {
      fail(pointer, fmt::format("must be a finite number in [{}, {}], got {}", min, max, x));
    }
    return x;
  }

  std::int64_t integer(const Json& value, const std::string& pointer, std::int64_t min,
                       std::int64_t max) const {
    if (!value.is_number_integer()) {
      fail(pointer,
           fmt::format("expected an integer, found {}",
                       value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
    }
    if (value.is_number_unsigned() &&
        value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
      fail(pointer,
           fmt::format("must be in [{}, {}], got {}", min, max,
                       value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
    }
    const auto x = value.get<std::int64_t>();
    if (x < min || x > max) {
      fail(pointer, fmt::format("must be in [{}, {}], got {}", min, max, x));
    }
    return x;
  }

  const Json& array(const Json& value, const std::string& pointer, bool nonEmpty) const {
    if (!value.is_array()) {
      fail(pointer, fmt::format("expected an array, found {}", value.type_name()));
    }
    if (nonEmpty && value.empty()) {
      fail(pointer, "must not be empty");
    }
    return value;
  }

  std::vector<int> experiments(const Json& value, const std::string& pointer) const {
    std::vector<int> out;
    for (const std::int64_t x : distinctIntegers(value, pointer, 1, 3)) {
      out.push_back(static_cast<int>(x));
    }
    return out;
  }

  std::vector<std::size_t> samples(const Json& value, const std::string& pointer) const {
    std::vector<std::size_t> out;
    for (const std::int64_t x : distinctIntegers(value, pointer, 1, 10000000)) {
      out.push_back(static_cast<std::size_t>(x));
    }
    return out;
  }

 private:
  /// A non-empty list without repeats: a value given twice would run, and count, its trials
  /// twice.
  std::vector<std::int64_t> distinctIntegers(const Json& value, const std::string& pointer,
                                             std::int64_t min, std::int64_t max) const {
    std::vector<std::int64_t> out;
    const Json& list = array(value, pointer, true);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string itemPointer = fmt::format("{}/{}", pointer, i);
      const std::int64_t x = integer(list[i], itemPointer, min, max);
      if (std::find(out.begin(), out.end(), x) != out.end()) {
        fail(itemPointer, fmt::format("{} is listed twice", x));
      }
      out.push_back(x);
    }
    return out;
  }

 public:
 private:
  std::string source_;
};

std::string paramText(const Reader& in, const Json& value, const std::string& pointer) {
  if (value.is_string()) {
    return value.get<std::string>();
  }
  if (value.is_boolean()) {
    return value.get<bool>() ? "true" : "false";
  }
  if (value.is_number_integer()) {
    return std::to_string(value.get<std::int64_t>());
  }
  if (value.is_number()) {
    return fmt::format("{}", value.get<double>());
  }
  in.fail(pointer,
          fmt::format("expected a string, number or boolean, found {}", value.type_name()));
}

/// "plugins": library paths, relative ones resolved against the suite's folder.
std::vector<std::string> pluginPaths(const Reader& in, const Json& doc,
                                     const std::string& baseDir) {
  std::vector<std::string> paths;
  if (!doc.is_object() || !doc.contains("plugins")) {
    return paths;
  }
  const Json& list = in.array(doc["plugins"], "/plugins", false);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = in.string(list[i], fmt::format("/plugins/{}", i));
    paths.push_back(std::filesystem::path(path).is_absolute()
                        ? path
                        : (std::filesystem::path(baseDir) / path).lexically_normal().string());
  }
  return paths;
}

/// Duplicate keys, malformed text and non-finite literals (1e999) are errors naming the
/// source, the field and the line, as in scenario files.
Json parseJson(std::string_view jsonText, std::string_view source) {
  return rtplan::detail::parseDocument(jsonText, source);
}

std::string readText(const std::string& path) { return readRegularFile(path, "the suite file"); }

std::string folderOf(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

/// The sample counts a configuration runs: its own, else the suite's.
const std::vector<std::size_t>& samplesOf(const Suite& suite, const PlannerConfig& config) {
  return config.samples.empty() ? suite.samples : config.samples;
}

template <typename T>
bool contains(const std::vector<T>& list, const T& value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

/// Whether a scenario with these cells (nullptr: all) runs `config` in `experiment`, at some
/// sample count.
bool keepsRun(const Suite& suite, const ScenarioCells* cells, int experiment,
              const PlannerConfig& config) {
  const auto& experiments = config.experiments.empty() ? suite.experiments : config.experiments;
  return contains(suite.experiments, experiment) && contains(experiments, experiment) &&
         (cells == nullptr ||
          ((cells->experiments.empty() || contains(cells->experiments, experiment)) &&
           (cells->configs.empty() || contains(cells->configs, config.config))));
}

bool keepsCell(const Suite& suite, const ScenarioCells* cells, int experiment,
               const PlannerConfig& config, std::size_t samples) {
  return keepsRun(suite, cells, experiment, config) &&
         contains(samplesOf(suite, config), samples) &&
         (cells == nullptr || cells->samples.empty() || contains(cells->samples, samples));
}

/// The number of (experiment, configuration, samples) cells of a scenario with these cells.
std::size_t cellCount(const Suite& suite, const ScenarioCells* cells) {
  std::size_t total = 0;
  for (const int experiment : suite.experiments) {
    for (const PlannerConfig& config : suite.planners) {
      if (!keepsRun(suite, cells, experiment, config)) {
        continue;
      }
      if (cells == nullptr || cells->samples.empty()) {
        total += samplesOf(suite, config).size();
        continue;
      }
      for (const std::size_t n : cells->samples) {
        total += contains(samplesOf(suite, config), n) ? 1U : 0U;
      }
    }
  }
  return total;
}

const ScenarioCells* cellsAt(const Suite& suite, std::size_t scenarioIndex) {
  return scenarioIndex < suite.scenarioCells.size() ? &suite.scenarioCells[scenarioIndex] : nullptr;
}

/// The cells an entry of "scenarios" keeps; nothing kept for a string. Read after the
/// experiments and configurations, which it must name from the suite's.
ScenarioCells parseCells(const Reader& in, const Json& entry, std::size_t index,
                         const Suite& suite) {
  ScenarioCells cells;
  if (!entry.is_object()) {
    return cells;
  }
  const std::string pointer = fmt::format("/scenarios/{}", index);
  if (entry.contains("experiments")) {
    cells.experiments = in.experiments(entry["experiments"], pointer + "/experiments");
    for (std::size_t i = 0; i < cells.experiments.size(); ++i) {
      if (!contains(suite.experiments, cells.experiments[i])) {
        in.fail(fmt::format("{}/experiments/{}", pointer, i),
                fmt::format("experiment {} is not one of the suite's experiments ({})",
                            cells.experiments[i], fmt::join(suite.experiments, ", ")));
      }
    }
  }
  if (entry.contains("samples")) {
    cells.samples = in.samples(entry["samples"], pointer + "/samples");
    for (std::size_t i = 0; i < cells.samples.size(); ++i) {
      const std::size_t n = cells.samples[i];
      const bool used =
          std::any_of(suite.planners.begin(), suite.planners.end(),
                      [&](const PlannerConfig& c) { return contains(samplesOf(suite, c), n); });
      if (!used) {
        in.fail(fmt::format("{}/samples/{}", pointer, i),
                fmt::format("{} samples is a sample count of neither the suite nor any "
                            "configuration",
                            n));
      }
    }
  }
  if (entry.contains("configs")) {
    const Json& list = in.array(entry["configs"], pointer + "/configs", true);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string itemPointer = fmt::format("{}/configs/{}", pointer, i);
      std::string name = in.string(list[i], itemPointer);
      const bool known = std::any_of(suite.planners.begin(), suite.planners.end(),
                                     [&](const PlannerConfig& c) { return c.config == name; });
      if (!known) {
        std::vector<std::string> names;
        for (const PlannerConfig& c : suite.planners) {
          names.push_back(c.config);
        }
        in.fail(itemPointer, fmt::format("unknown configuration '{}'; the suite's: {}", name,
                                         fmt::join(names, ", ")));
      }
      if (contains(cells.configs, name)) {
        in.fail(itemPointer, fmt::format("configuration '{}' is listed twice", name));
      }
      cells.configs.push_back(std::move(name));
    }
  }
  if (cellCount(suite, &cells) == 0) {
    in.fail(pointer,
            "the entry selects no trial: none of its configurations runs its experiments at its "
            "sample counts");
  }
  return cells;
}

}  // namespace

Suite parseSuite(std::string_view jsonText, std::string_view source, const Registries& registries,
                 const std::string& baseDir) {
  const Reader in(source);
  const Json doc = parseJson(jsonText, source);
  in.keys(doc, "",
          {"format", "name", "description", "seed", "plugins", "scenarios", "experiments",
           "samples", "repetitions", "planners", "trial", "claims"});
  if (in.string(in.required(doc, "", "format"), "/format") != "rtplan-suite/1") {
    in.fail("/format", "expected \"rtplan-suite/1\"");
  }
  Suite suite;
  suite.name = in.string(in.required(doc, "", "name"), "/name");
  if (suite.name.empty() || suite.name.find_first_of(" \t/\\") != std::string::npos) {
    in.fail("/name", "must be a non-empty name without spaces or slashes");
  }
  if (doc.contains("description")) {
    suite.description = in.string(doc["description"], "/description");
  }
  if (doc.contains("seed")) {
    suite.seed = static_cast<std::uint64_t>(in.integer(doc["seed"], "/seed", 0, INT64_MAX));
  }
  suite.plugins = pluginPaths(in, doc, baseDir);
  const Json& scenarios = in.array(in.required(doc, "", "scenarios"), "/scenarios", true);
  std::map<std::string, std::string> pointerOfKey;   // a trial key's scenario part
  std::map<std::string, std::string> pointerOfName;  // the scenario's own name (records, summary)
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    // A string names the scenario; an object names it under "scenario" and keeps some cells
    // (read below, once the experiments and configurations are known).
    const Json& entry = scenarios[i];
    const std::string entryPointer = fmt::format("/scenarios/{}", i);
    if (!entry.is_string() && !entry.is_object()) {
      in.fail(entryPointer,
              fmt::format("expected a scenario name or an object, found {}", entry.type_name()));
    }
    if (entry.is_object()) {
      in.keys(entry, entryPointer, {"scenario", "experiments", "samples", "configs"});
    }
    const std::string pointer = entry.is_object() ? entryPointer + "/scenario" : entryPointer;
    std::string name = in.string(
        entry.is_object() ? in.required(entry, entryPointer, "scenario") : entry, pointer);
    if (!registries.environments.contains(name) &&
        !environments::splitScenarioName(registries.environments, name)) {
      const std::filesystem::path path = std::filesystem::path(baseDir) / name;
      std::error_code unreadable;  // a name too long for a path is not a file either
      if (!std::filesystem::exists(path, unreadable)) {
        in.fail(pointer, fmt::format("'{}' is neither a registered scenario ({}) nor a file", name,
                                     fmt::join(registries.environments.names(), ", ")));
      }
      name = path.string();
    }
    // Read once here: the sweep runs exactly this content, however the file changes later.
    Scenario scenario;
    try {
      scenario = environments::resolveScenario(registries.environments, name);
    } catch (const ConfigError& e) {
      in.fail(pointer, e.what());
    }
    const std::string key = scenarioKey(name);
    if (const auto [it, fresh] = pointerOfKey.emplace(key, pointer); !fresh) {
      in.fail(pointer,
              fmt::format("'{}' gives the trial keys of {} ('{}') again", name, it->second, key));
    }
    if (const auto [it, fresh] = pointerOfName.emplace(scenario.name, pointer); !fresh) {
      in.fail(pointer, fmt::format("scenario name '{}' is also the name of {}; their trials "
                                   "would be pooled (give the file its own \"name\")",
                                   scenario.name, it->second));
    }
    suite.scenarios.push_back(name);
    suite.loadedScenarios.push_back(std::move(scenario));
  }
  suite.experiments = in.experiments(in.required(doc, "", "experiments"), "/experiments");
  suite.samples = in.samples(in.required(doc, "", "samples"), "/samples");
  suite.repetitions =
      static_cast<int>(in.integer(in.required(doc, "", "repetitions"), "/repetitions", 1, 1000000));

  const Json& planners = in.array(in.required(doc, "", "planners"), "/planners", true);
  std::set<std::string> names;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const std::string pointer = fmt::format("/planners/{}", i);
    const Json& p = planners[i];
    in.keys(p, pointer, {"config", "label", "planner", "params", "experiments", "samples"});
    PlannerConfig config;
    config.planner = in.string(in.required(p, pointer, "planner"), pointer + "/planner");
    if (!registries.planners.contains(config.planner)) {
      in.fail(pointer + "/planner", fmt::format("unknown planner '{}'; known: {}", config.planner,
                                                fmt::join(registries.planners.names(), ", ")));
    }
    config.config =
        p.contains("config") ? in.string(p["config"], pointer + "/config") : config.planner;
    config.label = p.contains("label") ? in.string(p["label"], pointer + "/label") : config.config;
    if (!names.insert(config.config).second) {
      in.fail(pointer + "/config", fmt::format("duplicate configuration name '{}'", config.config));
    }
    if (p.contains("params")) {
      if (!p["params"].is_object()) {
        in.fail(pointer + "/params", "expected an object of parameter values");
      }
      for (const auto& item : p["params"].items()) {
        config.params[item.key()] = paramText(in, item.value(), pointer + "/params/" + item.key());
      }
    }
    try {  // validate now, so that a typo fails before hours of sweep, not in every trial
      const PlannerEntry& entry = registries.planners.get(config.planner);
      ParamSet::resolve(entry.schema, config.params, fmt::format("planner '{}'", config.planner));
    } catch (const ConfigError& e) {
      in.fail(pointer + "/params", e.what());
    }
    if (p.contains("experiments")) {
      config.experiments = in.experiments(p["experiments"], pointer + "/experiments");
    }
    if (p.contains("samples")) {
      config.samples = in.samples(p["samples"], pointer + "/samples");
    }
    suite.planners.push_back(std::move(config));
  }
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    suite.scenarioCells.push_back(parseCells(in, scenarios[i], i, suite));
  }

  if (doc.contains("trial")) {
    const Json& t = doc["trial"];
    in.keys(t, "/trial",
            {"dt", "n_e", "time_limit_s", "tick_budget_us", "wall_clock_cap_s", "tick_clock",
             "cpu_runs"});
    if (t.contains("dt")) suite.trial.dt = in.number(t["dt"], "/trial/dt", 1e-4, 1.0);
    if (t.contains("n_e"))
      suite.trial.iterationsPerTick = in.integer(t["n_e"], "/trial/n_e", 1, 1000000);
    if (t.contains("time_limit_s")) {
      suite.trial.timeLimitS = in.number(t["time_limit_s"], "/trial/time_limit_s", 1e-3, 1e6);
    }
    if (t.contains("tick_budget_us")) {
      suite.trial.tickBudgetUs = in.number(t["tick_budget_us"], "/trial/tick_budget_us", 0.0, 1e7);
    }
    if (t.contains("tick_clock")) {
      const std::string name = in.string(t["tick_clock"], "/trial/tick_clock");
      const std::optional<TickClock> clock = parseTickClock(name);
      if (!clock) {
        in.fail("/trial/tick_clock",
                fmt::format(R"(expected "thread_cpu" or "monotonic", found "{}")", name));
      }
      suite.trial.tickClock = *clock;
    }
    if (t.contains("wall_clock_cap_s")) {
      suite.trial.wallClockCapS =
          in.number(t["wall_clock_cap_s"], "/trial/wall_clock_cap_s", 0.0, 1e7);
    }
    if (t.contains("cpu_runs")) {
      suite.trial.cpuRuns = in.integer(t["cpu_runs"], "/trial/cpu_runs", 1, 1000);
      const std::string problem = cpuRunsProblem(trialConfigWith(suite.trial));
      if (!problem.empty()) {
        in.fail("/trial/cpu_runs", problem);
      }
    }
    const double ticks = std::ceil(suite.trial.timeLimitS / suite.trial.dt);
    if (ticks > static_cast<double>(kMaxTicks)) {
      in.fail("/trial/time_limit_s",
              fmt::format("time_limit_s / dt = {} ticks per trial, more than the limit of {}",
                          ticks, kMaxTicks));
    }
  }
  if (doc.contains("claims")) {
    const Json& claims = in.array(doc["claims"], "/claims", false);
    for (std::size_t i = 0; i < claims.size(); ++i) {
      const std::string pointer = fmt::format("/claims/{}", i);
      std::string name = in.string(claims[i], pointer);
      if (findClaimSet(name) == nullptr) {
        in.fail(pointer, fmt::format("unknown claim set '{}'; known: {}", name,
                                     fmt::join(claimSetNames(), ", ")));
      }
      if (std::find(suite.claimSets.begin(), suite.claimSets.end(), name) !=
          suite.claimSets.end()) {
        in.fail(pointer, fmt::format("claim set '{}' is named twice", name));
      }
      suite.claimSets.push_back(std::move(name));
    }
  }
  if (const std::string problem = matrixSizeProblem(suite); !problem.empty()) {
    in.fail("/repetitions", problem);
  }
  return suite;
}

Suite loadSuiteFile(const std::string& path, const Registries& registries) {
  return parseSuite(readText(path), path, registries, folderOf(path));
}

std::vector<std::string> readSuitePlugins(const std::string& path) {
  return pluginPaths(Reader(path), parseJson(readText(path), path), folderOf(path));
}

std::string scenarioKey(const std::string& scenario) {
  // A file's key is its stem; a registered name with bracketed parameters is its own (the
  // stem of "maze[walk_rate_hz=0.5]" would cut it at the dot).
  const bool bracketed = !scenario.empty() && scenario.back() == ']';
  return bracketed ? scenario : std::filesystem::path(scenario).stem().string();
}

bool runsCell(const Suite& suite, std::size_t scenarioIndex, int experiment,
              const PlannerConfig& config, std::size_t samples) {
  return keepsCell(suite, cellsAt(suite, scenarioIndex), experiment, config, samples);
}

std::size_t matrixSize(const Suite& suite) {
  // Saturating: a suite written to exhaust memory must not wrap around to a small number.
  const auto times = [](std::size_t a, std::size_t b) {
    return a != 0 && b > SIZE_MAX / a ? SIZE_MAX : a * b;
  };
  std::size_t total = 0;
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) {
    const std::size_t trials =
        times(cellCount(suite, cellsAt(suite, s)), static_cast<std::size_t>(suite.repetitions));
    total = total > SIZE_MAX - trials ? SIZE_MAX : total + trials;
  }
  return total;
}

std::string matrixSizeProblem(const Suite& suite) {
  const std::size_t trials = matrixSize(suite);
  if (trials <= kMaxMatrixTrials) {
    return {};
  }
  return fmt::format(
      "the matrix has {} trials (scenarios x experiments x configurations x samples x "
      "repetitions), more than the limit of {}",
      trials == SIZE_MAX ? std::string("too many") : std::to_string(trials), kMaxMatrixTrials);
}

std::vector<TrialSpec> expandMatrix(const Suite& suite) {
  std::vector<TrialSpec> specs;
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) {
    const std::string& scenario = suite.scenarios[s];
    const std::string keyPrefix = scenarioKey(scenario);
    for (const int experiment : suite.experiments) {
      for (const PlannerConfig& config : suite.planners) {
        for (const std::size_t samples : samplesOf(suite, config)) {
          if (!runsCell(suite, s, experiment, config, samples)) {
            continue;
          }
          for (int rep = 0; rep < suite.repetitions; ++rep) {
            TrialSpec spec;
            spec.key = fmt::format("{}/{}/exp{}/n{}/rep{}", keyPrefix, config.config, experiment,
                                   samples, rep);
            spec.scenario = scenario;
            spec.scenarioIndex = s;
            spec.config = &config;
            spec.experiment = experiment;
            spec.samples = samples;
            spec.repetition = rep;
            spec.seed = deriveSeed(suite.seed, "repetition", static_cast<std::uint64_t>(rep));
            specs.push_back(std::move(spec));
          }
        }
      }
    }
  }
  return specs;
}

}  // namespace rtplan::experiments
