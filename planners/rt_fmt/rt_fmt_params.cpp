#include "rt_fmt/rt_fmt_params.hpp"

namespace rtplan::planners {

ParamSchema RtFmtParams::schema() {
  ParamSchema s;
  s.addEnum("preset", kRtFmtPresetNames, RtFmtPreset::kReferenceCode,
            "defaults for every 'auto' switch: the authors' code, the paper's text, or our "
            "safe planner (safe)")
      .addReal("gamma_s", 1.1, 0.1, 50.0, "radius multiplier gamma_s of eq. (1)")
      .addReal("blocking_radius", 2.0, 1e-3, 1e6,
               "r_b [m]: tree nodes closer than this to a sensed obstacle are blocked; "
               "default: the scene's r_b (maze 2 m, mine 14 m)")
      .addEnumOrAuto("radius_log", kRadiusLogNames,
                     "logarithm in eq. (1): log10 (code) or ln (paper, PRM* analysis)")
      .addEnumOrAuto("free_measure", kFreeMeasureEstimateNames,
                     "mu(X_free): 95% Wald upper bound (code) or point estimate (paper)")
      .addReal("radius_override", 0.0, 0.0, 1e6, "r_n in metres instead of eq. (1); 0 = eq. (1)")
      .addEnumOrAuto("inner_order", kInnerOrderNames,
                     "order within an iteration: Q_o, ExpandFMT, Q_r (code) or ExpandFMT first "
                     "(paper)")
      .addEnumOrAuto("local_path", kLocalPathNames,
                     "path before the goal is in the tree: greedy descent (code) or eq. (4) "
                     "(paper)")
      .addEnumOrAuto("blocked_path", kBlockedPathNames,
                     "global path through blocked nodes: follow it (code) or stop before them")
      .addEnumOrAuto("reopen_rule", kReopenRuleNames,
                     "record closing z for reopening: always (code) or only while nodes are "
                     "blocked (paper)")
      .addEnumOrAuto("root_hand_back", kRootHandBackNames,
                     "local path may step back into the former root (allow, as code and "
                     "paper) or only a global path may (global_path_only; safe)")
      .addEnumOrAuto("root_blocking", kRootBlockingNames,
                     "the root can be blocked by a sensed obstacle like any node (blocked, as "
                     "the code and the paper) or never (exempt; safe)")
      .addEnumOrAuto("blocking_shape", kBlockingShapeNames,
                     "nodes within r_b of a sensed obstacle's centre (center, as the code, the "
                     "paper and safe) or of its footprint (footprint)")
      .addEnumOrAuto("blocking_radius_rule", kBlockingRadiusRuleNames,
                     "r_b is blocking_radius for every obstacle (scene, as the code and the "
                     "paper) or, per obstacle, the robot's radius + the obstacle's circumradius "
                     "+ blocking_margin (obstacle; safe)")
      .addReal("blocking_margin", 0.5, 0.0, 1e3,
               "clearance [m] beyond contact that blocking_radius_rule=obstacle adds")
      .addReal("erratic_margin", 0.2, 0.0, 1e3,
               "the clearance instead for an obstacle that time_check cannot predict [m]")
      .addReal("erratic_reach_s", 0.3, 0.0, 60.0,
               "an unpredicted obstacle's clearance grows by its mean speed (over "
               "mobility_contexts) times this [s]: a walker that keeps its heading gets more "
               "room than one that jitters in place")
      .addInt("mobility_contexts", 25, 1, 1000000,
              "contexts over which an obstacle's mean velocity is averaged (erratic_reach_s)")
      .addEnumOrAuto("predictive_blocking", kPredictiveBlockingNames,
                     "also block along the obstacle's velocity over prediction_horizon_s (on; "
                     "safe) or not (off, as the code and the paper)")
      .addReal("prediction_horizon_s", 0.5, 0.0, 60.0,
               "horizon H [s] of predictive_blocking: positions centre + velocity * t, t <= H")
      .addEnumOrAuto("edge_guard", kEdgeGuardNames,
                     "stay at the root when the plan's first edge passes within the robot's "
                     "radius of a sensed obstacle, and with shortcut=on hand the root on only "
                     "(and back, if a sensed obstacle comes onto the way) where the robot's way "
                     "to it keeps the edges' clearance (on; safe) or not (off, as the code and "
                     "the paper)")
      .addEnumOrAuto("evasion", kEvasionNames,
                     "with no path and the root obstructed, step to the root's child farthest "
                     "from the obstacles (on), to the farthest of its children and its "
                     "neighbours within r_n joined by a free edge (neighbors; safe), or stay "
                     "(off, as the code and the paper)")
      .addReal("evasion_distance", 0.0, 0.0, 1e6,
               "evasion steps away when the root is closer than this [m] to a current or "
               "predicted footprint; 0 = whenever the root is within r_b of one")
      .addInt("reopen_guard_passes", 3, 0, 1000000,
              "fail after this many fruitless reopen passes; 0 = never (the code's endless loop)")
      .addEnumOrAuto("reopen_guard_moving", kReopenGuardMovingNames,
                     "when the reopen guard's passes run out while a sensed obstacle moves: "
                     "fail (as without this switch) or keep reopening until it opens the way "
                     "(wait; safe)")
      .addInt("detour_patience_ticks", 0, 0, 1000000,
              "wait at most this many ticks for the obstacle to pass when the path to the goal "
              "becomes a detour (projected executed cost above the best by more than "
              "detour_tolerance); 0 = never wait (the code and the paper)")
      .addReal("detour_tolerance", 0.05, 0.0, 100.0,
               "relative increase of the projected executed cost that counts as a detour")
      .addEnumOrAuto("time_check", kTimeCheckNames,
                     "check the plan in time against the sensed obstacles' motion and wait or "
                     "go to a refuge on a conflict (on) or not (off, as the code and the "
                     "paper)")
      .addReal("time_check_horizon_s", 8.0, 0.1, 60.0,
               "how far ahead [s] time_check follows the robot and the obstacles")
      .addReal("time_check_stand_s", 30.0, 0.0, 600.0,
               "a wait of time_check (at the root or a refuge) must stay clear this long [s]")
      .addReal("time_check_margin", 0.25, 0.0, 100.0,
               "clearance [m] beyond the robot's radius that time_check keeps from a "
               "footprint")
      .addReal("robot_speed", 1.0, 1e-3, 1e3,
               "the robot's speed [m/s] that time_check assumes; default: the scene's")
      .addInt("refuge_search_nodes", 1024, 1, 1000000,
              "most tree nodes one refuge search of time_check visits (bounded work)")
      .addInt("time_check_patience_ticks", 1000, 0, 1000000,
              "with time_check, wait at most this many ticks for a detour around a predictable "
              "moving obstacle to become unnecessary")
      .addReal("time_check_tolerance", 0.02, 0.0, 100.0,
               "relative increase of the projected executed cost that time_check's waiting "
               "counts as a detour (as detour_tolerance)")
      .addEnumOrAuto("shortcut", kShortcutNames,
                     "the robot drives to the root (off, as the code and the paper) or straight "
                     "to the farthest of the next shortcut_nodes path nodes it reaches clear of "
                     "the walls and r_b from every sensed obstacle (on; safe)")
      .addInt("shortcut_nodes", 8, 1, 1000,
              "how many path nodes ahead of the root a shortcut may reach (bounded work)")
      .addInt("predictable_after", 25, 0, 1000000,
              "time_check trusts an obstacle's constant-velocity prediction once its observed "
              "velocity stayed within predictable_tolerance for this many contexts; 0 = always")
      .addReal("predictable_tolerance", 0.05, 0.0, 1e3,
               "velocity change [m/s] that ends an obstacle's steady run (predictable_after)")
      .addInt("density_cap", 0, 0, 1000000,
              "keep a drawn sample only while fewer than this many kept samples lie closer "
              "than density_cap_distance to it (RT-RRT*'s density rule on RT-FMT's samples; "
              "ours): the tree's density, and so the tick's work, stays bounded at any sample "
              "budget, and r_n follows eq. (1) for the kept samples; 0 = keep every sample "
              "(the code and the paper)")
      .addReal("density_cap_distance", 0.0, 0.0, 1e6,
               "the disc radius [m] of density_cap; 0 = the robot's radius")
      .addInt("max_trials_per_sample", 1000, 1, 1000000,
              "rejection-sampling cap: give up after n * this many candidates");
  return s;
}

RtFmtParams RtFmtParams::fromParamSet(const ParamSet& set) {
  RtFmtParams p;
  p.preset = set.enumeration("preset", kRtFmtPresetNames);
  const bool paper = p.preset == RtFmtPreset::kPaper;
  const bool safe = p.preset == RtFmtPreset::kSafe;
  // What each `auto` switch means under the presets: (code, paper); `safe` takes the code's
  // value except where pickSafe names its own.
  const auto pickSafe = [&](std::string_view key, const auto& table, auto codeValue,
                            auto paperValue, auto safeValue) {
    return set.enumerationOr(key, table, safe ? safeValue : paper ? paperValue : codeValue);
  };
  const auto pick = [&](std::string_view key, const auto& table, auto codeValue, auto paperValue) {
    return pickSafe(key, table, codeValue, paperValue, codeValue);
  };
  p.gammaS = set.real("gamma_s");
  p.blockingRadius = set.real("blocking_radius");
  p.radiusLog = pick("radius_log", kRadiusLogNames, RadiusLog::kLog10, RadiusLog::kNatural);
  p.freeMeasure = pick("free_measure", kFreeMeasureEstimateNames, FreeMeasureEstimate::kWaldUpper,
                       FreeMeasureEstimate::kPoint);
  p.radiusOverride = set.real("radius_override");
  p.innerOrder = pick("inner_order", kInnerOrderNames, InnerOrder::kObstaclesExpandRoot,
                      InnerOrder::kExpandObstaclesRoot);
  p.localPath =
      pick("local_path", kLocalPathNames, LocalPath::kGreedyDescent, LocalPath::kArgminCostToGo);
  p.blockedPath = pickSafe("blocked_path", kBlockedPathNames, BlockedPath::kFollow,
                           BlockedPath::kFollow, BlockedPath::kStop);
  p.reopenRule =
      pick("reopen_rule", kReopenRuleNames, ReopenRule::kAnyUnvisited, ReopenRule::kWhileBlocked);
  p.rootHandBack = pickSafe("root_hand_back", kRootHandBackNames, RootHandBack::kAllow,
                            RootHandBack::kAllow, RootHandBack::kGlobalPathOnly);
  p.rootBlocking = pickSafe("root_blocking", kRootBlockingNames, RootBlocking::kBlocked,
                            RootBlocking::kBlocked, RootBlocking::kExempt);
  // safe keeps the centre rule: measured over 50 seeds it reaches the goal in every maze and
  // mine trial, footprint in 49 of 50 mine trials (docs/rt-fmt.md, "Safe preset").
  p.blockingShape =
      pick("blocking_shape", kBlockingShapeNames, BlockingShape::kCenter, BlockingShape::kCenter);
  p.blockingRadiusRule =
      pickSafe("blocking_radius_rule", kBlockingRadiusRuleNames, BlockingRadiusRule::kScene,
               BlockingRadiusRule::kScene, BlockingRadiusRule::kObstacle);
  p.blockingMargin = set.real("blocking_margin");
  p.erraticMargin = set.real("erratic_margin");
  p.erraticReachS = set.real("erratic_reach_s");
  p.mobilityContexts = set.integer("mobility_contexts");
  p.predictiveBlocking =
      pickSafe("predictive_blocking", kPredictiveBlockingNames, PredictiveBlocking::kOff,
               PredictiveBlocking::kOff, PredictiveBlocking::kOn);
  p.predictionHorizonS = set.real("prediction_horizon_s");
  p.edgeGuard =
      pickSafe("edge_guard", kEdgeGuardNames, EdgeGuard::kOff, EdgeGuard::kOff, EdgeGuard::kOn);
  p.evasionDistance = set.real("evasion_distance");
  p.evasion = pickSafe("evasion", kEvasionNames, Evasion::kOff, Evasion::kOff, Evasion::kNeighbors);
  p.reopenGuardPasses = set.integer("reopen_guard_passes");
  p.reopenGuardMoving =
      pickSafe("reopen_guard_moving", kReopenGuardMovingNames, ReopenGuardMoving::kFail,
               ReopenGuardMoving::kFail, ReopenGuardMoving::kWait);
  p.detourPatienceTicks = set.integer("detour_patience_ticks");
  p.detourTolerance = set.real("detour_tolerance");
  p.timeCheck =
      pickSafe("time_check", kTimeCheckNames, TimeCheck::kOff, TimeCheck::kOff, TimeCheck::kOn);
  p.timeCheckHorizonS = set.real("time_check_horizon_s");
  p.timeCheckMargin = set.real("time_check_margin");
  p.timeCheckStandS = set.real("time_check_stand_s");
  p.robotSpeed = set.real("robot_speed");
  p.refugeSearchNodes = set.integer("refuge_search_nodes");
  p.timeCheckPatienceTicks = set.integer("time_check_patience_ticks");
  p.timeCheckTolerance = set.real("time_check_tolerance");
  p.shortcut = pickSafe("shortcut", kShortcutNames, Shortcut::kOff, Shortcut::kOff, Shortcut::kOn);
  p.shortcutNodes = set.integer("shortcut_nodes");
  p.predictableAfter = set.integer("predictable_after");
  p.predictableTolerance = set.real("predictable_tolerance");
  p.densityCap = set.integer("density_cap");
  p.densityCapDistance = set.real("density_cap_distance");
  p.maxTrialsPerSample = set.integer("max_trials_per_sample");
  return p;
}

}  // namespace rtplan::planners
