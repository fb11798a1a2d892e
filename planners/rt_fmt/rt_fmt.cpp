#include "rt_fmt/rt_fmt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rtplan/planner_kit/sampling.hpp"

using rtplan::planner_kit::FreeSamples;
using rtplan::planner_kit::sampleFree;

namespace rtplan::planners {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

PlannerEntry RtFmt::entry() {
  PlannerEntry e;
  e.name = kName;
  e.summary = "RT-FMT (Silveira et al. 2023): real-time FMT* with rewiring, root at the robot";
  e.capabilities.realTime = true;
  e.capabilities.movesBeforeGlobalPath = true;
  e.capabilities.anytime = true;
  e.capabilities.supportsGoalChange = true;
  // Not yet: a root change recomputes every cost (recomputeAllCosts, O(|T|)) and a re-parent
  // re-costs the whole subtree (docs/rt-fmt.md).
  e.capabilities.boundedIteration = false;
  e.schema = RtFmtParams::schema();
  e.factory = [](const PlanningProblem& problem, const ParamSet& set, Rng rng) {
    return std::make_unique<RtFmt>(problem, RtFmtParams::fromParamSet(set), std::move(rng));
  };
  return e;
}

RtFmt::RtFmt(const PlanningProblem& problem, const RtFmtParams& params, Rng rng)
    : problem_(problem), params_(params), index_(makeKdTreeIndex()) {
  // S <- SampleFree(N) ∪ {x_s} ∪ {x_g}, static obstacles only (Algorithm 1, line 2).
  const auto maxTrials = static_cast<std::uint64_t>(problem.samples) *
                         static_cast<std::uint64_t>(params.maxTrialsPerSample);
  FreeSamples samples =
      sampleFree(*problem.world, problem.robotRadius, problem.samples, maxTrials, rng);
  setUp(std::move(samples.points), samples.trials, samples.complete);
}

RtFmt::RtFmt(const PlanningProblem& problem, const RtFmtParams& params, std::vector<Vec2> samples)
    : problem_(problem), params_(params), index_(makeKdTreeIndex()) {
  const auto n = static_cast<std::uint64_t>(samples.size());
  setUp(std::move(samples), n, true);
}

void RtFmt::setUp(std::vector<Vec2> samples, std::uint64_t trials, bool complete) {
  const std::size_t n = samples.size();
  if (!complete) {
    setupFailure_ =
        fmt::format("drew only {} free samples of {} in {} trials", n, problem_.samples, trials);
  }
  freeMeasure_ =
      estimateFreeMeasure(trials, n, problem_.world->bounds().area(), params_.freeMeasure);
  radius_ = params_.radiusOverride > 0.0
                ? params_.radiusOverride
                : prmStarRadius(n, freeMeasure_, params_.gammaS, params_.radiusLog);
  // Node ids as in the authors' code: samples in draw order, then the root, then the goal.
  samples.push_back(problem_.start);
  samples.push_back(problem_.goal);
  index_->build(samples);
  nodes_.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    nodes_[i].position = samples[i];
  }
  visitedSweep_.assign(nodes_.size(), 0);
  refilled_.assign(nodes_.size(), 0);
  root_ = static_cast<Id>(n);
  goal_ = static_cast<Id>(n + 1);
  goalPosition_ = problem_.goal;
  // T <- {x_s}; V_open <- {x_s}; z <- x_s (Algorithm 1, lines 1-5).
  Node& root = nodes_[root_];
  root.inTree = true;
  root.state = State::kOpen;
  root.cost = 0.0;
  open_.push_back(root_);
  z_ = static_cast<std::int32_t>(root_);
  treeSize_ = 1;
}

RtFmt::Id RtFmt::addGoalNode(const Vec2& goal) {
  const Id id = index_->add(goal);
  Node node;
  node.position = goal;
  nodes_.push_back(node);
  visitedSweep_.push_back(0);
  refilled_.push_back(0);
  // Nodes that already cached their neighbour list learn about the new node, as the authors'
  // setGoal copies the goal into those lists (rt-fmt.md 3.5).
  std::vector<NeighborIndex::Neighbor> found;
  index_->withinRadius(goal, radius_, found);
  for (const auto& neighbor : found) {
    Node& other = nodes_[neighbor.id];
    if (neighbor.id == id) {
      continue;
    }
    if (other.neighborsKnown) {
      other.near.push_back(id);
      other.nearFree.push_back(EdgeFlag::kUnknown);
    }
    // A closed tree node next to the new goal must be expanded again to reach it.
    if (other.state == State::kClosed &&
        std::find(toOpen_.begin(), toOpen_.end(), neighbor.id) == toOpen_.end()) {
      toOpen_.push_back(neighbor.id);
    }
  }
  return id;
}

