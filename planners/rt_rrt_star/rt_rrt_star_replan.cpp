// RT-RRT*: the context (goal changes, dynamic obstacles), Algorithm 6 (k-step paths) and the
// root hand-over.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "rt_rrt_star/rt_rrt_star.hpp"
#include "rt_rrt_star/rt_rrt_star_detail.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::planners {
using namespace rt_rrt_star_detail;  // NOLINT(google-build-using-namespace): this planner's own
                                     // helpers

// ---------------------------------------------------------------------------------------------
// Context: goal changes and dynamic obstacles.

void RtRrtStar::updateContext(const PlannerContext& context) {
  if ((context.goal - goal_).norm() > kSamePoint) {
    // Multi-query: keep the tree, forget the old goal's path and dead ends ([N] 4.5).
    goal_ = context.goal;
    goalNode_ = kNone;
    ++goalEpoch_;
    bestEnd_ = root_;
    if (const std::optional<Id> closest = index_->closest(goal_)) {
      tryConnectGoal(*closest, params_.connectNewGoal);
    }
  }
  blockNodes(context.obstacles);
}

double RtRrtStar::h(Id node) const { return dist(position_[node], goal_); }

double RtRrtStar::nodeDistance(Id a, Id b) const {
  const double dx = point_[a].x - point_[b].x;
  const double dy = point_[a].y - point_[b].y;
  return std::sqrt(dx * dx + dy * dy);
}

bool RtRrtStar::blockedByRule(Id node) const {
  for (const BlockingObstacle& o : obstacles_) {
    if (dist(position_[node], o.center) < blockingRadius_ && index_->inRegion(o.region, node)) {
      return true;
    }
  }
  return false;
}

void RtRrtStar::blockNodes(const std::vector<ObstacleObservation>& obstacles) {
  // Nodes within r_b of a sensed obstacle's centre are blocked (cost infinite, their subtrees
  // through cost()); with the grid only among the obstacle's 3x3 window ([A], [F]). The set is
  // recomputed each tick, so a node recovers as soon as no obstacle covers it. A tick stamp
  // marks this tick's set, so only its changes are sorted (the set itself is thousands of
  // nodes at 45 000 samples, its changes a few).
  obstacles_.clear();
  ++blockEpoch_;
  TreeIndex::IdList& hit = blockHits_;  // reused buffers: no allocation per tick
  std::vector<Id>& newlyBlocked = blockNew_;
  newlyBlocked.clear();
  std::size_t stillBlocked = 0;
  for (const ObstacleObservation& o : obstacles) {
    obstacles_.push_back({o.center, index_->blockRegion(o.center)});
    index_->nodesInRegion(obstacles_.back().region, o.center, blockingRadius_, hit);
    for (const Id x : hit) {
      if (blockMark_[x] == blockEpoch_ || (params_.exemptRoot && x == root_)) {
        continue;
      }
      blockMark_[x] = blockEpoch_;
      if (blocked_[x] == 0) {
        newlyBlocked.push_back(x);
      } else {
        ++stillBlocked;
      }
    }
  }
  if (newlyBlocked.empty() && stillBlocked == blockedList_.size()) {
    return;  // the same set as before (blocked_ marks exactly blockedList_'s nodes)
  }
  const auto freedNow = [&](Id x) { return blockMark_[x] != blockEpoch_; };
  std::vector<Id>& freed = blockFreed_;
  freed.clear();
  std::copy_if(blockedList_.begin(), blockedList_.end(), std::back_inserter(freed), freedNow);
  // Q_s restarts when a newly blocked node is cheaper than the current circle ([N] 4.3).
  std::sort(newlyBlocked.begin(), newlyBlocked.end());
  double cheapest = kInf;
  for (Id x : newlyBlocked) {
    cheapest = std::min(cheapest, cost(x));
  }
  // The costs that change are those below a node whose flag changes (below the root: all of
  // them, and the walk falls back to staling every cost). Both lists are in id order.
  std::vector<Id>& changed = staleRoots_;
  changed.clear();
  std::merge(newlyBlocked.begin(), newlyBlocked.end(), freed.begin(), freed.end(),
             std::back_inserter(changed));
  for (Id x : freed) {
    blocked_[x] = 0;
  }
  for (Id x : newlyBlocked) {
    blocked_[x] = 1;
  }
  blockedList_.erase(std::remove_if(blockedList_.begin(), blockedList_.end(), freedNow),
                     blockedList_.end());
  std::vector<Id>& next = blockScratch_;
  next.clear();
  std::merge(blockedList_.begin(), blockedList_.end(), newlyBlocked.begin(), newlyBlocked.end(),
             std::back_inserter(next));
  blockedList_.swap(next);
  staleSubtrees(changed);
  if (cheapest < circleCost_) {
    restartRootRewiring();
  }
}

// ---------------------------------------------------------------------------------------------
// Algorithm 6 and the root hand-over.

