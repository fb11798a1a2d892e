#include "rtplan/environments/scenario_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "json_fields.hpp"
#include "rtplan/environments/occupancy_map.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"
#include "rtplan/framework/json_document.hpp"

namespace rtplan::environments {
namespace {

using detail::childPath;
using detail::FieldReader;
using detail::Json;
using detail::kScenarioFormat;

/// Static obstacles (boxes, circles and grid cells together) and dynamic obstacles a scenario
/// may have: far above any real scene (the built-in maze has a few hundred), low enough that
/// a typo such as a 10^4 x 10^4 box grid fails at load instead of after minutes of planning
/// and gigabytes of memory.
constexpr std::size_t kMaxStaticObstacles = 100000;
constexpr std::size_t kMaxDynamicObstacles = 10000;

/// The static obstacles of a document, each with a label for collision messages (StaticWorld
/// keeps only the geometry).
struct StaticObstacles {
  std::vector<Box> boxes;
  std::vector<std::string> boxLabels;
  std::vector<Circle> circles;
  std::vector<std::string> circleLabels;
};

/// "maze" for "scenarios/maze.json" and for "builtin:maze".
std::string defaultName(std::string_view source) {
  const auto cut = source.find_last_of("/:\\");
  std::string_view stem = cut == std::string_view::npos ? source : source.substr(cut + 1);
  if (const auto dot = stem.rfind('.'); dot != std::string_view::npos && dot > 0) {
    stem = stem.substr(0, dot);
  }
  return std::string(stem);
}

std::string label(std::string_view kind, const std::string& name, const std::string& path) {
  return name.empty() ? fmt::format("{} {}", kind, path)
                      : fmt::format("{} '{}' ({})", kind, name, path);
}

std::string optionalName(const FieldReader& in, const Json& object, const std::string& path) {
  const Json* name = FieldReader::optional(object, "name");
  return name ? in.string(*name, childPath(path, "name")) : std::string();
}

Box parseBounds(const FieldReader& in, const Json& value, const std::string& path) {
  in.object(value, path, {"x", "y"});
  const auto [xMin, xMax] = in.interval(in.required(value, path, "x"), childPath(path, "x"));
  const auto [yMin, yMax] = in.interval(in.required(value, path, "y"), childPath(path, "y"));
  return Box{Vec2(xMin, yMin), Vec2(xMax, yMax)};
}

/// A box given by center and size must still have min < max once rounded to doubles (a tiny
/// size at a large coordinate does not), or it could not be written out and read back.
Box representableBox(const FieldReader& in, const Vec2& center, const Vec2& size,
                     const std::string& path) {
  Box box = Box::fromCenter(center, size);
  if (!(box.min.x() < box.max.x() && box.min.y() < box.max.y())) {
    in.fail(path, fmt::format("a box of size [{}, {}] at [{}, {}] is too small to represent",
                              size.x(), size.y(), center.x(), center.y()));
  }
  return box;
}

void requireRoom(const FieldReader& in, const std::string& path, std::size_t have,
                 std::size_t adding, std::size_t limit, std::string_view what) {
  if (adding > limit || have > limit - adding) {
    in.fail(path, fmt::format("more than {} {} in one scenario", limit, what));
  }
}

/// {"min": [x, y], "max": [x, y]} or {"center": [x, y], "size": [w, h]}.
Box parseBox(const FieldReader& in, const Json& value, const std::string& path) {
  in.object(value, path, {"name", "min", "max", "center", "size"});
  const bool corners = value.contains("min") || value.contains("max");
  const bool centered = value.contains("center") || value.contains("size");
  if (corners == centered) {
    in.fail(path, R"(give either "min" and "max" or "center" and "size")");
  }
  if (centered) {
    const Vec2 center = in.point(in.required(value, path, "center"), childPath(path, "center"));
    const Vec2 size = in.size(in.required(value, path, "size"), childPath(path, "size"));
    return representableBox(in, center, size, childPath(path, "size"));
  }
  const Vec2 lo = in.point(in.required(value, path, "min"), childPath(path, "min"));
  const Vec2 hi = in.point(in.required(value, path, "max"), childPath(path, "max"));
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) {
    in.fail(childPath(path, "max"),
            fmt::format("must exceed min in both coordinates, found min [{}, {}], max [{}, {}]",
                        lo.x(), lo.y(), hi.x(), hi.y()));
  }
  return Box{lo, hi};
}

std::vector<double> parseCoordinates(const FieldReader& in, const Json& value,
                                     const std::string& path) {
  in.array(value, path);
  if (value.empty()) {
    in.fail(path, "must not be empty");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(in.number(value[i], childPath(path, i)));
  }
  return out;
}

StaticObstacles parseObstacles(const FieldReader& in, const Json& value, const std::string& path) {
  in.object(value, path, {"boxes", "circles", "box_grids"});
  StaticObstacles out;
  if (const Json* boxes = FieldReader::optional(value, "boxes")) {
    const std::string listPath = childPath(path, "boxes");
    in.array(*boxes, listPath);
    requireRoom(in, listPath, 0, boxes->size(), kMaxStaticObstacles, "static obstacles");
    for (std::size_t i = 0; i < boxes->size(); ++i) {
      const std::string itemPath = childPath(listPath, i);
      out.boxes.push_back(parseBox(in, (*boxes)[i], itemPath));
      out.boxLabels.push_back(label("box", optionalName(in, (*boxes)[i], itemPath), itemPath));
    }
  }
  if (const Json* circles = FieldReader::optional(value, "circles")) {
    const std::string listPath = childPath(path, "circles");
    in.array(*circles, listPath);
    requireRoom(in, listPath, out.boxes.size(), circles->size(), kMaxStaticObstacles,
                "static obstacles");
    for (std::size_t i = 0; i < circles->size(); ++i) {
      const std::string itemPath = childPath(listPath, i);
      const Json& item = in.object((*circles)[i], itemPath, {"name", "center", "radius"});
      Circle circle{
          in.point(in.required(item, itemPath, "center"), childPath(itemPath, "center")),
          in.positive(in.required(item, itemPath, "radius"), childPath(itemPath, "radius"))};
      out.circles.push_back(circle);
      out.circleLabels.push_back(label("circle", optionalName(in, item, itemPath), itemPath));
    }
  }
  if (const Json* grids = FieldReader::optional(value, "box_grids")) {
    const std::string listPath = childPath(path, "box_grids");
    in.array(*grids, listPath);
    for (std::size_t g = 0; g < grids->size(); ++g) {
      const std::string itemPath = childPath(listPath, g);
      const Json& item =
          in.object((*grids)[g], itemPath, {"name", "centers_x", "centers_y", "size"});
      const auto xs = parseCoordinates(in, in.required(item, itemPath, "centers_x"),
                                       childPath(itemPath, "centers_x"));
      const auto ys = parseCoordinates(in, in.required(item, itemPath, "centers_y"),
                                       childPath(itemPath, "centers_y"));
      const Vec2 size = in.size(in.required(item, itemPath, "size"), childPath(itemPath, "size"));
      const std::string gridLabel = label("box_grid", optionalName(in, item, itemPath), itemPath);
      // Checked before expanding: xs x ys cells is where a small file becomes a huge scene.
      const std::size_t cells =
          ys.size() <= kMaxStaticObstacles / xs.size() ? xs.size() * ys.size() : SIZE_MAX;
      requireRoom(in, itemPath, out.boxes.size() + out.circles.size(), cells, kMaxStaticObstacles,
                  "static obstacles (grid cells count one each)");
      for (const double y : ys) {
        for (const double x : xs) {
          out.boxes.push_back(representableBox(in, Vec2(x, y), size, itemPath));
          out.boxLabels.push_back(fmt::format("{} cell ({}, {})", gridLabel, x, y));
        }
      }
    }
  }
  return out;
}

/// The boxes of a map_server map ("map": {"yaml": ..., "unknown_is_obstacle": ...}), added
/// after the document's own obstacles; the map's extent and free area come back too.
struct MapObstacles {
  Box extent;
  OccupancyGrid grid;
  bool unknownIsObstacle = true;
};

MapObstacles parseMap(const FieldReader& in, const Json& value, const std::string& path,
                      std::string_view source, StaticObstacles& out) {
  in.object(value, path, {"yaml", "unknown_is_obstacle"});
  const std::string yamlPath = childPath(path, "yaml");
  std::filesystem::path yaml(in.string(in.required(value, path, "yaml"), yamlPath));
  // Relative to the scenario file, as the YAML's image is relative to the YAML.
  if (yaml.is_relative() && source.rfind("builtin:", 0) != 0) {
    yaml = std::filesystem::path(std::string(source)).parent_path() / yaml;
  }
  MapObstacles map;
  if (const Json* unknown = FieldReader::optional(value, "unknown_is_obstacle")) {
    map.unknownIsObstacle = in.boolean(*unknown, childPath(path, "unknown_is_obstacle"));
  }
  try {
    map.grid = loadOccupancyMap(yaml.string());
  } catch (const ConfigError& e) {
    in.fail(yamlPath, e.what());
  }
  map.extent = gridExtent(map.grid);
  std::vector<std::array<int, 4>> ranges;
  const std::size_t room =
      kMaxStaticObstacles - std::min(kMaxStaticObstacles, out.boxes.size() + out.circles.size());
  std::vector<Box> boxes = mergeObstacleCells(map.grid, map.unknownIsObstacle, &ranges, room);
  requireRoom(in, yamlPath, out.boxes.size() + out.circles.size(), boxes.size(),
              kMaxStaticObstacles, "static obstacles (the map's merged cell boxes count one each)");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    out.boxes.push_back(boxes[i]);
    out.boxLabels.push_back(fmt::format("map {} cells columns {}..{}, rows {}..{}",
                                        map.grid.yamlPath, ranges[i][0], ranges[i][1], ranges[i][2],
                                        ranges[i][3]));
  }
  return map;
}

