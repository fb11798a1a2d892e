#pragma once

// RT-RRT* (Naderi, Rajamaki, Hamalainen, "RT-RRT*: a real-time path planning algorithm based
// on RRT*", MIG 2015): one tree kept for the whole trial and rooted at the robot, grown and
// rewired a bounded step at a time. Each iterate() is one pass of the paper's Algorithm 2:
// one sample and expansion (Algorithm 3), then a bounded slice of RewireRandomNode (Algorithm 4,
// queue Q_r) and of RewireFromRoot (Algorithm 5, queue Q_s). generatePath() is Algorithm 6 (the
// goal path, or a k-step local path by greedy c + h descent with dead-end marking); handOverRoot()
// moves the root to the next path node. Costs-to-reach are lazy, as in the paper (section 4.4).
//
// Two presets: `paper` (the published algorithm) and `rtfmt_baseline` (the copy the RT-FMT
// authors benchmarked: sample budget counted in attempts, no density control, the scene's r_b,
// the 2 m grid with its 3x3-window truncation). Every difference is also its own parameter;
// docs/rt-rrt-star.md has the table.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rt_rrt_star/rt_rrt_star_params.hpp"
#include "rt_rrt_star/tree_index.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/tree_observation.hpp"
#include "rtplan/planner_kit/child_lists.hpp"

namespace rtplan::planners {

class RtRrtStar final : public Planner, public TreeObservable {
 public:
  static constexpr const char* kName = "rt_rrt_star";
  static PlannerEntry entry();

  RtRrtStar(const PlanningProblem& problem, const RtRrtStarParams& params, Rng rng);

  void updateContext(const PlannerContext& context) override;
  IterationResult iterate() override;
  void generatePath() override;
  const Plan& currentPlan() const override { return plan_; }
  void handOverRoot(const Vec2& robot) override;
  std::vector<std::string> checkInvariants() const override;
  std::vector<std::pair<std::string, std::string>> resolvedSettings() const override;
  TreeSnapshot tree() const override;
  void observeTree(std::vector<ObservedNode>& out) const override;
  std::size_t treeSize() const override { return position_.size(); }
  PlannerCounters counters() const override;

  // Introspection for tests and benchmarks.
  std::uint64_t attempts() const { return attempts_; }
  std::size_t root() const { return root_; }
  bool isBlocked(std::size_t node) const { return blocked_[node] != 0; }
  double costOf(std::size_t node) { return cost(static_cast<Id>(node)); }
  double searchBall() const;
  double blockingRadius() const { return blockingRadius_; }

 private:
  using Id = TreeIndex::Id;
  static constexpr Id kNone = 0xFFFFFFFFU;

  struct BlockingObstacle {
    Vec2 center;
    BlockRegion region;
  };

  // Algorithm 2 and the pieces it calls, named as in the paper.
  void expandTree();
  Vec2 sample(bool& goalLine);
  Vec2 sampleEllipse(double cBest);
  void addNodeToTree(const Vec2& xNew, Id xClosest, const TreeIndex::IdList& xNear);
  void rewireRandomNode();
  void rewireFromRoot();
  void restartRootRewiring();
  // Algorithm 6.
  void planPathForKSteps();
  /// The tree path from the root to `to`, into `path` (its room reused).
  void treePath(Id to, std::vector<Id>& path) const;
  void reserveNodes(std::size_t n);
  /// Most nodes reserved up front (about 34 MB of per-node arrays); a larger tree grows.
  static constexpr std::size_t kReservedNodesCap = std::size_t{1} << 18;

  Id addNode(const Vec2& x, Id parent);
  void reparent(Id node, Id newParent);
  double cost(Id node) {  // the current cached value inline; the lazy walk out of line
    return node != root_ && nodeStamp_[node] == costStamp_ ? cost_[node] : walkCost(node);
  }
  double walkCost(Id node);
  double rootCost() const;
  void invalidateCosts() { ++costStamp_; }
  /// Makes the costs below each of `nodes` (the nodes included) stale: their root paths
  /// changed. A bounded walk; beyond kLocalStaleLimit nodes every cost goes stale at once.
  void staleSubtrees(const std::vector<Id>& nodes);
  static constexpr std::size_t kLocalStaleLimit = 256;
  bool collisionFree(const Vec2& a, const Vec2& b);
  void tryConnectGoal(Id node, bool anyDistance);
  void blockNodes(const std::vector<ObstacleObservation>& obstacles);
  bool blockedByRule(Id node) const;
  void reviveAncestors(Id node);
  bool isDeadEnd(Id node) const { return deadEpoch_[node] == goalEpoch_; }
  double h(Id node) const;
  double nodeDistance(Id a, Id b) const;
  /// A member of a tree node's X_near with its distance to that node (nodeDistance(id, node)).
  struct Near {
    Id id;
    double distance;
  };
  struct NearRange {
    const Near* first;
    const Near* last;
    const Near* begin() const { return first; }
    const Near* end() const { return last; }
  };
  NearRange nearOfNode(Id node);

