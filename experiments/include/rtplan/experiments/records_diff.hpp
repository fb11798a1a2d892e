#pragma once

// Compares two sets of trial records, measurements aside: the check that a change meant to be
// purely computational (a refactor, an optimisation) changed no trial (`rtplan diff`,
// docs/cli.md). The records are JSON lines: a suite's trials.jsonl, or the lines of
// `rtplan run ... --json` collected in a file.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rtplan::experiments {

struct RecordsDiffOptions {
  /// Top-level fields left out of the comparison besides the measurements (the fields whose
  /// names contain "_cpu_", at any depth, docs/trial-record.md).
  std::vector<std::string> ignoredFields;
  /// How many differing trials to describe, and how many fields of each.
  std::size_t maxTrialsShown = 10;
  std::size_t maxFieldsShown = 5;
};

/// One field in which a trial's two records differ: its JSON pointer and both values.
struct FieldDifference {
  std::string pointer;
  std::string before;  ///< the value as JSON text; "(absent)" when the field is missing
  std::string after;
};

struct TrialDifference {
  std::string trial;  ///< a suite record's key; else scenario/planner/expE/nN/seedS (line L)
  std::size_t fieldsDiffering = 0;
  std::vector<FieldDifference> fields;  ///< the first maxFieldsShown of them
};

struct RecordsDiff {
  std::size_t before = 0;  ///< records in each file
  std::size_t after = 0;
  std::size_t identical = 0;
  std::size_t differing = 0;
  std::vector<std::string> onlyBefore;  ///< the trials in one file only, in file order
  std::vector<std::string> onlyAfter;
  std::vector<TrialDifference> shown;  ///< the first maxTrialsShown differing trials

  bool same() const { return differing == 0 && onlyBefore.empty() && onlyAfter.empty(); }
};

/// A record's trial key: a suite record's `key` field; otherwise the trial's configuration
/// (scenario, planner, experiment, samples, seed, dt, n_e, budget, time limit, tick clock and
/// the planner's resolved parameters), so that two runs of one `rtplan run` command match.
std::string recordKey(const nlohmann::json& record);

/// Reads both files and compares the records of each trial key. Throws ConfigError naming the
/// file and line for a file that cannot be read, a line that is not a trial record, or a trial
/// key recorded twice in one file.
RecordsDiff diffRecords(const std::string& beforePath, const std::string& afterPath,
                        const RecordsDiffOptions& options);

}  // namespace rtplan::experiments