ObstacleShape parseShape(const FieldReader& in, const Json& value, const std::string& path) {
  if (!value.is_object()) {
    in.wrongType(path, "an object", value);
  }
  const std::string typePath = childPath(path, "type");
  const std::string type = in.string(in.required(value, path, "type"), typePath);
  if (type == "disc") {
    in.object(value, path, {"type", "radius"});
    return DiscShape{in.positive(in.required(value, path, "radius"), childPath(path, "radius"))};
  }
  if (type == "box") {
    in.object(value, path, {"type", "size"});
    return BoxShape{in.size(in.required(value, path, "size"), childPath(path, "size"))};
  }
  in.fail(typePath, fmt::format("unknown shape type '{}'; known: disc, box", type));
}

/// A non-zero direction vector.
Vec2 parseDirection(const FieldReader& in, const Json& value, const std::string& path) {
  Vec2 direction = in.point(value, path);
  if (!(direction.norm() > 0.0)) {
    in.fail(path, "must be non-zero");
  }
  return direction;
}

MotionModel parseMotion(const FieldReader& in, const Json& value, const std::string& path) {
  if (!value.is_object()) {
    in.wrongType(path, "an object", value);
  }
  const std::string modelPath = childPath(path, "model");
  const std::string model = in.string(in.required(value, path, "model"), modelPath);
  auto field = [&](std::string_view key) { return FieldReader::optional(value, key); };
  auto at = [&](std::string_view key) { return childPath(path, key); };
  if (model == "random_walk") {
    in.object(value, path, {"model", "speed", "smoothing", "rate_hz"});
    RandomWalkMotion m;
    if (const Json* v = field("speed")) m.speed = in.nonNegative(*v, at("speed"));
    if (const Json* v = field("rate_hz")) m.rateHz = in.nonNegative(*v, at("rate_hz"));
    if (const Json* v = field("smoothing")) {
      m.smoothing = in.nonNegative(*v, at("smoothing"));
      if (!(m.smoothing < 1.0)) {
        in.fail(at("smoothing"), fmt::format("must be in [0, 1), found {}", m.smoothing));
      }
    }
    return m;
  }
  if (model == "straight_line") {
    in.object(value, path, {"model", "speed", "direction", "cross_center"});
    StraightLineMotion m;
    if (const Json* v = field("speed")) m.speed = in.nonNegative(*v, at("speed"));
    if (const Json* v = field("direction")) m.direction = parseDirection(in, *v, at("direction"));
    if (const Json* v = field("cross_center")) m.crossCenter = in.boolean(*v, at("cross_center"));
    return m;
  }
  if (model == "back_and_forth") {
    in.object(value, path, {"model", "speed", "direction", "toward_center"});
    BackAndForthMotion m;
    if (const Json* v = field("speed")) m.speed = in.nonNegative(*v, at("speed"));
    if (const Json* v = field("direction")) m.direction = parseDirection(in, *v, at("direction"));
    if (const Json* v = field("toward_center")) {
      m.towardCenter = in.boolean(*v, at("toward_center"));
    }
    return m;
  }
  if (model == "waypoints") {
    in.object(value, path, {"model", "speed", "points", "loop", "random_phase"});
    WaypointMotion m;
    if (const Json* v = field("speed")) m.speed = in.nonNegative(*v, at("speed"));
    const Json& points = in.array(in.required(value, path, "points"), at("points"));
    if (points.empty()) {
      in.fail(at("points"), "must not be empty");
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      m.points.push_back(in.point(points[i], childPath(at("points"), i)));
    }
    if (const Json* v = field("loop")) m.loop = in.boolean(*v, at("loop"));
    if (const Json* v = field("random_phase")) m.randomPhase = in.boolean(*v, at("random_phase"));
    return m;
  }
  if (model == "ping_pong") {
    in.object(value, path, {"model", "speed", "a", "b", "random_phase"});
    PingPongMotion m;
    if (const Json* v = field("speed")) m.speed = in.nonNegative(*v, at("speed"));
    m.a = in.point(in.required(value, path, "a"), at("a"));
    m.b = in.point(in.required(value, path, "b"), at("b"));
    if (const Json* v = field("random_phase")) m.randomPhase = in.boolean(*v, at("random_phase"));
    return m;
  }
  if (model == "pedestrian") {
    in.object(value, path, {"model", "speed", "time_constant_s"});
    PedestrianMotion m;
    if (const Json* v = field("speed")) m.speed = in.nonNegative(*v, at("speed"));
    if (const Json* v = field("time_constant_s")) {
      m.timeConstantS = in.positive(*v, at("time_constant_s"));
    }
    return m;
  }
  in.fail(modelPath, fmt::format("unknown motion model '{}'; known: random_walk, straight_line, "
                                 "back_and_forth, waypoints, ping_pong, pedestrian",
                                 model));
}

