#include "rrt_star/rrt_star.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace rtplan::planners {
namespace {
constexpr double kDimension = 2.0;
constexpr double kSameState = 1e-9;
}  // namespace

ParamSchema RrtStarParams::schema() {
  ParamSchema schema;
  schema.addReal("range", 0.0, 0.0, 1e6, "steering distance [m]; 0 = 0.2 x bounds diagonal")
      .addReal("goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal")
      .addReal("rewire_factor", 1.1, 0.1, 50.0, "multiplier on the r-disc or k-nearest constant")
      .addBool("use_k_nearest", false, "k-nearest neighbourhood instead of the r-disc")
      .addReal("goal_radius", 0.0, 0.0, 1e6,
               "a node this close to the goal reaches it [m]; 0 = the goal state itself");
  return schema;
}

RrtStarParams RrtStarParams::fromParamSet(const ParamSet& set) {
  RrtStarParams p;
  p.range = set.real("range");
  p.goalBias = set.real("goal_bias");
  p.rewireFactor = set.real("rewire_factor");
  p.useKNearest = set.flag("use_k_nearest");
  p.goalRadius = set.real("goal_radius");
  return p;
}

PlannerEntry RrtStar::entry() {
  PlannerEntry e;
  e.name = kName;
  e.summary = "RRT* (Karaman & Frazzoli 2011): one sampling iteration per step, sample budget";
  // Rewiring propagates a cost change through the whole rewired subtree: not bounded.
  e.capabilities.boundedIteration = false;
  e.schema = RrtStarParams::schema();
  e.factory = [](const PlanningProblem& problem, const ParamSet& set, Rng rng) {
    return std::make_unique<RrtStar>(problem, RrtStarParams::fromParamSet(set), rng);
  };
  return e;
}

RrtStar::RrtStar(const PlanningProblem& problem, const RrtStarParams& params, Rng rng)
    : BatchPlanner(problem.robotRadius),
      problem_(problem),
      params_(params),
      rng_(rng),
      index_(makeKdTreeIndex()) {
  const Box& bounds = problem.world->bounds();
  range_ = params.range > 0.0 ? params.range : 0.2 * bounds.size().norm();
  // OMPL's lower bounds on the constants, with mu = the measure of the whole space.
  gammaRrt_ = params.rewireFactor *
              std::pow(2.0 * (1.0 + 1.0 / kDimension) * bounds.area() / kPi, 1.0 / kDimension);
  kRrt_ = params.rewireFactor * std::pow(2.0, kDimension + 1.0) * std::exp(1.0) *
          (1.0 + 1.0 / kDimension);
  addNode(problem.start, 0, 0.0);
  parent_[0] = TreeSnapshot::kNoParent;
}

RrtStar::Id RrtStar::addNode(const Vec2& x, Id parent, double cost) {
  const Id id = index_->add(x);
  positions_.push_back(x);
  parent_.push_back(static_cast<std::int32_t>(parent));
  cost_.push_back(cost);
  children_.addNode();
  if (id != 0) {
    children_.append(parent, id);
  }
  const double goalDistance = (x - problem_.goal).norm();
  if (goalDistance <= std::max(params_.goalRadius, kSameState)) {
    goalNodes_.push_back(id);
  }
  return id;
}

void RrtStar::nearSet(const Vec2& x, std::vector<NeighborIndex::Neighbor>& out) const {
  const auto n = static_cast<double>(positions_.size() + 1);
  if (params_.useKNearest) {
    const auto k = static_cast<std::size_t>(std::ceil(kRrt_ * std::log(n)));
    index_->nearestK(x, k, out);
  } else {
    const double r = std::min(range_, gammaRrt_ * std::pow(std::log(n) / n, 1.0 / kDimension));
    index_->withinRadius(x, r, out);
  }
}

bool RrtStar::collisionFree(const Vec2& a, const Vec2& b) {
  ++counters_.collisionChecks;
  return problem_.world->isSegmentFree(a, b, problem_.robotRadius);
}

void RrtStar::reparent(Id node, Id newParent, double newCost) {
  children_.remove(static_cast<Id>(parent_[node]), node);
  parent_[node] = static_cast<std::int32_t>(newParent);
  children_.append(newParent, node);
  // Propagate the cost change to the subtree (an explicit stack: trees can be deep).
  const double delta = newCost - cost_[node];
  std::vector<Id>& stack = stackScratch_;
  stack.assign(1, node);
  while (!stack.empty()) {
    const Id n = stack.back();
    stack.pop_back();
    cost_[n] += delta;
    ++counters_.nodeUpdates;
    for (const Id c : children_.of(n)) {
      stack.push_back(c);
    }
  }
}