const std::vector<RtFmt::Id>& RtFmt::near(Id x) {
  Node& node = nodes_[x];
  if (!node.neighborsKnown) {
    std::vector<NeighborIndex::Neighbor> found;
    index_->withinRadius(node.position, radius_, found);
    ++counters_.neighborQueries;
    for (const auto& neighbor : found) {
      if (neighbor.id != x) {
        node.near.push_back(neighbor.id);
      }
    }
    node.nearFree.assign(node.near.size(), EdgeFlag::kUnknown);
    node.neighborsKnown = true;
  }
  return node.near;
}

bool RtFmt::edgeFree(Id from, std::size_t nearIndex) {
  Node& node = nodes_[from];
  EdgeFlag& flag = node.nearFree[nearIndex];
  if (flag == EdgeFlag::kUnknown) {
    ++counters_.collisionChecks;
    const bool free = problem_.world->isSegmentFree(
        node.position, nodes_[node.near[nearIndex]].position, problem_.robotRadius);
    flag = free ? EdgeFlag::kFree : EdgeFlag::kBlocked;
  }
  return flag == EdgeFlag::kFree;
}

bool RtFmt::edgeFreeTo(Id from, Id to) {
  const std::vector<Id>& list = near(from);
  const auto it = std::lower_bound(list.begin(), list.end(), to);
  if (it == list.end() || *it != to) {
    return false;
  }
  return edgeFree(from, static_cast<std::size_t>(it - list.begin()));
}

// ---------------------------------------------------------------------------------------
// UpdateContext (rt-fmt.md 2.4, 3.8)

void RtFmt::updateContext(const PlannerContext& context) {
  ++contextCount_;
  if ((context.goal - goalPosition_).norm() > 1e-9) {  // a new query: reuse the tree
    goalPosition_ = context.goal;
    goal_ = addGoalNode(context.goal);
    for (Node& node : nodes_) {
      node.checkedPath = false;
    }
    path_.clear();
    finished_ = false;
    expansionSuspended_ = false;
    noteChange();
  }

  obstacleCenters_.clear();
  std::vector<Id> now;
  std::vector<NeighborIndex::Neighbor> found;
  for (const ObstacleObservation& obstacle : context.obstacles) {
    obstacleCenters_.push_back(obstacle.center);
    index_->withinRadius(obstacle.center, params_.blockingRadius, found);
    for (const auto& neighbor : found) {
      if (nodes_[neighbor.id].inTree) {
        now.push_back(neighbor.id);
      }
    }
  }
  std::sort(now.begin(), now.end());
  now.erase(std::unique(now.begin(), now.end()), now.end());

  std::vector<Id> newlyObstructed;
  std::set_difference(now.begin(), now.end(), obstructedList_.begin(), obstructedList_.end(),
                      std::back_inserter(newlyObstructed));
  std::vector<Id> freed;
  std::set_difference(obstructedList_.begin(), obstructedList_.end(), now.begin(), now.end(),
                      std::back_inserter(freed));
  obstructedList_ = std::move(now);
  if (newlyObstructed.empty() && freed.empty()) {
    return;
  }
  noteChange();
  expansionSuspended_ = false;
  for (Id x : newlyObstructed) {
    nodes_[x].obstructed = true;
  }
  for (Id x : freed) {
    nodes_[x].obstructed = false;
  }
  for (Id x : newlyObstructed) {  // block: c(x) = inf, and the subtree follows
    if (!nodes_[x].blocked) {
      setBlocked(x, true);
      recalculateChildrenCost(x);
    }
  }
  for (Id x : freed) {  // unblock: eq. (2), c(x) = c(parent) + Cost(parent, x)
    Node& node = nodes_[x];
    if (x == root_) {
      node.cost = 0.0;
    } else if (node.parent != kNone && std::isfinite(nodes_[static_cast<Id>(node.parent)].cost)) {
      node.cost = nodes_[static_cast<Id>(node.parent)].cost + edge(static_cast<Id>(node.parent), x);
    } else {
      continue;  // still below a blocked node: Q_o, Q_r or an ancestor will repair it
    }
    setBlocked(x, false);
    recalculateChildrenCost(x);
  }
}

