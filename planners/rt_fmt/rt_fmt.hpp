#pragma once

// RT-FMT (Silveira, Cabral, Givigi, Marshall, "Real-Time Fast Marching Tree for Mobile Robot
// Motion Planning in Dynamic Environments", ICRA 2023), with the authors' code's behaviour
// (rt-fmt.md section 3) as the default preset and every difference a declared switch.
//
// Per tick the scheduler calls updateContext (UpdateContext: block and unblock nodes), then
// iterate() N_e times (one step each of RewireFromObstacles, ExpandFMT, RewireFromRoot), then
// generatePath() (GeneratePath) and handOverRoot() (UpdateRoot).
//
// The code is split by the paper's functions: rt_fmt.cpp (set-up, neighbours, one iteration,
// views), rt_fmt_expand.cpp (ExpandFMT), rt_fmt_rewire.cpp (UpdateContext, RewireFromObstacles,
// RewireFromRoot), rt_fmt_costs.cpp (cost-to-come and blocking), rt_fmt_path.cpp
// (GeneratePath, UpdateRoot) and rt_fmt_invariants.cpp.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rt_fmt/node_grid.hpp"
#include "rt_fmt/rt_fmt_params.hpp"
#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/tree_observation.hpp"
#include "rtplan/planner_kit/child_lists.hpp"
#include "rtplan/planner_kit/neighbor_lists.hpp"

namespace rtplan::planners {

class RtFmt final : public Planner, public TreeObservable {
 public:
  static constexpr const char* kName = "rt_fmt";
  static PlannerEntry entry();

  RtFmt(const PlanningProblem& problem, const RtFmtParams& params, Rng rng);
  /// With a given sample set instead of SampleFree(n) (tests build traps this way).
  RtFmt(PlanningProblem problem, const RtFmtParams& params, std::vector<Vec2> samples);

  void updateContext(const PlannerContext& context) override;
  IterationResult iterate() override;
  void generatePath() override;
  const Plan& currentPlan() const override { return plan_; }
  void handOverRoot(const Vec2& robot) override;
  std::vector<std::string> checkInvariants() const override;
  std::vector<std::pair<std::string, std::string>> resolvedSettings() const override;
  TreeSnapshot tree() const override;
  void observeTree(std::vector<ObservedNode>& out) const override;
  std::size_t treeSize() const override { return treeSize_; }
  /// nodeUpdates counts every cost computed (lazily or by propagation) and every blocked flag
  /// set or cleared by propagation: the work of the cost-to-come bookkeeping.
  PlannerCounters counters() const override {
    PlannerCounters c = counters_;
    c.nodeUpdates += costsComputed_;
    return c;
  }

  double radius() const { return radius_; }
  /// The samples in S (without x_s and x_g): all that were drawn, or those the density cap kept.
  std::size_t samplesKept() const { return samplesKept_; }
  std::size_t nodeCount() const { return position_.size(); }
  std::size_t blockedCount() const { return blockedCount_; }
  std::uint64_t reopenPasses() const { return reopenPasses_; }
  std::uint64_t rootChanges() const { return rootChanges_; }
  /// Root changes that made a former root (the one before the current) the root again.
  std::uint64_t rootHandBacks() const { return rootHandBacks_; }
  /// Ticks at which edge_guard cut the plan to the root.
  std::uint64_t edgeGuardStops() const { return edgeGuardStops_; }
  /// Ticks at which evasion published a step away from the obstacles.
  std::uint64_t evasionSteps() const { return evasionSteps_; }
  /// Evasion steps to a neighbour of the root that was not its child (evasion=neighbors).
  std::uint64_t evasionAdoptions() const { return evasionAdoptions_; }
  std::uint64_t detourWaits() const { return detourWaits_; }
  /// Ticks at which time_check kept the robot at the root, or sent it to a refuge.
  std::uint64_t timeCheckWaits() const { return timeCheckWaits_; }
  std::uint64_t refugeMoves() const { return refugeMoves_; }
  /// Sensed obstacles that time_check currently predicts (tests).
  std::size_t predictableSensed() const;
  /// Whether the node nearest to p is obstructed by the last context's obstacles (tests).
  bool obstructedNear(const Vec2& p) const;
  /// Tree nodes found within r_b of a sensed obstacle, summed over the contexts so far, and
  /// how many of them changed state (newly obstructed or freed): UpdateContext's work.
  std::uint64_t sensedNodes() const { return sensedNodes_; }
  std::uint64_t obstructionChanges() const { return obstructionChanges_; }
  /// Open nodes scanned by ExpandFMT's z selection, summed.
  std::uint64_t openScans() const { return openScans_; }
  /// Cost-to-come of the node nearest to p (tests).
  double costNear(const Vec2& p) const;