IterationResult RrtStar::iterate() {
  const IterationResult result = sampleOnce();
  finishWhenBudgetSpent();
  return result;
}

IterationResult RrtStar::sampleOnce() {
  if (finished()) {
    return IterationResult::kIdle;
  }
  ++attempts_;
  ++counters_.iterations;
  const Box& bounds = problem_.world->bounds();
  Vec2 sample = problem_.goal;
  if (!(rng_.uniform01() < params_.goalBias)) {
    // One draw per statement: a call's arguments are evaluated in an unspecified order (GCC
    // draws the second first, clang the first), and a trial must be the same with every
    // compiler. y before x is the order of every record made so far (GCC builds).
    const double y = rng_.uniform(bounds.min.y(), bounds.max.y());
    sample = Vec2(rng_.uniform(bounds.min.x(), bounds.max.x()), y);
  }
  const auto nearest = index_->nearest(sample);
  ++counters_.neighborQueries;
  const Vec2& from = positions_[nearest->id];
  const double distance = nearest->distance;
  if (distance < kSameState) {
    return IterationResult::kWorked;  // the sample is already a node
  }
  const Vec2 x = distance > range_ ? Vec2(from + (sample - from) * (range_ / distance)) : sample;
  if (!problem_.world->isDiscFree(x, problem_.robotRadius) || !collisionFree(from, x)) {
    return IterationResult::kWorked;
  }

  // Choose parent: the cheapest neighbour with a free edge, starting from x_nearest.
  std::vector<NeighborIndex::Neighbor>& near = nearScratch_;
  nearSet(x, near);
  ++counters_.neighborQueries;
  Id parent = nearest->id;
  double best = cost_[parent] + (x - from).norm();
  for (const auto& y : near) {
    const double candidate = cost_[y.id] + y.distance;
    if (y.id != nearest->id && candidate < best && collisionFree(positions_[y.id], x)) {
      parent = y.id;
      best = candidate;
    }
  }
  const Id xId = addNode(x, parent, best);

  // Rewire: route each neighbour through x when that is cheaper and the edge is free.
  for (const auto& y : near) {
    if (y.id == parent) {
      continue;
    }
    const double through = best + y.distance;
    if (through < cost_[y.id] && collisionFree(x, positions_[y.id])) {
      reparent(y.id, xId, through);
    }
  }
  return IterationResult::kWorked;
}

std::int32_t RrtStar::bestGoalNode() const {
  std::int32_t best = TreeSnapshot::kNoParent;
  for (Id g : goalNodes_) {
    if (best == TreeSnapshot::kNoParent || cost_[g] < cost_[static_cast<std::size_t>(best)]) {
      best = static_cast<std::int32_t>(g);
    }
  }
  return best;
}

void RrtStar::finishWhenBudgetSpent() {
  if (finished() || attempts_ < problem_.samples) {
    return;
  }
  // The budget is spent: freeze the best path found, or fail.
  const std::int32_t goal = bestGoalNode();
  if (goal == TreeSnapshot::kNoParent) {
    fail("sample budget spent without reaching the goal");
  } else {
    solve(planner_kit::rootToNode(positions_, parent_, static_cast<std::size_t>(goal)));
  }
}

std::vector<std::string> RrtStar::checkInvariants() const {
  std::vector<std::string> errors = checkTreeSnapshot(tree());
  std::size_t links = 0;
  for (Id i = 0; i < children_.size(); ++i) {
    for (Id child : children_.of(i)) {
      ++links;
      if (parent_[child] != static_cast<std::int32_t>(i) && errors.size() < 5) {
        errors.push_back(
            fmt::format("node {} lists child {} whose parent is {}", i, child, parent_[child]));
      }
    }
  }
  if (links + 1 != positions_.size() && errors.size() < 5) {
    errors.push_back(fmt::format("{} child links for {} nodes", links, positions_.size()));
  }
  return errors;
}

void RrtStar::observeTree(std::vector<ObservedNode>& out) const {
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    out.push_back({static_cast<std::uint32_t>(i), positions_[i], parent_[i], false});
  }
}

TreeSnapshot RrtStar::tree() const {
  TreeSnapshot snapshot;
  snapshot.positions = positions_;
  snapshot.parents = parent_;
  snapshot.costs = cost_;
  snapshot.root = 0;
  return snapshot;
}

}  // namespace rtplan::planners
