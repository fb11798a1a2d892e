// GeneratePath (Algorithm 1, line 12: the global path, or a local one) and UpdateRoot
// (lines 13-15), as the authors' code runs them (rt-fmt.md 3.11-3.13).
#include <algorithm>
#include <limits>

#include "rt_fmt/rt_fmt.hpp"
#include "rt_fmt/rt_fmt_blocking.hpp"
#include "rtplan/framework/robot_motion.hpp"

namespace rtplan::planners {

std::vector<RtFmt::Id> RtFmt::pathToRoot(Id node) const {
  std::vector<Id> path;
  for (auto n = static_cast<std::int32_t>(node); n != kNone; n = parent_[static_cast<Id>(n)]) {
    path.push_back(static_cast<Id>(n));
    if (path.size() > nodeCount()) {
      break;  // a cycle; checkInvariants reports it
    }
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<RtFmt::Id> RtFmt::greedyDescent() {
  std::vector<Id> path{root_};
  Id n = root_;
  const bool skipFormerRoot = params_.rootHandBack == RootHandBack::kGlobalPathOnly;
  for (;;) {
    std::int32_t next = kNone;
    double bestScore = kInf;
    for (Id c : children_.of(n)) {
      if (skipFormerRoot && n == root_ && static_cast<std::int32_t>(c) == formerRoot_) {
        continue;  // root_hand_back=global_path_only
      }
      const double score = cost(c) + (position_[c] - goalPosition_).norm();
      if (checkedPath_[c] == 0 && score < bestScore) {
        bestScore = score;
        next = static_cast<std::int32_t>(c);
      }
    }
    if (next == kNone) {
      break;
    }
    n = static_cast<Id>(next);
    path.push_back(n);
  }
  checkedPath_[n] = 1;
  return path;
}

std::vector<RtFmt::Id> RtFmt::argminCostToGo() const {
  // Eq. (4): a scan of the whole tree, once per tick (the paper's definition), in the
  // authors' order, so that a tie goes to the same node.
  auto best = static_cast<std::int32_t>(root_);
  double bestScore = kInf;
  for (const Id i : nodeOfDraw_) {
    if (inTree_[i] == 0) {
      continue;
    }
    const double score = cost(i) + (position_[i] - goalPosition_).norm();
    if (score < bestScore) {
      bestScore = score;
      best = static_cast<std::int32_t>(i);
    }
  }
  return pathToRoot(static_cast<Id>(best));
}

void RtFmt::generatePath() {
  if (!setupFailure_.empty() || finished_) {
    plan_.status = PlanStatus::kFailed;
    if (!setupFailure_.empty()) {
      plan_.failureReason = setupFailure_;
    } else if (!failureReason_.empty()) {
      plan_.failureReason = failureReason_;
    } else {
      plan_.failureReason = "V_open and V_toOpen are empty and the goal is not in the tree";
    }
    return;
  }
  const bool global = inTree_[goal_] != 0;
  bool reachesGoal = global;
  if (global) {
    path_ = pathToRoot(goal_);
    if (params_.blockedPath == BlockedPath::kStop) {
      const auto firstBlocked =
          std::find_if(path_.begin() + 1, path_.end(), [&](Id n) { return blocked_[n] != 0; });
      reachesGoal = firstBlocked == path_.end();
      path_.erase(firstBlocked, path_.end());
    }
  } else if (params_.localPath == LocalPath::kArgminCostToGo) {
    path_ = argminCostToGo();
  } else {
    // The stored local path must still be a chain of the tree from the root; rewiring can
    // break it, and then it is replaced (the authors' code would keep following it).
    bool valid = !path_.empty() && path_.front() == root_;
    for (std::size_t i = 1; valid && i < path_.size(); ++i) {
      valid = parent_[path_[i]] == static_cast<std::int32_t>(path_[i - 1]);
    }
    const std::vector<Id> candidate = greedyDescent();
    const auto goalDistance = [&](Id n) { return (position_[n] - goalPosition_).norm(); };
    if (!valid || goalDistance(candidate.back()) < goalDistance(path_.back())) {
      path_ = candidate;
    }
  }
  // Detour waiting: by detour_patience_ticks, or with time_check while a predictable moving
  // obstacle is sensed (one that will pass); the projection is followed in either case.
  const bool timeChecked = params_.timeCheck == TimeCheck::kOn;
  std::int64_t patience = params_.detourPatienceTicks;
  if (timeChecked && patience == 0 && predictableMoverSensed()) {
    patience = params_.timeCheckPatienceTicks;
  }
  const double tolerance =
      params_.detourPatienceTicks > 0 ? params_.detourTolerance : params_.timeCheckTolerance;
  if (global && (params_.detourPatienceTicks > 0 || timeChecked) && path_.size() >= 2 &&
      waitForDetour(patience, tolerance)) {
    path_.resize(1);  // stay at the root: the obstacle may pass before the detour pays
    reachesGoal = false;
    ++detourWaits_;
  }
  // time_check=on: a plan that meets a predictable obstacle in time becomes a wait or the
  // way to a refuge. Evasion then answers only for the obstacles the check does not follow,
  // unless the check found no answer.
  bool evadeAll = true;
  if (timeChecked && !sensedObstacles_.empty()) {
    const TimeCheckResult result = applyTimeCheck();
    if (result == TimeCheckResult::kChanged) {
      reachesGoal = false;
    }
    evadeAll = result == TimeCheckResult::kNoAnswer;
  }
  if (params_.edgeGuard == EdgeGuard::kOn && path_.size() >= 2 && firstEdgeIsUnsafe()) {
    // edge_guard=on: the first edge passes within the robot's radius of a sensed obstacle's
    // footprint; the robot stays at the root (the edge is not committed) until it is clear.
    path_.resize(1);
    reachesGoal = false;
    ++edgeGuardStops_;
  }
  if (params_.evasion != Evasion::kOff && path_.size() < 2) {
    const std::int32_t step = evasionStep(evadeAll);
    if (step != kNone && parent_[static_cast<Id>(step)] != static_cast<std::int32_t>(root_)) {
      adoptByRoot(static_cast<Id>(step));  // evasion=neighbors: one edge from the root
      ++evasionAdoptions_;
    }
    if (step != kNone) {
      path_ = {root_, static_cast<Id>(step)};
      reachesGoal = false;
      ++evasionSteps_;
    }
  }
  // The goal joining the tree completes RT-FMT's planning (the authors' drivers start the
  // robot of Experiment 1 then); a global path cut before a blocked node is a local one.
  plan_.status = reachesGoal ? PlanStatus::kSolved : PlanStatus::kLocalPath;
  plan_.waypoints.clear();
  plan_.cost = 0.0;
  plan_.steerTo = params_.shortcut == Shortcut::kOn ? shortcutTarget() : 0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    plan_.waypoints.push_back(position_[path_[i]]);
    if (i > 0) {
      plan_.cost += edge(path_[i - 1], path_[i]);
    }
  }
}

std::size_t RtFmt::shortcutTarget() {
  // shortcut=on: the farthest of the next shortcut_nodes path nodes, none of them blocked,
  // that the robot reaches in a straight line clear of the walls and of every sensed
  // obstacle's blocking discs; 0 (the root) if none. A node within the robot's radius is not
  // a target: the robot stops short of a target within steerStopDistance, and the hand-over
  // moves the root to a node that near. Every candidate is tested, not only up to the first
  // that fails: past a wall's end the next nodes may lie behind the corner while a farther
  // one is in plain view.
  shortcutCandidates_.clear();
  const std::size_t last = std::min<std::size_t>(path_.empty() ? 0 : path_.size() - 1,
                                                 static_cast<std::size_t>(params_.shortcutNodes));
  for (std::size_t k = 1; k <= last && blocked_[path_[k]] == 0; ++k) {
    const Vec2& node = position_[path_[k]];
    if ((node - robot_).norm() < problem_.robotRadius) {
      continue;
    }
    ++counters_.collisionChecks;
    if (problem_.world->isSegmentFree(robot_, node, problem_.robotRadius) && shortcutClear(node)) {
      shortcutCandidates_.push_back(k);
    }
  }
  // The robot gets ahead of the plan's timing by cutting across, so with time_check=on the
  // route it will drive (from where it is through the target and on) is checked in time as
  // the plan was; nearer targets are tried when it meets a predicted obstacle.
  const bool timed = params_.timeCheck == TimeCheck::kOn && !sensedObstacles_.empty();
  for (auto k = shortcutCandidates_.rbegin(); k != shortcutCandidates_.rend(); ++k) {
    if (!timed || timedClear(wayAhead(*k), params_.timeCheckHorizonS)) {
      return *k;
    }
  }
  return 0;
}

bool RtFmt::shortcutClear(const Vec2& to) {
  // The straight line keeps the clearance the tree's nodes keep: r_b from every blocking
  // centre, current and predicted.
  std::vector<Vec2>& centres = blockingCentres_;  // UpdateContext's scratch, free by now
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    const double rb = blockingRadiusOf(i);
    blockingCentresOf(i, centres);
    for (const Vec2& c : centres) {
      if (distanceToSegment(c, robot_, to) < rb) {
        return false;
      }
    }
  }
  return true;
}

bool RtFmt::handOverClear(const Vec2& to) const {
  // Against the obstacles the time check does not follow (nor has followed: a shuttle is
  // unpredictable for a moment where it turns, and the time check's way out must not be
  // refused then). With the obstacle moving on at its observed velocity while the robot
  // drives to `to`, the robot keeps what the tree's edges keep, or at least what it would
  // keep standing where it is (a robot that stands is no safer from a pedestrian that walks
  // on into it).
  const double driveTime = (to - robot_).norm() / params_.robotSpeed;
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    if (params_.timeCheck == TimeCheck::kOn && tracks_[i].everPredictable) {
      continue;
    }
    const ObstacleObservation& o = sensedObstacles_[i];
    const Vec2 shift = o.velocity * driveTime;  // relative motion: the obstacle stands still
    const double driving = distanceToSegment(o.center, robot_, to - shift);
    const double standing = distanceToSegment(o.center, robot_, robot_ - shift);
    if (driving < std::min(edgeClearanceOf(i), standing)) {
      return false;
    }
  }
  return true;
}

