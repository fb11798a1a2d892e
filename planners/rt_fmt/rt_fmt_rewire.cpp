// UpdateContext (rt-fmt.md 2.4, 3.8), RewireFromObstacles (Algorithm 3, 3.9) and
// RewireFromRoot (3.10), as the authors' code runs them.
#include <algorithm>
#include <cmath>
#include <limits>

#include "rt_fmt/rt_fmt.hpp"
#include "rt_fmt/rt_fmt_blocking.hpp"

namespace rtplan::planners {

// ---------------------------------------------------------------------------------------
// UpdateContext: the tree nodes within r_b of a sensed obstacle are obstructed; c = inf for
// them and their subtrees (blocking), and eq. (2) again once they are free (unblocking).

void RtFmt::updateContext(const PlannerContext& context) {
  ++contextCount_;
  if ((context.goal - goalPosition_).norm() > 1e-9) {  // a new query: reuse the tree
    goalPosition_ = context.goal;
    goal_ = addGoalNode(context.goal);
    travelled_ = 0.0;  // detour waiting compares projections toward this goal only
    bestProjection_ = std::numeric_limits<double>::infinity();
    detourWaited_ = 0;
    std::fill(checkedPath_.begin(), checkedPath_.end(), std::uint8_t{0});
    path_.clear();
    finished_ = false;
    expansionSuspended_ = false;
    noteChange();
  }

  // The tree nodes within r_b of a sensed obstacle; the newly obstructed ones in id order
  // (the order in which the code blocks them), the freed ones in any order (unblocking
  // gives the same flags and costs in every order).
  ++sensedEpoch_;
  trackObstacles(context.obstacles);
  sensedObstacles_ = context.obstacles;
  sensedMoving_ =
      std::any_of(context.obstacles.begin(), context.obstacles.end(),
                  [](const ObstacleObservation& o) { return o.velocity != Vec2::Zero(); });
  obstructedNow_.clear();
  newlyObstructed_.clear();
  freed_.clear();
  const bool rootExempt = params_.rootBlocking == RootBlocking::kExempt;
  contextRoot_ = static_cast<std::int32_t>(root_);
  const bool byCentre = params_.blockingShape == BlockingShape::kCenter;
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    // blocking_shape=footprint queries r_b plus the circumradius and keeps the nodes within
    // r_b of the footprint; center keeps every node of the r_b query (the code's rule).
    const ObstacleObservation& obstacle = sensedObstacles_[i];
    const double rb = blockingRadiusOf(i);
    const double queryRadius = blockingQueryRadius(obstacle.shape, params_, rb);
    blockingCentresOf(i, blockingCentres_);
    for (const Vec2& centre : blockingCentres_) {
      blockingHits_.clear();
      blockingGrid_.appendWithin(centre, queryRadius, blockingHits_);
      for (const Id x : blockingHits_) {
        if (x == root_ && rootExempt) {
          continue;  // root_blocking=exempt
        }
        if (inTree_[x] != 0 && sensedStamp_[x] != sensedEpoch_ &&
            (byCentre || obstructs(position_[x], centre, obstacle.shape, params_, rb))) {
          sensedStamp_[x] = sensedEpoch_;
          obstructedNow_.push_back(x);
          if (obstructed_[x] == 0) {
            newlyObstructed_.push_back(x);
          }
        }
      }
    }
  }
  for (Id x : obstructedList_) {
    if (sensedStamp_[x] != sensedEpoch_) {
      freed_.push_back(x);
    }
  }
  obstructedList_.swap(obstructedNow_);
  sensedNodes_ += obstructedList_.size();
  obstructionChanges_ += newlyObstructed_.size() + freed_.size();
  if (newlyObstructed_.empty() && freed_.empty()) {
    return;
  }
  std::sort(newlyObstructed_.begin(), newlyObstructed_.end(),
            [&](Id a, Id b) { return drawBefore(a, b); });  // the authors' blocking order
  noteChange();
  expansionSuspended_ = false;
  for (Id x : newlyObstructed_) {
    obstructed_[x] = 1;
  }
  for (Id x : freed_) {
    obstructed_[x] = 0;
  }
  for (Id x : newlyObstructed_) {  // block: c(x) = inf, and the subtree follows
    if (blocked_[x] == 0) {
      blockSubtree(x);
    }
  }
  for (Id x : freed_) {  // unblock: eq. (2), c(x) = c(parent) + Cost(parent, x)
    if (blocked_[x] == 0) {
      continue;  // already unblocked with a freed ancestor
    }
    const std::int32_t p = parent_[x];
    if (x == root_ || (p != kNone && blocked_[static_cast<Id>(p)] == 0)) {
      unblockSubtree(x);
    } else if (p != kNone && costCurrent(x)) {
      // Still below a blocked node (Q_o, Q_r or an ancestor will repair it): c(x) stays inf,
      // and now that x is unobstructed its parent's cost must be current too.
      cost(static_cast<Id>(p));
    }
  }
}

