#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/scenario.hpp"

namespace rtplan {

/// The paper's three experiments (rt-fmt.md 4.1).
enum class Experiment {
  kWaitForGlobalPath = 1,  ///< static world; the robot moves once a complete global path exists
  kMoveAtOnce = 2,         ///< static world; the robot follows local paths from the first tick
  kDynamic = 3,            ///< as 2, with the scenario's dynamic obstacles active
};
Experiment parseExperiment(std::int64_t number);

enum class BudgetMode {
  kIterations,  ///< N_e iterations per tick: deterministic (the default)
  kWallClock,   ///< iterate until a wall-clock budget per tick is spent: real time
};

/// The clock of a trial's CPU-time fields (docs/trial-record.md, "Tick clock").
enum class TickClock {
  /// The thread's CPU time: what the planner used, whatever the load. One read is a system
  /// call (about 1.2 us on the reference VM), two per tick.
  kThreadCpu,
  /// The monotonic clock (vDSO, about 25 ns a read): the same as the thread's CPU time while
  /// the thread has a core to itself; it also counts the time the thread waits for a core.
  kMonotonic,
};

enum class TrialStatus { kReachedGoal, kCollision, kPlannerFailed, kTimeout };

/// The names records and command lines use (docs/trial-record.md).
inline constexpr EnumTable<TrialStatus, 4> kTrialStatusNames{{
    {TrialStatus::kReachedGoal, "reached_goal"},
    {TrialStatus::kCollision, "collision"},
    {TrialStatus::kPlannerFailed, "planner_failed"},
    {TrialStatus::kTimeout, "timeout"},
}};
inline constexpr EnumTable<BudgetMode, 2> kBudgetModeNames{
    {{BudgetMode::kIterations, "iterations"}, {BudgetMode::kWallClock, "wall_clock"}}};
inline constexpr EnumTable<TickClock, 2> kTickClockNames{
    {{TickClock::kThreadCpu, "thread_cpu"}, {TickClock::kMonotonic, "monotonic"}}};

inline std::string_view toString(TrialStatus status) { return enumName(kTrialStatusNames, status); }
inline std::string_view toString(BudgetMode mode) { return enumName(kBudgetModeNames, mode); }
inline std::string_view toString(TickClock clock) { return enumName(kTickClockNames, clock); }
/// "thread_cpu" or "monotonic"; nullopt for anything else.
inline std::optional<TickClock> parseTickClock(std::string_view name) {
  return findEnum(kTickClockNames, name);
}

struct TrialConfig {
  Experiment experiment = Experiment::kWaitForGlobalPath;
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  double dt = 0.02;  ///< tick length [s]
  BudgetMode budgetMode = BudgetMode::kIterations;
  std::int64_t iterationsPerTick = 32;          ///< N_e
  double tickBudgetUs = 1000.0;                 ///< wall-clock budget per tick in kWallClock mode
  TickClock tickClock = TickClock::kThreadCpu;  ///< of the CPU-time fields
  double timeLimitS = 300.0;                    ///< simulated time after which the trial times out
  /// > 0: wall-clock seconds after which a trial still running ends as timeout (checked after
  /// each tick). Only a guard against runaway trials: where such a trial stops depends on the
  /// machine, so its record is not reproducible. 0 = no cap.
  double wallClockCapS = 0.0;
  /// > 1: run the trial this many times and keep each CPU-time field's least value (each
  /// tick's least time for the tick percentiles). The runs' records must otherwise be
  /// identical; iterations mode only. Filters out what the machine adds to a tick (a stalled
  /// virtual CPU is charged to the thread), since the planner's work is the same every run.
  std::int64_t cpuRuns = 1;
  ParamOverrides plannerParams;
  /// The clock of wall-clock mode [s]; empty = the monotonic wall clock. Tests inject a fake
  /// clock to check the budget logic deterministically.
  std::function<double()> wallClock;
  /// The clock of the CPU-time fields [s]; empty = `tickClock`. Tests inject a fake clock to
  /// check the rules on CPU times (cpuRuns) deterministically.
  std::function<double()> cpuClock;
};

/// How the trials of a sweep tick and end: a suite's "trial" object, or `rtplan run`'s
/// options. Both build their TrialConfig from it with trialConfigWith, so the rule that a tick
/// budget selects the wall-clock mode lives in one place.
struct TickSettings {
  double dt = 0.02;                     ///< tick length [s]
  std::int64_t iterationsPerTick = 32;  ///< N_e
  double timeLimitS = 300.0;
  double tickBudgetUs = 0.0;  ///< > 0: real time, a wall-clock budget per tick instead of N_e
  TickClock tickClock = TickClock::kThreadCpu;  ///< of the records' CPU-time fields
  /// > 0: a trial still running after this much wall-clock time ends as `timeout`; the wall
  /// clock then decides where it stops, so its record is not reproducible.
  double wallClockCapS = 0.0;
  std::int64_t cpuRuns = 1;  ///< TrialConfig::cpuRuns
};

/// A TrialConfig that ticks by `settings`; the experiment, task and parameters are the
/// caller's to set.
TrialConfig trialConfigWith(const TickSettings& settings);

/// One leg of a goal sequence: from the previous goal (or the start) to the next. Times are
/// measured from the leg's start, which is the end of the dwell at the previous goal.
struct LegRecord {
  Vec2 goal{0.0, 0.0};
  double startS = 0.0;                  ///< simulated time at which the goal was given
  bool treeKept = true;                 ///< the planner served this goal from its kept tree
  std::optional<double> planningTimeS;  ///< until the plan first reached this goal (solved)
  std::optional<double> planningCpuS;   ///< planner CPU time until then
  std::optional<std::uint64_t> planningIterations;
  std::optional<double> arrivalTimeS;  ///< null when the trial ended on this leg
  double executedCost = 0.0;           ///< distance driven on this leg [m]
};

/// What happened at a collision with a dynamic obstacle, for the classification in reports.
struct CollisionRecord {
  std::string obstacle;  ///< its name in the scenario
  std::size_t obstacleIndex = 0;
  std::string shape;   ///< "disc" or "box"
  std::string motion;  ///< its motion model
  /// Seconds between the first tick it was sensed (centre within r_o) and the impact; null
  /// if it was never sensed.
  std::optional<double> sensedForS;
  double robotSpeed = 0.0;     ///< in the impact tick [m/s]
  double obstacleSpeed = 0.0;  ///< [m/s]
  /// The robot's motion in the impact tick had a positive component toward the obstacle.
  bool robotMovingToward = false;
  /// The plan the robot followed passed within the robot's radius of the obstacle's surface.
  bool pathBlocked = false;
  /// The planner's root had an infinite cost-to-come (it was blocked) at the impact.
  bool rootBlocked = false;
  /// "avoidable": sensed at least kAvoidableAfterS before the impact and hit while driving
  /// toward it; otherwise "unavoidable" (standing still, hit from behind or the side, or
  /// sensed too late to react).
  std::string classification;
  static constexpr double kAvoidableAfterS = 0.5;
};

/// One trial, as written to JSON. Fields ending in `_cpu_s` or `_cpu_*_us` are measured CPU
/// time and are the only ones that may differ between two runs of the same trial in
/// iteration-budget mode. Optional fields are null when undefined (e.g. no plan ever).
struct TrialRecord {
  std::string scenario;
  std::string planner;
  std::string plannerOrigin = "builtin";  ///< "builtin", or the plugin that registered it
  std::string plannerVersion;  ///< the plugin's version; the rtplan version for a built-in
  int experiment = 1;
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  std::uint64_t plannerSeed = 0;
  std::vector<std::uint64_t> obstacleSeeds;
  TrialStatus status = TrialStatus::kTimeout;
  std::string failureReason;
  std::optional<double> plannedCost;    ///< cost of the first complete global path
  double executedCost = 0.0;            ///< distance driven [m]
  std::optional<double> planningTimeS;  ///< simulated time until a complete global path
  std::optional<double> planningCpuS;   ///< planner CPU time (set-up included) until then
  std::optional<std::uint64_t> planningIterations;  ///< iterations until then
  std::optional<double> arrivalTimeS;               ///< simulated time of arrival
  std::optional<double> firstMotionS;               ///< simulated time of the first move
  double durationS = 0.0;                           ///< simulated time at the end of the trial
  std::size_t treeNodes = 0;                        ///< at the end of the trial
  std::int64_t ticks = 0;
  std::uint64_t iterations = 0;
  std::uint64_t collisionChecks = 0;
  std::int64_t staticContacts = 0;  ///< ticks in which a wall stopped part of the motion
  double setupCpuS = 0.0;
  double totalCpuS = 0.0;
  double tickCpuP50Us = 0.0;
  double tickCpuP99Us = 0.0;
  double tickCpuMaxUs = 0.0;
  /// The clock of the CPU-time fields: "thread_cpu" or "monotonic" (TickClock).
  std::string tickClock = "thread_cpu";
  /// The trial's thread CPU time over its monotonic time, from set-up to the record: 1 when
  /// the thread had a core to itself, less when it waited for one (with the monotonic clock
  /// the CPU-time fields then include the wait).
  double threadCpuShare = 1.0;
  /// The number of runs whose least CPU times the CPU-time fields are (TrialConfig::cpuRuns);
  /// 1 for a single run.
  std::int64_t minCpuOfRuns = 1;
  std::optional<double> minClearance;  ///< to active dynamic obstacles [m]; null without any
  /// One entry per goal given so far (one for a single-goal scene).
  std::vector<LegRecord> legs;
  std::optional<CollisionRecord> collision;  ///< set when the trial ended in a collision
  double dt = 0.02;
  std::string budgetMode;
  std::int64_t iterationsPerTick = 32;
  double tickBudgetUs = 0.0;
  double timeLimitS = 300.0;
  std::map<std::string, ParamValue, std::less<>> params;
  /// What the planner reports it used once presets and `auto` values were resolved.
  std::vector<std::pair<std::string, std::string>> resolved;
};

/// A record plus what is needed to draw the trial.
struct TrialResult {
  TrialRecord record;
  std::vector<Vec2> plannedPath;   ///< the first complete global path
  std::vector<Vec2> executedPath;  ///< the robot's positions, one per tick with motion
  TreeSnapshot finalTree;
  std::vector<std::vector<Vec2>> obstacleTracks;
  /// Each tick's planner CPU time [µs] on the record's tick clock, in tick order: what the
  /// record's tick_cpu percentiles summarise (rtplan run --tick-trace writes it).
  std::vector<double> tickCpuUs;
};

/// The problem a trial sets a planner up with: the scenario's world, task and robot radius,
/// and the sample budget (benchmarks and tests that drive a planner by hand use it too).
PlanningProblem planningProblem(const Scenario& scenario, std::size_t samples);

/// The parameter defaults a scene suggests to every planner that declares the key:
/// `blocking_radius` = the scene's r_b and `robot_speed` = its robot's speed (ParamSet::resolve
/// applies them under the overrides).
ParamOverrides sceneParameterDefaults(const Scenario& scenario);

/// The planner's validated parameters for a trial on `scenario`: schema defaults, the
/// scene's suggestions, then `overrides`.
ParamSet resolvePlannerParams(const PlannerEntry& planner, const Scenario& scenario,
                              const ParamOverrides& overrides);

/// A planner set up for `scenario` exactly as a trial with this seed sets it up (its own
/// random stream included); for tests and benchmarks that drive a planner by hand.
std::unique_ptr<Planner> makePlanner(const PlannerEntry& planner, const Scenario& scenario,
                                     std::size_t samples, std::uint64_t trialSeed,
                                     const ParamOverrides& overrides = {});

/// Runs one trial of `planner` on `scenario` to its end: TrialSimulation stepped until it
/// finishes (config.cpuRuns times, keeping the least CPU times). Throws ConfigError for bad
/// configuration, std::runtime_error when two of the runs' records differ beyond their CPU
/// times; every other outcome is in the record.
TrialResult runTrial(const Scenario& scenario, const PlannerEntry& planner,
                     const TrialConfig& config);

/// Checks a trial configuration; throws ConfigError naming the field.
void validate(const TrialConfig& config);

/// Why config.cpuRuns runs of this trial cannot be compared tick by tick (a wall-clock budget
/// or cap: the runs would not do the same work), or "" when they can. The one rule behind
/// validate(), a suite's trial.cpu_runs and `--cpu-runs`.
std::string cpuRunsProblem(const TrialConfig& config);

/// Seeds of a trial's streams, all derived from the trial seed.
std::uint64_t plannerStreamSeed(std::uint64_t trialSeed);
std::uint64_t obstacleStreamSeed(std::uint64_t trialSeed, std::size_t index,
                                 std::uint64_t obstacleSeed);

}  // namespace rtplan