void RtRrtStar::planPathForKSteps() {
  // Greedy descent on f = c + h from the root for at most k steps. The node a descent ends at
  // (a leaf, or a node whose children are all blocked or dead ends) is marked so that the next
  // descent explores elsewhere; [A]/[F] do not mark leaves (mark_leaves).
  Id x = root_;
  bool stuck = false;
  for (std::int64_t i = 0; i < params_.pathHorizon; ++i) {
    Id best = kNone;
    double bestF = kInf;
    for (Id c : children_.of(x)) {
      const double cc = cost(c);
      if (std::isinf(cc) || isDeadEnd(c)) {
        continue;
      }
      const double f = cc + h(c);
      if (f < bestF) {
        bestF = f;
        best = c;
      }
    }
    if (best == kNone) {
      stuck = true;
      break;
    }
    x = best;
  }
  if (stuck && x != root_ && (params_.markLeaves || !children_.of(x).empty())) {
    deadEpoch_[x] = goalEpoch_;
  }
  // Keep the best path so far by how close its end is to the goal.
  if (h(x) < h(bestEnd_)) {
    bestEnd_ = x;
  }
  std::vector<Id>& path = planNodes_;
  treePath(bestEnd_, path);
  const auto firstBlocked =
      std::find_if(path.begin() + 1, path.end(), [this](Id y) { return std::isinf(cost(y)); });
  path.erase(firstBlocked, path.end());
  // Stay at the root when following the best path would not bring the robot closer.
  if (h(path.back()) >= h(root_)) {
    path.resize(1);
  }
}

void RtRrtStar::generatePath() {
  if (!growthFinishedChecked_ && attempts_ >= problem_.samples) {
    // rt-fmt.md 4.4 rule 2 as the RT-RRT* harness applies it: evaluated once, when the k
    // attempts are done; a path found by then means success for the rest of the run.
    growthFinishedChecked_ = true;
    failed_ = goalNode_ == kNone;
  }
  // A new plan in the old one's room: no allocation per tick (and no fresh pages when the
  // path grows, only when it grows past its longest so far).
  std::vector<Vec2> waypoints = std::move(plan_.waypoints);
  waypoints.clear();
  plan_ = Plan{};
  plan_.waypoints = std::move(waypoints);
  bool reachesGoal = false;
  planNodes_.clear();
  if (goalNode_ != kNone) {
    // The goal is in the tree: the tree path, cut at the last unblocked node when blocked (the
    // robot waits there for rewiring or for the obstacle to leave).
    treePath(goalNode_, planNodes_);
    const auto firstBlocked = std::find_if(planNodes_.begin(), planNodes_.end(),
                                           [this](Id y) { return std::isinf(cost(y)); });
    reachesGoal = firstBlocked == planNodes_.end();
    planNodes_.erase(firstBlocked, planNodes_.end());
    if (planNodes_.empty()) {
      planNodes_.push_back(root_);  // a blocked root (exempt_root=false): stay
    }
  } else {
    planPathForKSteps();
  }
  plan_.waypoints.reserve(planNodes_.size());
  for (Id y : planNodes_) {
    plan_.waypoints.push_back(position_[y]);
  }
  const double end = cost(planNodes_.back());
  plan_.cost = std::isinf(end) ? 0.0 : end - (std::isinf(rootCost()) ? 0.0 : rootCost());
  if (params_.plannedCostFrom == PlannedCostFrom::kRobot) {
    plan_.cost += (position_[planNodes_.front()] - robot_).norm();
  }
  // Planning is complete when the k attempts are spent with the goal in reach (the RT-FMT
  // authors' harness, rt-fmt.md 4.4); a goal path before that is still being improved.
  if (failed_) {
    plan_.status = PlanStatus::kFailed;
    plan_.failureReason = "sample budget spent without a path to the goal";
  } else if (reachesGoal) {
    plan_.status = attempts_ >= problem_.samples ? PlanStatus::kSolved : PlanStatus::kGlobalPath;
  } else {
    plan_.status = PlanStatus::kLocalPath;
  }
}

void RtRrtStar::handOverRoot(const Vec2& robot) {
  // x_0 <- x_1 when the robot is near x_0 ([N] Algorithm 1; [F]: within r of its target, which
  // is the root). The edge is reversed, so the old root becomes x_1's child; nothing is pruned.
  robot_ = robot;
  if (planNodes_.size() < 2 || (robot - position_[root_]).norm() >= robotRadius_) {
    return;
  }
  const Id next = planNodes_[1];
  planNodes_.clear();  // at most one hand-over per plan
  if (parent_[next] != root_) {
    return;
  }
  const Id old = root_;
  children_.remove(old, next);
  children_.append(next, old);
  parent_[old] = next;
  edge_[old] = edge_[next];
  parent_[next] = kNone;
  edge_[next] = 0.0;
  root_ = next;
  if (params_.exemptRoot) {
    // The exemption moves with the root: the new root is unblocked, the old one obeys the rule.
    const auto it = std::lower_bound(blockedList_.begin(), blockedList_.end(), next);
    if (it != blockedList_.end() && *it == next) {
      blockedList_.erase(it);
    }
    blocked_[next] = 0;
    if (blockedByRule(old)) {
      blocked_[old] = 1;
      blockedList_.insert(std::upper_bound(blockedList_.begin(), blockedList_.end(), old), old);
    }
  }
  invalidateCosts();
  restartRootRewiring();
}

}  // namespace rtplan::planners