void RtFmt::setBlocked(Id x, bool blocked) {
  Node& node = nodes_[x];
  if (blocked) {
    node.cost = kInf;
    if (!node.blocked) {
      blockedList_.push_back(x);
    }
  }
  if (blocked != node.blocked) {
    blocked ? ++blockedCount_ : --blockedCount_;
  }
  node.blocked = blocked;
}

void RtFmt::recalculateChildrenCost(Id x) {
  // Breadth-first over the subtree; obstructed nodes keep their infinite cost, and their
  // subtrees are not entered (rt-fmt.md 3.8). The paper demands this recursive update.
  std::deque<Id> queue{x};
  while (!queue.empty()) {
    const Id n = queue.front();
    queue.pop_front();
    for (Id c : nodes_[n].children) {
      Node& child = nodes_[c];
      if (child.obstructed) {
        continue;
      }
      child.cost = nodes_[n].cost + edge(n, c);  // inf + d = inf
      setBlocked(c, !std::isfinite(child.cost));
      ++counters_.nodeUpdates;
      queue.push_back(c);
    }
  }
}

void RtFmt::recomputeAllCosts() {
  Node& root = nodes_[root_];
  root.cost = root.obstructed ? kInf : 0.0;
  setBlocked(root_, root.obstructed);
  std::deque<Id> queue{root_};
  while (!queue.empty()) {
    const Id n = queue.front();
    queue.pop_front();
    for (Id c : nodes_[n].children) {
      Node& child = nodes_[c];
      child.cost = child.obstructed ? kInf : nodes_[n].cost + edge(n, c);
      setBlocked(c, !std::isfinite(child.cost));
      ++counters_.nodeUpdates;
      queue.push_back(c);
    }
  }
}

// ---------------------------------------------------------------------------------------
// One iteration (Algorithm 1, lines 8-11)

IterationResult RtFmt::iterate() {
  ++counters_.iterations;
  if (params_.innerOrder == InnerOrder::kObstaclesExpandRoot) {
    rewireFromObstacles();
    expandFmt();
  } else {
    expandFmt();
    rewireFromObstacles();
  }
  rewireFromRoot();
  return IterationResult::kWorked;
}

// ExpandFMT (Algorithm 2) as the authors' code runs it: refill and process in one call, one
// x per call, z closed in the call that empties X_near (rt-fmt.md 3.6).
void RtFmt::expandFmt() {
  if (finished_ || expansionSuspended_) {
    return;
  }
  if (xNear_.empty() && z_ != kNone) {  // X_near <- Near(z, V_unv)
    for (Id x : near(static_cast<Id>(z_))) {
      if (nodes_[x].state == State::kUnvisited) {
        xNear_.push_back(x);
      }
    }
  }
  if (!xNear_.empty()) {
    const Id x = xNear_.back();  // PopLast
    xNear_.pop_back();
    if (nodes_[x].state == State::kUnvisited) {
      // y_min <- argmin over Near(x, V_open) of c(y) + Cost(y, x); ties go to the last.
      const std::vector<Id>& candidates = near(x);
      std::int32_t yMin = kNone;
      std::size_t yIndex = 0;
      double best = kInf;
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        const Id y = candidates[i];
        if (nodes_[y].state != State::kOpen) {
          continue;
        }
        const double c = nodes_[y].cost + edge(x, y);
        if (yMin == kNone || c <= best) {
          best = c;
          yMin = static_cast<std::int32_t>(y);
          yIndex = i;
        }
      }
      // CollisionFree(y_min, x) and c(y_min) < inf (the dynamic-obstacle test).
      if (yMin != kNone && std::isfinite(nodes_[static_cast<Id>(yMin)].cost) &&
          edgeFree(x, yIndex)) {
        connect(x, static_cast<Id>(yMin));
      }
    }
  }
  if (xNear_.empty() && z_ != kNone) {
    closeZ();
  }
  if (z_ == kNone) {
    if (!toOpen_.empty()) {
      reopen();
    } else if (!nodes_[goal_].inTree) {
      finished_ = true;
    }
  }
}

