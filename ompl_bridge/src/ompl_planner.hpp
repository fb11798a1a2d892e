#pragma once

// One OMPL geometric planner as an rtplan planner (docs/ompl.md). The batch solve(ptc) runs in
// a coroutine on the tick loop's thread; its termination condition is the iteration budget:
// every evaluation of it is one rtplan iteration, after which the coroutine hands control back
// until the next iterate(). Once solved, the robot follows the path as it follows rtplan's
// batch planners. With replanning on (Experiment 3), a path that a sensed obstacle blocks is
// dropped: the robot stops and a new solve starts from where it stands, for the obstacles
// sensed at that tick.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include "coroutine.hpp"
#include "ompl_planners.hpp"
#include "ompl_world.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/planner_kit/paths.hpp"

namespace rtplan::ompl_bridge {

/// The bridge's own parameters (beside the OMPL planner's ParamSet).
struct BridgeSettings {
  /// Iterations (iterate() calls) per solve; 0 = the trial's sample budget (FMT*, BFMT*:
  /// 50 x samples + 1000, they stop on their own).
  std::int64_t iterations = 0;
  /// Replan when a sensed obstacle blocks the followed path.
  bool replan = true;
  /// FMT*, BFMT*: mu(X_free) for the radius; 0 = estimated by rejection sampling as rtplan's
  /// FMT* does (95 % Wald upper bound, n = the sample budget).
  double freeSpaceVolume = 0.0;
};

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(const PlanningProblem& problem, const OmplPlannerSpec& spec, const ParamSet& params,
              Rng rng);
  ~OmplPlanner() override;
  OmplPlanner(const OmplPlanner&) = delete;
  OmplPlanner& operator=(const OmplPlanner&) = delete;

  void updateContext(const PlannerContext& context) override;
  IterationResult iterate() override;
  void generatePath() override;
  const Plan& currentPlan() const override { return plan_; }
  void handOverRoot(const Vec2& robot) override;
  std::vector<std::string> checkInvariants() const override;
  std::vector<std::pair<std::string, std::string>> resolvedSettings() const override;
  TreeSnapshot tree() const override;
  std::size_t treeSize() const override { return tree_.positions.size(); }
  PlannerCounters counters() const override;

  std::uint64_t solves() const { return solves_; }
  std::uint64_t replans() const { return replans_; }

 private:
  enum class Phase : std::uint8_t { kWaiting, kSolving, kFollowing, kFailed };
  void startSolve();
  void finishSolve();
  bool evaluateTermination();
  bool pathBlocked(const std::vector<ObstacleObservation>& obstacles) const;

  PlanningProblem problem_;
  const OmplPlannerSpec& spec_;
  ParamOverrides omplParams_;  ///< the OMPL parameters to set on every planner instance
  BridgeSettings settings_;
  std::uint64_t seed_ = 0;
  std::int64_t budget_ = 0;
  std::shared_ptr<SceneChecks> checks_;
  ompl::base::SpaceInformationPtr si_;
  ompl::base::PlannerPtr planner_;
  ompl::base::ProblemDefinitionPtr pdef_;
  std::unique_ptr<Coroutine> coroutine_;
  ompl::base::PlannerStatus status_;
  // Read by a planner's own thread too (PRM's solution checker evaluates the condition).
  std::atomic<bool> stop_{false};        ///< the planner is being destroyed: end the solve
  std::atomic<bool> terminated_{false};  ///< the condition has said "stop" in this solve
  std::int64_t solveEvaluations_ = 0;    ///< termination-condition evaluations in this solve
  std::int64_t solveIterations_ = 0;     ///< iterate() calls in this solve

  Phase phase_ = Phase::kWaiting;
  Vec2 robot_;
  std::vector<ObstacleObservation> sensed_;
  planner_kit::PathFollower follower_;
  TreeSnapshot tree_;  ///< the last solve's graph as a tree (graphAsTree)
  Plan plan_;
  std::string failure_;
  std::uint64_t solves_ = 0;
  std::uint64_t replans_ = 0;
  std::uint64_t failedSolves_ = 0;
  std::uint64_t iterations_ = 0;
  double freeMeasure_ = 0.0;
};

}  // namespace rtplan::ompl_bridge
