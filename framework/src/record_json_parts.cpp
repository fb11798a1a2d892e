#include "record_json_parts.hpp"

#include <string>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan::detail {
namespace {

using nlohmann::json;

template <typename T>
json orNull(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

/// Typed reads of one nested object, with errors "<source>: /<path>/<field>: <problem>".
class PartReader {
 public:
  PartReader(const json& object, std::string_view source, std::string path)
      : object_(object), source_(source), path_(std::move(path)) {}

  [[noreturn]] void fail(std::string_view field, std::string_view problem) const {
    throw ConfigError(fmt::format("{}: {}/{}: {}", source_, path_, field, problem));
  }
  const json& required(std::string_view field) const {
    const auto it = object_.find(field);
    if (it == object_.end()) {
      fail(field, "missing");
    }
    return *it;
  }
  double number(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_number()) {
      fail(field, fmt::format("expected a number, found {}", v.type_name()));
    }
    return v.get<double>();
  }
  std::optional<double> numberOrNull(std::string_view field) const {
    return required(field).is_null() ? std::nullopt : std::optional<double>(number(field));
  }
  std::uint64_t count(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_number_unsigned()) {
      fail(field, fmt::format("expected a non-negative integer, found {}", v.dump()));
    }
    return v.get<std::uint64_t>();
  }
  std::optional<std::uint64_t> countOrNull(std::string_view field) const {
    return required(field).is_null() ? std::nullopt : std::optional<std::uint64_t>(count(field));
  }
  bool boolean(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_boolean()) {
      fail(field, fmt::format("expected true or false, found {}", v.type_name()));
    }
    return v.get<bool>();
  }
  std::string string(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_string()) {
      fail(field, fmt::format("expected a string, found {}", v.type_name()));
    }
    return v.get<std::string>();
  }
  Vec2 point(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      fail(field, "expected [x, y]");
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }

 private:
  const json& object_;
  std::string_view source_;
  std::string path_;
};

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
    const PartReader in(item, source, path);
    LegRecord leg;
    leg.goal = in.point("goal");
    leg.startS = in.number("start_s");
    leg.treeKept = in.boolean("tree_kept");
    leg.planningTimeS = in.numberOrNull("planning_time_s");
    leg.planningCpuS = in.numberOrNull("planning_cpu_s");
    leg.planningIterations = in.countOrNull("planning_iterations");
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
  const PartReader in(*it, source, "/collision");
  CollisionRecord c;
  c.obstacle = in.string("obstacle");
  c.obstacleIndex = static_cast<std::size_t>(in.count("obstacle_index"));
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
