#include "rt_rrt_star/rt_rrt_star_params.hpp"

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan::planners {

ParamSchema RtRrtStarParams::schema() {
  ParamSchema s;
  s.addEnum("preset", kRtRrtPresetNames, RtRrtPreset::kRtfmtBaseline,
            "paper: the published RT-RRT*; rtfmt_baseline: the RT-FMT authors' modified copy. "
            "Keys set to auto (or 0 for radii) take the preset's value")
      .addEnumOrAuto("spatial_index", kRtRrtIndexNames,
                     "X_SI: the original's grid with its 3x3-window truncation of neighbourhoods "
                     "and blocking, or the exact shared kd-tree (auto: paper kd_tree, "
                     "rtfmt_baseline grid)")
      .addReal("grid_cell_size", 2.0, 0.1, 1000.0, "grid cell side [m] (2 m in [N], [A], [F])")
      .addEnumOrAuto("density_control", kOnOffNames,
                     "Algorithm 2's rule: insert only if |X_near| < k_max or ||x_closest - "
                     "x_rand|| > r_s (auto: paper on, rtfmt_baseline off)")
      .addInt("k_max", 5, 1, 1000, "k_max: neighbours per epsilon-ball, eq. (2)")
      .addReal("density_distance", 0.0, 0.0, 1e6,
               "r_s of the density rule [m]; 0 = the robot radius ([N]: 0.5 m with r = 0.5)")
      .addReal("search_ball_floor", 0.0, 0.0, 1e6,
               "lower bound on epsilon [m]; 0 = the robot radius ([N], [A], [F])")
      .addReal("blocking_radius", 2.0, 1e-3, 1e6,
               "r_b [m]; default: the scene's r_b (rtfmt_baseline); the paper preset uses 3 x "
               "the robot radius (1.5 m in [N]) unless this is set explicitly")
      .addReal("goal_region", 0.0, 0.0, 1e6,
               "a node inserted this close to the goal gets the goal node [m]; 0 = robot radius")
      .addReal("goal_bias", 0.1, 0.0, 1.0, "alpha: probability of a LineTo(x_goal) sample")
      .addEnumOrAuto("ellipse_split", kEllipseSplitNames,
                     "ellipse share once a path exists: paper 45 % (beta = 2), author_code 40 % "
                     "([A], [F]); auto: as the preset")
      .addEnumOrAuto("ellipse_sampler", kEllipseSamplerNames,
                     "uniform in the ellipse, or [A]/[F]'s radius ~ U(0, 1) without the square "
                     "root (auto: paper uniform, rtfmt_baseline centre_biased)")
      .addEnumOrAuto("mark_leaves", kOnOffNames,
                     "Algorithm 6 marks the leaf a descent ends at as a dead end ([N]); [A] and "
                     "[F] mark only nodes whose children are all dead or blocked (auto: paper on)")
      .addEnumOrAuto("root_rewire_push", kRootRewirePushNames,
                     "Q_s pushes every neighbour once per restart ([N]) or only those with "
                     "c(x_s) < c(x_near) ([A], [F]); auto: paper all, rtfmt_baseline outward")
      .addBool("exempt_root", true, "the root is never blocked ([N], [A], [F])")
      .addBool("connect_new_goal", true,
               "on a goal change, connect the goal to its closest node when the edge is free "
               "([A]; never fires in [F], whose goal is fixed)")
      .addEnum("planned_cost_from", kPlannedCostFromNames, PlannedCostFrom::kRoot,
               "the plan's cost from the root (the code; the root can be a whole edge ahead "
               "of the robot) or from the robot (its distance to the root added)")
      .addInt("path_horizon", 100, 1, 100000, "k of Algorithm 6: steps of a local path")
      .addInt("rewire_random_steps", 8, 0, 100000,
              "Q_r pops per iteration: our virtual-time stand-in for [A]'s 1 ms slice")
      .addInt("rewire_root_steps", 8, 0, 100000,
              "Q_s pops per iteration: our virtual-time stand-in for [A]'s 1 ms slice");
  return s;
}

RtRrtStarParams RtRrtStarParams::fromParamSet(const ParamSet& set) {
  RtRrtStarParams p;
  p.preset = set.enumeration("preset", kRtRrtPresetNames);
  const bool paper = p.preset == RtRrtPreset::kPaper;
  p.spatialIndex = set.enumerationOr("spatial_index", kRtRrtIndexNames,
                                     paper ? RtRrtIndex::kKdTree : RtRrtIndex::kGrid);
  p.gridCellSize = set.real("grid_cell_size");
  p.densityControl = set.enumerationOr("density_control", kOnOffNames, paper);
  p.kMax = set.integer("k_max");
  p.densityDistance = set.real("density_distance");
  p.searchBallFloor = set.real("search_ball_floor");
  p.blockingRadius = set.real("blocking_radius");
  p.blockingRadiusExplicit = set.source("blocking_radius") == ParamSource::kUser;
  p.goalRegion = set.real("goal_region");
  p.goalBias = set.real("goal_bias");
  const EllipseSplit split =
      set.enumerationOr("ellipse_split", kEllipseSplitNames,
                        paper ? EllipseSplit::kPaper : EllipseSplit::kAuthorCode);
  p.ellipseProbability = split == EllipseSplit::kPaper ? 0.45 : 0.40;
  p.ellipseSampler =
      set.enumerationOr("ellipse_sampler", kEllipseSamplerNames,
                        paper ? EllipseSampler::kUniform : EllipseSampler::kCentreBiased);
  p.markLeaves = set.enumerationOr("mark_leaves", kOnOffNames, paper);
  p.outwardOnlyRootRewire =
      set.enumerationOr("root_rewire_push", kRootRewirePushNames,
                        paper ? RootRewirePush::kAll : RootRewirePush::kOutward) ==
      RootRewirePush::kOutward;
  p.exemptRoot = set.flag("exempt_root");
  p.connectNewGoal = set.flag("connect_new_goal");
  p.plannedCostFrom = set.enumeration("planned_cost_from", kPlannedCostFromNames);
  p.pathHorizon = set.integer("path_horizon");
  p.rewireRandomSteps = set.integer("rewire_random_steps");
  p.rewireRootSteps = set.integer("rewire_root_steps");
  if (p.goalBias + p.ellipseProbability > 1.0) {
    throw ConfigError(fmt::format("planner 'rt_rrt_star': goal_bias {} + ellipse share {} > 1",
                                  p.goalBias, p.ellipseProbability));
  }
  return p;
}

}  // namespace rtplan::planners
