#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan {

/// The tick scheduler and simulator of one trial, steppable: runTrial() steps it to the end,
/// and tests and benchmarks drive it tick by tick. Each tick of dt (docs/design.md):
///   1. the dynamic obstacles advance (Experiment 3 only);
///   2. the planner's context: the goal and the obstacles within the sensing range r_o;
///   3. updateContext, then N_e iterate() calls (or a wall-clock budget), then generatePath();
///   4. the robot steers toward the plan's first waypoint (steerRobot), unless Experiment 1 is
///      still waiting for the complete global path;
///   5. handOverRoot(robot), only while the robot may move (run at the start of the next
///      tick's measured planner share, or at once when the trial ends);
///   6. end checks: planner failure (after 3), collision, arrival; the time limit.
/// A scene with a goal sequence gives the next goal after the robot reached one and waited its
/// dwell time there (standing still, the planner still planning); a planner that declares
/// supportsGoalChange is told the new goal in its context and keeps its tree, any other is
/// set up afresh from the robot's position (docs/design.md, "Goal sequences").
/// The planner's share of one tick split by call, on the monotonic clock [s]; see
/// TrialSimulation::setPhaseTiming.
struct TickPhases {
  double handOverS = 0.0;    ///< the previous tick's root hand-over
  double contextS = 0.0;     ///< updateContext
  double iterationsS = 0.0;  ///< the iterations (N_e, or the wall-clock budget)
  double pathS = 0.0;        ///< generatePath
};

class TrialSimulation {
 public:
  /// Validates the configuration and sets the planner up (its set-up CPU time is recorded).
  /// Throws ConfigError for bad configuration.
  TrialSimulation(const Scenario& scenario, const PlannerEntry& planner, TrialConfig config);
  ~TrialSimulation();
  TrialSimulation(const TrialSimulation&) = delete;
  TrialSimulation& operator=(const TrialSimulation&) = delete;

  /// Runs one tick. Returns false once the trial has ended (and then does nothing).
  bool step();
  bool finished() const { return finished_; }

  /// Ticks run so far.
  std::int64_t ticks() const { return result_.record.ticks; }
  double time() const { return static_cast<double>(ticks()) * config_.dt; }
  const Vec2& robot() const { return robot_; }
  const Planner& planner() const { return *planner_; }
  const std::vector<DynamicObstacle>& obstacles() const { return obstacles_; }
  /// CPU time of the planner in the last tick [s]: its UpdateContext, iterations and
  /// GeneratePath, and the root hand-over of the tick before (which runs at the start of this
  /// tick: after step() returns, the hand-over to the robot's new position is pending until
  /// the next step(); a step() that ends the trial performs it at once).
  double lastTickCpuS() const { return lastTickCpuS_; }
  /// Times each planner call of a tick (lastTickPhases). Off by default: it reads the monotonic
  /// clock four more times per tick (about 25 ns each) inside the measured share, so records
  /// are made without it; the tick benchmarks turn it on to show where a tick's time goes.
  void setPhaseTiming(bool on) { phaseTiming_ = on; }
  /// The last tick's planner calls, timed; all zero unless setPhaseTiming(true).
  const TickPhases& lastTickPhases() const { return phases_; }
  /// The record so far; complete once finished() (the summary fields are filled by result()).
  const TrialRecord& record() const { return result_.record; }

  /// The whole result: finishes the record (counters, CPU percentiles, final tree). If the
  /// trial has not ended it is reported as it stands (status timeout).
  TrialResult result() const;

 private:
  /// The tick clock (TrialConfig::tickClock) [s].
  double clockSeconds() const;
  double wallNow() const;
  void iterateUntilDeadline();
  void startNextLeg(double time);
  void finishLegPlanning(const Plan& plan, double time, double tickCpu);
  void recordCollision(const Vec2& robotBefore, double time);

  Scenario scenario_;  // a copy: the world itself is shared
  PlannerEntry plannerEntry_;
  ParamSet plannerParams_;
  TrialConfig config_;
  std::vector<GoalStop> goals_;
  std::size_t leg_ = 0;              // index of the goal being served
  std::int64_t dwellTicksLeft_ = 0;  // ticks still to wait at the goal just reached
  double legStartCpuS_ = 0.0;        // plannerCpuS_ when the leg started
  std::uint64_t legStartIterations_ = 0;
  double legStartCost_ = 0.0;
  PlannerCounters retiredCounters_;                 // of planners replaced at a goal change
  std::vector<std::optional<double>> firstSensed_;  // per obstacle, end time of that tick
  std::int64_t maxTicks_ = 0;
  double wallStart_ = 0.0;        // for TrialConfig::wallClockCapS
  double shareStartCpuS_ = 0.0;   // thread CPU and monotonic time at construction, for
  double shareStartWallS_ = 0.0;  // TrialRecord::threadCpuShare
  std::unique_ptr<Planner> planner_;
  std::vector<DynamicObstacle> obstacles_;
  TrialResult result_;
  Vec2 robot_;
  double plannerCpuS_ = 0.0;
  double lastTickCpuS_ = 0.0;
  double minClearance_;
  std::vector<double> tickCpuUs_;
  bool finished_ = false;
  bool handOverPending_ = false;
  bool phaseTiming_ = false;
  TickPhases phases_;
};

}  // namespace rtplan
