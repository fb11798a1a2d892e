#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rtplan/framework/trial.hpp"

namespace rtplan {

/// `text` with every byte sequence that is not valid UTF-8 replaced by U+FFFD. Strings that
/// come from outside (exception messages, plugin failure reasons, file names) go through it
/// before they enter a JSON value: serializing invalid UTF-8 throws, and a throw while writing
/// a record would end the whole sweep.
std::string toValidUtf8(std::string_view text);

/// The trial record as one JSON object (docs/trial-record.md lists the fields).
nlohmann::json toJson(const TrialRecord& record);

/// Reads back what toJson writes, every field exactly (numbers are written with round-trip
/// precision). `resolved` is a JSON object, so its entries come back in key order.
/// `planner_origin` and `planner_version` are optional ("builtin" and "" when absent, as in
/// records written before plugins existed); every other field is required. A missing field or
/// a wrong type is a ConfigError "<source>: /<field>: <problem>", e.g.
/// "trials.jsonl:12: /planning_time_s: expected a number or null, found string". Keys it does
/// not know are ignored (the suite's identity fields sit in the same object).
TrialRecord fromJson(const nlohmann::json& record, std::string_view source);

/// The same record without its CPU-time fields: what two runs of one trial must agree on.
nlohmann::json withoutCpuFields(nlohmann::json record);

}  // namespace rtplan
