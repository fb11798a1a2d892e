#pragma once

#include <cstdint>

#include "rtplan/framework/free_space.hpp"
#include "rtplan/framework/params.hpp"

namespace rtplan::planners {

/// Order of the three steps inside one iteration (rt-fmt.md 3.1).
enum class InnerOrder {
  kObstaclesExpandRoot,  ///< authors' code: Q_o, ExpandFMT, Q_r
  kExpandObstaclesRoot,  ///< paper, Algorithm 1 lines 9-11: ExpandFMT, Q_o, Q_r
};
inline constexpr EnumTable<InnerOrder, 2> kInnerOrderNames{
    {{InnerOrder::kObstaclesExpandRoot, "obstacles_expand_root"},
     {InnerOrder::kExpandObstaclesRoot, "expand_obstacles_root"}}};

/// How the path is built while the goal is not in the tree (rt-fmt.md 3.12 vs 2.8).
enum class LocalPath {
  kGreedyDescent,   ///< authors' code: one greedy descent per tick with checked-leaf marking
  kArgminCostToGo,  ///< paper eq. (4): argmin over the tree of c(x) + ||x - x_goal||
};
inline constexpr EnumTable<LocalPath, 2> kLocalPathNames{
    {{LocalPath::kGreedyDescent, "greedy_descent"},
     {LocalPath::kArgminCostToGo, "argmin_cost_to_go"}}};

/// What the robot does when the global path runs through blocked nodes (rt-fmt.md 3.11).
enum class BlockedPath {
  kFollow,  ///< authors' code: follow it anyway
  kStop,    ///< stop before the first blocked node and wait (as RT-RRT* does)
};
inline constexpr EnumTable<BlockedPath, 2> kBlockedPathNames{
    {{BlockedPath::kFollow, "follow"}, {BlockedPath::kStop, "stop"}}};

/// When a closing z is recorded in V_toOpen (rt-fmt.md 3.7).
enum class ReopenRule {
  kAnyUnvisited,  ///< code and pseudo-code: z has a statically free edge to an unvisited node
  kWhileBlocked,  ///< the paper's stated intent ("in case a dynamic obstacle moves"): as
                  ///< above, but only while some tree node is blocked
};
inline constexpr EnumTable<ReopenRule, 2> kReopenRuleNames{
    {{ReopenRule::kAnyUnvisited, "any_unvisited"}, {ReopenRule::kWhileBlocked, "while_blocked"}}};

/// Whether a local path may hand the root straight back to the root before it (a declared
/// behaviour switch, not in the paper or the code: docs/rt-fmt.md, "Root hand-back").
enum class RootHandBack {
  kAllow,           ///< code and paper: the greedy descent may step into the former root
  kGlobalPathOnly,  ///< only a global path may; the local path's descent skips it at the root
};
inline constexpr EnumTable<RootHandBack, 2> kRootHandBackNames{
    {{RootHandBack::kAllow, "allow"}, {RootHandBack::kGlobalPathOnly, "global_path_only"}}};

/// Whether the root itself can be blocked by a sensed obstacle (docs/rt-fmt.md, "Root
/// blocking"; issue 11's fidelity switch).
enum class RootBlocking {
  kBlocked,  ///< authors' code: the root is blocked like any node; the whole tree then has
             ///< c = inf and the robot follows its last path
  kExempt,   ///< the root (where the robot is) is never obstructed, so the tree keeps its
             ///< costs around it and the planner can replan away from the obstacle
};
inline constexpr EnumTable<RootBlocking, 2> kRootBlockingNames{
    {{RootBlocking::kBlocked, "blocked"}, {RootBlocking::kExempt, "exempt"}}};

/// Which part of a sensed obstacle blocks the nodes within r_b (docs/rt-fmt.md, "Blocking
/// shape"; issue 11's fidelity switch).
enum class BlockingShape {
  kCenter,     ///< authors' code: nodes within r_b of the obstacle's centre
  kFootprint,  ///< nodes within r_b of its footprint (the box, or the disc's surface)
};
inline constexpr EnumTable<BlockingShape, 2> kBlockingShapeNames{
    {{BlockingShape::kCenter, "center"}, {BlockingShape::kFootprint, "footprint"}}};

/// Where r_b comes from (docs/rt-fmt.md, "Safe preset").
enum class BlockingRadiusRule {
  kScene,     ///< blocking_radius (by default the scene's r_b), the same for every obstacle
  kObstacle,  ///< per obstacle: robot radius + its circumradius + blocking_margin (safe)
};
inline constexpr EnumTable<BlockingRadiusRule, 2> kBlockingRadiusRuleNames{
    {{BlockingRadiusRule::kScene, "scene"}, {BlockingRadiusRule::kObstacle, "obstacle"}}};
/// Whether a sensed obstacle also blocks along its observed velocity (docs/rt-fmt.md, "Safe
/// preset"): at centre + velocity * t for t in (0, prediction_horizon_s].
enum class PredictiveBlocking { kOff, kOn };
inline constexpr EnumTable<PredictiveBlocking, 2> kPredictiveBlockingNames{
    {{PredictiveBlocking::kOff, "off"}, {PredictiveBlocking::kOn, "on"}}};

/// Whether the plan is cut to the root alone when its first edge passes within the robot's
/// radius of a sensed obstacle's footprint (docs/rt-fmt.md, "Safe preset").
enum class EdgeGuard { kOff, kOn };
inline constexpr EnumTable<EdgeGuard, 2> kEdgeGuardNames{
    {{EdgeGuard::kOff, "off"}, {EdgeGuard::kOn, "on"}}};

/// What the robot does when it has no path to follow and its root is obstructed (it would be
/// under root_blocking=blocked): stay, or step to the root's child farthest from the sensed
/// obstacles' current and predicted footprints (docs/rt-fmt.md, "Safe preset").
enum class Evasion { kOff, kOn, kNeighbors };
inline constexpr EnumTable<Evasion, 3> kEvasionNames{
    {{Evasion::kOff, "off"}, {Evasion::kOn, "on"}, {Evasion::kNeighbors, "neighbors"}}};

/// What the reopen guard does when its passes ran out with the goal not in the tree while a
/// sensed obstacle is moving: end the trial (fail, the guard as written) or keep reopening,
/// since the moving obstacle may yet open the way (wait; safe).
enum class ReopenGuardMoving { kFail, kWait };
inline constexpr EnumTable<ReopenGuardMoving, 2> kReopenGuardMovingNames{
    {{ReopenGuardMoving::kFail, "fail"}, {ReopenGuardMoving::kWait, "wait"}}};

/// Whether the plan is checked in time before the robot follows it (docs/rt-fmt.md, "Time
/// check"): the robot driving the path at robot_speed against every sensed obstacle moving on
/// at its observed velocity, over time_check_horizon_s. On a conflict the robot waits at the
/// root if the root stays clear, else it drives to the nearest refuge (a tree node it reaches
/// and can stand at, clear for the rest of the horizon).
enum class TimeCheck { kOff, kOn };
inline constexpr EnumTable<TimeCheck, 2> kTimeCheckNames{
    {{TimeCheck::kOff, "off"}, {TimeCheck::kOn, "on"}}};
/// Whether the robot may cut across the plan (docs/rt-fmt-safe.md, "Shortcuts"): it drives
/// straight to the farthest of the next shortcut_nodes path nodes that it reaches clear of the
/// walls and at least r_b from every sensed obstacle (off: to the root, as the code and the
/// paper; on: safe), and the root moves on to the path node nearest to it.
enum class Shortcut { kOff, kOn };
inline constexpr EnumTable<Shortcut, 2> kShortcutNames{
    {{Shortcut::kOff, "off"}, {Shortcut::kOn, "on"}}};
/// Which text the `auto` switches follow; `safe` is ours (docs/rt-fmt.md, "Safe preset").
enum class RtFmtPreset { kReferenceCode, kPaper, kSafe };
inline constexpr EnumTable<RtFmtPreset, 3> kRtFmtPresetNames{
    {{RtFmtPreset::kReferenceCode, "reference_code"},
     {RtFmtPreset::kPaper, "paper"},
     {RtFmtPreset::kSafe, "safe"}}};

struct RtFmtParams {
  RtFmtPreset preset = RtFmtPreset::kReferenceCode;
  double gammaS = 1.1;
  double blockingRadius = 2.0;  ///< r_b: tree nodes this close to a sensed obstacle are blocked
  RadiusLog radiusLog = RadiusLog::kLog10;
  FreeMeasureEstimate freeMeasure = FreeMeasureEstimate::kWaldUpper;
  double radiusOverride = 0.0;  ///< > 0: use this r_n instead of eq. (1)
  InnerOrder innerOrder = InnerOrder::kObstaclesExpandRoot;
  LocalPath localPath = LocalPath::kGreedyDescent;
  BlockedPath blockedPath = BlockedPath::kFollow;
  ReopenRule reopenRule = ReopenRule::kAnyUnvisited;
  RootHandBack rootHandBack = RootHandBack::kAllow;
  RootBlocking rootBlocking = RootBlocking::kBlocked;
  BlockingShape blockingShape = BlockingShape::kCenter;
  BlockingRadiusRule blockingRadiusRule = BlockingRadiusRule::kScene;
  double blockingMargin = 0.5;  ///< [m] beyond contact, with blocking_radius_rule=obstacle
  /// The margin instead for an obstacle that time_check does not predict [m].
  double erraticMargin = 0.2;
  /// The erratic clearance grows by this [s] times the obstacle's mean speed, its velocity
  /// averaged over mobility_contexts contexts (an exponential mean).
  double erraticReachS = 0.3;
  std::int64_t mobilityContexts = 25;
  PredictiveBlocking predictiveBlocking = PredictiveBlocking::kOff;
  double predictionHorizonS = 0.5;  ///< H of predictive blocking [s]
  EdgeGuard edgeGuard = EdgeGuard::kOff;
  Evasion evasion = Evasion::kOff;
  /// evasion steps away when the root is closer than this to a current or predicted
  /// footprint [m]; 0 = whenever the root is obstructed (within r_b)
  double evasionDistance = 0.0;
  /// Declare failure after this many consecutive reopen passes that connect no node while
  /// nothing else changes (0: never, which can loop forever as the authors' code does).
  std::int64_t reopenGuardPasses = 3;
  ReopenGuardMoving reopenGuardMoving = ReopenGuardMoving::kFail;
  /// Detour waiting (ours; 0 = off): while the projected executed cost (distance travelled
  /// plus c(goal)) exceeds the best projection so far by more than detour_tolerance, the robot
  /// waits at the root for at most this many ticks, then takes the detour.
  std::int64_t detourPatienceTicks = 0;
  double detourTolerance = 0.05;
  TimeCheck timeCheck = TimeCheck::kOff;
  double timeCheckHorizonS = 8.0;  ///< how far ahead the time check looks [s]
  double timeCheckMargin = 0.25;   ///< clearance beyond the robot's radius it keeps [m]
  /// A wait (at the root or a refuge) must stay clear this long [s]: an obstacle that would
  /// reach a waiting robot later than the horizon still rules the wait out.
  double timeCheckStandS = 30.0;
  /// The robot's top speed, which the time check assumes it drives at [m/s]; default: the
  /// scene's robot speed.
  double robotSpeed = 1.0;
  std::int64_t refugeSearchNodes = 1024;  ///< most tree nodes one refuge search visits
  /// With time_check=on, the robot waits up to this many ticks for a detour around a
  /// predictable moving obstacle to become unnecessary (detour waiting, detour_tolerance).
  std::int64_t timeCheckPatienceTicks = 1000;
  double timeCheckTolerance = 0.02;  ///< its detour_tolerance
  Shortcut shortcut = Shortcut::kOff;
  std::int64_t shortcutNodes = 8;  ///< how many path nodes ahead a shortcut may reach
  /// An obstacle is predictable once its observed velocity has stayed within
  /// predictable_tolerance [m/s] of one value for this many consecutive contexts.
  std::int64_t predictableAfter = 25;
  double predictableTolerance = 0.05;
  /// Density cap (ours; 0 = off): a drawn sample joins S only while fewer than densityCap
  /// kept samples lie closer than densityCapDistance (0: the robot's radius) to it.
  std::int64_t densityCap = 0;
  double densityCapDistance = 0.0;
  std::int64_t maxTrialsPerSample = 1000;

  /// The declared parameters. `preset` chooses the defaults of the switches whose value is
  /// `auto`; an explicit value always wins.
  static ParamSchema schema();
  static RtFmtParams fromParamSet(const ParamSet& set);
};

}  // namespace rtplan::planners
