#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/framework/trial.hpp"

namespace rtplan::detail {

/// The record's "legs" array and "collision" object (null without a collision).
nlohmann::json legsJson(const std::vector<LegRecord>& legs);
nlohmann::json collisionJson(const std::optional<CollisionRecord>& collision);

/// Their readers; `record` is the whole record object, in which both keys are optional
/// (records written before they existed). Errors name the source and the field.
std::vector<LegRecord> legsFromJson(const nlohmann::json& record, std::string_view source);
std::optional<CollisionRecord> collisionFromJson(const nlohmann::json& record,
                                                 std::string_view source);

}  // namespace rtplan::detail