bool RtFmt::waitForDetour(std::int64_t patienceTicks, double tolerance) {
  // The projected executed cost: what the robot has driven plus the tree's cost to the goal.
  // Following a path keeps it constant; a rewiring around a blocked region raises it by the
  // detour's extra length, and it falls back when the obstacle has passed and Q_r restores
  // the short path. Wait while it is above the best by more than the tolerance, for at most
  // detour_patience_ticks, then accept the detour as the new best.
  const double goalCost = cost(goal_);
  if (!std::isfinite(goalCost)) {
    return false;  // the path is blocked: blocked_path decides
  }
  const double projection = travelled_ + goalCost;
  if (projection <= bestProjection_ * (1.0 + tolerance)) {
    bestProjection_ = std::min(bestProjection_, projection);
    detourWaited_ = 0;
    return false;
  }
  if (detourWaited_ < patienceTicks) {
    ++detourWaited_;
    return true;
  }
  bestProjection_ = projection;
  detourWaited_ = 0;
  return false;
}

bool RtFmt::firstEdgeIsUnsafe() const {
  // The robot takes the root over within its radius of it and then drives straight from where
  // it is to the next node, cutting the corner; that segment can pass closer to an obstacle
  // than the tree's edge does, so both are checked.
  const Vec2& next = position_[path_[1]];
  return segmentIsUnsafe(position_[path_[0]], next) || segmentIsUnsafe(robot_, next);
}

