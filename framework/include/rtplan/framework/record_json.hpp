#pragma once

#include <nlohmann/json.hpp>

#include "rtplan/framework/trial.hpp"

namespace rtplan {

/// The trial record as one JSON object (docs/trial-record.md lists the fields).
nlohmann::json toJson(const TrialRecord& record);

/// The same record without its CPU-time fields: what two runs of one trial must agree on.
nlohmann::json withoutCpuFields(nlohmann::json record);

}  // namespace rtplan