DynamicObstacleSpec parseDynamicObstacle(const FieldReader& in, const Json& value,
                                         const std::string& path, std::size_t index) {
  in.object(value, path,
            {"name", "shape", "start", "start_choices", "motion", "seed", "collides_with_static"});
  DynamicObstacleSpec spec;
  spec.name = optionalName(in, value, path);
  if (spec.name.empty()) {
    spec.name = fmt::format("obstacle {}", index);
  }
  spec.shape = parseShape(in, in.required(value, path, "shape"), childPath(path, "shape"));
  spec.motion = parseMotion(in, in.required(value, path, "motion"), childPath(path, "motion"));
  // A shuttle starts at its end a unless the file says otherwise.
  const auto* pingPong = std::get_if<PingPongMotion>(&spec.motion);
  if (pingPong != nullptr && FieldReader::optional(value, "start") == nullptr) {
    spec.start = pingPong->a;
  } else {
    spec.start = in.point(in.required(value, path, "start"), childPath(path, "start"));
  }
  if (const Json* choices = FieldReader::optional(value, "start_choices")) {
    const std::string choicesPath = childPath(path, "start_choices");
    in.array(*choices, choicesPath);
    for (std::size_t i = 0; i < choices->size(); ++i) {
      spec.startChoices.push_back(in.point((*choices)[i], childPath(choicesPath, i)));
    }
  }
  if (const Json* seed = FieldReader::optional(value, "seed")) {
    spec.seed = in.unsignedInteger(*seed, childPath(path, "seed"));
  }
  if (const Json* collides = FieldReader::optional(value, "collides_with_static")) {
    spec.collidesWithStatic = in.boolean(*collides, childPath(path, "collides_with_static"));
  }
  return spec;
}

