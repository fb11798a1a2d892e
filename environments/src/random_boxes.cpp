#include "random_boxes.hpp"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/rng.hpp"

namespace rtplan::environments::detail {
namespace {

// Each box gets this many placement tries on average before the generator gives up, so a
// crowded request returns fewer boxes instead of looping.
constexpr std::int64_t kAttemptsPerBox = 50;

Scenario makeRandomBoxes(const ParamSet& params) {
  const auto seed = params.integer("seed");
  const auto count = params.integer("count");
  const double minSize = params.real("min_size");
  const double maxSize = params.real("max_size");
  const double width = params.real("width");
  const double height = params.real("height");
  const double radius = params.real("robot_radius");
  const std::string owner = "scenario 'random_boxes'";
  if (minSize > maxSize) {
    throw ConfigError(
        fmt::format("{}: min_size ({}) must not exceed max_size ({})", owner, minSize, maxSize));
  }
  // The start and the goal sit 2 radii in from opposite corners; they need room.
  if (width <= 4.0 * radius || height <= 4.0 * radius) {
    throw ConfigError(
        fmt::format("{}: width ({}) and height ({}) must exceed 4 * robot_radius "
                    "({})",
                    owner, width, height, 4.0 * radius));
  }

  const Box bounds{Vec2(-0.5 * width, -0.5 * height), Vec2(0.5 * width, 0.5 * height)};
  const Vec2 start = bounds.min + Vec2(2.0 * radius, 2.0 * radius);
  const Vec2 goal = bounds.max - Vec2(2.0 * radius, 2.0 * radius);
  // Boxes keep this clearance from the start and the goal, so the robot can always leave the
  // start and enter the goal; the route between them is not guaranteed.
  const double keepClear = 2.0 * radius;

  Rng rng(deriveSeed(static_cast<std::uint64_t>(seed), "random_boxes"));
  std::vector<Box> boxes;
  for (std::int64_t attempt = 0;
       attempt < count * kAttemptsPerBox && static_cast<std::int64_t>(boxes.size()) < count;
       ++attempt) {
    // One draw per statement: a call's arguments are evaluated in an unspecified order (GCC
    // draws the second first, clang the first), and a scene must be the same with every
    // compiler. y before x is the order of every scene made so far (GCC builds).
    const double centreY = rng.uniform(bounds.min.y(), bounds.max.y());
    const Vec2 center(rng.uniform(bounds.min.x(), bounds.max.x()), centreY);
    const double sizeY = rng.uniform(minSize, maxSize);
    const Vec2 size(rng.uniform(minSize, maxSize), sizeY);
    const Box box = Box::fromCenter(center, size);
    if (distance(start, box) > keepClear && distance(goal, box) > keepClear) {
      boxes.push_back(box);
    }
  }

  Scenario s;
  s.name = "random_boxes";
  s.description = fmt::format(
      "{} random axis-aligned boxes (seed {}) in a {} x {} m rectangle; start and goal in "
      "opposite corners. Not guaranteed to be solvable.",
      boxes.size(), seed, width, height);
  s.world = std::make_shared<const StaticWorld>(bounds, std::move(boxes), std::vector<Circle>{});
  s.start = start;
  s.goal = goal;
  s.robot = RobotSpec{radius, params.real("speed")};
  s.goalTolerance = radius;
  s.blockingRadius = params.real("blocking_radius");
  s.sensingRange = params.real("sensing_range");
  return s;
}

}  // namespace

EnvironmentEntry randomBoxesEntry() {
  ParamSchema schema;
  schema.addInt("seed", 1, 0, std::int64_t{1} << 53, "seed of the box layout")
      .addInt("count", 20, 0, 10000, "number of boxes to place (fewer if they do not fit)")
      .addReal("min_size", 0.5, 0.01, 1000.0, "smallest box side [m]")
      .addReal("max_size", 4.0, 0.01, 1000.0, "largest box side [m]")
      .addReal("width", 30.0, 0.1, 10000.0, "world extent along x [m]")
      .addReal("height", 30.0, 0.1, 10000.0, "world extent along y [m]")
      .addReal("robot_radius", 0.5, 0.01, 100.0, "robot disc radius [m]")
      .addReal("speed", 2.0, 0.01, 100.0, "robot speed [m/s]")
      .addReal("blocking_radius", 2.0, 0.0, 1000.0, "r_b [m]")
      .addReal("sensing_range", 10.0, 0.0, 10000.0, "r_o [m]");
  return EnvironmentEntry{
      "random_boxes",
      "generator: random axis-aligned boxes, start and goal in opposite corners (may be "
      "unsolvable)",
      std::move(schema), makeRandomBoxes, Provenance{}};
}

}  // namespace rtplan::environments::detail
