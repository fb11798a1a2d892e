#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {

/// What a planner is set up with, once per trial.
struct PlanningProblem {
  std::shared_ptr<const StaticWorld> world;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  double robotRadius = 0.5;
  double goalTolerance = 0.5;
  /// The sample budget: free samples for FMT-family planners, sampling iterations
  /// (attempts) for RRT-family planners, as in the RT-FMT paper.
  std::size_t samples = 1000;
  double blockingRadius = 2.0;  ///< r_b
  double sensingRange = 10.0;   ///< r_o
};

/// What a planner is told at the start of every tick (UpdateContext in the paper).
struct PlannerContext {
  Vec2 robot{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  /// The dynamic obstacles whose centre is within r_o of the robot.
  std::vector<ObstacleObservation> obstacles;
  double time = 0.0;  ///< simulated time [s]
};

enum class IterationResult {
  kWorked,  ///< the iteration did work; more may follow
  kIdle,    ///< nothing useful is left to do until the context changes
};

/// The planner's current answer, rebuilt once per tick (GeneratePath).
struct Plan {
  /// The path the robot should follow; waypoints[0] is the point to steer to now (for tree
  /// planners that keep their root at the robot, the root). Empty: stay where you are.
  std::vector<Vec2> waypoints;
  /// The path ends at the goal (a global path), rather than being a local path.
  bool reachesGoal = false;
  /// The planner considers its planning done (FMT*: goal reached; RRT*: sample budget spent).
  /// Experiment 1 starts moving once a plan is complete and reaches the goal.
  bool complete = false;
  /// The planner has given up; the trial ends as planner_failed.
  bool failed = false;
  std::string failureReason;
  /// Cost of the path from waypoints[0] along the tree (the remaining cost).
  double cost = 0.0;
};

/// Read-only copy of a planner's tree, for metrics and drawing.
struct TreeSnapshot {
  static constexpr std::int32_t kNoParent = -1;
  std::vector<Vec2> positions;
  std::vector<std::int32_t> parents;
  std::vector<double> costs;  ///< cost-to-come; infinite for blocked nodes
  std::int32_t root = kNoParent;
};

/// Work counters, for the trial record and for bounded-work tests.
struct PlannerCounters {
  std::uint64_t iterations = 0;
  std::uint64_t collisionChecks = 0;  ///< swept-disc segment tests
  std::uint64_t neighborQueries = 0;
};

/// The planner plugin interface. One instance plans one trial. The scheduler calls, per tick:
///   updateContext(ctx); iterate() up to the budget; plan(); handOverRoot(robot).
/// Batch planners (FMT*, RRT*) simply report kIdle once done and follow their fixed path in
/// handOverRoot; real-time planners (RT-FMT, RT-RRT*) keep their tree across ticks and move
/// its root with the robot.
class Planner {
 public:
  virtual ~Planner() = default;

  /// Robot position, goal and sensed obstacles; real-time planners block and unblock nodes
  /// here. A new goal must be served from the existing tree where the planner can.
  virtual void updateContext(const PlannerContext& context) = 0;
  /// One bounded step of work.
  virtual IterationResult iterate() = 0;
  /// Builds the current plan (once per tick, after the iterations).
  virtual const Plan& plan() = 0;
  /// Called after the robot moved: hand the root (or the current waypoint) over when the
  /// robot has reached it.
  virtual void handOverRoot(const Vec2& robot) = 0;

  /// Debug check of the planner's own invariants (tree costs, no cycles, blocked sets, ...);
  /// returns one message per violation. The tests call it after every tick.
  virtual std::vector<std::string> checkInvariants() const { return {}; }

  /// The settings in effect after presets and `auto` values are resolved (e.g. the spatial
  /// index or the radius actually used), for the trial record's "resolved" object.
  virtual std::vector<std::pair<std::string, std::string>> resolvedSettings() const { return {}; }

  virtual TreeSnapshot tree() const = 0;
  virtual std::size_t treeSize() const = 0;
  virtual PlannerCounters counters() const = 0;
};

}  // namespace rtplan