/// "goals": [{"position": [x, y], "dwell_s": t}, ...], exclusive with "goal". One entry is
/// the same as "goal"; it is kept as a sequence of one.
std::vector<GoalStop> parseGoals(const FieldReader& in, const Json& doc) {
  const Json* list = FieldReader::optional(doc, "goals");
  if (list == nullptr) {
    return {};
  }
  if (FieldReader::optional(doc, "goal") != nullptr) {
    in.fail("/goals", "give either 'goal' or 'goals', not both");
  }
  in.array(*list, "/goals");
  if (list->empty()) {
    in.fail("/goals", "must not be empty");
  }
  std::vector<GoalStop> goals;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = childPath("/goals", i);
    const Json& item = in.object((*list)[i], path, {"position", "dwell_s"});
    GoalStop stop;
    stop.position = in.point(in.required(item, path, "position"), childPath(path, "position"));
    if (const Json* dwell = FieldReader::optional(item, "dwell_s")) {
      stop.dwellS = in.nonNegative(*dwell, childPath(path, "dwell_s"));
    }
    goals.push_back(stop);
  }
  return goals;
}

/// The robot must fit at the start and at the goal; the message says why it does not.
void requireFree(const FieldReader& in, const std::string& path, std::string_view what,
                 const Vec2& p, double radius, const StaticWorld& world,
                 const StaticObstacles& obstacles) {
  if (world.isDiscFree(p, radius)) {
    return;
  }
  const Box& b = world.bounds();
  if (!b.contains(p)) {
    in.fail(path, fmt::format("{} ({}, {}) is outside the bounds x in [{}, {}], y in [{}, {}]",
                              what, p.x(), p.y(), b.min.x(), b.max.x(), b.min.y(), b.max.y()));
  }
  std::string culprit = "a static obstacle";
  for (std::size_t i = 0; i < obstacles.boxes.size(); ++i) {
    if (distance(p, obstacles.boxes[i]) <= radius) {
      culprit = obstacles.boxLabels[i];
      break;
    }
  }
  for (std::size_t i = 0; i < obstacles.circles.size() && culprit == "a static obstacle"; ++i) {
    const Circle& c = obstacles.circles[i];
    if ((p - c.center).norm() - c.radius <= radius) {
      culprit = obstacles.circleLabels[i];
      break;
    }
  }
  in.fail(path, fmt::format("{} ({}, {}) is in collision with {} for a robot of radius {}", what,
                            p.x(), p.y(), culprit, radius));
}