 private:
  using Id = NeighborIndex::Id;
  static constexpr std::int32_t kNone = -1;
  /// Unvisited, Open, Closed as in FMT*; kUndefined is V_open,new (in the tree but not yet a
  /// candidate parent), as in the authors' code.
  enum class State : std::uint8_t { kUnvisited, kOpen, kUndefined, kClosed };
  enum class EdgeFlag : std::uint8_t { kUnknown, kFree, kBlocked };  // kUnknown: EdgeFlag{}
  using NeighborRange = planner_kit::NeighborLists<EdgeFlag>::Range;

  void setUp(std::vector<Vec2> samples, std::uint64_t trials, bool complete);
  Id addNode(const Vec2& position);
  Id addGoalNode(const Vec2& goal);
  /// x's neighbours (every node closer than r_n, in draw order), computed on first use.
  /// Valid until the next near() of a node whose list is not known yet.
  NeighborRange near(Id x);
  bool edgeFree(Id from, std::size_t nearIndex);
  double edge(Id a, Id b) const { return (position_[a] - position_[b]).norm(); }
  bool inOpenOrClosed(Id y) const {
    return state_[y] == State::kOpen || state_[y] == State::kClosed;
  }

  // The three steps of one iteration.
  void rewireFromObstacles();  // Algorithm 3 (Q_o)
  void expandFmt();            // Algorithm 2 (one x per call)
  void rewireFromRoot();       // Q_r, pull style

  // ExpandFMT's parts (rt_fmt_expand.cpp).
  void closeZ();
  void selectZ();
  void reopen();
  void connect(Id x, Id parent);

  // Tree changes (rt_fmt_rewire.cpp, rt_fmt_costs.cpp).
  void reparent(Id x, Id newParent);
  bool isDescendant(Id candidate, Id ancestor) const;
  void noteChange() { ++version_; }

  // Cost-to-come, computed on demand (rt_fmt_costs.cpp). c(x) is inf when x or an ancestor is
  // obstructed, 0 at an unobstructed root, else c(parent) + ||parent - x||, summed from the
  // root down exactly as a whole-tree recomputation would sum it. A cached value is current
  // when its stamp equals costEpoch_; a root change makes every value stale in O(1), and
  // re-parenting, blocking and unblocking update the current values they reach. Invariant: a
  // current, unobstructed node with a parent has a current parent (so a stale node has no
  // current descendants along unobstructed paths, and propagation may stop at stale nodes).
  double cost(Id x) const { return costStamp_[x] == costEpoch_ ? cost_[x] : computeCost(x); }
  double computeCost(Id x) const;
  bool costCurrent(Id x) const { return costStamp_[x] == costEpoch_; }
  void invalidateAllCosts() {
    ++costEpoch_;
    openHeapValid_ = false;
  }
  /// After x's parent changed: x's and its current descendants' cached costs follow.
  void refreshSubtreeCosts(Id x);
  // The blocked flags (c = inf) are kept eagerly: the order in which nodes become blocked is
  // the order of Q_o's refill (rt-fmt.md 3.9), so it is that of the authors' breadth-first
  // cost propagation. Both passes also keep the current cached costs exact.
  void markBlocked(Id x);
  /// x and the unobstructed part of its subtree become blocked (c = inf).
  void blockSubtree(Id x);
  /// x (whose parent is unblocked, or the root) and the unobstructed part of its subtree
  /// become unblocked, with c(x) from its parent.
  void unblockSubtree(Id x);
  void setRootBlocking(Id oldRoot, Id newRoot);

