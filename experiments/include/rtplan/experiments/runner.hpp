#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/experiments/suite.hpp"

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
RunStats runSuite(const Suite& suite, const Registries& registries, const std::string& outDir,
                  const RunOptions& options);

/// Runs one trial and returns its record with the suite's identity fields (suite, key, config,
/// label, repetition). An exception becomes a record with status "error" and its message.
nlohmann::json runOne(const Suite& suite, const Registries& registries, const TrialSpec& spec);

/// Reads a trials.jsonl file; a truncated last line (a killed run) is dropped, any other
/// malformed line is a ConfigError naming the line.
std::vector<nlohmann::json> readTrials(const std::string& path);

/// Combines the trials of shard directories into `outDir` (sorted by key, duplicates of a key
/// dropped), then writes the reports. Every record carries its suite name, key and
/// configuration, so the trials alone are enough.
std::size_t mergeShards(const std::vector<std::string>& shardDirs, const std::string& outDir,
                        const RunOptions& options);

/// trials.csv, summary.json, the OMPL logs and the report, from trials.jsonl.
void writeReports(const std::string& outDir, const std::vector<nlohmann::json>& trials,
                  const RunOptions& options);

}  // namespace rtplan::experiments
