// RT-RRT*: construction, tree bookkeeping and lazy costs, Algorithm 2 (expansion and
// rewiring). Context, Algorithm 6 and the hand-over: rt_rrt_star_replan.cpp; views and
// invariant checks: rt_rrt_star_checks.cpp.
#include "rt_rrt_star/rt_rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "rt_rrt_star/rt_rrt_star_detail.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/planner_kit/reserve.hpp"

namespace rtplan::planners {
using namespace rt_rrt_star_detail;  // NOLINT(google-build-using-namespace): this planner's own
                                     // helpers

PlannerEntry RtRrtStar::entry() {
  PlannerEntry e;
  e.name = kName;
  e.summary =
      "RT-RRT* (Naderi et al. 2015): retained tree at the robot, interleaved expansion and "
      "Q_r/Q_s rewiring, k-step paths; presets paper | rtfmt_baseline";
  e.capabilities.realTime = true;
  e.capabilities.movesBeforeGlobalPath = true;
  e.capabilities.anytime = true;
  e.capabilities.supportsGoalChange = true;
  // Not yet: a root change invalidates every cached cost, and the lazy refill walks chains
  // of the tree's depth (docs/rt-rrt-star.md).
  e.capabilities.boundedIteration = false;
  e.schema = RtRrtStarParams::schema();
  e.factory = [](const PlanningProblem& problem, const ParamSet& set, Rng rng) {
    return std::make_unique<RtRrtStar>(problem, RtRrtStarParams::fromParamSet(set), rng);
  };
  return e;
}

RtRrtStar::RtRrtStar(const PlanningProblem& problem, const RtRrtStarParams& params, Rng rng)
    : problem_(problem), params_(params), rng_(rng), goal_(problem.goal) {
  if (params.spatialIndex == RtRrtIndex::kGrid) {
    index_ = std::make_unique<GridTreeIndex>(problem.world->bounds(), params.gridCellSize);
  } else {
    index_ = std::make_unique<KdTreeTreeIndex>();
  }
  robotRadius_ = problem.robotRadius;
  robot_ = problem.start;
  area_ = problem.world->bounds().area();
  // The paper's r_b is 3 r ([N]); the RT-FMT authors' copy takes the scene's, which is this
  // parameter's default. An explicit value always wins.
  blockingRadius_ = params.preset == RtRrtPreset::kPaper && !params.blockingRadiusExplicit
                        ? 3.0 * robotRadius_
                        : params.blockingRadius;
  densityDistance_ = params.densityDistance > 0.0 ? params.densityDistance : robotRadius_;
  searchBallFloor_ = params.searchBallFloor > 0.0 ? params.searchBallFloor : robotRadius_;
  goalRegion_ = params.goalRegion > 0.0 ? params.goalRegion : robotRadius_;
  // Initialise T with x_a as the root (Algorithm 1). The goal is known before the tree exists,
  // as in [F], so the initial goal is reached only by a node landing within r_g of it.
  reserveNodes(std::min<std::size_t>(problem.samples + 2, kReservedNodesCap));
  root_ = addNode(problem.start, kNone);
  restartRootRewiring();
}

PlannerCounters RtRrtStar::counters() const {
  PlannerCounters c = counters_;
  c.neighborQueries = index_->queries();
  return c;
}

double RtRrtStar::searchBall() const {
  // Eq. (2): k_max : n = mu(B_eps) : mu(X) in 2-D, floored (a small ball stops rewiring from
  // spreading). mu(X) is the bounding-box area, as in [A] and [F].
  const auto n = static_cast<double>(position_.size());
  return std::max(std::sqrt(static_cast<double>(params_.kMax) * area_ / (kPi * n)),
                  searchBallFloor_);
}

// ---------------------------------------------------------------------------------------------
// Tree bookkeeping and lazy costs.

RtRrtStar::Id RtRrtStar::addNode(const Vec2& x, Id parent) {
  const auto id = static_cast<Id>(position_.size());
  position_.push_back(x);
  point_.push_back({x.x(), x.y()});
  parent_.push_back(parent);
  edge_.push_back(parent == kNone ? 0.0 : dist(x, position_[parent]));
  children_.addNode();
  cost_.push_back(0.0);
  nodeStamp_.push_back(0);
  blocked_.push_back(0);
  blockMark_.push_back(0);
  qsEpoch_.push_back(0);
  deadEpoch_.push_back(0);
  nearFirst_.push_back(nullptr);
  nearCount_.push_back(0);
  nearEpoch_.push_back(0);
  index_->add(id, x);
  if (blockedByRule(id) && !(params_.exemptRoot && parent == kNone)) {
    blocked_[id] = 1;  // a node inserted inside an obstacle's r_b is blocked at once
    blockedList_.insert(std::upper_bound(blockedList_.begin(), blockedList_.end(), id), id);
  }
  if (parent != kNone) {
    children_.append(parent, id);
    // A new leaf changes no other cost, so it gets its cost now without invalidating others.
    const double c = blocked_[id] ? kInf : cost(parent) + edge_[id];
    cost_[id] = c;
    nodeStamp_[id] = costStamp_;
    if (!std::isinf(c)) {
      reviveAncestors(parent);
    }
  }
  return id;
}

void RtRrtStar::reserveNodes(std::size_t n) {
  // The tree holds at most the sample budget's nodes plus the goals': room claimed once, so
  // that adding a node never copies the per-node arrays nor maps fresh pages in a tick
  // (planner_kit/reserve.hpp). Capped at kReservedNodesCap: a budget of millions of attempts
  // would otherwise touch gigabytes that a trial's time limit never lets the tree fill.
  using planner_kit::reserveTouched;
  index_->reserve(n);
  reserveTouched(position_, n);
  reserveTouched(point_, n);
  reserveTouched(parent_, n);
  reserveTouched(edge_, n);
  children_.reserveTouched(n);
  reserveTouched(cost_, n);
  reserveTouched(nodeStamp_, n);
  reserveTouched(blocked_, n);
  reserveTouched(blockMark_, n);
  reserveTouched(qsEpoch_, n);
  reserveTouched(deadEpoch_, n);
  reserveTouched(nearFirst_, n);
  reserveTouched(nearCount_, n);
  reserveTouched(nearEpoch_, n);
  staleStack_.reserve(kLocalStaleLimit + 64);  // grows once if a change is larger
  // The first block of X_near lists holds about two balls of k_max per node: the kept lists
  // of a steady-state tree of this size (later blocks, if any, are claimed when needed).
  nearBlocks_.emplace_back();
  reserveTouched(nearBlocks_.back(),
                 std::max(kNearBlock,
                          std::min(n * 2 * static_cast<std::size_t>(params_.kMax), kNearArenaCap)));
}

double RtRrtStar::rootCost() const { return blocked_[root_] ? kInf : 0.0; }

double RtRrtStar::walkCost(Id node) {
  // Section 4.4's lazy cost-to-reach: walk up to the nearest ancestor whose cost is current
  // (or the root), then fill the chain back down. A blocked node is infinite, and so is
  // everything below it. Work: O(depth) after an invalidation, O(1) when current.
  if (node == root_) {
    return rootCost();
  }
  if (nodeStamp_[node] == costStamp_) {
    return cost_[node];
  }
  chain_.clear();
  Id y = node;
  while (y != root_ && nodeStamp_[y] != costStamp_) {
    chain_.push_back(y);
    y = parent_[y];
    RTPLAN_ASSERT(y != kNone, "a non-root node without parent");
  }
  double c = y == root_ ? rootCost() : cost_[y];
  counters_.nodeUpdates += chain_.size();
  for (auto it = chain_.rbegin(); it != chain_.rend(); ++it) {
    c = blocked_[*it] ? kInf : c + edge_[*it];
    cost_[*it] = c;
    nodeStamp_[*it] = costStamp_;
  }
  return c;
}

void RtRrtStar::reparent(Id node, Id newParent) {
  children_.remove(parent_[node], node);
  parent_[node] = newParent;
  children_.append(newParent, node);
  edge_[node] = nodeDistance(node, newParent);
  if (children_.of(node).empty()) {
    const double c = blocked_[node] ? kInf : cost(newParent) + edge_[node];
    cost_[node] = c;
    nodeStamp_[node] = costStamp_;
    ++counters_.nodeUpdates;
  } else {
    staleRoots_.assign(1, node);
    staleSubtrees(staleRoots_);  // the subtree's costs changed: recomputed lazily
  }
  reviveAncestors(newParent);
}

void RtRrtStar::staleSubtrees(const std::vector<Id>& nodes) {
  // A cached cost is right as long as no node on its root path changed (its parent, edge or
  // blocked flag): the lazy walk recomputes it from the same sums in the same order. So only
  // the subtrees below the changed nodes need to go stale. They are walked when small; a
  // large one (a change near the root) makes every cost stale instead, in O(1). A node that
  // is stale already has no current descendant (a cost is made current with its whole root
  // path), so the walk does not enter it; the root is the exception, its cost is never cached.
  std::vector<Id>& stack = staleStack_;
  stack.assign(nodes.begin(), nodes.end());
  std::size_t visited = 0;
  while (!stack.empty()) {
    const Id x = stack.back();
    stack.pop_back();
    if (x != root_ && nodeStamp_[x] != costStamp_) {
      continue;
    }
    if (++visited > kLocalStaleLimit) {
      invalidateCosts();
      return;
    }
    nodeStamp_[x] = 0;  // never equal to costStamp_, which starts at 1
    for (const Id c : children_.of(x)) {
      stack.push_back(c);
    }
  }
}

void RtRrtStar::reviveAncestors(Id node) {
  // Algorithm 6's dead-end marks are lifted from a node and its ancestors when an unblocked
  // child is attached to it (section 4.5). O(depth).
  for (Id y = node; y != kNone; y = parent_[y]) {
    if (isDeadEnd(y)) {
      deadEpoch_[y] = 0;
    }
  }
}

RtRrtStar::NearRange RtRrtStar::nearOfNode(Id node) {
  // The rewiring queues visit the same nodes again and again once the tree has stopped
  // growing (the steady state of a trial); their balls are then answered from the kept
  // lists. A list is the index's answer itself, in its order, with the distances the loops
  // would compute (the same expression), so every result is unchanged. Adding a node drops
  // every list (the ball of eq. (2) shrinks with n).
  if (nearCacheNodes_ != position_.size()) {
    nearCacheNodes_ = position_.size();
    ++nearCacheEpoch_;
    for (std::size_t b = 0; b < nearBlocksUsed_; ++b) {
      nearBlocks_[b].clear();  // keeps the capacity
    }
    nearBlocksUsed_ = 0;
  }
  if (nearEpoch_[node] != nearCacheEpoch_) {
    index_->near(position_[node], searchBall(), near_);
    // The current block if the list fits, else the next one (reserved once, reused after).
    if (nearBlocksUsed_ == 0 || nearBlocks_[nearBlocksUsed_ - 1].size() + near_.size() >
                                    nearBlocks_[nearBlocksUsed_ - 1].capacity()) {
      if (nearBlocksUsed_ == nearBlocks_.size()) {
        nearBlocks_.emplace_back();
      }
      std::vector<Near>& block = nearBlocks_[nearBlocksUsed_++];
      block.reserve(std::max(kNearBlock, near_.size()));
    }
    std::vector<Near>& block = nearBlocks_[nearBlocksUsed_ - 1];
    const std::size_t start = block.size();
    for (Id x : near_) {
      block.push_back({x, nodeDistance(x, node)});
    }
    nearEpoch_[node] = nearCacheEpoch_;
    nearFirst_[node] = block.data() + start;
    nearCount_[node] = static_cast<std::uint32_t>(near_.size());
  }
  const Near* first = nearFirst_[node];
  return {first, first + nearCount_[node]};
}

bool RtRrtStar::collisionFree(const Vec2& a, const Vec2& b) {
  ++counters_.collisionChecks;
  return problem_.world->isSegmentFree(a, b, robotRadius_);
}

void RtRrtStar::treePath(Id to, std::vector<Id>& path) const {
  path.clear();
  for (Id y = to; y != kNone; y = parent_[y]) {
    path.push_back(y);
  }
  std::reverse(path.begin(), path.end());
}

// ---------------------------------------------------------------------------------------------
// Algorithm 2: expansion and rewiring.

IterationResult RtRrtStar::iterate() {
  ++counters_.iterations;
  expandTree();
  rewireFromRoot();
  return IterationResult::kWorked;
}

Vec2 RtRrtStar::sampleEllipse(double cBest) {
  // Informed sampling with foci at the current root and the goal (eq. 1).
  const Vec2& root = position_[root_];
  const double cMin = (goal_ - root).norm();
  const Vec2 axis = cMin > kSamePoint ? Vec2((goal_ - root) / cMin) : Vec2(1.0, 0.0);
  const Vec2 normal(-axis.y(), axis.x());
  const double a = 0.5 * cBest;
  const double b = 0.5 * std::sqrt(std::max(cBest * cBest - cMin * cMin, 0.0));
  const double u = rng_.uniform01();
  const double rho = params_.ellipseSampler == EllipseSampler::kUniform ? std::sqrt(u) : u;
  const double theta = 2.0 * kPi * rng_.uniform01();
  return 0.5 * (root + goal_) + axis * (a * rho * std::cos(theta)) +
         normal * (b * rho * std::sin(theta));
}

Vec2 RtRrtStar::sample(bool& goalLine) {
  // Eq. (1): LineTo(x_goal) with probability alpha, the ellipse once a path exists, else
  // uniform. An ellipse sample outside the bounds falls back to uniform, as in [A].
  const Box& bounds = problem_.world->bounds();
  const double u = rng_.uniform01();
  goalLine = u < params_.goalBias;
  if (goalLine) {
    return goal_;
  }
  if (goalNode_ != kNone && u < params_.goalBias + params_.ellipseProbability) {
    const double cBest = cost(goalNode_);
    if (!std::isinf(cBest) && cBest > robotRadius_) {
      Vec2 x = sampleEllipse(cBest);
      if (bounds.contains(x)) {
        return x;
      }
    }
  }
  const double x = rng_.uniform(bounds.min.x(), bounds.max.x());
  const double y = rng_.uniform(bounds.min.y(), bounds.max.y());
  return {x, y};
}

void RtRrtStar::expandTree() {
  bool goalLine = false;
  const Vec2 xRand = sample(goalLine);
  const std::optional<Id> closest = index_->closest(xRand);
  if (!closest) {
    return;  // [F]: no closest node, no attempt counted (never happens with a non-empty tree)
  }
  const Id xClosest = *closest;
  // LineTo(x_goal): a point on the segment from the node closest to the goal to the goal.
  const Vec2 xNew =
      goalLine ? Vec2(position_[xClosest] + rng_.uniform01() * (goal_ - position_[xClosest]))
               : xRand;
  // The sample budget k counts attempts, colliding ones included ([F]); once it is spent the
  // tree stops growing and samples only seed Q_r around x_closest.
  const bool growing = attempts_ < problem_.samples;
  if (growing) {
    ++attempts_;
  }
  if (dist(xNew, position_[xClosest]) < kSamePoint || !collisionFree(position_[xClosest], xNew)) {
    return;
  }
  if (growing) {
    index_->near(xNew, searchBall(), near_);
    if (!params_.densityControl || near_.size() < static_cast<std::size_t>(params_.kMax) ||
        dist(position_[xClosest], xNew) > densityDistance_) {
      addNodeToTree(xNew, xClosest, near_);
    } else {
      qr_.push_front(xClosest);
    }
  } else {
    qr_.push_front(xClosest);
  }
  rewireRandomNode();
}

void RtRrtStar::addNodeToTree(const Vec2& xNew, Id xClosest, const TreeIndex::IdList& xNear) {
  // Algorithm 3 (RRT*'s choose-parent): the neighbour with the least c + d and a free edge,
  // trying candidates cheapest first; x_closest, whose edge is known free, is the fallback.
  Id parent = xClosest;
  const double fallback = cost(xClosest) + dist(xNew, position_[xClosest]);
  std::vector<std::pair<double, Id>>& candidates = parentCandidates_;  // reused: no allocation
  candidates.clear();
  for (Id x : xNear) {
    const double c = cost(x) + dist(xNew, position_[x]);
    if (x != xClosest && c < fallback) {
      candidates.emplace_back(c, x);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [c, x] : candidates) {
    if (collisionFree(position_[x], xNew)) {
      parent = x;
      break;
    }
  }
  const Id id = addNode(xNew, parent);
  qr_.push_front(id);
  tryConnectGoal(id, false);
}

void RtRrtStar::tryConnectGoal(Id node, bool anyDistance) {
  // The goal region r_g ([F] 4.3.7): a node within r_g of the goal gets a goal node as child.
  // Unlike [F] we check that last short edge for collisions.
  if (goalNode_ != kNone) {
    return;
  }
  const double d = (position_[node] - goal_).norm();
  if (d >= goalRegion_ && !anyDistance) {
    return;
  }
  if (anyDistance && std::isinf(cost(node))) {
    return;
  }
  if (d < kSamePoint) {
    goalNode_ = node;
    return;
  }
  if (!collisionFree(position_[node], goal_)) {
    return;
  }
  goalNode_ = addNode(goal_, node);
}

void RtRrtStar::rewireRandomNode() {
  // Algorithm 4: pop x_r from the front of Q_r; re-parent each neighbour that gets cheaper
  // through x_r, and push it to the end. x_r's own cost cannot change meanwhile: a re-parented
  // neighbour is never an ancestor of x_r (an ancestor is never cheaper through a descendant).
  for (std::int64_t step = 0; step < params_.rewireRandomSteps && !qr_.empty(); ++step) {
    const Id xr = qr_.front();
    qr_.pop_front();
    const double cr = cost(xr);
    if (std::isinf(cr)) {
      continue;
    }
    for (const auto& [xNear, distance] : nearOfNode(xr)) {
      if (xNear == xr || xNear == root_ || blocked_[xNear] || xNear == parent_[xr]) {
        continue;
      }
      const double through = cr + distance;
      if (through < cost(xNear) && collisionFree(position_[xr], position_[xNear])) {
        reparent(xNear, xr);
        qr_.push_back(xNear);
      }
    }
  }
  if (qr_.size() > position_.size()) {
    qr_.clear();  // [A] resets Q_r when it outgrows the tree
  }
}

void RtRrtStar::restartRootRewiring() {
  qs_.clear();
  ++rootEpoch_;
  qsEpoch_[root_] = rootEpoch_;
  qs_.push_back(root_);
  circleCost_ = 0.0;
}

void RtRrtStar::rewireFromRoot() {
  // Algorithm 5, the rewiring circle: breadth-first from the root, each node pushed once per
  // restart; inside the circle the tree holds shortest paths from x_0 within the tree.
  if (qs_.empty()) {
    restartRootRewiring();
  }
  for (std::int64_t step = 0; step < params_.rewireRootSteps && !qs_.empty(); ++step) {
    const Id xs = qs_.front();
    qs_.pop_front();
    const double cs = cost(xs);
    if (!std::isinf(cs)) {
      circleCost_ = cs;
    }
    for (const auto& [xNear, distance] : nearOfNode(xs)) {
      if (xNear == xs || xNear == root_) {
        continue;
      }
      const double old = cost(xNear);
      const double through = cs + distance;
      if (!blocked_[xNear] && through < old && collisionFree(position_[xs], position_[xNear])) {
        reparent(xNear, xs);
      }
      if (qsEpoch_[xNear] != rootEpoch_ && (!params_.outwardOnlyRootRewire || cs < old)) {
        qsEpoch_[xNear] = rootEpoch_;
        qs_.push_back(xNear);
      }
    }
  }
}

}  // namespace rtplan::planners