Scenario parseScenarioDocument(const FieldReader& in, const Json& doc, std::string_view source) {
  if (!doc.is_object()) {
    in.wrongType("", "an object", doc);
  }
  // The version first: a newer file may have keys that this reader does not know.
  const std::string format = in.string(in.required(doc, "", "format"), "/format");
  if (format != kScenarioFormat) {
    in.fail("/format",
            fmt::format("unsupported format '{}'; expected '{}'", format, kScenarioFormat));
  }
  in.object(doc, "",
            {"format", "name", "description", "bounds", "start", "goal", "goals", "robot",
             "goal_tolerance", "blocking_radius", "sensing_range", "optimal_cost", "obstacles",
             "dynamic_obstacles", "map", "free_area"});
  Scenario s;
  const Json* name = FieldReader::optional(doc, "name");
  s.name = name ? in.string(*name, "/name") : defaultName(source);
  if (const Json* description = FieldReader::optional(doc, "description")) {
    s.description = in.string(*description, "/description");
  }
  const Json* mapValue = FieldReader::optional(doc, "map");
  const Json* boundsValue = FieldReader::optional(doc, "bounds");
  if (boundsValue == nullptr && mapValue == nullptr) {
    in.required(doc, "", "bounds");  // the missing-key message
  }
  s.start = in.point(in.required(doc, "", "start"), "/start");
  s.goals = parseGoals(in, doc);
  s.goal =
      s.goals.empty() ? in.point(in.required(doc, "", "goal"), "/goal") : s.goals.front().position;

  const Json& robot = in.object(in.required(doc, "", "robot"), "/robot", {"radius", "speed"});
  s.robot.radius = in.positive(in.required(robot, "/robot", "radius"), "/robot/radius");
  s.robot.speed = in.positive(in.required(robot, "/robot", "speed"), "/robot/speed");
  const Json* tolerance = FieldReader::optional(doc, "goal_tolerance");
  s.goalTolerance = tolerance ? in.positive(*tolerance, "/goal_tolerance") : s.robot.radius;
  s.blockingRadius = in.nonNegative(in.required(doc, "", "blocking_radius"), "/blocking_radius");
  s.sensingRange = in.nonNegative(in.required(doc, "", "sensing_range"), "/sensing_range");
  if (const Json* cost = FieldReader::optional(doc, "optimal_cost")) {
    s.optimalCost = in.positive(*cost, "/optimal_cost");
  }

  StaticObstacles obstacles;
  if (const Json* value = FieldReader::optional(doc, "obstacles")) {
    obstacles = parseObstacles(in, *value, "/obstacles");
  }
  const bool ownObstacles = !obstacles.boxes.empty() || !obstacles.circles.empty();
  std::optional<double> freeArea;
  if (const Json* area = FieldReader::optional(doc, "free_area")) {
    if (mapValue != nullptr) {
      in.fail("/free_area", "a scenario with a map takes its free area from the map's cells");
    }
    freeArea = in.positive(*area, "/free_area");
  }
  Box bounds;
  std::optional<MapObstacles> map;
  if (mapValue != nullptr) {
    map = parseMap(in, *mapValue, "/map", source, obstacles);
  }
  bounds = boundsValue ? parseBounds(in, *boundsValue, "/bounds") : map->extent;
  // The map's free cells are the free measure, unless the file adds obstacles of its own
  // (their overlap with the free cells is not computed; the planners then sample it).
  if (map && !ownObstacles) {
    freeArea = freeAreaWithin(map->grid, map->unknownIsObstacle, bounds);
  }
  if (const Json* list = FieldReader::optional(doc, "dynamic_obstacles")) {
    in.array(*list, "/dynamic_obstacles");
    requireRoom(in, "/dynamic_obstacles", 0, list->size(), kMaxDynamicObstacles,
                "dynamic obstacles");
    for (std::size_t i = 0; i < list->size(); ++i) {
      s.dynamicObstacles.push_back(
          parseDynamicObstacle(in, (*list)[i], childPath("/dynamic_obstacles", i), i));
    }
  }
  auto world =
      std::make_shared<const StaticWorld>(bounds, obstacles.boxes, obstacles.circles, freeArea);
  requireFree(in, "/start", "start", s.start, s.robot.radius, *world, obstacles);
  if (s.goals.empty()) {
    requireFree(in, "/goal", "goal", s.goal, s.robot.radius, *world, obstacles);
  }
  for (std::size_t i = 0; i < s.goals.size(); ++i) {
    requireFree(in, childPath(childPath("/goals", i), "position"), fmt::format("goal {}", i),
                s.goals[i].position, s.robot.radius, *world, obstacles);
  }
  s.world = std::move(world);
  return s;
}

}  // namespace

