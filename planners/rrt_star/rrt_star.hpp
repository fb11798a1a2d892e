#pragma once

// RRT* (Karaman and Frazzoli, "Sampling-based algorithms for optimal motion planning", IJRR
// 2011, Algorithm 6), run inside the tick loop: each iterate() is one sampling iteration
// (sample, nearest, steer, choose parent, rewire). The sample budget counts iterations,
// including those whose new state collides, as the RT-FMT paper counts RRT-family samples.

#include <cstdint>
#include <memory>
#include <vector>

#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/tree_observation.hpp"
#include "rtplan/planner_kit/batch_planner.hpp"
#include "rtplan/planner_kit/child_lists.hpp"

namespace rtplan::planners {

struct RrtStarParams {
  double range = 0.0;  ///< steering distance; 0 = 0.2 x the bounds' diagonal (OMPL default)
  double goalBias = 0.05;
  double rewireFactor = 1.1;
  bool useKNearest = false;
  double goalRadius = 0.0;  ///< a node this close to the goal reaches it; 0 = exactly the goal

  static ParamSchema schema();
  static RrtStarParams fromParamSet(const ParamSet& set);
};

class RrtStar final : public planner_kit::BatchPlanner, public TreeObservable {
 public:
  static constexpr const char* kName = "rrt_star";
  static PlannerEntry entry();

  RrtStar(const PlanningProblem& problem, const RrtStarParams& params, Rng rng);

  IterationResult iterate() override;
  std::vector<std::string> checkInvariants() const override;
  TreeSnapshot tree() const override;
  void observeTree(std::vector<ObservedNode>& out) const override;
  std::size_t treeSize() const override { return positions_.size(); }
  PlannerCounters counters() const override { return counters_; }

 private:
  using Id = NeighborIndex::Id;

  IterationResult sampleOnce();
  void nearSet(const Vec2& x, std::vector<NeighborIndex::Neighbor>& out) const;
  bool collisionFree(const Vec2& a, const Vec2& b);
  Id addNode(const Vec2& x, Id parent, double cost);
  void reparent(Id node, Id newParent, double newCost);
  std::int32_t bestGoalNode() const;
  void finishWhenBudgetSpent();

  PlanningProblem problem_;
  RrtStarParams params_;
  Rng rng_;
  std::unique_ptr<NeighborIndex> index_;
  std::vector<Vec2> positions_;
  std::vector<std::int32_t> parent_;
  std::vector<double> cost_;
  planner_kit::ChildLists children_;
  std::vector<Id> goalNodes_;
  double range_ = 0.0;
  double gammaRrt_ = 0.0;
  double kRrt_ = 0.0;
  std::uint64_t attempts_ = 0;
  PlannerCounters counters_;
  // Scratch reused by every iteration (no allocation once warmed up).
  std::vector<NeighborIndex::Neighbor> nearScratch_;
  std::vector<Id> stackScratch_;
};

}  // namespace rtplan::planners
