#pragma once

// RT-FMT (Silveira, Cabral, Givigi, Marshall, "Real-Time Fast Marching Tree for Mobile Robot
// Motion Planning in Dynamic Environments", ICRA 2023), with the authors' code's behaviour
// (rt-fmt.md section 3) as the default preset and every difference a declared switch.
//
// Per tick the scheduler calls updateContext (UpdateContext: block and unblock nodes), then
// iterate() N_e times (one step each of RewireFromObstacles, ExpandFMT, RewireFromRoot), then
// generatePath() (GeneratePath) and handOverRoot() (UpdateRoot).

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "rt_fmt/rt_fmt_params.hpp"
#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"

namespace rtplan::planners {

class RtFmt final : public Planner {
 public:
  static constexpr const char* kName = "rt_fmt";
  static PlannerEntry entry();

  RtFmt(const PlanningProblem& problem, const RtFmtParams& params, Rng rng);
  /// With a given sample set instead of SampleFree(n) (tests build traps this way).
  RtFmt(const PlanningProblem& problem, const RtFmtParams& params, std::vector<Vec2> samples);

  void updateContext(const PlannerContext& context) override;
  IterationResult iterate() override;
  void generatePath() override;
  const Plan& currentPlan() const override { return plan_; }
  void handOverRoot(const Vec2& robot) override;
  std::vector<std::string> checkInvariants() const override;
  std::vector<std::pair<std::string, std::string>> resolvedSettings() const override;
  TreeSnapshot tree() const override;
  std::size_t treeSize() const override { return treeSize_; }
  PlannerCounters counters() const override { return counters_; }

  double radius() const { return radius_; }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t blockedCount() const { return blockedCount_; }
  std::uint64_t reopenPasses() const { return reopenPasses_; }
  /// Cost-to-come of the node nearest to p (tests).
  double costNear(const Vec2& p) const;

 private:
  using Id = NeighborIndex::Id;
  static constexpr std::int32_t kNone = -1;
  /// Unvisited, Open, Closed as in FMT*; kUndefined is V_open,new (in the tree but not yet a
  /// candidate parent), as in the authors' code.
  enum class State : std::uint8_t { kUnvisited, kOpen, kUndefined, kClosed };
  enum class EdgeFlag : std::uint8_t { kUnknown, kFree, kBlocked };

  struct Node {
    Vec2 position;
    State state = State::kUnvisited;
    double cost = 0.0;  ///< infinite when blocked
    std::int32_t parent = kNone;
    std::vector<Id> children;
    bool inTree = false;
    bool obstructed = false;   ///< within r_b of a sensed obstacle
    bool blocked = false;      ///< cost is infinite (obstructed, or below an obstructed node)
    bool checkedPath = false;  ///< greedy descent already ended here
    bool neighborsKnown = false;
    std::vector<Id> near;             ///< every node closer than r_n, by id
    std::vector<EdgeFlag> nearFree;   ///< static swept-disc check of this -> near[i], cached
    std::int64_t addedInContext = 0;  ///< updateContext count when it joined the tree
  };

  void setUp(std::vector<Vec2> samples, std::uint64_t trials, bool complete);
  Id addGoalNode(const Vec2& goal);
  const std::vector<Id>& near(Id x);
  bool edgeFree(Id from, std::size_t nearIndex);
  bool edgeFreeTo(Id from, Id to);
  double edge(Id a, Id b) const { return (nodes_[a].position - nodes_[b].position).norm(); }

  // The three steps of one iteration.
  void rewireFromObstacles();  // Algorithm 3 (Q_o)
  void expandFmt();            // Algorithm 2 (one x per call)
  void rewireFromRoot();       // Q_r, pull style

  void closeZ();
  void selectZ();
  void reopen();
  void connect(Id x, Id parent);
  void reparent(Id x, Id newParent);
  bool isDescendant(Id candidate, Id ancestor) const;
  void setBlocked(Id x, bool blocked);
  void recalculateChildrenCost(Id x);
  void recomputeAllCosts();
  void noteChange() { ++version_; }

  // GeneratePath.
  std::vector<Id> pathToRoot(Id node) const;
  std::vector<Id> greedyDescent();
  std::vector<Id> argminCostToGo() const;
  void setRoot(Id node);

  PlanningProblem problem_;
  RtFmtParams params_;
  std::unique_ptr<NeighborIndex> index_;
  std::vector<Node> nodes_;
  double radius_ = 0.0;
  double freeMeasure_ = 0.0;
  Id root_ = 0;
  Id goal_ = 0;
  Vec2 goalPosition_{0.0, 0.0};

  // ExpandFMT state.
  std::vector<Id> open_;     ///< V_open, in insertion order (argmin: first minimum wins)
  std::vector<Id> openNew_;  ///< V_open,new
  std::vector<Id> toOpen_;   ///< V_toOpen
  std::vector<Id> xNear_;
  std::int32_t z_ = kNone;
  bool finished_ = false;  ///< V_open and V_toOpen empty, goal not in the tree
  bool expansionSuspended_ = false;
  std::uint64_t reopenPasses_ = 0;
  std::int64_t fruitlessReopens_ = 0;
  std::uint64_t version_ = 0;  ///< bumped by every connection, rewiring, block, root or goal change
  std::uint64_t versionAtLastReopen_ = ~std::uint64_t{0};

  // Rewiring queues.
  std::deque<Id> qObstacles_;
  std::deque<Id> qRoot_;
  std::vector<std::uint32_t> visitedSweep_;
  std::uint32_t sweep_ = 1;
  std::vector<std::uint32_t> refilled_;
  std::uint32_t refillStamp_ = 0;
  std::vector<Id> blockedList_;
  std::size_t blockedCount_ = 0;  ///< nodes with infinite cost, kept by setBlocked  ///<
                                  ///< blockedNodes in blocking order (may hold stale ids)

  // Context and path.
  std::vector<Vec2> obstacleCenters_;
  std::vector<Id> obstructedList_;
  std::int64_t contextCount_ = 0;
  std::vector<Id> path_;
  std::int32_t lastRootCandidate_ = kNone;
  std::size_t treeSize_ = 0;
  PlannerCounters counters_;
  Plan plan_;
  std::string setupFailure_;
  std::string failureReason_;  ///< why expansion finished without the goal
};

}  // namespace rtplan::planners
