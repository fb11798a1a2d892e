#include "replays.hpp"

#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/metrics/trial_replay.hpp"

namespace rtplan::experiments {
namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string replayFileName(const std::string& key) {
  std::string name;
  for (const char c : key) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.';
    name += plain ? c : '_';
  }
  return name + ".html";
}

namespace {

struct Pick {
  const TrialSpec* spec = nullptr;
  std::string status;
  std::string reason;  // "failed" or "success example"
  std::string rerunStatus;
};

std::vector<Pick> pickTrials(const std::vector<TrialSpec>& matrix,
                             const std::vector<StoredTrial>& trials, std::size_t& failedTotal) {
  std::map<std::string, const metrics::SuiteTrial*> byKey;
  for (const StoredTrial& stored : trials) {
    if (stored.trial.identity) {
      byKey.emplace(stored.trial.identity->key, &stored.trial);
    }
  }
  // The matrix order is fixed (expandMatrix), so the pick does not depend on finishing order.
  using CellKey = std::tuple<std::size_t, int, std::size_t, const PlannerConfig*>;
  std::map<CellKey, bool> groupHasExample;
  std::vector<Pick> picks;
  std::size_t failedPicked = 0;
  failedTotal = 0;
  for (const TrialSpec& spec : matrix) {
    const auto it = byKey.find(spec.key);
    if (it == byKey.end() || it->second->error) {
      continue;  // not run in this folder (another shard), or it threw: nothing to replay
    }
    const std::string status(it->second->status());
    if (status != "reached_goal") {
      ++failedTotal;
      if (failedPicked < kMaxFailedReplays) {
        ++failedPicked;
        picks.push_back({&spec, status, "failed", ""});
      }
    } else if (bool& has = groupHasExample[{spec.scenarioIndex, spec.experiment, spec.samples,
                                            spec.config}];
               !has) {
      has = true;
      picks.push_back({&spec, status, "success example", ""});
    }
  }
  return picks;
}

}  // namespace

std::size_t writeReplays(const Suite& suite, const Registries& registries,
                         const std::vector<TrialSpec>& matrix,
                         const std::vector<Scenario>& scenarios,
                         const std::vector<StoredTrial>& trials, const std::string& outDir,
                         std::size_t jobs) {
  std::size_t failedTotal = 0;
  std::vector<Pick> picks = pickTrials(matrix, trials, failedTotal);
  const fs::path dir = fs::path(outDir) / "replays";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw ConfigError(fmt::format("replays: cannot create '{}': {}", dir.string(), ec.message()));
  }
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t i = next++; i < picks.size(); i = next++) {
      Pick& pick = picks[i];
      const fs::path file = dir / replayFileName(pick.spec->key);
      if (fs::exists(file)) {
        continue;  // a resumed run: the trial and so its replay are the same
      }
      try {
        const metrics::ReplayedTrial replayed = metrics::runTrialWithReplay(
            scenarios[pick.spec->scenarioIndex],
            registries.planners.get(pick.spec->config->planner), trialConfigOf(suite, *pick.spec));
        writeFileAtomically(file.string(), replayed.page);
        const std::string rerun(toString(replayed.result.record.status));
        if (rerun != pick.status) {
          pick.rerunStatus = rerun;
        }
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) {
          failure = std::current_exception();
        }
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t j = 1; j < std::max<std::size_t>(1, std::min(jobs, picks.size())); ++j) {
    threads.emplace_back(worker);
  }
  worker();
  for (std::thread& t : threads) {
    t.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  Json list = Json::array();
  for (const Pick& pick : picks) {
    Json entry = {{"key", pick.spec->key},
                  {"file", "replays/" + replayFileName(pick.spec->key)},
                  {"status", pick.status},
                  {"reason", pick.reason},
                  {"config", pick.spec->config->config},
                  {"experiment", pick.spec->experiment},
                  {"samples", pick.spec->samples}};
    if (!pick.rerunStatus.empty()) {
      entry["rerun_status"] = pick.rerunStatus;
    }
    list.push_back(entry);
  }
  const Json index = {{"format", "rtplan-replays/1"},
                      {"max_failed", kMaxFailedReplays},
                      {"failed_trials", failedTotal},
                      {"replays", list}};
  writeFileAtomically((dir / "index.json").string(), index.dump(2) + '\n');
  return picks.size();
}

}  // namespace rtplan::experiments
