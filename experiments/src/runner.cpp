#include "rtplan/experiments/runner.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <system_error>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "fingerprint.hpp"
#include "process.hpp"
#include "replays.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/experiments/claims.hpp"
#include "rtplan/experiments/outputs.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/metrics/summary.hpp"

namespace rtplan::experiments {
namespace fs = std::filesystem;
using Json = nlohmann::json;

Shard parseShard(const std::string& text) {
  // Digits only: std::stoul would take "-1" as 2^64 - 1 and "0x3" as 0.
  const auto number = [](std::string_view digits, std::size_t& value) {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos) {
      return false;
    }
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return error == std::errc() && end == digits.data() + digits.size();
  };
  const std::size_t slash = text.find('/');
  Shard shard;
  if (slash != std::string::npos && number(std::string_view(text).substr(0, slash), shard.index) &&
      number(std::string_view(text).substr(slash + 1), shard.count) && shard.count >= 1 &&
      shard.index < shard.count) {
    return shard;
  }
  throw ConfigError(fmt::format("--shard: expected I/N with 0 <= I < N, got '{}'", text));
}

metrics::SuiteTrial runOne(const Suite& suite, const Registries& registries,
                           const TrialSpec& spec) {
  if (spec.scenarioIndex < suite.loadedScenarios.size()) {
    return runOne(suite, registries, spec, suite.loadedScenarios[spec.scenarioIndex]);
  }
  try {
    return runOne(suite, registries, spec,
                  environments::resolveScenario(registries.environments, spec.scenario));
  } catch (const std::exception& e) {
    metrics::SuiteTrial trial = runOne(suite, registries, spec, Scenario{});
    trial.error = e.what();
    return trial;
  }
}

TrialConfig trialConfigOf(const Suite& suite, const TrialSpec& spec) {
  TrialConfig config = trialConfigWith(suite.trial);
  config.experiment = parseExperiment(spec.experiment);
  config.samples = spec.samples;
  config.seed = spec.seed;
  config.plannerParams = spec.config->params;
  return config;
}

metrics::SuiteTrial runOne(const Suite& suite, const Registries& registries, const TrialSpec& spec,
                           const Scenario& scenario) {
  metrics::SuiteTrial trial;
  trial.identity = metrics::TrialIdentity{suite.name,         spec.key,        spec.config->config,
                                          spec.config->label, spec.repetition, suite.claimSets};
  try {
    const TrialConfig config = trialConfigOf(suite, spec);
    trial.record = runTrial(scenario, registries.planners.get(spec.config->planner), config).record;
  } catch (const std::exception& e) {
    TrialRecord& r = trial.record;  // still default: runTrial threw before returning it
    r.scenario = scenario.name.empty() ? scenarioKey(spec.scenario) : scenario.name;
    r.planner = spec.config->planner;
    r.experiment = spec.experiment;
    r.samples = spec.samples;
    r.seed = spec.seed;
    trial.error = e.what();
  }
  return trial;
}

