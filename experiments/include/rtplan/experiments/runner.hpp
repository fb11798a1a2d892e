#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/experiments/suite.hpp"
#include "rtplan/metrics/suite_trial.hpp"

namespace rtplan::experiments {

struct Shard {
  std::size_t index = 0;  ///< 0-based
  std::size_t count = 1;
};
/// Parses "I/N" with 0 <= I < N.
Shard parseShard(const std::string& text);

struct RunOptions {
  std::size_t jobs = 1;
  Shard shard;
  std::ostream* progress = nullptr;  ///< progress bar; nullptr = silent
  bool writeReports = true;          ///< trials.csv, summary.json, OMPL logs, report
  std::string reportScript;          ///< the path of report.py; empty = no report.html
  /// With writeReports: replay pages of the failed trials (up to a cap) and of one successful
  /// trial per group in DIR/replays/, re-run from their seeds (docs/reports.md, "Replays");
  /// `rtplan experiment` turns it on.
  bool writeReplays = false;
};

struct RunStats {
  std::size_t matrix = 0;   ///< trials in this shard
  std::size_t skipped = 0;  ///< already in trials.jsonl (resumed)
  std::size_t ran = 0;
  std::size_t errors = 0;
};

/// Runs every trial of the suite's matrix (or of one shard) that `outDir/trials.jsonl` does not
/// hold yet, on `jobs` threads, appending each record as soon as it is done; then writes the
/// reports. Results do not depend on the number of jobs or on the order of completion.
/// Holds an exclusive lock on `outDir`; repairs a torn tail; refuses (ConfigError) records of
/// another suite, of trials not in the matrix, or whose fingerprint differs from what the
/// suite gives now. A failed write ends the run with a ConfigError; the records written
/// before it stay whole.
RunStats runSuite(const Suite& suite, const Registries& registries, const std::string& outDir,
                  const RunOptions& options);

/// Runs one trial and returns its record with the suite's identity (suite, key, config, label,
/// repetition, claim sets). An exception becomes a trial with `error` set to its message.
metrics::SuiteTrial runOne(const Suite& suite, const Registries& registries, const TrialSpec& spec);
/// The same on a scenario already read (a sweep reads each scenario once).
metrics::SuiteTrial runOne(const Suite& suite, const Registries& registries, const TrialSpec& spec,
                           const Scenario& scenario);

/// One line of trials.jsonl, as written (kept whole, so that merge copies even fields this
/// version does not know) and as read into the typed form everything downstream uses.
struct StoredTrial {
  nlohmann::json json;
  metrics::SuiteTrial trial;
};

/// Reads a trials.jsonl file; a truncated last line (a killed run) is dropped. Any other
/// malformed line, or a record with a missing field or a wrong type, is a ConfigError naming
/// the file, the line and the field.
std::vector<StoredTrial> readTrials(const std::string& path);

/// Repairs trials.jsonl after a crash: cuts an unterminated last record, then a last line that
/// does not parse, each with one ftruncate (never a rewrite: a kill during the repair loses no
/// finished trial). Returns the bytes removed; a missing file is left alone.
std::size_t repairTrialsFile(const std::string& path);

/// Combines the trials of shard directories into `outDir` (sorted by key, duplicates of a key
/// dropped), then writes the reports. Every record carries its suite name, key, configuration
/// and claim sets, so the trials alone are enough: the summary checks the claim sets that any
/// record names.
std::size_t mergeShards(const std::vector<std::string>& shardDirs, const std::string& outDir,
                        const RunOptions& options);

/// trials.csv, summary.json (with the named claim sets checked), the OMPL logs and the report,
/// from the trials of trials.jsonl. summary.json does not depend on the order of `trials`.
void writeReports(const std::string& outDir, const std::vector<StoredTrial>& trials,
                  const std::vector<std::string>& claimSets, const RunOptions& options);

}  // namespace rtplan::experiments
