// trials.jsonl (read, repaired after a crash) and the reports written from it.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "process.hpp"
#include "rtplan/experiments/claims.hpp"
#include "rtplan/experiments/outputs.hpp"
#include "rtplan/experiments/runner.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/metrics/summary.hpp"

namespace rtplan::experiments {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

bool parses(const std::string& line) { return Json::accept(line); }

}  // namespace

std::vector<StoredTrial> readTrials(const std::string& path) {
  std::vector<StoredTrial> trials;
  std::ifstream file(path, std::ios::binary);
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
    } catch (const Json::exception&) {
      if (file.peek() == EOF) {
        break;  // the torn last record of a killed run: that trial simply runs again
      }
      throw ConfigError(fmt::format("{}:{}: malformed trial record", path, number));
    }
    metrics::SuiteTrial trial =
        metrics::suiteTrialFromJson(json, fmt::format("{}:{}", path, number));
    trials.push_back({std::move(json), std::move(trial)});
  }
  if (file.bad()) {
    throw ConfigError(fmt::format("{}: cannot read (read error)", path));
  }
  return trials;
}

std::size_t repairTrialsFile(const std::string& path) {
  // An unterminated tail first, then a terminated last line that does not parse (a record torn
  // by a full disk before its newline went out in a later write). Each step is one ftruncate
  // and repeating it is harmless, so a kill during the repair loses nothing.
  std::size_t removed = truncateAfterLastNewline(path);
  const std::string last = readLastLine(path);
  if (!last.empty() && !parses(last)) {
    removed += truncateLastLine(path);
  }
  return removed;
}

void writeReports(const std::string& outDir, const std::vector<StoredTrial>& trials,
                  const std::vector<std::string>& claimSets, const RunOptions& options) {
  const fs::path dir(outDir);
  // Every output in the canonical order, so that none depends on the order in which the
  // trials finished (--jobs).
  std::vector<metrics::SuiteTrial> typed;
  typed.reserve(trials.size());
  for (const StoredTrial& stored : trials) {
    typed.push_back(stored.trial);
  }
  std::vector<Json> records;
  for (const std::size_t i : metrics::canonicalOrder(typed)) {
    records.push_back(trials[i].json);
  }
  writeTrialsCsv((dir / "trials.csv").string(), records);
  const metrics::SuiteSummary summary(std::move(typed), 1);
  writeFileAtomically(
      (dir / "summary.json").string(),
      summaryDocument(summary, claimSets).dump(2, ' ', false, Json::error_handler_t::replace) +
          '\n');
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
