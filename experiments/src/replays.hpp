#pragma once

// The replay pages an experiment writes beside its report (docs/reports.md, "Replays"): every
// failed trial up to a cap, and one successful trial per group, re-run from their seeds.

#include <cstddef>
#include <string>
#include <vector>

#include "rtplan/experiments/runner.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::experiments {

/// The trial configuration of a suite trial (defined in runner.cpp, which runs trials with it).
TrialConfig trialConfigOf(const Suite& suite, const TrialSpec& spec);

/// Replays of at most this many failed trials per output folder (the first in key order).
inline constexpr std::size_t kMaxFailedReplays = 20;

/// The file name of a trial's replay in DIR/replays/: its key with every character other than
/// a letter, a digit, '-' or '.' as '_', and ".html".
std::string replayFileName(const std::string& key);

/// Picks the trials (see the top of this file) from `trials`, writes DIR/replays/<key>.html for
/// each that has none yet, on `jobs` threads, and DIR/replays/index.json listing them. A trial
/// whose re-run ends otherwise than its record says (a wall-clock-mode suite) is listed with
/// "rerun_status". Returns the number of pages listed.
std::size_t writeReplays(const Suite& suite, const Registries& registries,
                         const std::vector<TrialSpec>& matrix,
                         const std::vector<Scenario>& scenarios,
                         const std::vector<StoredTrial>& trials, const std::string& outDir,
                         std::size_t jobs);

}  // namespace rtplan::experiments