  // GeneratePath and UpdateRoot (rt_fmt_path.cpp).
  std::vector<Id> pathToRoot(Id node) const;
  /// edge_guard: path_[0] -> path_[1] within the robot's radius of a sensed footprint.
  bool firstEdgeIsUnsafe() const;
  std::size_t shortcutTarget();
  /// shortcut: the line from the robot to `to` keeps r_b from every blocking centre.
  bool shortcutClear(const Vec2& to);
  /// shortcut with edge_guard: the robot's way to a new root at `to` keeps the tree's edges'
  /// clearance from the sensed obstacles the time check does not follow.
  bool handOverClear(const Vec2& to) const;
  /// shortcut with edge_guard: gives up the way to the root when a sensed obstacle comes
  /// onto it, by handing the root back to the former root; whether it did.
  bool handBackRoot();
  bool waitForDetour(std::int64_t patienceTicks, double tolerance);
  /// edge_guard: the segment [a, b] passes within the robot's radius of a sensed footprint.
  bool segmentIsUnsafe(const Vec2& a, const Vec2& b) const;
  /// evasion: the node to step to (kNone: stay), a child of the root or, with
  /// evasion=neighbors, a neighbour it joins by a free edge (the caller re-parents it under the
  /// root); fromPredictable: whether the obstacles time_check follows count as threats.
  std::int32_t evasionStep(bool fromPredictable);
  /// Makes node y (in the tree, not the root) a child of the root, keeping the costs and the
  /// blocked flags exact.
  void adoptByRoot(Id y);
  std::vector<Id> greedyDescent();
  std::vector<Id> argminCostToGo() const;
  void setRoot(Id node);

  // time_check (rt_fmt_time_check.cpp).
  enum class TimeCheckResult {
    kClear,    ///< the plan keeps its clearance over the horizon: unchanged
    kChanged,  ///< the plan became a wait at the root or the way to a refuge
    kNoAnswer  ///< a conflict, and neither waiting nor a refuge is clear: unchanged
  };
  TimeCheckResult applyTimeCheck();
  /// Associates the context's observations with the last context's (UpdateContext).
  void trackObstacles(const std::vector<ObstacleObservation>& observed);
  /// Whether sensed obstacle i has moved steadily for predictable_after contexts.
  bool predictable(std::size_t obstacle) const;
  bool predictableMoverSensed() const;
  /// r_b for sensed obstacle i (blocking_radius_rule).
  double blockingRadiusOf(std::size_t obstacle) const;
  /// The distance from sensed obstacle i's centre that every edge between nodes outside its
  /// r_b keeps: sqrt(r_b^2 - (r_n / 2)^2).
  double edgeClearanceOf(std::size_t obstacle) const;
  /// The centres sensed obstacle i blocks around (rt_fmt_blocking.hpp).
  void blockingCentresOf(std::size_t obstacle, std::vector<Vec2>& centres) const;
  /// Whether the robot keeps its clearance from every sensed obstacle, moving on at its
  /// observed velocity, while it drives from a to b during [t0, t1] (a == b: stands).
  bool legClear(const Vec2& a, const Vec2& b, double t0, double t1) const;
  /// Whether it does so driving `points` in order from time 0 at robot_speed (up to the
  /// horizon) and standing at the last one until standUntil (at least the horizon).
  bool timedClear(const std::vector<Vec2>& points, double standUntil) const;
  /// Where the robot stands after driving from `from` towards `to`: steerStopDistance short
  /// of `to`, or at `from` if that is nearer (the motion model, robot_motion.hpp).
  Vec2 stopPoint(const Vec2& from, const Vec2& to) const;
  /// Whether the robot, arriving from `from`, stands clear at `node` during [t0, t1]: at the
  /// spot where it stops (stopPoint) and at the node.
  bool standsClear(const Vec2& from, const Vec2& node, double t0, double t1) const;
  /// The robot's way ahead for the time check: from where it is through path_[first] and on,
  /// up to the horizon's reach (in timedPoints_).
  const std::vector<Vec2>& wayAhead(std::size_t first);
  /// The nearest tree node the robot can reach and stand at clear of the obstacles until the
  /// horizon (kNone: none among the refuge_search_nodes nearest).
  std::int32_t findRefuge();

