// The Slurm script emitter (experiments/slurm_script.hpp): shell quoting that a real shell
// reads back unchanged, the job array's directives and command, and sanitised job names.
#include "rtplan/experiments/slurm_script.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

/// What /bin/sh prints for `printf %s <quoted>`, run in an empty folder: the quoted word as the
/// shell sees it, and whether anything in it ran (it would create a file there).
struct ShellReading {
  std::string word;
  bool ranSomething = false;
};

ShellReading readBack(const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("rtplan-quote-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path script = dir / "script.sh";
  std::ofstream(script) << "cd " << shellQuote(dir.string()) << " && printf %s " << shellQuote(text)
                        << " > out.txt\n";
  const std::string command = "/bin/sh " + shellQuote(script.string());
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream out(dir / "out.txt", std::ios::binary);
  std::ostringstream word;
  word << out.rdbuf();
  ShellReading reading{word.str(), false};
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    reading.ranSomething = reading.ranSomething || (name != "script.sh" && name != "out.txt");
  }
  fs::remove_all(dir);
  return reading;
}

TEST(ShellQuote, TheShellReadsBackExactlyTheText) {
  const std::vector<std::string> texts = {
      "",           "plain",      "with space", "it's",       "'",
      "''",         "$(touch x)", "`touch y`",  "${HOME}",    "a\\b\\'c",
      "line\nnext", "*?[a]~",     "-n",         "\"double\"", "semi;colon&&amp|pipe>redirect"};
  for (const std::string& text : texts) {
    const ShellReading reading = readBack(text);
    EXPECT_EQ(reading.word, text);
    EXPECT_FALSE(reading.ranSomething) << text;
  }
}

TEST(ShellQuote, QuotesEveryWordAndEscapesSingleQuotes) {
  EXPECT_EQ(shellQuote("abc"), "'abc'");
  EXPECT_EQ(shellQuote(""), "''");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
}

TEST(SlurmJobName, KeepsOnlySafeCharacters) {
  EXPECT_EQ(slurmJobName("paper_v2.1-b"), "rtplan-paper_v2.1-b");
  EXPECT_EQ(slurmJobName("a b\n#SBATCH --x$(y)'"), "rtplan-a_b__SBATCH_--x__y__");
}

SlurmSweep sweepIn(const std::string& dir) {
  SlurmSweep sweep;
  sweep.rtplan = "/opt/rtplan/bin/rtplan";
  sweep.suite = dir + "/suite.json";
  sweep.outDir = dir + "/out";
  sweep.suiteName = "quick";
  sweep.shards = 4;
  sweep.cpusPerTask = 2;
  return sweep;
}

TEST(SlurmScripts, ArrayHasOneTaskPerShardAndRunsItsShard) {
  const SlurmScripts scripts = makeSlurmScripts(sweepIn("/data/sweeps"));
  EXPECT_THAT(scripts.array, HasSubstr("\n#SBATCH --array=0-3\n"));
  EXPECT_THAT(scripts.array, HasSubstr("\n#SBATCH --job-name=rtplan-quick\n"));
  EXPECT_THAT(scripts.array, HasSubstr("\n#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(scripts.array, HasSubstr("\nrtplan='/opt/rtplan/bin/rtplan'\n"));
  EXPECT_THAT(scripts.array, HasSubstr("\nsuite='/data/sweeps/suite.json'\n"));
  EXPECT_THAT(scripts.array, HasSubstr("\nout='/data/sweeps/out'\nshards=4\n"));
  EXPECT_THAT(scripts.array,
              HasSubstr("experiment \"$suite\" --shard \"$task/$shards\" \\\n"
                        "  --out \"$out/shard-$task\" --jobs \"${SLURM_CPUS_PER_TASK:-2}\""));
  EXPECT_THAT(scripts.merge, HasSubstr("merge --out \"$out/merged\" \"${dirs[@]}\""));
  EXPECT_THAT(scripts.merge, Not(HasSubstr("--array")));
  EXPECT_THAT(scripts.submit, HasSubstr("--dependency=\"afterok:$array\""));
  // The #SBATCH directives come before the first command, or sbatch ignores them.
  EXPECT_LT(scripts.array.find("#SBATCH --array"), scripts.array.find("\nset -euo pipefail"));
}

TEST(SlurmScripts, UserStringsAppearOnlyQuoted) {
  const std::string hostile = "/tmp/it's $(touch PWNED) `id`\n#SBATCH --partition=evil";
  SlurmSweep sweep = sweepIn(hostile);
  sweep.suiteName = "x\n#SBATCH --partition=evil";
  sweep.plugins = {hostile + "/libp.so"};
  const SlurmScripts scripts = makeSlurmScripts(sweep);
  for (const std::string* script : {&scripts.array, &scripts.merge, &scripts.submit}) {
    EXPECT_THAT(*script, HasSubstr("\nout=" + shellQuote(hostile + "/out") + "\n"));
    EXPECT_THAT(*script,
                HasSubstr("\nplugins=(--plugin " + shellQuote(hostile + "/libp.so") + ")"));
    EXPECT_THAT(*script, Not(HasSubstr("\n#SBATCH --partition=evil\n#")));
  }
  EXPECT_THAT(scripts.array, HasSubstr("\n#SBATCH --job-name=rtplan-x__SBATCH_--partition_evil\n"));
}

TEST(SlurmScripts, RefusesRelativePaths) {
  SlurmSweep sweep = sweepIn("/data");
  sweep.outDir = "results/out";
  EXPECT_THROW(makeSlurmScripts(sweep), ConfigError);
  sweep = sweepIn("/data");
  sweep.shards = 0;
  EXPECT_THROW(makeSlurmScripts(sweep), ConfigError);
}

}  // namespace
}  // namespace rtplan::experiments
