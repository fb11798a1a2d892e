#include "record_json_parts.hpp"

#include <string>

#include <fmt/format.h>

#include "record_reader.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::detail {
namespace {

using nlohmann::json;

template <typename T>
json orNull(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

}  // namespace

json legsJson(const std::vector<LegRecord>& legs) {
  json out = json::array();
  for (const LegRecord& leg : legs) {
    out.push_back({{"goal", {leg.goal.x(), leg.goal.y()}},
                   {"start_s", leg.startS},
                   {"tree_kept", leg.treeKept},
                   {"planning_time_s", orNull(leg.planningTimeS)},
                   {"planning_cpu_s", orNull(leg.planningCpuS)},
                   {"planning_iterations", orNull(leg.planningIterations)},
                   {"arrival_time_s", orNull(leg.arrivalTimeS)},
                   {"executed_cost", leg.executedCost}});
  }
  return out;
}

json collisionJson(const std::optional<CollisionRecord>& collision) {
  if (!collision) {
    return nullptr;
  }
  const CollisionRecord& c = *collision;
  return {{"obstacle", c.obstacle},
          {"obstacle_index", c.obstacleIndex},
          {"shape", c.shape},
          {"motion", c.motion},
          {"sensed_for_s", orNull(c.sensedForS)},
          {"robot_speed", c.robotSpeed},
          {"obstacle_speed", c.obstacleSpeed},
          {"robot_moving_toward", c.robotMovingToward},
          {"path_blocked", c.pathBlocked},
          {"root_blocked", c.rootBlocked},
          {"classification", c.classification}};
}

std::vector<LegRecord> legsFromJson(const json& record, std::string_view source) {
  std::vector<LegRecord> legs;
  const auto it = record.find("legs");
  if (it == record.end()) {
    return legs;
  }
  if (!it->is_array()) {
    throw ConfigError(
        fmt::format("{}: /legs: expected an array, found {}", source, it->type_name()));
  }
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& item = (*it)[i];
    const std::string path = fmt::format("/legs/{}", i);
    if (!item.is_object()) {
      throw ConfigError(
          fmt::format("{}: {}: expected an object, found {}", source, path, item.type_name()));
    }
    const RecordReader in(item, source, path);
    LegRecord leg;
    leg.goal = in.point("goal");
    leg.startS = in.number("start_s");
    leg.treeKept = in.boolean("tree_kept");
    leg.planningTimeS = in.numberOrNull("planning_time_s");
    leg.planningCpuS = in.numberOrNull("planning_cpu_s");
    leg.planningIterations = in.unsignedOrNull("planning_iterations");
    leg.arrivalTimeS = in.numberOrNull("arrival_time_s");
    leg.executedCost = in.number("executed_cost");
    legs.push_back(leg);
  }
  return legs;
}

std::optional<CollisionRecord> collisionFromJson(const json& record, std::string_view source) {
  const auto it = record.find("collision");
  if (it == record.end() || it->is_null()) {
    return std::nullopt;
  }
  if (!it->is_object()) {
    throw ConfigError(fmt::format("{}: /collision: expected an object or null, found {}", source,
                                  it->type_name()));
  }
  const RecordReader in(*it, source, "/collision");
  CollisionRecord c;
  c.obstacle = in.string("obstacle");
  c.obstacleIndex = static_cast<std::size_t>(in.unsignedInteger("obstacle_index"));
  c.shape = in.string("shape");
  c.motion = in.string("motion");
  c.sensedForS = in.numberOrNull("sensed_for_s");
  c.robotSpeed = in.number("robot_speed");
  c.obstacleSpeed = in.number("obstacle_speed");
  c.robotMovingToward = in.boolean("robot_moving_toward");
  c.pathBlocked = in.boolean("path_blocked");
  c.rootBlocked = in.boolean("root_blocked");
  c.classification = in.string("classification");
  if (c.classification != "avoidable" && c.classification != "unavoidable") {
    in.fail("classification",
            fmt::format("expected avoidable or unavoidable, found '{}'", c.classification));
  }
  return c;
}

}  // namespace rtplan::detail
