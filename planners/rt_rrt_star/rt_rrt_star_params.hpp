#pragma once

#include <cstdint>

#include "rtplan/framework/params.hpp"

namespace rtplan::planners {

/// Which RT-RRT* the `auto` switches follow.
enum class RtRrtPreset { kPaper, kRtfmtBaseline };
inline constexpr EnumTable<RtRrtPreset, 2> kRtRrtPresetNames{
    {{RtRrtPreset::kPaper, "paper"}, {RtRrtPreset::kRtfmtBaseline, "rtfmt_baseline"}}};

/// X_SI: the grid of [N]/[A]/[F] (with its 3x3-window truncation) or the exact kd-tree.
enum class RtRrtIndex { kGrid, kKdTree };
inline constexpr EnumTable<RtRrtIndex, 2> kRtRrtIndexNames{
    {{RtRrtIndex::kGrid, "grid"}, {RtRrtIndex::kKdTree, "kd_tree"}}};

enum class EllipseSampler { kUniform, kCentreBiased };
inline constexpr EnumTable<EllipseSampler, 2> kEllipseSamplerNames{
    {{EllipseSampler::kUniform, "uniform"}, {EllipseSampler::kCentreBiased, "centre_biased"}}};

/// The ellipse's share of the samples once a path exists.
enum class EllipseSplit { kPaper, kAuthorCode };
inline constexpr EnumTable<EllipseSplit, 2> kEllipseSplitNames{
    {{EllipseSplit::kPaper, "paper"}, {EllipseSplit::kAuthorCode, "author_code"}}};

/// Which neighbours Q_s pushes once per restart.
enum class RootRewirePush { kAll, kOutward };
inline constexpr EnumTable<RootRewirePush, 2> kRootRewirePushNames{
    {{RootRewirePush::kAll, "all"}, {RootRewirePush::kOutward, "outward"}}};

/// Every value resolved: the `auto` choices replaced by what the preset says. Radii left at 0
/// in the schema are resolved by the planner against the problem (the robot radius).
/// Where the plan's cost (and so the record's planned_cost) is measured from (issue 11).
enum class PlannedCostFrom {
  kRoot,   ///< authors' code: from the root, which can run a whole edge ahead of the robot
  kRobot,  ///< from the robot: its distance to the root plus the path's cost from the root
};
inline constexpr EnumTable<PlannedCostFrom, 2> kPlannedCostFromNames{
    {{PlannedCostFrom::kRoot, "root"}, {PlannedCostFrom::kRobot, "robot"}}};

struct RtRrtStarParams {
  RtRrtPreset preset = RtRrtPreset::kRtfmtBaseline;
  RtRrtIndex spatialIndex = RtRrtIndex::kGrid;
  double gridCellSize = 2.0;
  bool densityControl = false;
  std::int64_t kMax = 5;
  double densityDistance = 0.0;         ///< r_s of the density rule; 0 = the robot radius
  double searchBallFloor = 0.0;         ///< lower bound on epsilon; 0 = the robot radius
  double blockingRadius = 2.0;          ///< r_b (the scene's by default)
  bool blockingRadiusExplicit = false;  ///< set by the user: wins over the paper preset's 3 r
  double goalRegion = 0.0;              ///< r_g; 0 = the robot radius
  double goalBias = 0.1;                ///< alpha
  double ellipseProbability = 0.4;
  EllipseSampler ellipseSampler = EllipseSampler::kCentreBiased;
  bool markLeaves = false;
  bool outwardOnlyRootRewire = true;
  bool exemptRoot = true;
  bool connectNewGoal = true;
  PlannedCostFrom plannedCostFrom = PlannedCostFrom::kRoot;
  std::int64_t pathHorizon = 100;
  std::int64_t rewireRandomSteps = 8;
  std::int64_t rewireRootSteps = 8;

  static ParamSchema schema();
  static RtRrtStarParams fromParamSet(const ParamSet& set);
};

}  // namespace rtplan::planners