void RtFmt::connect(Id x, Id parent) {
  Node& node = nodes_[x];
  node.parent = static_cast<std::int32_t>(parent);
  nodes_[parent].children.push_back(x);
  node.cost = nodes_[parent].cost + edge(parent, x);
  node.inTree = true;
  node.state = State::kUndefined;  // V_open,new
  node.addedInContext = contextCount_;
  openNew_.push_back(x);
  ++treeSize_;
  noteChange();
  // A new leaf below them makes the ancestors worth a new greedy descent (rt-fmt.md 3.12).
  for (std::int32_t a = static_cast<std::int32_t>(parent); a != kNone;
       a = nodes_[static_cast<Id>(a)].parent) {
    nodes_[static_cast<Id>(a)].checkedPath = false;
  }
}

void RtFmt::closeZ() {
  // Close(z): V_open <- (V_open ∪ V_open,new) \ {z}; V_closed <- V_closed ∪ {z}.
  const auto z = static_cast<Id>(z_);
  for (Id x : openNew_) {
    nodes_[x].state = State::kOpen;
    open_.push_back(x);
  }
  openNew_.clear();
  open_.erase(std::find(open_.begin(), open_.end(), z));
  nodes_[z].state = State::kClosed;
  // Record z for reopening when it still has an unvisited neighbour with a free edge.
  const bool mayRecord = params_.reopenRule == ReopenRule::kAnyUnvisited || blockedCount() > 0;
  if (mayRecord) {
    const std::vector<Id>& list = near(z);
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (nodes_[list[i]].state == State::kUnvisited && edgeFree(z, i)) {
        toOpen_.push_back(z);
        break;
      }
    }
  }
  selectZ();
}

void RtFmt::selectZ() {
  // z <- argmin over V_open of c: a linear scan, the first minimum wins (strict <).
  z_ = kNone;
  double best = kInf;
  for (Id y : open_) {
    if (z_ == kNone || nodes_[y].cost < best) {
      z_ = static_cast<std::int32_t>(y);
      best = nodes_[y].cost;
    }
  }
}

void RtFmt::reopen() {
  ++reopenPasses_;
  // The guard (a deviation from the authors' code): a reopen pass after which nothing at all
  // changed repeats the previous pass exactly, so K of them in a row is an endless cycle.
  fruitlessReopens_ = version_ == versionAtLastReopen_ ? fruitlessReopens_ + 1 : 0;
  versionAtLastReopen_ = version_;
  if (params_.reopenGuardPasses > 0 && fruitlessReopens_ >= params_.reopenGuardPasses) {
    if (!nodes_[goal_].inTree) {
      finished_ = true;
      failureReason_ =
          fmt::format("reopen cycle: {} reopen passes changed nothing", fruitlessReopens_);
    } else {
      expansionSuspended_ = true;  // harmless once the goal is in the tree: stop wasting time
    }
    return;
  }
  for (Id n : toOpen_) {  // Open(V_toOpen)
    if (nodes_[n].state == State::kClosed) {
      nodes_[n].state = State::kOpen;
      open_.push_back(n);
    }
  }
  toOpen_.clear();
  selectZ();
}

// ---------------------------------------------------------------------------------------
// RewireFromObstacles (Algorithm 3) as the authors' code runs it (rt-fmt.md 3.9)