  PlanningProblem problem_;
  RtRrtStarParams params_;
  Rng rng_;
  std::unique_ptr<TreeIndex> index_;
  double robotRadius_ = 0.5;
  Vec2 robot_{0.0, 0.0};  // where handOverRoot last saw the robot (the start before that)
  double area_ = 1.0;     // mu(X): the bounding-box area
  double blockingRadius_ = 2.0;
  double densityDistance_ = 0.5;
  double searchBallFloor_ = 0.5;
  double goalRegion_ = 0.5;

  // The tree. edge_[x] is the length of the edge to parent_[x].
  std::vector<Vec2> position_;
  struct Point {  // a plain copy of position_ for the hot distance loops (Debug builds too)
    double x;
    double y;
  };
  std::vector<Point> point_;
  std::vector<Id> parent_;
  std::vector<double> edge_;
  planner_kit::ChildLists children_;
  Id root_ = 0;

  // Lazy costs-to-reach: cost_[x] is valid when costStamp_[x] == costStamp_.
  std::vector<double> cost_;
  std::vector<std::uint64_t> nodeStamp_;
  std::vector<Id> staleStack_;  // staleSubtrees' scratch
  std::vector<Id> staleRoots_;
  std::uint64_t costStamp_ = 1;
  std::vector<Id> chain_;

  // Dynamic obstacles: the sensed obstacles and the nodes within r_b of one (the rule).
  std::vector<BlockingObstacle> obstacles_;
  std::vector<std::uint8_t> blocked_;  // bytes, not vector<bool>: read in every rewiring step
  std::vector<Id> blockedList_;
  std::vector<Id> blockScratch_;  // blockNodes' next blocked set (swapped with blockedList_)
  TreeIndex::IdList blockHits_;   // blockNodes' per-obstacle hits
  std::vector<Id> blockNew_;      // blockNodes' newly blocked nodes
  std::vector<Id> blockFreed_;    // blockNodes' freed nodes
  std::vector<std::uint64_t> blockMark_;  // == blockEpoch_: within r_b in this blockNodes call
  std::uint64_t blockEpoch_ = 0;

  // Rewiring queues. Q_s pushes a node once per restart (visitEpoch_ == rootEpoch_).
  std::deque<Id> qr_;
  std::deque<Id> qs_;
  std::vector<std::uint64_t> qsEpoch_;
  std::uint64_t rootEpoch_ = 1;
  double circleCost_ = 0.0;

  // The goal, the node that reaches it, and Algorithm 6's state for the current goal.
  Vec2 goal_;
  Id goalNode_ = kNone;
  std::uint64_t goalEpoch_ = 1;
  std::vector<std::uint64_t> deadEpoch_;
  Id bestEnd_ = 0;  // end of the best local path so far

  std::uint64_t attempts_ = 0;
  bool growthFinishedChecked_ = false;
  bool failed_ = false;
  PlannerCounters counters_;
  TreeIndex::IdList near_;
  std::vector<std::pair<double, Id>> parentCandidates_;  // addNodeToTree's scratch
  // X_near of tree nodes (nearOfNode): the ball of eq. (2) and the index depend only on the
  // node count, so a node's X_near stays valid until the next node is added. Lists live in
  // fixed-capacity blocks that are reused and never reallocated (no tick pays for copying a
  // grown arena); nearEpoch_[x] == nearCacheEpoch_ marks a valid list.
  static constexpr std::size_t kNearBlock = 4096;
  static constexpr std::size_t kNearArenaCap = std::size_t{1} << 20;  // entries of block 0
  std::vector<std::vector<Near>> nearBlocks_;
  std::size_t nearBlocksUsed_ = 0;  // blocks [0, used) hold lists of the current epoch
  std::vector<const Near*> nearFirst_;
  std::vector<std::uint32_t> nearCount_;
  std::vector<std::uint64_t> nearEpoch_;
  std::uint64_t nearCacheEpoch_ = 1;
  std::size_t nearCacheNodes_ = 0;
  std::vector<Id> planNodes_;
  Plan plan_;
};

}  // namespace rtplan::planners
