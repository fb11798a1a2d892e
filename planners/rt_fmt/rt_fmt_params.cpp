#include "rt_fmt/rt_fmt_params.hpp"

#include <string>

namespace rtplan::planners {

ParamSchema RtFmtParams::schema() {
  ParamSchema s;
  s.addChoice("preset", "reference_code", {"reference_code", "paper"},
              "defaults for every 'auto' switch: the authors' code or the paper's text")
      .addReal("gamma_s", 1.1, 0.1, 50.0, "radius multiplier gamma_s of eq. (1)")
      .addChoice("radius_log", "auto", {"auto", "log10", "ln"},
                 "logarithm in eq. (1): log10 (code) or ln (paper, PRM* analysis)")
      .addChoice("free_measure", "auto", {"auto", "wald_upper", "point"},
                 "mu(X_free): 95% Wald upper bound (code) or point estimate (paper)")
      .addReal("radius_override", 0.0, 0.0, 1e6, "r_n in metres instead of eq. (1); 0 = eq. (1)")
      .addChoice("inner_order", "auto", {"auto", "obstacles_expand_root", "expand_obstacles_root"},
                 "order within an iteration: Q_o, ExpandFMT, Q_r (code) or ExpandFMT first (paper)")
      .addChoice("local_path", "auto", {"auto", "greedy_descent", "argmin_cost_to_go"},
                 "path before the goal is in the tree: greedy descent (code) or eq. (4) (paper)")
      .addChoice("blocked_path", "auto", {"auto", "follow", "stop"},
                 "global path through blocked nodes: follow it (code) or stop before them")
      .addChoice("reopen_rule", "auto", {"auto", "any_unvisited", "while_blocked"},
                 "record closing z for reopening: always (code) or only while nodes are blocked")
      .addInt("reopen_guard_passes", 3, 0, 1000000,
              "fail after this many fruitless reopen passes; 0 = never (the code's endless loop)")
      .addInt("max_trials_per_sample", 1000, 1, 1000000,
              "rejection-sampling cap: give up after n * this many candidates");
  return s;
}

RtFmtParams RtFmtParams::fromParamSet(const ParamSet& set) {
  const bool paper = set.choice("preset") == "paper";
  const auto pick = [&](const char* key, const char* codeValue, const char* paperValue) {
    const std::string& value = set.choice(key);
    return value == "auto" ? std::string(paper ? paperValue : codeValue) : value;
  };
  RtFmtParams p;
  p.gammaS = set.real("gamma_s");
  p.radiusLog = parseRadiusLog(pick("radius_log", "log10", "ln"));
  p.freeMeasure = parseFreeMeasureEstimate(pick("free_measure", "wald_upper", "point"));
  p.radiusOverride = set.real("radius_override");
  p.innerOrder = pick("inner_order", "obstacles_expand_root", "expand_obstacles_root") ==
                         "obstacles_expand_root"
                     ? InnerOrder::kObstaclesExpandRoot
                     : InnerOrder::kExpandObstaclesRoot;
  p.localPath = pick("local_path", "greedy_descent", "argmin_cost_to_go") == "greedy_descent"
                    ? LocalPath::kGreedyDescent
                    : LocalPath::kArgminCostToGo;
  p.blockedPath = pick("blocked_path", "follow", "follow") == "follow" ? BlockedPath::kFollow
                                                                       : BlockedPath::kStop;
  p.reopenRule = pick("reopen_rule", "any_unvisited", "while_blocked") == "any_unvisited"
                     ? ReopenRule::kAnyUnvisited
                     : ReopenRule::kWhileBlocked;
  p.reopenGuardPasses = set.integer("reopen_guard_passes");
  p.maxTrialsPerSample = set.integer("max_trials_per_sample");
  return p;
}

}  // namespace rtplan::planners