  PlanningProblem problem_;
  RtFmtParams params_;
  std::unique_ptr<NeighborIndex> index_;
  NodeGrid blockingGrid_;  ///< for the r_b queries of UpdateContext
  NodeGrid nearGrid_;      ///< for the r_n neighbour lists (cell size r_n / 2)
  std::vector<Id> nearScratch_;
  double radius_ = 0.0;
  double freeMeasure_ = 0.0;
  std::size_t samplesKept_ = 0;  ///< |S| without x_s and x_g, after the density cap
  Id root_ = 0;
  Id goal_ = 0;
  Vec2 goalPosition_{0.0, 0.0};

  // Node data, one array per field (the hot loops read positions, states and costs of
  // neighbours; the rest stays out of their cache lines).
  std::vector<Vec2> position_;
  /// Node ids are the samples in a space-filling (Morton) order, for memory locality, then
  /// the root, the goal and later goals. drawId_[x] is x's id in the authors' numbering (draw
  /// order), which every order that decides a result uses, and which the views report;
  /// nodeOfDraw_ is its inverse.
  std::vector<Id> drawId_;
  std::vector<Id> nodeOfDraw_;
  bool drawBefore(Id a, Id b) const { return drawId_[a] < drawId_[b]; }
  std::vector<State> state_;
  std::vector<std::int32_t> parent_;
  planner_kit::ChildLists children_;  ///< in the order they were added, as the code keeps them
  std::vector<std::uint8_t> inTree_;
  std::vector<std::uint8_t> obstructed_;   ///< within r_b of a sensed obstacle
  std::vector<std::uint8_t> blocked_;      ///< c = inf (obstructed, or below an obstructed node)
  std::vector<std::uint8_t> checkedPath_;  ///< greedy descent already ended here
  /// Every node closer than r_n, in draw order, with the static check of x -> near(x)[i]
  /// cached as the entry's flag.
  planner_kit::NeighborLists<EdgeFlag> near_;
  std::vector<std::int64_t> addedInContext_;  ///< updateContext count when it joined T
  mutable std::vector<double> cost_;
  mutable std::vector<std::uint32_t> costStamp_;
  mutable std::uint32_t costEpoch_ = 1;
  mutable std::vector<Id> chainScratch_;
  mutable std::uint64_t costsComputed_ = 0;
  std::vector<Id> bfsScratch_;

  // ExpandFMT state.
  /// V_open in insertion order, as (node, sequence number); an entry is stale once its node
  /// left V_open or was opened again (openSeq_ differs). z is the first minimum of c in this
  /// order, i.e. the minimum of (c, sequence): a heap of those, rebuilt from here only after
  /// a change to the cost of an open node.
  struct OpenEntry {
    double cost;
    std::uint64_t seq;
    Id id;
  };
  std::vector<OpenEntry> open_;
  std::vector<OpenEntry> openHeap_;
  std::vector<std::uint64_t> openSeq_;
  std::uint64_t nextOpenSeq_ = 0;
  bool openHeapValid_ = false;
  struct OpenAfter;
  void openNode(Id x);
  bool isOpenEntry(const OpenEntry& e) const {
    return state_[e.id] == State::kOpen && openSeq_[e.id] == e.seq;
  }
  /// Called where a cached cost changes: the z heap no longer holds it.
  void noteCostChange(Id x) {
    if (state_[x] == State::kOpen) {
      openHeapValid_ = false;
    }
  }
  std::vector<Id> openNew_;  ///< V_open,new
  std::vector<Id> toOpen_;   ///< V_toOpen
  std::vector<Id> xNear_;
  std::int32_t z_ = kNone;
  bool finished_ = false;  ///< V_open and V_toOpen empty, goal not in the tree
  bool expansionSuspended_ = false;
  std::uint64_t reopenPasses_ = 0;
  std::int64_t fruitlessReopens_ = 0;
  bool sensedMoving_ = false;  // the last context sensed an obstacle with non-zero velocity
  std::uint64_t version_ = 0;  ///< bumped by every connection, rewiring, block, root or goal change
  std::uint64_t versionAtLastReopen_ = ~std::uint64_t{0};