Scenario parseScenario(std::string_view jsonText, std::string_view source) {
  const FieldReader in(source);
  const Json doc = rtplan::detail::parseDocument(jsonText, source);
  Scenario scenario = parseScenarioDocument(in, doc, source);
  for (const std::string& warning : scenarioWarnings(scenario, source)) {
    // A warning is advice: a failed write to stderr must not fail the load.
    std::fprintf(stderr, "%s\n", warning.c_str());
  }
  return scenario;
}

std::vector<std::string> scenarioWarnings(const Scenario& scenario, std::string_view source) {
  std::vector<std::string> warnings;
  const double rb = scenario.blockingRadius;
  for (std::size_t i = 0; i < scenario.dynamicObstacles.size(); ++i) {
    const ObstacleShape& shape = scenario.dynamicObstacles[i].shape;
    const std::string field = childPath(childPath("/dynamic_obstacles", i), "shape");
    if (const auto* box = std::get_if<BoxShape>(&shape)) {
      const double halfDiagonal = 0.5 * box->size.norm();
      if (halfDiagonal > rb) {
        warnings.push_back(fmt::format(
            "{}: {}: warning: the box's half-diagonal {:g} m exceeds blocking_radius {:g} m; "
            "blocking by its centre leaves tree nodes under its corners unblocked",
            source, field, halfDiagonal, rb));
      }
    } else if (const auto* disc = std::get_if<DiscShape>(&shape); disc && disc->radius > rb) {
      warnings.push_back(fmt::format(
          "{}: {}: warning: the disc's radius {:g} m exceeds blocking_radius {:g} m; blocking "
          "by its centre leaves tree nodes under its rim unblocked",
          source, field, disc->radius, rb));
    }
  }
  return warnings;
}

Scenario loadScenarioFile(const std::string& path) {
  return parseScenario(readRegularFile(path, "the scenario file"), path);
}

}  // namespace rtplan::environments