bool RtFmt::segmentIsUnsafe(const Vec2& a, const Vec2& b) const {
  return std::any_of(
      sensedObstacles_.begin(), sensedObstacles_.end(), [&](const ObstacleObservation& o) {
        return segmentDistanceToFootprint(a, b, o.center, o.shape) < problem_.robotRadius;
      });
}

std::int32_t RtFmt::evasionStep(bool fromPredictable) {
  // Only when the root is where an obstacle blocks (now or, with prediction, soon): then the
  // candidate with the largest clearance (distance to the nearest current or predicted
  // footprint), if it gains clearance and its edge is safe. Without fromPredictable the
  // obstacles time_check follows do not count as a threat.
  // Every sensed obstacle's blocking centres, once for the threat and every candidate.
  evasionCentres_.clear();
  for (std::size_t i = 0; i < sensedObstacles_.size(); ++i) {
    blockingCentresOf(i, blockingCentres_);  // UpdateContext's scratch, free by now
    for (const Vec2& c : blockingCentres_) {
      evasionCentres_.emplace_back(c, i);
    }
  }
  const Vec2& here = position_[root_];
  const bool threatened =
      std::any_of(evasionCentres_.begin(), evasionCentres_.end(), [&](const auto& centre) {
        const auto& [c, i] = centre;
        if (!fromPredictable && params_.timeCheck == TimeCheck::kOn && predictable(i)) {
          return false;
        }
        const ObstacleShape& shape = sensedObstacles_[i].shape;
        return params_.evasionDistance > 0.0
                   ? distanceToFootprint(here, c, shape) < params_.evasionDistance
                   : obstructs(here, c, shape, params_, blockingRadiusOf(i));
      });
  if (!threatened) {
    return kNone;
  }
  const auto clearance = [&](const Vec2& p) {
    double nearest = kInf;
    for (const auto& [c, i] : evasionCentres_) {
      nearest = std::min(nearest, distanceToFootprint(p, c, sensedObstacles_[i].shape));
    }
    return nearest;
  };
  std::int32_t best = kNone;
  double bestClearance = clearance(here);
  for (Id c : children_.of(root_)) {  // in child order: deterministic ties
    const double gained = clearance(position_[c]);
    if (gained > bestClearance && !segmentIsUnsafe(here, position_[c])) {
      bestClearance = gained;
      best = static_cast<std::int32_t>(c);
    }
  }
  if (params_.evasion == Evasion::kNeighbors) {
    // The root's children are what the rewiring left it, and when an obstacle comes close
    // that can be a single node on the obstacle's side (a narrow-passage trial: a shuttle
    // turned back 1.7 m from the robot, and the root's one child gained no clearance). Its
    // neighbours within r_n are the places one edge away; near an obstacle they are often
    // obstructed too, and one of them can still be farther from it.
    const NeighborRange candidates = near(root_);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const Id y = candidates[i];
      if (!inOpenOrClosed(y) || parent_[y] == static_cast<std::int32_t>(root_)) {
        continue;
      }
      const double gained = clearance(position_[y]);
      if (gained > bestClearance && !segmentIsUnsafe(here, position_[y]) && edgeFree(root_, i)) {
        bestClearance = gained;
        best = static_cast<std::int32_t>(y);
      }
    }
  }
  return best;
}