namespace {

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

namespace {

/// One line of trials.jsonl. `replace`: bytes that are not UTF-8 can never make writing throw.
std::string recordLine(const Json& record) {
  return record.dump(-1, ' ', false, Json::error_handler_t::replace) + '\n';
}

/// The trials of the matrix that `trialsPath` holds already, after checking that each record
/// belongs to this suite and was run with the settings the suite gives now.
std::set<std::string> finishedTrials(const std::vector<StoredTrial>& existing,
                                     const std::map<std::string, const Json*>& expected,
                                     const Suite& suite, const std::string& trialsPath) {
  std::map<std::string, std::size_t> lineOf;
  std::size_t line = 0;
  for (const StoredTrial& stored : existing) {
    ++line;  // readTrials keeps no blank lines, and the runner writes none
    const std::string where = fmt::format("{}: record {}", trialsPath, line);
    if (!stored.trial.identity) {
      throw ConfigError(fmt::format("{} has no key: not the output of a suite", where));
    }
    const metrics::TrialIdentity& id = *stored.trial.identity;
    const std::string advice = "use another --out, or delete the folder to start over";
    if (id.suite != suite.name) {
      throw ConfigError(
          fmt::format("{} is of suite '{}', not '{}'; {}", where, id.suite, suite.name, advice));
    }
    const auto it = expected.find(id.key);
    if (it == expected.end()) {
      throw ConfigError(
          fmt::format("{}: trial '{}' is not in the suite's matrix any more (the "
                      "suite changed); {}",
                      where, id.key, advice));
    }
    const auto fingerprint = stored.json.find("fingerprint");
    const std::string difference = fingerprintDifference(
        fingerprint == stored.json.end() ? Json() : *fingerprint, *it->second);
    if (!difference.empty()) {
      throw ConfigError(fmt::format("{}: trial '{}' was run with other settings: {}; {}", where,
                                    id.key, difference, advice));
    }
    if (const auto [seen, fresh] = lineOf.emplace(id.key, line); !fresh) {
      throw ConfigError(fmt::format("{}: trial '{}' is recorded twice (records {} and {})",
                                    trialsPath, id.key, seen->second, line));
    }
  }
  std::set<std::string> done;
  for (const auto& [key, unused] : lineOf) {
    done.insert(key);
  }
  return done;
}

/// Appends records, fsyncing every kSyncEvery records or kSyncSeconds, whichever comes first:
/// a power cut loses at most that much, and the disk is not asked to sync every trial.
class RecordSink {
 public:
  explicit RecordSink(const std::string& path) : file_(path) {}
  void write(const std::string& line) {
    file_.append(line);
    ++unsynced_;
    const auto now = std::chrono::steady_clock::now();
    if (unsynced_ >= kSyncEvery || now - lastSync_ >= kSyncInterval) {
      file_.sync();
      unsynced_ = 0;
      lastSync_ = now;
    }
  }
  void close() { file_.close(); }

 private:
  static constexpr std::size_t kSyncEvery = 64;
  static constexpr std::chrono::seconds kSyncInterval{2};
  AppendFile file_;
  std::size_t unsynced_ = 0;
  std::chrono::steady_clock::time_point lastSync_ = std::chrono::steady_clock::now();
};

void createFolder(const std::string& dir, std::string_view option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw ConfigError(fmt::format("{}: cannot create '{}': {}", option, dir, ec.message()));
  }
}

}  // namespace

