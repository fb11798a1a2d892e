#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {

struct RobotSpec {
  double radius = 0.5;  ///< disc radius [m]
  double speed = 2.0;   ///< constant cruise speed [m/s]
};

/// One stop of a goal sequence: the robot drives to `position`, waits `dwellS` seconds there,
/// then is given the next goal.
struct GoalStop {
  Vec2 position{0.0, 0.0};
  double dwellS = 0.0;
};

/// Everything a trial needs to know about a world: geometry, task, robot and the dynamic
/// obstacles of Experiment 3. Built-in scenes and user files are both read into this by
/// environments/scenario_io.
struct Scenario {
  std::string name;
  std::string description;
  std::shared_ptr<const StaticWorld> world;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  /// The goal sequence when the scene has more than one goal ("goals" in the file):
  /// goals[0].position == goal. Empty means the single goal `goal`; use goalSequence().
  std::vector<GoalStop> goals;
  RobotSpec robot;
  /// The run ends when the robot centre is closer than this to the goal; defaults to the
  /// robot radius (rt-fmt.md 4.4).
  double goalTolerance = 0.5;
  double blockingRadius = 2.0;  ///< r_b: tree nodes this close to a sensed obstacle are blocked
  double sensingRange = 10.0;   ///< r_o: obstacles whose centre is this close are sensed
  std::vector<DynamicObstacleSpec> dynamicObstacles;
  /// Length of the shortest collision-free path, when known (scenes.md 8); a test oracle.
  std::optional<double> optimalCost;
};

/// The goals a trial visits in order: `goals`, or the single `goal` when that is empty.
std::vector<GoalStop> goalSequence(const Scenario& scenario);

}  // namespace rtplan