void RtFmt::rewireFromObstacles() {
  if (qObstacles_.empty()) {  // Q_o <- N_b; the refill call does nothing else
    std::vector<Id> still;    // the blocked ones, once each, in blocking order
    ++refillStamp_;
    for (Id x : blockedList_) {
      if (nodes_[x].blocked && refilled_[x] != refillStamp_) {
        refilled_[x] = refillStamp_;
        still.push_back(x);
      }
    }
    blockedList_ = still;
    qObstacles_.assign(still.begin(), still.end());
    return;
  }
  const Id xb = qObstacles_.front();
  qObstacles_.pop_front();
  Node& node = nodes_[xb];
  if (node.obstructed || node.parent == kNone) {
    return;  // x_b ∈ X_Dobs, or the root: never rewired
  }
  // y_min <- argmin over the collision-free Near(x_b, V_open ∪ V_closed) of c(y) + Cost.
  const std::vector<Id>& candidates = near(xb);
  std::int32_t yMin = kNone;
  double best = kInf;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Id y = candidates[i];
    const State s = nodes_[y].state;
    if (s != State::kOpen && s != State::kClosed) {
      continue;
    }
    const double c = nodes_[y].cost + edge(xb, y);
    if ((yMin == kNone || c <= best) && edgeFree(xb, i)) {
      // A stale (no longer blocked) x_b has finite descendants; never hang it below one.
      if (!node.blocked && isDescendant(y, xb)) {
        continue;
      }
      best = c;
      yMin = static_cast<std::int32_t>(y);
    }
  }
  if (yMin != kNone && std::isfinite(nodes_[static_cast<Id>(yMin)].cost)) {
    reparent(xb, static_cast<Id>(yMin));
  }
}

bool RtFmt::isDescendant(Id candidate, Id ancestor) const {
  for (std::int32_t a = static_cast<std::int32_t>(candidate); a != kNone;
       a = nodes_[static_cast<Id>(a)].parent) {
    if (static_cast<Id>(a) == ancestor) {
      return true;
    }
  }
  return false;
}

void RtFmt::reparent(Id x, Id newParent) {
  Node& node = nodes_[x];
  auto& siblings = nodes_[static_cast<Id>(node.parent)].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), x));
  node.parent = static_cast<std::int32_t>(newParent);
  nodes_[newParent].children.push_back(x);
  node.cost = nodes_[newParent].cost + edge(newParent, x);
  setBlocked(x, !std::isfinite(node.cost));
  ++counters_.nodeUpdates;
  recalculateChildrenCost(x);
  noteChange();
}

// ---------------------------------------------------------------------------------------
// RewireFromRoot: pull style, one node per call, a breadth-first sweep over the tree's
// neighbour graph that restarts at the root (rt-fmt.md 3.10)

void RtFmt::rewireFromRoot() {
  if (qRoot_.empty()) {
    qRoot_.push_back(root_);
    ++sweep_;  // clears the visited set in O(1)
  }
  const Id xc = qRoot_.front();
  qRoot_.pop_front();
  const std::vector<Id>& candidates = near(xc);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Id y = candidates[i];
    const State s = nodes_[y].state;
    if (s != State::kOpen && s != State::kClosed) {
      continue;
    }
    const double cNew = nodes_[y].cost + edge(xc, y);
    if (cNew < nodes_[xc].cost && !nodes_[xc].obstructed && xc != root_ && edgeFree(xc, i)) {
      reparent(xc, y);
    }
    if (visitedSweep_[y] != sweep_) {
      visitedSweep_[y] = sweep_;
      qRoot_.push_back(y);
    }
  }
}

// ---------------------------------------------------------------------------------------
// GeneratePath and UpdateRoot