void RtFmt::adoptByRoot(Id y) {
  if (obstructed_[y] == 0) {
    reparent(y, root_);
    return;
  }
  // An obstructed node keeps c = inf and its subtree stays blocked below it: only the edge
  // moves (reparent would unblock it).
  children_.remove(static_cast<Id>(parent_[y]), y);
  parent_[y] = static_cast<std::int32_t>(root_);
  children_.append(root_, y);
  ++counters_.nodeUpdates;
  noteChange();
}

bool RtFmt::handBackRoot() {
  // shortcut with edge_guard: the robot drives straight to a root up to r_n away. When a
  // sensed obstacle comes onto that way (handOverClear fails), the committed way is given up:
  // the root goes back to the node the robot came from, if the way there is clear.
  if (params_.shortcut != Shortcut::kOn || params_.edgeGuard != EdgeGuard::kOn ||
      formerRoot_ == kNone) {
    return false;
  }
  const Vec2& root = position_[root_];
  if ((robot_ - root).norm() < steerStopDistance(problem_.robotRadius) || handOverClear(root)) {
    return false;
  }
  const auto former = static_cast<Id>(formerRoot_);
  if (inTree_[former] == 0 || parent_[former] != static_cast<std::int32_t>(root_)) {
    return false;
  }
  ++counters_.collisionChecks;
  if (!problem_.world->isSegmentFree(robot_, position_[former], problem_.robotRadius) ||
      !handOverClear(position_[former])) {
    return false;
  }
  setRoot(former);
  lastRootCandidate_ = kNone;  // the root given up may be taken over again
  path_.clear();
  return true;
}

