#include "describe_files.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <ostream>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "rtplan/environments/occupancy_map.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan::cli {
namespace {

using environments::CellState;
using environments::OccupancyGrid;

constexpr double kTemplateRadius = 0.3;  ///< the template's robot: a small indoor base
/// Cells tried for the template's start and goal: a stride keeps big maps quick.
constexpr std::size_t kMaxCandidates = 20000;

std::string_view modeName(environments::MapMode mode) {
  switch (mode) {
    case environments::MapMode::kScale:
      return "scale";
    case environments::MapMode::kRaw:
      return "raw";
    case environments::MapMode::kTrinary:
      break;
  }
  return "trinary";
}

/// The centre of the free cell nearest `corner` where the template robot fits.
std::optional<Vec2> freeCellNear(const OccupancyGrid& grid, const StaticWorld& world,
                                 const Vec2& corner) {
  const std::size_t cells = grid.cells.size();
  const std::size_t stride = std::max<std::size_t>(1, cells / kMaxCandidates);
  std::optional<Vec2> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cells; i += stride) {
    if (grid.cells[i] != CellState::kFree) {
      continue;
    }
    const int c = static_cast<int>(i % static_cast<std::size_t>(grid.width));
    const int r = static_cast<int>(i / static_cast<std::size_t>(grid.width));
    const Vec2 p = environments::cellRectangle(grid, c, c, r, r).center();
    const double d = (p - corner).norm();
    if (d < bestDistance && world.isDiscFree(p, 2.0 * kTemplateRadius)) {
      bestDistance = d;
      best = p;
    }
  }
  return best;
}

}  // namespace

void describeMapFile(const std::string& yamlPath, std::ostream& out) {
  const OccupancyGrid grid = environments::loadOccupancyMap(yamlPath);
  const Box extent = environments::gridExtent(grid);
  const std::vector<Box> boxes = environments::mergeObstacleCells(grid, true);
  const std::size_t boxesUnknownFree = environments::mergeObstacleCells(grid, false).size();
  fmt::print(out,
             "map {} (ROS map_server)\n  image {}: {} x {} cells at {} m, mode {}\n"
             "  origin ({}, {}), turned {} x 90 degrees\n"
             "  cells: {} free, {} occupied, {} unknown\n"
             "  merged boxes: {} (unknown_is_obstacle true, the default), {} (false)\n"
             "  extent (the default bounds): x [{}, {}], y [{}, {}]\n"
             "  free area: {:.6g} m2 (unknown cells as obstacles)\n",
             yamlPath, grid.imagePath, grid.width, grid.height, grid.resolution,
             modeName(grid.mode), grid.origin.x(), grid.origin.y(), grid.quarterTurns,
             grid.count(CellState::kFree), grid.count(CellState::kOccupied),
             grid.count(CellState::kUnknown), boxes.size(), boxesUnknownFree, extent.min.x(),
             extent.max.x(), extent.min.y(), extent.max.y(),
             environments::freeAreaWithin(grid, true, extent));
  const StaticWorld world(extent, boxes, {});
  const auto start = freeCellNear(grid, world, extent.min);
  const auto goal = freeCellNear(grid, world, extent.max);
  const auto walkA = freeCellNear(grid, world, Vec2(extent.max.x(), extent.min.y()));
  const auto walkB = freeCellNear(grid, world, Vec2(extent.min.x(), extent.max.y()));
  if (!start || !goal || !walkA || !walkB) {
    out << "no free cell fits a robot of radius 0.3 m: no scenario template\n";
    return;
  }
  using Json = nlohmann::ordered_json;  // the keys in the order docs/scenario-format.md has
  const auto point = [](const Vec2& p) { return Json::array({p.x(), p.y()}); };
  const Json scenario = {
      {"format", "rtplan-scenario/1"},
      {"name", std::filesystem::path(yamlPath).stem().string()},
      {"description", "A scenario on a ROS map_server map."},
      {"map",
       {{"yaml", std::filesystem::path(yamlPath).filename().string()},
        {"unknown_is_obstacle", true}}},
      {"start", point(*start)},
      {"goal", point(*goal)},
      {"robot", {{"radius", kTemplateRadius}, {"speed", 1.0}}},
      {"blocking_radius", 1.0},
      {"sensing_range", 4.0},
      {"dynamic_obstacles",
       Json::array(
           {{{"name", "person"},
             {"shape", {{"type", "disc"}, {"radius", 0.3}}},
             {"motion",
              {{"model", "ping_pong"}, {"speed", 0.5}, {"a", point(*walkA)}, {"b", point(*walkB)}}},
             {"seed", 1}}})}};
  fmt::print(out,
             "scenario template (save it next to the YAML, e.g. as {}.json; start and goal are "
             "the free cells nearest the extent's lower-left and upper-right corners, the person "
             "walks between those nearest the other two: edit all of them):\n{}\n",
             std::filesystem::path(yamlPath).stem().string(), scenario.dump(2));
}

void describeScenarioFile(const std::string& path, std::ostream& out) {
  const Scenario s = environments::loadScenarioFile(path);
  const Box& b = s.world->bounds();
  fmt::print(out,
             "scenario {} (file {})\n  {}\n  bounds x [{}, {}], y [{}, {}]\n"
             "  static obstacles: {} boxes, {} circles\n  dynamic obstacles: {}\n"
             "  start ({}, {}), goal ({}, {}), robot radius {} m, speed {} m/s\n",
             s.name, path, s.description, b.min.x(), b.max.x(), b.min.y(), b.max.y(),
             s.world->boxes().size(), s.world->circles().size(), s.dynamicObstacles.size(),
             s.start.x(), s.start.y(), s.goal.x(), s.goal.y(), s.robot.radius, s.robot.speed);
  if (s.world->freeArea()) {
    fmt::print(out, "  free area {:.6g} m2 (from the map's free cells)\n", *s.world->freeArea());
  }
}

}  // namespace rtplan::cli
