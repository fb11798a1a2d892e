#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rtplan::experiments {

/// `text` as one word of a POSIX shell command: in single quotes, each ' written as '\''.
/// Nothing in it is expanded: $, `, \, *, spaces and newlines stay literal.
std::string shellQuote(std::string_view text);

/// A Slurm job name from a suite name: the characters outside [A-Za-z0-9._-] become '_', so
/// that the name is safe in an #SBATCH line and in a comment.
std::string slurmJobName(std::string_view suiteName);

/// A sharded sweep of one suite on Slurm (docs/cluster.md). Every path is absolute: the tasks
/// run on other nodes, in other working directories.
struct SlurmSweep {
  std::string rtplan;     ///< the rtplan executable the tasks run
  std::string suite;      ///< the suite file
  std::string outDir;     ///< shard k writes outDir/shard-k; the merge writes outDir/merged
  std::string suiteName;  ///< for the job names
  std::size_t shards = 1;
  std::size_t cpusPerTask = 1;       ///< --cpus-per-task, and each task's --jobs
  std::vector<std::string> plugins;  ///< passed to every task as --plugin
};

/// The three files of a sweep: the job array (one task per shard), the merge job, and the
/// submit script that queues both, the merge after every task has succeeded.
struct SlurmScripts {
  std::string array;
  std::string merge;
  std::string submit;
};

/// Every user-given string appears in the scripts only as a shellQuote'd word, or sanitised
/// (slurmJobName); the shard count and CPU count are numbers.
SlurmScripts makeSlurmScripts(const SlurmSweep& sweep);

/// The file names makeSlurmScripts' scripts are written to, in outDir.
inline constexpr std::string_view kSlurmArrayFile = "rtplan-array.sbatch";
inline constexpr std::string_view kSlurmMergeFile = "rtplan-merge.sbatch";
inline constexpr std::string_view kSlurmSubmitFile = "submit.sh";

/// Writes the three scripts into sweep.outDir (created if needed), executable; returns their
/// paths. A failed write is a ConfigError naming the file.
std::vector<std::string> writeSlurmScripts(const SlurmSweep& sweep);

}  // namespace rtplan::experiments