void RtFmt::handOverRoot(const Vec2& robot) {
  robot_ = robot;
  if (handBackRoot() || path_.size() < 2) {
    return;
  }
  // UpdateRoot: within r_robot of the root, the next path node becomes the root (3.13).
  std::size_t until = (robot - position_[path_[0]]).norm() < problem_.robotRadius ? 1 : 0;
  if (params_.shortcut == Shortcut::kOn) {
    // The robot cuts across the path, so the root moves on to the path node nearest to it
    // among those a shortcut can reach and that it could drive straight back to (a wall's
    // end may lie between them), one hand-over per node passed. With edge_guard=on the way
    // there must also keep from the sensed obstacles what the tree's edges keep: a new root
    // can lie up to r_n from the robot, which then drives straight to it.
    const std::size_t last =
        std::min<std::size_t>(path_.size() - 1, static_cast<std::size_t>(params_.shortcutNodes));
    const bool guarded = params_.edgeGuard == EdgeGuard::kOn;
    const auto safe = [&](std::size_t k) { return !guarded || handOverClear(position_[path_[k]]); };
    const auto reachable = [&](std::size_t k) {
      ++counters_.collisionChecks;
      return problem_.world->isSegmentFree(robot, position_[path_[k]], problem_.robotRadius) &&
             safe(k);
    };
    // Not to a next node round a wall's end that the robot cannot drive to straight from
    // where it is, unless it is as close to the root as it ever steers (then it must move on),
    // and never to one the way to which passes a sensed obstacle too near (the robot waits).
    std::size_t from = until + 1;
    if (until == 1 &&
        ((robot - position_[path_[0]]).norm() >= steerStopDistance(problem_.robotRadius)
             ? !reachable(1)
             : !safe(1))) {
      until = 0;
      from = 2;  // path_[1] is out of sight, or the way there is not clear
    }
    double nearest = (robot - position_[path_[until]]).norm();
    for (std::size_t k = from; k <= last; ++k) {
      const double d = (robot - position_[path_[k]]).norm();
      if (d < nearest && reachable(k)) {
        nearest = d;
        until = k;
      }
    }
  }
  bool handedOver = false;
  for (std::size_t k = 1; k <= until; ++k) {
    const Id candidate = path_[k];
    if (static_cast<std::int32_t>(candidate) == lastRootCandidate_) {
      break;
    }
    lastRootCandidate_ = static_cast<std::int32_t>(candidate);
    setRoot(candidate);
    handedOver = true;
    if (root_ != candidate) {
      break;
    }
  }
  if (handedOver) {
    path_.clear();
  }
}

void RtFmt::setRoot(Id node) {
  if (inTree_[node] == 0 || parent_[node] != static_cast<std::int32_t>(root_)) {
    return;
  }
  const Id old = root_;
  children_.remove(old, node);
  parent_[old] = static_cast<std::int32_t>(node);
  parent_[node] = kNone;
  children_.append(node, old);
  root_ = node;
  travelled_ += edge(old, node);
  ++rootChanges_;
  if (static_cast<std::int32_t>(node) == formerRoot_) {
    ++rootHandBacks_;
  }
  formerRoot_ = static_cast<std::int32_t>(old);
  // Every cost-to-come changes with the root. The authors' code recomputes them all, O(|T|);
  // here they are recomputed when read (rt_fmt_costs.cpp), and only the blocked flags move.
  if (params_.rootBlocking == RootBlocking::kExempt && obstructed_[node] != 0) {
    // root_blocking=exempt: the new root sheds its obstruction, and the part of the tree that
    // only it blocked is free again (the old root, now its child, was never obstructed).
    obstructed_[node] = 0;
    obstructedList_.erase(std::find(obstructedList_.begin(), obstructedList_.end(), node));
    unblockSubtree(node);
  } else {
    setRootBlocking(old, node);
  }
  invalidateAllCosts();
  qRoot_.clear();
  qRootHead_ = 0;
  ++sweep_;
  noteChange();
}

}  // namespace rtplan::planners
