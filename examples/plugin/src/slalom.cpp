#include "slalom.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/scenario.hpp"

namespace example {
namespace {

using rtplan::Box;
using rtplan::Vec2;

rtplan::Scenario makeSlalom(const rtplan::ParamSet& params) {
  const auto gates = params.integer("gates");
  const double length = params.real("length");
  const double width = params.real("width");
  const double gap = params.real("gap");
  const double radius = params.real("robot_radius");
  const double wall = 0.5;  // wall thickness [m]
  const double spacing = length / static_cast<double>(gates + 1);
  if (gap <= 2.0 * radius || gap >= width) {
    throw rtplan::ConfigError(fmt::format(
        "scenario 'slalom': gap ({} m) must exceed the robot's diameter ({} m) and be less than "
        "the width ({} m)",
        gap, 2.0 * radius, width));
  }
  if (spacing <= wall + 2.0 * radius) {
    throw rtplan::ConfigError(
        fmt::format("scenario 'slalom': {} gates do not fit in {} m: walls would be {} m apart",
                    gates, length, spacing));
  }

  const Box bounds{Vec2(0.0, 0.0), Vec2(length, width)};
  std::vector<Box> walls;
  std::vector<rtplan::DynamicObstacleSpec> walkers;
  for (std::int64_t i = 1; i <= gates; ++i) {
    const double x = spacing * static_cast<double>(i);
    const bool gapAtTop = i % 2 == 1;
    const double y0 = gapAtTop ? 0.0 : gap;
    const double y1 = gapAtTop ? width - gap : width;
    walls.push_back(Box{Vec2(x - 0.5 * wall, y0), Vec2(x + 0.5 * wall, y1)});
    rtplan::DynamicObstacleSpec walker;
    walker.name = fmt::format("walker{}", i);
    walker.shape = rtplan::DiscShape{0.4};
    walker.start = Vec2(x - 0.5 * spacing, 0.5 * width);
    walker.motion = rtplan::RandomWalkMotion{params.real("walker_speed"), 0.6};
    walker.seed = static_cast<std::uint64_t>(i);
    walkers.push_back(walker);
  }

  rtplan::Scenario s;
  s.name = "slalom";
  s.description = fmt::format("{} gates in a {} x {} m corridor, gaps of {} m alternating", gates,
                              length, width, gap);
  s.world = std::make_shared<const rtplan::StaticWorld>(bounds, std::move(walls),
                                                        std::vector<rtplan::Circle>{});
  s.start = Vec2(2.0 * radius, 0.5 * width);
  s.goal = Vec2(length - 2.0 * radius, 0.5 * width);
  s.robot = rtplan::RobotSpec{radius, params.real("speed")};
  s.goalTolerance = radius;
  s.blockingRadius = params.real("blocking_radius");
  s.sensingRange = params.real("sensing_range");
  s.dynamicObstacles = std::move(walkers);
  return s;
}

}  // namespace

rtplan::EnvironmentEntry slalomEntry() {
  rtplan::ParamSchema schema;
  schema.addInt("gates", 4, 1, 50, "number of walls across the corridor")
      .addReal("length", 40.0, 1.0, 10000.0, "corridor length along x [m]")
      .addReal("width", 10.0, 1.0, 1000.0, "corridor width along y [m]")
      .addReal("gap", 2.5, 0.01, 1000.0, "opening left by each wall [m]")
      .addReal("robot_radius", 0.5, 0.01, 100.0, "robot disc radius [m]")
      .addReal("speed", 2.0, 0.01, 100.0, "robot speed [m/s]")
      .addReal("walker_speed", 0.8, 0.0, 100.0, "speed of the random-walk obstacles [m/s]")
      .addReal("blocking_radius", 2.0, 0.001, 1000.0, "r_b suggested to planners [m]")
      .addReal("sensing_range", 10.0, 0.0, 10000.0, "r_o [m]");
  rtplan::EnvironmentEntry entry;
  entry.name = "slalom";
  entry.summary = "generator (example plugin): a corridor of walls with alternating gaps";
  entry.schema = std::move(schema);
  entry.factory = makeSlalom;
  return entry;
}

}  // namespace example
