#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/framework/trial.hpp"

/// The typed form of one line of a sweep's trials.jsonl: a trial record plus what the suite
/// adds to it (docs/trial-record.md, "Fields added by rtplan experiment"). Everything after the
/// trial (the summary, `rtplan compare`, the report's statistics) reads trials in this form.
namespace rtplan::metrics {

/// Who a trial is within its suite.
struct TrialIdentity {
  std::string suite;   ///< the suite's name
  std::string key;     ///< unique in the suite: scenario/config/exp<e>/n<samples>/rep<r>
  std::string config;  ///< the planner configuration's name in the suite
  std::string label;   ///< its display name
  int repetition = 0;  ///< trials of one repetition share their seed (paired comparisons)
  /// The claim sets the suite names (experiments/claims.hpp); analysis settings carried along
  /// so that the records alone are enough to summarise merged shards.
  std::vector<std::string> claimSets;
};

/// One trial of a sweep, or a standalone record (`rtplan run --json`) without an identity.
struct SuiteTrial {
  std::optional<TrialIdentity> identity;
  /// The record. For a trial that threw (`error` set) only scenario, planner, experiment,
  /// samples and seed are meaningful; the other fields keep their defaults.
  TrialRecord record;
  std::optional<std::string> error;  ///< the exception message of a trial that threw

  /// "error" for a trial that threw, else the record's status ("reached_goal", ...).
  std::string_view status() const;
  /// The configuration: the identity's, else the planner (a standalone record's planner is
  /// its own configuration).
  const std::string& config() const;
  /// The display label: the identity's, else config().
  const std::string& label() const;
};

/// The JSON object of a trials.jsonl line: rtplan::toJson(record) plus `suite`, `key`,
/// `config`, `label`, `repetition` and `claims`; for a trial that threw, the five meaningful
/// record fields, `"status": "error"` and `error` instead of the full record.
nlohmann::json toJson(const SuiteTrial& trial);

/// Reads what toJson writes. With `key` present the other identity fields are required (a
/// suite trial); without it the object is a standalone record. A missing required field or a
/// wrong type is a ConfigError "<source>: /<field>: <problem>". Unknown keys are ignored.
SuiteTrial suiteTrialFromJson(const nlohmann::json& object, std::string_view source);

/// The canonical order of trials: by key, then by every other field (standalone records have
/// no key, and even duplicates need a defined order). Returns the indices of `trials` in that
/// order. Outputs computed in this order do not depend on the order in which trials finished.
std::vector<std::size_t> canonicalOrder(const std::vector<SuiteTrial>& trials);
/// Sorts trials into the canonical order.
void sortCanonically(std::vector<SuiteTrial>& trials);

}  // namespace rtplan::metrics
