// toJson(Scenario): the scenario as a document of the format parseScenario reads
// (docs/scenario-format.md); parseScenario(toJson(s)) gives s back (the fuzz target checks it).
#include <string>
#include <variant>

#include <fmt/format.h>

#include "json_fields.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::environments {
namespace {

using detail::Json;
using detail::kScenarioFormat;

Json pointJson(const Vec2& p) { return Json::array({p.x(), p.y()}); }

template <typename... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <typename... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

Json motionJson(const MotionModel& motion) {
  return std::visit(
      Overloaded{
          [](const RandomWalkMotion& m) {
            Json j{{"model", "random_walk"}, {"speed", m.speed}, {"smoothing", m.smoothing}};
            if (m.rateHz > 0.0) {
              j["rate_hz"] = m.rateHz;
            }
            return j;
          },
          [](const StraightLineMotion& m) {
            return Json{{"model", "straight_line"},
                        {"speed", m.speed},
                        {"direction", pointJson(m.direction)},
                        {"cross_center", m.crossCenter}};
          },
          [](const BackAndForthMotion& m) {
            return Json{{"model", "back_and_forth"},
                        {"speed", m.speed},
                        {"direction", pointJson(m.direction)},
                        {"toward_center", m.towardCenter}};
          },
          [](const WaypointMotion& m) {
            Json points = Json::array();
            for (const Vec2& p : m.points) {
              points.push_back(pointJson(p));
            }
            return Json{{"model", "waypoints"},
                        {"speed", m.speed},
                        {"points", std::move(points)},
                        {"loop", m.loop},
                        {"random_phase", m.randomPhase}};
          },
          [](const PingPongMotion& m) {
            return Json{{"model", "ping_pong"},
                        {"speed", m.speed},
                        {"a", pointJson(m.a)},
                        {"b", pointJson(m.b)},
                        {"random_phase", m.randomPhase}};
          },
          [](const PedestrianMotion& m) {
            return Json{
                {"model", "pedestrian"}, {"speed", m.speed}, {"time_constant_s", m.timeConstantS}};
          },
      },
      motion);
}

Json shapeJson(const ObstacleShape& shape) {
  if (const auto* disc = std::get_if<DiscShape>(&shape)) {
    return Json{{"type", "disc"}, {"radius", disc->radius}};
  }
  return Json{{"type", "box"}, {"size", pointJson(std::get<BoxShape>(shape).size)}};
}

}  // namespace

Json toJson(const Scenario& scenario) {
  if (!scenario.world) {
    throw ConfigError(fmt::format("scenario '{}' has no world to write", scenario.name));
  }
  const StaticWorld& world = *scenario.world;
  Json boxes = Json::array();
  for (const Box& box : world.boxes()) {
    boxes.push_back(Json{{"min", pointJson(box.min)}, {"max", pointJson(box.max)}});
  }
  Json circles = Json::array();
  for (const Circle& circle : world.circles()) {
    circles.push_back(Json{{"center", pointJson(circle.center)}, {"radius", circle.radius}});
  }
  Json dynamic = Json::array();
  for (const DynamicObstacleSpec& spec : scenario.dynamicObstacles) {
    Json item{{"name", spec.name},
              {"shape", shapeJson(spec.shape)},
              {"start", pointJson(spec.start)},
              {"motion", motionJson(spec.motion)},
              {"seed", spec.seed},
              {"collides_with_static", spec.collidesWithStatic}};
    if (!spec.startChoices.empty()) {
      Json choices = Json::array();
      for (const Vec2& p : spec.startChoices) {
        choices.push_back(pointJson(p));
      }
      item["start_choices"] = std::move(choices);
    }
    dynamic.push_back(std::move(item));
  }
  const Box& b = world.bounds();
  Json doc{{"format", kScenarioFormat},
           {"name", scenario.name},
           {"description", scenario.description},
           {"bounds", {{"x", {b.min.x(), b.max.x()}}, {"y", {b.min.y(), b.max.y()}}}},
           {"start", pointJson(scenario.start)},
           {"goal", pointJson(scenario.goal)},
           {"robot", {{"radius", scenario.robot.radius}, {"speed", scenario.robot.speed}}},
           {"goal_tolerance", scenario.goalTolerance},
           {"blocking_radius", scenario.blockingRadius},
           {"sensing_range", scenario.sensingRange},
           {"obstacles", {{"boxes", std::move(boxes)}, {"circles", std::move(circles)}}},
           {"dynamic_obstacles", std::move(dynamic)}};
  if (scenario.optimalCost) {
    doc["optimal_cost"] = *scenario.optimalCost;
  }
  if (world.freeArea()) {
    doc["free_area"] = *world.freeArea();
  }
  if (!scenario.goals.empty()) {
    Json goals = Json::array();
    for (const GoalStop& stop : scenario.goals) {
      goals.push_back(Json{{"position", pointJson(stop.position)}, {"dwell_s", stop.dwellS}});
    }
    doc.erase("goal");
    doc["goals"] = std::move(goals);
  }
  return doc;
}

}  // namespace rtplan::environments
