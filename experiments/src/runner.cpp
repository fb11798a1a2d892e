#include "rtplan/experiments/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "process.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/experiments/claims.hpp"
#include "rtplan/experiments/outputs.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/metrics/summary.hpp"

namespace rtplan::experiments {
namespace fs = std::filesystem;
using Json = nlohmann::json;

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used = 0;
      const std::string indexText = text.substr(0, slash);
      const std::string countText = text.substr(slash + 1);
      const unsigned long index = std::stoul(indexText, &used);
      if (used == indexText.size()) {
        const unsigned long count = std::stoul(countText, &used);
        if (used == countText.size() && count >= 1 && index < count) {
          return {index, count};
        }
      }
    }
  } catch (const std::exception&) {
    // fall through to the error below
  }
  throw ConfigError(fmt::format("--shard: expected I/N with 0 <= I < N, got '{}'", text));
}

metrics::SuiteTrial runOne(const Suite& suite, const Registries& registries,
                           const TrialSpec& spec) {
  metrics::SuiteTrial trial;
  trial.identity = metrics::TrialIdentity{suite.name,         spec.key,        spec.config->config,
                                          spec.config->label, spec.repetition, suite.claimSets};
  try {
    const Scenario scenario = environments::resolveScenario(registries.environments, spec.scenario);
    TrialConfig config;
    config.experiment = parseExperiment(spec.experiment);
    config.samples = spec.samples;
    config.seed = spec.seed;
    config.dt = suite.dt;
    config.iterationsPerTick = suite.iterationsPerTick;
    config.timeLimitS = suite.timeLimitS;
    if (suite.tickBudgetUs > 0.0) {
      config.budgetMode = BudgetMode::kWallClock;
      config.tickBudgetUs = suite.tickBudgetUs;
    }
    config.plannerParams = spec.config->params;
    trial.record = runTrial(scenario, registries.planners.get(spec.config->planner), config).record;
  } catch (const std::exception& e) {
    TrialRecord& r = trial.record;  // still default: runTrial threw before returning it
    r.scenario = fs::path(spec.scenario).stem().string();
    r.planner = spec.config->planner;
    r.experiment = spec.experiment;
    r.samples = spec.samples;
    r.seed = spec.seed;
    trial.error = e.what();
  }
  return trial;
}

std::vector<StoredTrial> readTrials(const std::string& path) {
  std::vector<StoredTrial> trials;
  std::ifstream file(path);
  if (!file) {
    return trials;
  }
  std::string line;
  std::size_t number = 0;
  while (std::getline(file, line)) {
    ++number;
    if (line.empty()) {
      continue;
    }
    Json json;
    try {
      json = Json::parse(line);
    } catch (const Json::parse_error&) {
      if (file.peek() == EOF) {
        break;  // the last line of a killed run: that trial simply runs again
      }
      throw ConfigError(fmt::format("{}:{}: malformed trial record", path, number));
    }
    metrics::SuiteTrial trial =
        metrics::suiteTrialFromJson(json, fmt::format("{}:{}", path, number));
    trials.push_back({std::move(json), std::move(trial)});
  }
  return trials;
}

namespace {

/// Rewrites trials.jsonl without a truncated last line, so that appends start on a new line.
void repairTrialsFile(const std::string& path, const std::vector<StoredTrial>& trials) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return;
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  if (content.empty() || content.back() == '\n') {
    return;
  }
  std::ofstream out(path, std::ios::trunc);
  for (const StoredTrial& trial : trials) {
    out << trial.json.dump() << '\n';
  }
}

/// Trials done, rate and time left, redrawn in place on a terminal.
class ProgressBar {
 public:
  ProgressBar(std::ostream* out, std::size_t total)
      : out_(out), total_(total), start_(std::chrono::steady_clock::now()) {}

  void update(std::size_t done, std::size_t errors) {
    if (out_ == nullptr) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - lastDraw_ < std::chrono::milliseconds(200)) {
      return;
    }
    lastDraw_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = total_ == 0 ? kWidth : kWidth * done / total_;
    *out_ << fmt::format("\r[{:#<{}}{:.<{}}] {}/{} trials, {:.1f}/s, {} left{}", "", filled, "",
                         kWidth - filled, done, total_, rate, formatDuration(left),
                         errors > 0 ? fmt::format(", {} errors", errors) : "")
          << std::flush;
    if (done == total_) {
      *out_ << '\n';
    }
  }

 private:
  static std::string formatDuration(double seconds) {
    const auto s = static_cast<long>(seconds);
    return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, s / 60 % 60)
                     : fmt::format("{}m{:02}s", s / 60, s % 60);
  }

  std::ostream* out_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_{};
};

}  // namespace