  // Rewiring queues: vectors read from a head index, reused across refills.
  std::vector<Id> qObstacles_;
  std::size_t qObstaclesHead_ = 0;
  std::vector<Id> qRoot_;
  std::size_t qRootHead_ = 0;
  std::vector<std::uint32_t> visitedSweep_;
  std::uint32_t sweep_ = 1;
  /// == listStamp_: in blockedList_ (the stamp moves on at each of Q_o's refills).
  std::vector<std::uint32_t> listed_;
  std::uint32_t listStamp_ = 1;
  /// The nodes blocked since Q_o's last refill, in blocking order, each once (with stale ids
  /// of nodes unblocked since).
  std::vector<Id> blockedList_;
  std::size_t blockedCount_ = 0;

  // Context and path.
  std::vector<ObstacleObservation> sensedObstacles_;  ///< the last context's obstacles
  std::vector<Vec2> blockingCentres_;  ///< scratch: one obstacle's current and predicted centres
  /// evasionStep's scratch: every sensed obstacle's blocking centres, with the obstacle's index.
  std::vector<std::pair<Vec2, std::size_t>> evasionCentres_;
  std::vector<std::size_t> shortcutCandidates_;  ///< scratch: path indices a shortcut reaches
  std::vector<Id> obstructedList_;
  std::vector<Id> obstructedNow_;
  std::vector<Id> newlyObstructed_;
  std::vector<Id> blockingHits_;  // one r_b query's nodes (UpdateContext's scratch)
  std::vector<Id> freed_;
  std::vector<std::uint32_t> sensedStamp_;  ///< == sensedEpoch_: within r_b in this context
  std::uint32_t sensedEpoch_ = 0;
  std::int64_t contextCount_ = 0;
  std::vector<Id> path_;
  std::int32_t lastRootCandidate_ = kNone;
  std::int32_t formerRoot_ = kNone;   ///< the root before the current one
  std::int32_t contextRoot_ = kNone;  ///< the root at the last UpdateContext
  std::uint64_t rootChanges_ = 0;
  std::uint64_t rootHandBacks_ = 0;
  std::uint64_t evasionSteps_ = 0;      ///< ticks at which evasion stepped away from the obstacles
  std::uint64_t evasionAdoptions_ = 0;  ///< of those, steps to a neighbour the root adopted
  std::uint64_t detourWaits_ = 0;       ///< ticks at which the robot waited instead of a detour
  std::uint64_t timeCheckWaits_ = 0;
  std::uint64_t refugeMoves_ = 0;
  Vec2 robot_{0.0, 0.0};           ///< the robot's position at the last hand-over
  std::vector<Vec2> timedPoints_;  ///< time_check's scratch: the robot's way ahead
  struct RefugeItem {
    double time;  ///< when the robot gets there [s from now]
    Id node;
  };
  std::vector<RefugeItem> refugeHeap_;
  struct ObstacleTrack {
    Vec2 center;
    Vec2 runVelocity;              ///< the velocity its steady run began with
    std::int64_t runLength = 0;    ///< contexts in that run
    Vec2 meanVelocity;             ///< exponential mean over mobility_contexts contexts
    bool everPredictable = false;  ///< predictable in some context so far (a shuttle turning)
  };
  std::vector<ObstacleTrack> tracks_;  ///< parallel to sensedObstacles_
  std::vector<ObstacleTrack> nextTracks_;
  std::vector<std::uint8_t> trackTaken_;
  double travelled_ = 0.0;  ///< length of the root's moves so far (this goal)
  double bestProjection_ = std::numeric_limits<double>::infinity();  ///< travelled + c(goal)
  std::int64_t detourWaited_ = 0;     ///< ticks waited for the current detour
  std::uint64_t edgeGuardStops_ = 0;  ///< ticks at which edge_guard kept the robot at the root
  std::uint64_t sensedNodes_ = 0;
  std::uint64_t obstructionChanges_ = 0;
  std::uint64_t openScans_ = 0;
  std::size_t treeSize_ = 0;
  PlannerCounters counters_;
  Plan plan_;
  std::string setupFailure_;
  std::string failureReason_;  ///< why expansion finished without the goal
};

}  // namespace rtplan::planners
