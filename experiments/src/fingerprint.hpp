#pragma once

// The fingerprint of a trial: everything its result depends on, stored in its record, so that
// resume and merge can refuse to mix results of different settings (docs/experiment-suites.md,
// "Fingerprints").

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"

namespace rtplan::experiments {

/// A hash of the scenario's content (its canonical JSON document): "fnv1a64:<16 hex digits>".
/// A change detector, not a cryptographic hash.
std::string scenarioHash(const Scenario& scenario);

/// {"rtplan", "planner", "scenario", "params", "experiment", "samples", "seed", "dt", "n_e",
/// "time_limit_s", "budget_mode", "tick_budget_us", "wall_clock_cap_s"}: the rtplan version,
/// the planner with its origin and version, the scenario's hash, the planner parameters as
/// resolved (defaults included, so a changed default shows), and the trial settings.
nlohmann::json trialFingerprint(const Suite& suite, const Registries& registries,
                                const TrialSpec& spec, const Scenario& scenario,
                                const std::string& hash);

/// Empty when both fingerprints agree; else "<field> was <stored>, now <expected>" for the
/// first field that differs (a field missing on one side counts as differing).
std::string fingerprintDifference(const nlohmann::json& stored, const nlohmann::json& expected);

/// Checks that the records merged from several folders belong to one sweep: each fingerprint
/// field must agree among the records it is shared by (the rtplan version and trial settings
/// across all of them, the scenario hash per scenario, the planner per configuration, the
/// parameters per configuration and scenario, the seed per repetition).
class MergeConsistency {
 public:
  /// Throws a ConfigError naming both records and the field when `record` disagrees with one
  /// added before.
  void add(const nlohmann::json& record, const std::string& where);

 private:
  struct Seen {
    nlohmann::json value;
    std::string where;
  };
  std::map<std::string, Seen> seen_;  // "<field>@<scope>" -> first value
};

}  // namespace rtplan::experiments