RunStats runSuite(const Suite& suite, const Registries& registries, const std::string& outDir,
                  const RunOptions& options) {
  fs::create_directories(outDir);
  const std::string trialsPath = (fs::path(outDir) / "trials.jsonl").string();
  std::vector<StoredTrial> existing = readTrials(trialsPath);
  repairTrialsFile(trialsPath, existing);
  std::set<std::string> done;
  for (const StoredTrial& stored : existing) {
    if (stored.trial.identity) {
      done.insert(stored.trial.identity->key);
    }
  }

  const std::vector<TrialSpec> matrix = expandMatrix(suite);
  std::vector<const TrialSpec*> todo;
  RunStats stats;
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    if (i % options.shard.count != options.shard.index) {
      continue;
    }
    ++stats.matrix;
    if (done.count(matrix[i].key) != 0) {
      ++stats.skipped;
    } else {
      todo.push_back(&matrix[i]);
    }
  }

  std::ofstream out(trialsPath, std::ios::app);
  if (!out) {
    throw ConfigError(fmt::format("--out: cannot write '{}'", trialsPath));
  }
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  ProgressBar bar(options.progress, todo.size());
  bar.update(0, 0);
  const auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      const metrics::SuiteTrial trial = runOne(suite, registries, *todo[i]);
      const std::string line = metrics::toJson(trial).dump();
      const std::lock_guard<std::mutex> lock(mutex);
      out << line << '\n' << std::flush;  // a killed run loses only trials in flight
      ++finished;
      if (trial.error) {
        ++stats.errors;
      }
      bar.update(finished, stats.errors);
    }
  };
  const std::size_t jobs = std::max<std::size_t>(1, std::min(options.jobs, todo.size()));
  std::vector<std::thread> threads;
  for (std::size_t j = 1; j < jobs; ++j) {
    threads.emplace_back(worker);
  }
  worker();
  for (std::thread& t : threads) {
    t.join();
  }
  out.close();
  stats.ran = finished;

  if (options.writeReports) {
    writeReports(outDir, readTrials(trialsPath), suite.claimSets, options);
  }
  return stats;
}

std::size_t mergeShards(const std::vector<std::string>& shardDirs, const std::string& outDir,
                        const RunOptions& options) {
  std::map<std::string, StoredTrial> byKey;
  std::set<std::string> claimSets;  // of every record: shards of one suite name the same
  for (const std::string& dir : shardDirs) {
    const std::string path = (fs::path(dir) / "trials.jsonl").string();
    if (!fs::exists(path)) {
      throw ConfigError(fmt::format("merge: '{}' has no trials.jsonl", dir));
    }
    for (StoredTrial& stored : readTrials(path)) {
      if (!stored.trial.identity) {
        throw ConfigError(fmt::format("merge: a record in '{}' has no key", path));
      }
      claimSets.insert(stored.trial.identity->claimSets.begin(),
                       stored.trial.identity->claimSets.end());
      byKey.emplace(stored.trial.identity->key, std::move(stored));
    }
  }
  fs::create_directories(outDir);
  std::vector<StoredTrial> trials;
  std::ofstream out(fs::path(outDir) / "trials.jsonl", std::ios::trunc);
  for (auto& [key, stored] : byKey) {
    out << stored.json.dump() << '\n';
    trials.push_back(std::move(stored));
  }
  out.close();
  if (options.writeReports) {
    writeReports(outDir, trials, {claimSets.begin(), claimSets.end()}, options);
  }
  return trials.size();
}

void writeReports(const std::string& outDir, const std::vector<StoredTrial>& trials,
                  const std::vector<std::string>& claimSets, const RunOptions& options) {
  const fs::path dir(outDir);
  // Every output in the canonical order, so that none depends on the order in which the
  // trials finished (--jobs).
  std::vector<metrics::SuiteTrial> typed;
  for (const StoredTrial& stored : trials) {
    typed.push_back(stored.trial);
  }
  std::vector<Json> records;
  for (const std::size_t i : metrics::canonicalOrder(typed)) {
    records.push_back(trials[i].json);
  }
  writeTrialsCsv((dir / "trials.csv").string(), records);
  const metrics::SuiteSummary summary(std::move(typed), 1);
  std::ofstream(dir / "summary.json") << summaryDocument(summary, claimSets).dump(2) << '\n';
  writeOmplLogs((dir / "ompl").string(), records);
  // The caller says where the renderer is (the CLI: <share/rtplan>/scripts/report.py); no path
  // is compiled in.
  const std::string& script = options.reportScript;
  if (script.empty() || !fs::exists(script) || !fs::exists("/usr/bin/python3")) {
    if (options.progress != nullptr) {
      *options.progress << fmt::format("report: {} or /usr/bin/python3 not found; no report.html\n",
                                       script.empty() ? "(no report script given)" : script);
    }
    return;
  }
  // An argument vector, no shell: the paths reach the script as they are, quotes and all.
  const std::string failure = runProgram({"/usr/bin/python3", script, outDir});
  if (!failure.empty() && options.progress != nullptr) {
    *options.progress << fmt::format("report: {} {} failed ({}); the data files are complete\n",
                                     script, outDir, failure);
  }
}

}  // namespace rtplan::experiments
