#include "rt_rrt_star/rt_rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan::planners {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSamePoint = 1e-9;

/// ||a - b|| without Eigen expression templates, which dominate Debug-build profiles.
double dist(const Vec2& a, const Vec2& b) {
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  return std::sqrt(dx * dx + dy * dy);
}

bool sameCost(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) {
    return std::isinf(a) && std::isinf(b);
  }
  return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b));
}
}  // namespace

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
    return std::make_unique<RtRrtStar>(problem, RtRrtStarParams::fromParamSet(set), std::move(rng));
  };
  return e;
}

RtRrtStar::RtRrtStar(const PlanningProblem& problem, const RtRrtStarParams& params, Rng rng)
    : problem_(problem), params_(params), rng_(std::move(rng)), goal_(problem.goal) {
  if (params.spatialIndex == RtRrtIndex::kGrid) {
    index_ = std::make_unique<GridTreeIndex>(problem.world->bounds(), params.gridCellSize);
  } else {
    index_ = std::make_unique<KdTreeTreeIndex>();
  }
  robotRadius_ = problem.robotRadius;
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
  const double n = static_cast<double>(position_.size());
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
  children_.emplace_back();
  cost_.push_back(0.0);
  nodeStamp_.push_back(0);
  blocked_.push_back(0);
  qsEpoch_.push_back(0);
  deadEpoch_.push_back(0);
  index_->add(id, x);
  if (blockedByRule(id) && !(params_.exemptRoot && parent == kNone)) {
    blocked_[id] = 1;  // a node inserted inside an obstacle's r_b is blocked at once
    blockedList_.insert(std::upper_bound(blockedList_.begin(), blockedList_.end(), id), id);
  }
  if (parent != kNone) {
    children_[parent].push_back(id);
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

double RtRrtStar::rootCost() const { return blocked_[root_] ? kInf : 0.0; }

double RtRrtStar::cost(Id node) {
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
  auto& siblings = children_[parent_[node]];
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  parent_[node] = newParent;
  children_[newParent].push_back(node);
  edge_[node] = nodeDistance(node, newParent);
  if (children_[node].empty()) {
    const double c = blocked_[node] ? kInf : cost(newParent) + edge_[node];
    cost_[node] = c;
    nodeStamp_[node] = costStamp_;
    ++counters_.nodeUpdates;
  } else {
    invalidateCosts();  // the subtree's costs changed: recomputed lazily
  }
  reviveAncestors(newParent);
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

bool RtRrtStar::collisionFree(const Vec2& a, const Vec2& b) {
  ++counters_.collisionChecks;
  return problem_.world->isSegmentFree(a, b, robotRadius_);
}

std::vector<RtRrtStar::Id> RtRrtStar::treePath(Id to) const {
  std::vector<Id> path;
  for (Id y = to; y != kNone; y = parent_[y]) {
    path.push_back(y);
  }
  std::reverse(path.begin(), path.end());
  return path;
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
      const Vec2 x = sampleEllipse(cBest);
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

void RtRrtStar::addNodeToTree(const Vec2& xNew, Id xClosest, const std::vector<Id>& xNear) {
  // Algorithm 3 (RRT*'s choose-parent): the neighbour with the least c + d and a free edge,
  // trying candidates cheapest first; x_closest, whose edge is known free, is the fallback.
  Id parent = xClosest;
  const double fallback = cost(xClosest) + dist(xNew, position_[xClosest]);
  std::vector<std::pair<double, Id>> candidates;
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
    index_->near(position_[xr], searchBall(), near_);
    for (Id xNear : near_) {
      if (xNear == xr || xNear == root_ || blocked_[xNear] || xNear == parent_[xr]) {
        continue;
      }
      const double through = cr + nodeDistance(xNear, xr);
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
    index_->near(position_[xs], searchBall(), near_);
    for (Id xNear : near_) {
      if (xNear == xs || xNear == root_) {
        continue;
      }
      const double old = cost(xNear);
      const double through = cs + nodeDistance(xNear, xs);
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
  // recomputed each tick, so a node recovers as soon as no obstacle covers it.
  obstacles_.clear();
  std::vector<Id> next;
  std::vector<Id> hit;
  for (const ObstacleObservation& o : obstacles) {
    obstacles_.push_back({o.center, index_->blockRegion(o.center)});
    index_->nodesInRegion(obstacles_.back().region, o.center, blockingRadius_, hit);
    next.insert(next.end(), hit.begin(), hit.end());
  }
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  if (params_.exemptRoot) {
    next.erase(std::remove(next.begin(), next.end(), root_), next.end());
  }
  if (next == blockedList_) {
    return;
  }
  // Q_s restarts when a newly blocked node is cheaper than the current circle ([N] 4.3).
  std::vector<Id> newlyBlocked;
  std::set_difference(next.begin(), next.end(), blockedList_.begin(), blockedList_.end(),
                      std::back_inserter(newlyBlocked));
  double cheapest = kInf;
  for (Id x : newlyBlocked) {
    cheapest = std::min(cheapest, cost(x));
  }
  for (Id x : blockedList_) {
    blocked_[x] = 0;
  }
  for (Id x : next) {
    blocked_[x] = 1;
  }
  blockedList_ = std::move(next);
  invalidateCosts();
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
    for (Id c : children_[x]) {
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
  if (stuck && x != root_ && (params_.markLeaves || !children_[x].empty())) {
    deadEpoch_[x] = goalEpoch_;
  }
  // Keep the best path so far by how close its end is to the goal.
  if (h(x) < h(bestEnd_)) {
    bestEnd_ = x;
  }
  std::vector<Id> path = treePath(bestEnd_);
  const auto firstBlocked =
      std::find_if(path.begin() + 1, path.end(), [this](Id y) { return std::isinf(cost(y)); });
  path.erase(firstBlocked, path.end());
  // Stay at the root when following the best path would not bring the robot closer.
  if (h(path.back()) >= h(root_)) {
    path.resize(1);
  }
  planNodes_ = std::move(path);
}

void RtRrtStar::generatePath() {
  if (!growthFinishedChecked_ && attempts_ >= problem_.samples) {
    // rt-fmt.md 4.4 rule 2 as the RT-RRT* harness applies it: evaluated once, when the k
    // attempts are done; a path found by then means success for the rest of the run.
    growthFinishedChecked_ = true;
    failed_ = goalNode_ == kNone;
  }
  plan_ = Plan{};
  bool reachesGoal = false;
  planNodes_.clear();
  if (goalNode_ != kNone) {
    // The goal is in the tree: the tree path, cut at the last unblocked node when blocked (the
    // robot waits there for rewiring or for the obstacle to leave).
    planNodes_ = treePath(goalNode_);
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
  if (planNodes_.size() < 2 || (robot - position_[root_]).norm() >= robotRadius_) {
    return;
  }
  const Id next = planNodes_[1];
  planNodes_.clear();  // at most one hand-over per plan
  if (parent_[next] != root_) {
    return;
  }
  const Id old = root_;
  auto& siblings = children_[old];
  siblings.erase(std::find(siblings.begin(), siblings.end(), next));
  children_[next].push_back(old);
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

// ---------------------------------------------------------------------------------------------
// Views and invariant checks.

TreeSnapshot RtRrtStar::tree() const {
  TreeSnapshot s;
  s.positions = position_;
  s.parents.reserve(parent_.size());
  for (Id p : parent_) {
    s.parents.push_back(p == kNone ? TreeSnapshot::kNoParent : static_cast<std::int32_t>(p));
  }
  // Exact costs by a breadth-first pass from the root (the lazy cache may be stale).
  s.costs.assign(position_.size(), kInf);
  std::vector<Id> queue{root_};
  s.costs[root_] = rootCost();
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Id x = queue[i];
    for (Id c : children_[x]) {
      s.costs[c] = blocked_[c] ? kInf : s.costs[x] + edge_[c];
      queue.push_back(c);
    }
  }
  s.root = static_cast<std::int32_t>(root_);
  return s;
}

std::vector<std::string> RtRrtStar::checkInvariants() const {
  std::vector<std::string> errors;
  const auto fail = [&errors](std::string message) {
    if (errors.size() < 20) {
      errors.push_back(std::move(message));
    }
  };
  const std::size_t n = position_.size();
  if (parent_[root_] != kNone) {
    fail(fmt::format("root {} has parent {}", root_, parent_[root_]));
  }
  // Parents and children agree; edges are free of static obstacles and have the right length.
  for (Id x = 0; x < n; ++x) {
    if (x == root_) {
      continue;
    }
    const Id p = parent_[x];
    if (p == kNone || p >= n) {
      fail(fmt::format("node {} has no parent", x));
      continue;
    }
    if (std::count(children_[p].begin(), children_[p].end(), x) != 1) {
      fail(fmt::format("node {} is not listed once among its parent {}'s children", x, p));
    }
    if (std::abs(edge_[x] - nodeDistance(x, p)) > 1e-9) {
      fail(fmt::format("node {}: stored edge length {} is not the distance", x, edge_[x]));
    }
    if (!problem_.world->isSegmentFree(position_[p], position_[x], robotRadius_)) {
      fail(fmt::format("edge {} -> {} hits a static obstacle", p, x));
    }
  }
  // No cycles: every node reaches the root within |tree| steps.
  std::vector<std::uint8_t> reaches(n, 0);  // 0 unknown, 1 reaches the root
  reaches[root_] = 1;
  for (Id x = 0; x < n; ++x) {
    std::vector<Id> walk;
    Id y = x;
    while (y != kNone && y < n && reaches[y] == 0 && walk.size() <= n) {
      walk.push_back(y);
      y = parent_[y];
    }
    if (y == kNone || y >= n || reaches[y] == 0) {
      fail(fmt::format("node {} does not reach the root (cycle or broken chain)", x));
      break;
    }
    for (Id w : walk) {
      reaches[w] = 1;
    }
  }
  // Costs: exact costs from the root; every cached cost that claims to be current agrees.
  const TreeSnapshot snapshot = tree();
  for (Id x = 0; x < n; ++x) {
    if (x != root_ && nodeStamp_[x] == costStamp_ && !sameCost(cost_[x], snapshot.costs[x])) {
      fail(fmt::format("node {}: cached cost {} but parent cost + edge gives {}", x, cost_[x],
                       snapshot.costs[x]));
    }
    if (blocked_[x] && !std::isinf(snapshot.costs[x])) {
      fail(fmt::format("blocked node {} has finite cost", x));
    }
  }
  // Blocking: exactly the rule (within r_b of a sensed obstacle, in its window with the grid),
  // the root exempt when configured.
  std::size_t listed = 0;
  for (Id x = 0; x < n; ++x) {
    const bool expected = blockedByRule(x) && !(params_.exemptRoot && x == root_);
    if (blocked_[x] != expected) {
      fail(fmt::format("node {}: blocked = {} but the blocking rule says {}", x, blocked_[x],
                       expected));
    }
    listed += blocked_[x] ? 1U : 0U;
  }
  if (listed != blockedList_.size() || !std::is_sorted(blockedList_.begin(), blockedList_.end())) {
    fail("the blocked list does not match the blocked flags");
  }
  if (goalNode_ != kNone && (position_[goalNode_] - goal_).norm() > kSamePoint) {
    fail(fmt::format("goal node {} is not at the goal", goalNode_));
  }
  return errors;
}

std::vector<std::pair<std::string, std::string>> RtRrtStar::resolvedSettings() const {
  const RtRrtStarParams& p = params_;
  return {
      {"preset", std::string(enumName(kRtRrtPresetNames, p.preset))},
      {"spatial_index", std::string(enumName(kRtRrtIndexNames, p.spatialIndex))},
      {"density_control", p.densityControl ? "true" : "false"},
      {"blocking_radius", fmt::format("{:.6g}", blockingRadius_)},
      {"ellipse_sampler", std::string(enumName(kEllipseSamplerNames, p.ellipseSampler))},
      {"mark_leaves", p.markLeaves ? "true" : "false"},
      {"outward_only_root_rewire", p.outwardOnlyRootRewire ? "true" : "false"},
  };
}

}  // namespace rtplan::planners