RunStats runSuite(const Suite& suite, const Registries& registries, const std::string& outDir,
                  const RunOptions& options) {
  createFolder(outDir, "--out");
  const DirectoryLock folderLock(outDir, "--out");
  const std::string trialsPath = (fs::path(outDir) / "trials.jsonl").string();
  if (const std::size_t removed = repairTrialsFile(trialsPath); removed > 0 && options.progress) {
    *options.progress << fmt::format(
        "{}: removed the torn last record ({} bytes) of a killed run\n", trialsPath, removed);
  }
  const std::vector<StoredTrial> existing = readTrials(trialsPath);

  // Each scenario once: the suite read them at load time (a hand-made Suite did not).
  std::vector<Scenario> ownScenarios;
  if (suite.loadedScenarios.size() != suite.scenarios.size()) {
    for (const std::string& name : suite.scenarios) {
      ownScenarios.push_back(environments::resolveScenario(registries.environments, name));
    }
  }
  const std::vector<Scenario>& scenarios =
      ownScenarios.empty() ? suite.loadedScenarios : ownScenarios;
  std::vector<std::string> hashes;
  hashes.reserve(scenarios.size());
  for (const Scenario& scenario : scenarios) {
    hashes.push_back(scenarioHash(scenario));
  }

  const std::vector<TrialSpec> matrix = expandMatrix(suite);
  std::vector<Json> fingerprints;
  fingerprints.reserve(matrix.size());
  std::map<std::string, const Json*> expected;
  for (const TrialSpec& spec : matrix) {
    fingerprints.push_back(trialFingerprint(suite, registries, spec, scenarios[spec.scenarioIndex],
                                            hashes[spec.scenarioIndex]));
    expected.emplace(spec.key, &fingerprints.back());
  }
  const std::set<std::string> done = finishedTrials(existing, expected, suite, trialsPath);

  std::vector<std::size_t> todo;
  RunStats stats;
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    if (i % options.shard.count != options.shard.index) {
      continue;
    }
    ++stats.matrix;
    if (done.count(matrix[i].key) != 0) {
      ++stats.skipped;
    } else {
      todo.push_back(i);
    }
  }

  RecordSink out(trialsPath);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;  // the first write error; it ends the sweep
  std::size_t finished = 0;
  ProgressBar bar(options.progress, todo.size());
  bar.update(0, 0);
  const auto worker = [&] {
    for (std::size_t i = next++; i < todo.size() && !stop; i = next++) {
      const TrialSpec& spec = matrix[todo[i]];
      const metrics::SuiteTrial trial =
          runOne(suite, registries, spec, scenarios[spec.scenarioIndex]);
      Json record = metrics::toJson(trial);
      record["fingerprint"] = fingerprints[todo[i]];
      const std::string line = recordLine(record);
      const std::lock_guard<std::mutex> lock(mutex);
      if (stop) {
        return;
      }
      try {
        out.write(line);  // one write() per record: a kill tears at most this one
      } catch (...) {
        failure = std::current_exception();
        stop = true;
        return;
      }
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
  if (failure) {
    try {
      out.close();  // keep what was written durable; the write error is the news
    } catch (const ConfigError&) {
    }
    std::rethrow_exception(failure);
  }
  out.close();
  stats.ran = finished;

  if (options.writeReports) {
    const std::vector<StoredTrial> all = readTrials(trialsPath);
    if (options.writeReplays) {
      writeReplays(suite, registries, matrix, scenarios, all, outDir, options.jobs);
    }
    writeReports(outDir, all, suite.claimSets, options);
  }
  return stats;
}

std::size_t mergeShards(const std::vector<std::string>& shardDirs, const std::string& outDir,
                        const RunOptions& options) {
  std::map<std::string, StoredTrial> byKey;
  std::set<std::string> claimSets;  // of every record: shards of one suite name the same
  std::set<std::string> suites;
  MergeConsistency consistency;
  createFolder(outDir, "merge --out");
  const DirectoryLock folderLock(outDir, "merge --out");
  for (const std::string& dir : shardDirs) {
    const std::string path = (fs::path(dir) / "trials.jsonl").string();
    std::error_code unreadable;
    if (!fs::exists(path, unreadable)) {
      throw ConfigError(fmt::format("merge: '{}' has no trials.jsonl", dir));
    }
    // Inputs are only read: a torn last record (an interrupted shard) is skipped, and said so.
    if (const std::string last = readLastLine(path);
        !last.empty() && !Json::accept(last) && options.progress != nullptr) {
      *options.progress << fmt::format(
          "merge: {}: skipped a torn last record (an interrupted shard: rerun it to complete it)\n",
          path);
    }
    std::size_t line = 0;
    for (StoredTrial& stored : readTrials(path)) {
      ++line;
      if (!stored.trial.identity) {
        throw ConfigError(fmt::format("merge: a record in '{}' has no key", path));
      }
      consistency.add(stored.json, fmt::format("{} record {}", path, line));
      suites.insert(stored.trial.identity->suite);
      if (suites.size() > 1) {
        throw ConfigError(fmt::format("merge: the folders hold trials of more than one suite ({})",
                                      fmt::join(suites, ", ")));
      }
      claimSets.insert(stored.trial.identity->claimSets.begin(),
                       stored.trial.identity->claimSets.end());
      byKey.emplace(stored.trial.identity->key, std::move(stored));
    }
  }
  std::vector<StoredTrial> trials;
  std::string text;
  for (auto& [key, stored] : byKey) {
    text += recordLine(stored.json);
    trials.push_back(std::move(stored));
  }
  // Written whole and renamed: a killed merge leaves the old trials.jsonl or the new one.
  writeFileAtomically((fs::path(outDir) / "trials.jsonl").string(), text);
  if (options.writeReports) {
    writeReports(outDir, trials, {claimSets.begin(), claimSets.end()}, options);
  }
  return trials.size();
}

}  // namespace rtplan::experiments