std::vector<RtFmt::Id> RtFmt::pathToRoot(Id node) const {
  std::vector<Id> path;
  for (std::int32_t n = static_cast<std::int32_t>(node); n != kNone;
       n = nodes_[static_cast<Id>(n)].parent) {
    path.push_back(static_cast<Id>(n));
    if (path.size() > nodes_.size()) {
      break;  // a cycle; checkInvariants reports it
    }
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<RtFmt::Id> RtFmt::greedyDescent() {
  std::vector<Id> path{root_};
  Id n = root_;
  for (;;) {
    std::int32_t next = kNone;
    double bestScore = kInf;
    for (Id c : nodes_[n].children) {
      const Node& child = nodes_[c];
      const double score = child.cost + (child.position - goalPosition_).norm();
      if (!child.checkedPath && score < bestScore) {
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
  nodes_[n].checkedPath = true;
  return path;
}

std::vector<RtFmt::Id> RtFmt::argminCostToGo() const {
  // Eq. (4): a scan of the whole tree, once per tick (the paper's definition).
  std::int32_t best = static_cast<std::int32_t>(root_);
  double bestScore = kInf;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    if (!node.inTree) {
      continue;
    }
    const double score = node.cost + (node.position - goalPosition_).norm();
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
  const bool global = nodes_[goal_].inTree;
  bool reachesGoal = global;
  if (global) {
    path_ = pathToRoot(goal_);
    if (params_.blockedPath == BlockedPath::kStop) {
      const auto firstBlocked =
          std::find_if(path_.begin() + 1, path_.end(), [&](Id n) { return nodes_[n].blocked; });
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
      valid = nodes_[path_[i]].parent == static_cast<std::int32_t>(path_[i - 1]);
    }
    const std::vector<Id> candidate = greedyDescent();
    const auto goalDistance = [&](Id n) { return (nodes_[n].position - goalPosition_).norm(); };
    if (!valid || goalDistance(candidate.back()) < goalDistance(path_.back())) {
      path_ = candidate;
    }
  }
  // The goal joining the tree completes RT-FMT's planning (the authors' drivers start the
  // robot of Experiment 1 then); a global path cut before a blocked node is a local one.
  plan_.status = reachesGoal ? PlanStatus::kSolved : PlanStatus::kLocalPath;
  plan_.waypoints.clear();
  plan_.cost = 0.0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    plan_.waypoints.push_back(nodes_[path_[i]].position);
    if (i > 0) {
      plan_.cost += edge(path_[i - 1], path_[i]);
    }
  }
}

void RtFmt::handOverRoot(const Vec2& robot) {
  // UpdateRoot: within r_robot of the root, the next path node becomes the root (3.13).
  if (path_.size() < 2 || (robot - nodes_[path_[0]].position).norm() >= problem_.robotRadius) {
    return;
  }
  const Id candidate = path_[1];
  if (static_cast<std::int32_t>(candidate) == lastRootCandidate_) {
    return;
  }
  lastRootCandidate_ = static_cast<std::int32_t>(candidate);
  setRoot(candidate);
  path_.clear();
}

void RtFmt::setRoot(Id node) {
  Node& next = nodes_[node];
  if (!next.inTree || next.parent != static_cast<std::int32_t>(root_)) {
    return;
  }
  Node& old = nodes_[root_];
  old.children.erase(std::find(old.children.begin(), old.children.end(), node));
  old.parent = static_cast<std::int32_t>(node);
  next.parent = kNone;
  next.children.push_back(root_);
  root_ = node;
  // Every cost-to-come changes with the root: the authors' code recomputes them all at once,
  // O(|T|) per root change (measured by bench rt_fmt tick benchmarks).
  recomputeAllCosts();
  qRoot_.clear();
  ++sweep_;
  noteChange();
}

// ---------------------------------------------------------------------------------------
// Views and checks

std::vector<std::pair<std::string, std::string>> RtFmt::resolvedSettings() const {
  const RtFmtParams& p = params_;
  return {
      {"radius_log", std::string(enumName(kRadiusLogNames, p.radiusLog))},
      {"free_measure", std::string(enumName(kFreeMeasureEstimateNames, p.freeMeasure))},
      {"inner_order", std::string(enumName(kInnerOrderNames, p.innerOrder))},
      {"local_path", std::string(enumName(kLocalPathNames, p.localPath))},
      {"blocked_path", std::string(enumName(kBlockedPathNames, p.blockedPath))},
      {"reopen_rule", std::string(enumName(kReopenRuleNames, p.reopenRule))},
      {"r_n", fmt::format("{:.6g}", radius_)},
      {"free_measure_m2", fmt::format("{:.6g}", freeMeasure_)},
  };
}

double RtFmt::costNear(const Vec2& p) const {
  const auto nearest = index_->nearest(p);
  return nearest ? nodes_[nearest->id].cost : kInf;
}

TreeSnapshot RtFmt::tree() const {
  TreeSnapshot snapshot;
  std::vector<std::int32_t> remap(nodes_.size(), TreeSnapshot::kNoParent);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].inTree) {
      remap[i] = static_cast<std::int32_t>(snapshot.positions.size());
      snapshot.positions.push_back(nodes_[i].position);
      snapshot.costs.push_back(nodes_[i].cost);
    }
  }
  for (const Node& node : nodes_) {
    if (node.inTree) {
      snapshot.parents.push_back(node.parent == kNone
                                     ? TreeSnapshot::kNoParent
                                     : remap[static_cast<std::size_t>(node.parent)]);
    }
  }
  snapshot.root = remap[root_];
  return snapshot;
}

std::vector<std::string> RtFmt::checkInvariants() const {
  std::vector<std::string> errors;
  const auto fail = [&](std::string message) {
    if (errors.size() < 20) {
      errors.push_back(std::move(message));
    }
  };
  if (nodes_[root_].parent != kNone || !nodes_[root_].inTree) {
    fail(fmt::format("root {} has a parent or is not in the tree", root_));
  }
  std::size_t inTree = 0;
  std::vector<std::int8_t> belowObstructed(nodes_.size(), -1);  // memo: -1 unknown
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    if (!node.inTree) {
      continue;
    }
    ++inTree;
    // No cycles: the root is reached within |T| steps.
    std::size_t steps = 0;
    std::int32_t a = static_cast<std::int32_t>(i);
    bool obstructedAncestor = false;
    while (a != kNone && steps <= nodes_.size()) {
      obstructedAncestor = obstructedAncestor || nodes_[static_cast<Id>(a)].obstructed;
      a = nodes_[static_cast<Id>(a)].parent;
      ++steps;
    }
    if (a != kNone) {
      fail(fmt::format("node {} is on a cycle", i));
      continue;
    }
    belowObstructed[i] = obstructedAncestor ? 1 : 0;
    if (node.blocked != !std::isfinite(node.cost)) {
      fail(fmt::format("node {}: blocked flag {} but cost {}", i, node.blocked, node.cost));
    }
    if (node.blocked != obstructedAncestor) {
      fail(fmt::format("node {}: blocked {} but obstructed-or-below-obstructed {}", i, node.blocked,
                       obstructedAncestor));
    }
    if (node.parent == kNone) {
      if (i != root_) {
        fail(fmt::format("node {} is in the tree without a parent", i));
      } else if (!node.obstructed && node.cost != 0.0) {
        fail(fmt::format("root cost {} instead of 0", node.cost));
      }
      continue;
    }
    const auto p = static_cast<Id>(node.parent);
    const Node& parent = nodes_[p];
    if (!parent.inTree) {
      fail(fmt::format("node {} hangs below {}, which is not in the tree", i, p));
    }
    if (std::find(parent.children.begin(), parent.children.end(), i) == parent.children.end()) {
      fail(fmt::format("node {} is missing from the children of {}", i, p));
    }
    if (std::isfinite(node.cost)) {
      const double expected = parent.cost + edge(p, static_cast<Id>(i));
      if (std::abs(node.cost - expected) > 1e-9 * std::max(1.0, expected)) {
        fail(fmt::format("node {}: cost {} but parent cost + edge = {}", i, node.cost, expected));
      }
    }
    if (!problem_.world->isSegmentFree(parent.position, node.position, problem_.robotRadius)) {
      fail(fmt::format("tree edge {} -> {} collides with a static obstacle", p, i));
    }
  }
  const auto blocked = static_cast<std::size_t>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const Node& n) { return n.blocked; }));
  if (blocked != blockedCount_) {
    fail(fmt::format("{} nodes are blocked but the count says {}", blocked, blockedCount_));
  }
  if (inTree != treeSize_) {
    fail(fmt::format("tree size {} but {} nodes are in the tree", treeSize_, inTree));
  }
  // Obstructed = tree nodes within r_b of a sensed obstacle centre (nodes connected since the
  // last UpdateContext are only checked at the next one, as in the authors' code).
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    if (!node.inTree || node.addedInContext == contextCount_) {
      continue;
    }
    bool within = false;
    for (const Vec2& c : obstacleCenters_) {
      within = within || (node.position - c).norm() < params_.blockingRadius;
    }
    if (within != node.obstructed) {
      fail(fmt::format("node {}: obstructed {} but within r_b of an obstacle {}", i,
                       node.obstructed, within));
    }
  }
  if (!path_.empty() && path_.front() != root_) {
    fail(fmt::format("the path starts at {}, not at the root {}", path_.front(), root_));
  }
  return errors;
}

}  // namespace rtplan::planners
