#pragma once

// The planner contract (version 2). One planner instance plans one trial. Per tick the
// scheduler (TrialSimulation, trial_simulation.hpp) calls, in this order:
//
//   updateContext(ctx)            the goal and the sensed obstacles (UpdateContext)
//   iterate() ... up to a budget  bounded steps of work
//   generatePath()                once: rebuild the plan (GeneratePath; it may mutate state)
//   currentPlan()                 read it, as often as wanted (const)
//   handOverRoot(robot)           after the robot moved, while it may move (UpdateRoot)
//
// Batch planners derive from planner_kit's BatchPlanner, which publishes their fixed path
// and follows it; real-time planners keep their tree across ticks and move its root.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {

/// What a planner is set up with, once per trial: the static world and the query. Planner
/// knobs (r_b, radii, presets) are parameters, never problem data; a scene suggests values
/// for them through Scenario::plannerDefaults.
struct PlanningProblem {
  std::shared_ptr<const StaticWorld> world;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  double robotRadius = 0.5;
  double goalTolerance = 0.5;
  /// The sample budget: free samples for FMT-family planners, sampling iterations
  /// (attempts) for RRT-family planners, as in the RT-FMT paper.
  std::size_t samples = 1000;
};

/// What a planner is told at the start of every tick (UpdateContext in the paper). The robot
/// position comes with handOverRoot, after the robot moved.
struct PlannerContext {
  Vec2 goal{0.0, 0.0};
  /// The dynamic obstacles the robot senses (centre within the scene's sensing range r_o).
  std::vector<ObstacleObservation> obstacles;
};

enum class IterationResult {
  kWorked,  ///< the iteration did work; more may follow
  kIdle,    ///< nothing useful is left to do until the context changes
};

/// What the current plan is.
enum class PlanStatus : std::uint8_t {
  kPlanning,    ///< no path yet: the robot stays where it is
  kLocalPath,   ///< a path toward the goal that ends short of it (or stops before a block)
  kGlobalPath,  ///< a path that reaches the goal; planning goes on (its budget is not spent)
  kSolved,      ///< the complete global path: planning is done. Experiment 1 starts moving,
                ///< and the planned cost and planning time are taken, at the first such tick
  kFailed,      ///< the planner gave up; the trial ends as planner_failed
};
inline constexpr EnumTable<PlanStatus, 5> kPlanStatusNames{{
    {PlanStatus::kPlanning, "planning"},
    {PlanStatus::kLocalPath, "local_path"},
    {PlanStatus::kGlobalPath, "global_path"},
    {PlanStatus::kSolved, "solved"},
    {PlanStatus::kFailed, "failed"},
}};
inline std::string_view toString(PlanStatus status) { return enumName(kPlanStatusNames, status); }
/// The plan's path ends at the goal.
inline bool reachesGoal(PlanStatus status) {
  return status == PlanStatus::kGlobalPath || status == PlanStatus::kSolved;
}

/// The planner's current answer, rebuilt once per tick by generatePath().
struct Plan {
  PlanStatus status = PlanStatus::kPlanning;
  /// The path the robot should follow, from waypoints[0] (for tree planners that keep their
  /// root at the robot, the root). Empty: stay where you are.
  std::vector<Vec2> waypoints;
  /// The waypoint to steer to now: 0, unless the planner lets the robot cut straight across
  /// the first ones (RT-FMT's shortcut=on); the robot then drives from where it is to
  /// waypoints[steerTo] and on. Less than waypoints.size() whenever there are waypoints.
  std::size_t steerTo = 0;
  /// Cost of the path from waypoints[0] (the remaining cost).
  double cost = 0.0;
  std::string failureReason;  ///< set with kFailed

  /// The waypoints the robot drives through from where it is: waypoints[steerTo] onwards (a
  /// steerTo past the end counts as the last waypoint).
  const Vec2* driveBegin() const {
    return waypoints.data() + (waypoints.empty() ? 0 : std::min(steerTo, waypoints.size() - 1));
  }
  const Vec2* driveEnd() const { return waypoints.data() + waypoints.size(); }
};

/// Read-only copy of a planner's tree, for metrics and drawing.
struct TreeSnapshot {
  static constexpr std::int32_t kNoParent = -1;
  std::vector<Vec2> positions;
  std::vector<std::int32_t> parents;
  std::vector<double> costs;  ///< cost-to-come; infinite for blocked nodes
  std::int32_t root = kNoParent;
};

/// Work counters, for the trial record and for bounded-work tests: they count the expensive
/// primitives, so that "bounded work per tick" can be checked without timing anything.
struct PlannerCounters {
  std::uint64_t iterations = 0;
  std::uint64_t collisionChecks = 0;  ///< swept-disc segment tests
  std::uint64_t neighborQueries = 0;
  /// Tree nodes whose cost-to-come or parent was recomputed (rewiring, cost propagation,
  /// blocking): the work that whole-tree and whole-subtree passes do.
  std::uint64_t nodeUpdates = 0;
};

/// The planner plugin interface (contract version 2; see the top of this file).
class Planner {
 public:
  virtual ~Planner() = default;

  /// The goal and the sensed obstacles; real-time planners block and unblock nodes here. A
  /// new goal is served from the existing tree by planners that declare supportsGoalChange.
  virtual void updateContext(const PlannerContext& context) = 0;
  /// One bounded step of work.
  virtual IterationResult iterate() = 0;
  /// Rebuilds the current plan (the paper's GeneratePath): exactly once per tick, after the
  /// iterations. It may change the planner's state (local-path bookkeeping, dead ends).
  virtual void generatePath() = 0;
  /// The plan made by the last generatePath().
  virtual const Plan& currentPlan() const = 0;
  /// Called after the robot moved: hand the root (or the current waypoint) over when the
  /// robot has reached it.
  virtual void handOverRoot(const Vec2& robot) = 0;

  /// Check of the planner's own invariants (tree costs, parent/child links, no cycles,
  /// blocked sets, ...); returns one message per violation. The conformance suite calls it
  /// after every tick.
  virtual std::vector<std::string> checkInvariants() const = 0;

  /// The settings in effect after presets and `auto` values are resolved (e.g. the spatial
  /// index or the radius actually used), for the trial record's "resolved" object.
  virtual std::vector<std::pair<std::string, std::string>> resolvedSettings() const { return {}; }

  virtual TreeSnapshot tree() const = 0;
  virtual std::size_t treeSize() const = 0;
  virtual PlannerCounters counters() const = 0;
};

/// Generic checks of a tree snapshot: sizes agree, one root without a parent, every other
/// node has a valid parent, no cycles, and each finite cost is its parent's plus the edge
/// (within `tolerance`, relative). One message per violation (at most `maxMessages`).
std::vector<std::string> checkTreeSnapshot(const TreeSnapshot& tree, double tolerance = 1e-9,
                                           std::size_t maxMessages = 5);

}  // namespace rtplan
