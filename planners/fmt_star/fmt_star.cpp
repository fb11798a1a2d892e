#include "fmt_star/fmt_star.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/sampling.hpp"

namespace rtplan::planners {

ParamSchema FmtStarParams::schema() {
  ParamSchema schema;
  schema.addReal("gamma_s", 1.1, 0.1, 50.0, "radius multiplier gamma_s of eq. (1)")
      .addChoice("radius_log", "ln", {"ln", "log10"},
                 "logarithm in eq. (1): ln (PRM*/FMT* analysis) or log10 (RT-FMT authors' code)")
      .addChoice("free_measure", "wald_upper", {"wald_upper", "point"},
                 "mu(X_free) estimate from rejection sampling: 95% Wald upper bound or point")
      .addBool("cache_collision_checks", true, "remember failed y_min -> x checks (OMPL cache_cc)")
      .addInt("max_trials_per_sample", 1000, 1, 1000000,
              "rejection-sampling cap: give up after n * this many candidates");
  return schema;
}

FmtStarParams FmtStarParams::fromParamSet(const ParamSet& set) {
  FmtStarParams p;
  p.gammaS = set.real("gamma_s");
  p.radiusLog = parseRadiusLog(set.choice("radius_log"));
  p.freeMeasure = parseFreeMeasureEstimate(set.choice("free_measure"));
  p.cacheCollisionChecks = set.flag("cache_collision_checks");
  p.maxTrialsPerSample = set.integer("max_trials_per_sample");
  return p;
}

PlannerEntry FmtStar::entry() {
  PlannerEntry e;
  e.name = kName;
  e.summary = "FMT* (Janson et al. 2015): batch lazy fast marching tree, one x per iteration";
  e.realTime = false;
  e.schema = FmtStarParams::schema();
  e.factory = [](const PlanningProblem& problem, const ParamSet& set, Rng rng) {
    return std::make_unique<FmtStar>(problem, FmtStarParams::fromParamSet(set), std::move(rng));
  };
  return e;
}

FmtStar::FmtStar(const PlanningProblem& problem, const FmtStarParams& params, Rng rng)
    : problem_(problem), params_(params), index_(makeKdTreeIndex()) {
  // V <- {x_init} ∪ SampleFree(n) ∪ {x_goal}; ids: samples in draw order, then start, goal.
  const auto maxTrials = static_cast<std::uint64_t>(problem.samples) *
                         static_cast<std::uint64_t>(params.maxTrialsPerSample);
  FreeSamples samples =
      sampleFree(*problem.world, problem.robotRadius, problem.samples, maxTrials, rng);
  freeMeasure_ = estimateFreeMeasure(samples.trials, samples.points.size(),
                                     problem.world->bounds().area(), params.freeMeasure);
  radius_ = prmStarRadius(samples.points.size(), freeMeasure_, params.gammaS, params.radiusLog);
  positions_ = std::move(samples.points);
  start_ = static_cast<Id>(positions_.size());
  positions_.push_back(problem.start);
  goal_ = static_cast<Id>(positions_.size());
  positions_.push_back(problem.goal);
  index_->build(positions_);

  const std::size_t n = positions_.size();
  state_.assign(n, State::kUnvisited);
  cost_.assign(n, std::numeric_limits<double>::infinity());
  parent_.assign(n, TreeSnapshot::kNoParent);
  neighbors_.resize(n);
  neighborsKnown_.assign(n, false);
  state_[start_] = State::kOpen;
  cost_[start_] = 0.0;
  z_ = start_;
  if (!samples.complete) {
    plan_.failed = true;
    plan_.failureReason = fmt::format("drew only {} free samples of {} in {} trials",
                                      positions_.size() - 2, problem.samples, samples.trials);
  }
}

void FmtStar::updateContext(const PlannerContext& /*context*/) {
  // A batch planner for static worlds: dynamic obstacles are not its business.
}

const std::vector<FmtStar::Id>& FmtStar::near(Id node) {
  if (!neighborsKnown_[node]) {
    std::vector<NeighborIndex::Neighbor> found;
    index_->withinRadius(positions_[node], radius_, found);
    ++counters_.neighborQueries;
    auto& list = neighbors_[node];
    for (const auto& neighbor : found) {
      if (neighbor.id != node) {
        list.push_back(neighbor.id);
      }
    }
    neighborsKnown_[node] = true;
  }
  return neighbors_[node];
}

bool FmtStar::collisionFree(Id from, Id to) {
  const std::uint64_t key = (std::uint64_t{from} << 32U) | to;
  if (params_.cacheCollisionChecks && failedEdges_.count(key) != 0) {
    return false;
  }
  ++counters_.collisionChecks;
  const bool free =
      problem_.world->isSegmentFree(positions_[from], positions_[to], problem_.robotRadius);
  if (!free && params_.cacheCollisionChecks) {
    failedEdges_.insert(key);
  }
  return free;
}

IterationResult FmtStar::iterate() {
  if (plan_.complete || plan_.failed) {
    return IterationResult::kIdle;
  }
  ++counters_.iterations;
  if (!zLoaded_) {  // X_near <- Near(z) ∩ V_unv
    xNear_.clear();
    for (Id x : near(z_)) {
      if (state_[x] == State::kUnvisited) {
        xNear_.push_back(x);
      }
    }
    zLoaded_ = true;
  }
  if (!xNear_.empty()) {
    const Id x = xNear_.back();
    xNear_.pop_back();
    expand(x);
  } else {
    closeZ();
  }
  return IterationResult::kWorked;
}

void FmtStar::expand(Id x) {
  if (state_[x] != State::kUnvisited) {
    return;
  }
  // y_min <- argmin over Near(x) ∩ V_open of c(y) + ||y - x||, obstacles ignored (lazy).
  double best = std::numeric_limits<double>::infinity();
  std::int32_t yMin = TreeSnapshot::kNoParent;
  for (Id y : near(x)) {
    if (state_[y] != State::kOpen) {
      continue;
    }
    const double candidate = cost_[y] + (positions_[y] - positions_[x]).norm();
    if (candidate < best) {
      best = candidate;
      yMin = static_cast<std::int32_t>(y);
    }
  }
  if (yMin == TreeSnapshot::kNoParent || !collisionFree(static_cast<Id>(yMin), x)) {
    return;  // x stays unvisited and may be reached from a later z
  }
  parent_[x] = yMin;
  cost_[x] = best;
  state_[x] = State::kOpenNew;
  openNew_.push_back(x);
  ++treeSize_;
}

void FmtStar::closeZ() {
  // V_open <- (V_open ∪ V_open,new) \ {z};  V_closed <- V_closed ∪ {z}
  for (Id x : openNew_) {
    state_[x] = State::kOpen;
    open_.push({cost_[x], x});
  }
  openNew_.clear();
  state_[z_] = State::kClosed;
  zLoaded_ = false;
  while (!open_.empty() && state_[open_.top().id] != State::kOpen) {
    open_.pop();
  }
  if (open_.empty()) {
    plan_.failed = true;
    plan_.failureReason = "V_open is empty: the goal is not reachable with these samples";
    return;
  }
  z_ = open_.top().id;
  open_.pop();
  if (z_ == goal_) {  // z is in the goal region: done
    plan_.complete = true;
    plan_.reachesGoal = true;
    follower_.setPath(rootToNode(positions_, parent_, goal_));
  }
}

const Plan& FmtStar::plan() {
  if (plan_.complete) {
    plan_.waypoints = follower_.remaining();
    plan_.cost = follower_.remainingCost();
  }
  return plan_;
}

void FmtStar::handOverRoot(const Vec2& robot) { follower_.handOver(robot, problem_.robotRadius); }

TreeSnapshot FmtStar::tree() const {
  TreeSnapshot snapshot;
  std::vector<std::int32_t> remap(positions_.size(), TreeSnapshot::kNoParent);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (state_[i] != State::kUnvisited) {
      remap[i] = static_cast<std::int32_t>(snapshot.positions.size());
      snapshot.positions.push_back(positions_[i]);
      snapshot.costs.push_back(cost_[i]);
    }
  }
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (state_[i] != State::kUnvisited) {
      const std::int32_t p = parent_[i];
      snapshot.parents.push_back(p == TreeSnapshot::kNoParent ? TreeSnapshot::kNoParent
                                                              : remap[static_cast<std::size_t>(p)]);
    }
  }
  snapshot.root = remap[start_];
  return snapshot;
}

}  // namespace rtplan::planners