// ---------------------------------------------------------------------------------------
// RewireFromObstacles: one blocked node per call; Q_o is refilled from the blocked nodes in
// blocking order when it runs empty, and the refill call does nothing else.

void RtFmt::rewireFromObstacles() {
  if (qObstaclesHead_ == qObstacles_.size()) {  // Q_o <- N_b
    qObstacles_.clear();
    qObstaclesHead_ = 0;
    ++listStamp_;
    for (Id x : blockedList_) {  // the blocked ones, in blocking order (each is listed once)
      if (blocked_[x] != 0) {
        listed_[x] = listStamp_;
        qObstacles_.push_back(x);
      }
    }
    blockedList_.assign(qObstacles_.begin(), qObstacles_.end());
    return;
  }
  const Id xb = qObstacles_[qObstaclesHead_++];
  if (obstructed_[xb] != 0 || parent_[xb] == kNone) {
    return;  // x_b ∈ X_Dobs, or the root: never rewired
  }
  // y_min <- argmin over the collision-free Near(x_b, V_open ∪ V_closed) of c(y) + Cost.
  const NeighborRange candidates = near(xb);
  std::int32_t yMin = kNone;
  double best = kInf;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Id y = candidates[i];
    if (!inOpenOrClosed(y)) {
      continue;
    }
    const double c = cost(y) + edge(xb, y);
    if ((yMin == kNone || c <= best) && edgeFree(xb, i)) {
      // A stale (no longer blocked) x_b has finite descendants; never hang it below one.
      // Costs never decrease down a chain, so a y cheaper than x_b is not below it.
      if (blocked_[xb] == 0 && !(cost(y) < cost(xb)) && isDescendant(y, xb)) {
        continue;
      }
      best = c;
      yMin = static_cast<std::int32_t>(y);
    }
  }
  if (yMin != kNone && std::isfinite(cost(static_cast<Id>(yMin)))) {
    reparent(xb, static_cast<Id>(yMin));
  }
}

bool RtFmt::isDescendant(Id candidate, Id ancestor) const {
  // Up from the candidate towards the root. Costs never increase on the way up (c(child) =
  // c(parent) + edge, inf at and below an obstructed node), so once a node's current cost is
  // below the ancestor's, neither it nor anything above it is the ancestor: the walk stops
  // there, a few edges up, instead of at the root. Only current costs are read; a stale one is
  // walked past, so no cost is computed here (and with a stale ancestor the walk goes all the
  // way up).
  const double ancestorCost =
      costCurrent(ancestor) ? cost_[ancestor] : -std::numeric_limits<double>::infinity();
  for (auto a = static_cast<std::int32_t>(candidate); a != kNone; a = parent_[static_cast<Id>(a)]) {
    const auto node = static_cast<Id>(a);
    if (node == ancestor) {
      return true;
    }
    if (costCurrent(node) && cost_[node] < ancestorCost) {
      return false;
    }
  }
  return false;
}

void RtFmt::reparent(Id x, Id newParent) {
  const auto oldParent = static_cast<Id>(parent_[x]);
  children_.remove(oldParent, x);
  parent_[x] = static_cast<std::int32_t>(newParent);
  children_.append(newParent, x);  // also when it is the same parent: x becomes its last child
  ++counters_.nodeUpdates;
  noteChange();
  if (oldParent == newParent) {
    // The same parent gives every node of the subtree the same cost as before (and x was
    // not blocked, as the new parent's cost is finite): nothing to propagate.
    return;
  }
  if (blocked_[x] != 0) {  // the new parent's cost is finite
    unblockSubtree(x);
  } else {
    refreshSubtreeCosts(x);
  }
}

// ---------------------------------------------------------------------------------------
// RewireFromRoot: pull style, one node per call, a breadth-first sweep over the tree's
// neighbour graph that restarts at the root.

void RtFmt::rewireFromRoot() {
  if (qRootHead_ == qRoot_.size()) {
    qRoot_.clear();
    qRootHead_ = 0;
    qRoot_.push_back(root_);
    ++sweep_;  // clears the visited set in O(1)
  }
  const Id xc = qRoot_[qRootHead_++];
  const NeighborRange candidates = near(xc);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Id y = candidates[i];
    if (!inOpenOrClosed(y)) {
      continue;
    }
    const double cNew = cost(y) + edge(xc, y);
    if (cNew < cost(xc) && obstructed_[xc] == 0 && xc != root_ && edgeFree(xc, i)) {
      reparent(xc, y);
    }
    if (visitedSweep_[y] != sweep_) {
      visitedSweep_[y] = sweep_;
      qRoot_.push_back(y);
    }
  }
}

}  // namespace rtplan::planners
