#include "fmt_star/fmt_star.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

#include "rtplan/planner_kit/sampling.hpp"

namespace rtplan::planners {
ParamSchema FmtStarParams::schema() {
  ParamSchema schema;
  schema.addReal("gamma_s", 1.1, 0.1, 50.0, "radius multiplier gamma_s of eq. (1)")
      .addEnum("radius_log", kRadiusLogNames, RadiusLog::kNatural,
               "logarithm in eq. (1): ln (PRM*/FMT* analysis) or log10 (RT-FMT authors' code)")
      .addEnum("free_measure", kFreeMeasureEstimateNames, FreeMeasureEstimate::kWaldUpper,
               "mu(X_free) estimate from rejection sampling: 95% Wald upper bound or point")
      .addBool("cache_collision_checks", true, "remember failed y_min -> x checks (OMPL cache_cc)")
      .addInt("max_trials_per_sample", 1000, 1, 1000000,
              "rejection-sampling cap: give up after n * this many candidates");
  return schema;
}

FmtStarParams FmtStarParams::fromParamSet(const ParamSet& set) {
  FmtStarParams p;
  p.gammaS = set.real("gamma_s");
  p.radiusLog = set.enumeration("radius_log", kRadiusLogNames);
  p.freeMeasure = set.enumeration("free_measure", kFreeMeasureEstimateNames);
  p.cacheCollisionChecks = set.flag("cache_collision_checks");
  p.maxTrialsPerSample = set.integer("max_trials_per_sample");
  return p;
}

PlannerEntry FmtStar::entry() {
  PlannerEntry e;
  e.name = kName;
  e.summary = "FMT* (Janson et al. 2015): batch lazy fast marching tree, one x per iteration";
  e.capabilities.boundedIteration = true;  // one cached query and at most one check
  e.schema = FmtStarParams::schema();
  e.factory = [](const PlanningProblem& problem, const ParamSet& set, Rng rng) {
    return std::make_unique<FmtStar>(problem, FmtStarParams::fromParamSet(set), rng);
  };
  return e;
}

FmtStar::FmtStar(const PlanningProblem& problem, const FmtStarParams& params, Rng rng)
    : BatchPlanner(problem.robotRadius), problem_(problem), params_(params) {
  // V <- {x_init} ∪ SampleFree(n) ∪ {x_goal}; ids: samples in draw order, then start, goal.
  const auto maxTrials = static_cast<std::uint64_t>(problem.samples) *
                         static_cast<std::uint64_t>(params.maxTrialsPerSample);
  planner_kit::FreeSamples samples =
      planner_kit::sampleFree(*problem.world, problem.robotRadius, problem.samples, maxTrials, rng);
  freeMeasure_ =
      freeMeasureOf(*problem.world, samples.trials, samples.points.size(), params.freeMeasure);
  radius_ = prmStarRadius(samples.points.size(), freeMeasure_, params.gammaS, params.radiusLog);
  std::vector<Vec2> drawn = std::move(samples.points);
  const auto startDrawId = static_cast<Id>(drawn.size());
  drawn.push_back(problem.start);
  drawn.push_back(problem.goal);
  // Cells of r_n / 2: a query scans about 5 x 5 cells, 2 x the disc's area (r_n cells: 3 x 3,
  // 2.9 x); rows of cells are contiguous id ranges.
  grid_.emplace(drawn, radius_ > 0.0 ? 0.5 * radius_ : 1.0);
  const std::size_t n = drawn.size();
  positions_.resize(n);
  drawId_.resize(n);
  for (Id id = 0; id < n; ++id) {
    drawId_[id] = grid_->originalId(id);
    positions_[id] = drawn[drawId_[id]];
  }
  start_ = grid_->cellOrderId(startDrawId);
  goal_ = grid_->cellOrderId(startDrawId + 1);

  state_.assign(n, State::kUnvisited);
  cost_.assign(n, std::numeric_limits<double>::infinity());
  parent_.assign(n, TreeSnapshot::kNoParent);
  neighborStart_.assign(n, 0);
  neighborCount_.assign(n, kUnknown);
  // Room for every node's list at the expected density (pi r_n^2 n / mu(X_free) neighbours)
  // plus a margin, so that the arena rarely reallocates (a copy of everything so far).
  const double expected =
      kPi * radius_ * radius_ * static_cast<double>(n) / std::max(freeMeasure_, 1e-9);
  neighborArena_.reserve(
      static_cast<std::size_t>(std::min(1.3 * expected + 8.0, 4096.0) * static_cast<double>(n)));
  state_[start_] = State::kOpen;
  cost_[start_] = 0.0;
  z_ = start_;
  if (!samples.complete) {
    fail(fmt::format("drew only {} free samples of {} in {} trials", positions_.size() - 2,
                     problem.samples, samples.trials));
  }
}

FmtStar::NeighborRange FmtStar::near(Id node) {
  if (neighborCount_[node] == kUnknown) {
    const std::size_t first = neighborArena_.size();
    grid_->appendWithinRadius(positions_[node], radius_, neighborArena_, node);
    ++counters_.neighborQueries;
    neighborStart_[node] = static_cast<std::uint32_t>(first);
    neighborCount_[node] = static_cast<std::uint32_t>(neighborArena_.size() - first);
  }
  const Id* base = neighborArena_.data() + neighborStart_[node];
  return {base, base + neighborCount_[node]};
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
  if (finished()) {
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
    // Ties go to the lower draw-order id, as a scan in draw order would give.
    if (candidate < best || (candidate == best && yMin != TreeSnapshot::kNoParent &&
                             drawId_[y] < drawId_[static_cast<std::size_t>(yMin)])) {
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
    open_.push({cost_[x], drawId_[x], x});
  }
  openNew_.clear();
  state_[z_] = State::kClosed;
  zLoaded_ = false;
  while (!open_.empty() && state_[open_.top().id] != State::kOpen) {
    open_.pop();
  }
  if (open_.empty()) {
    fail("V_open is empty: the goal is not reachable with these samples");
    return;
  }
  z_ = open_.top().id;
  open_.pop();
  if (z_ == goal_) {  // z is in the goal region: done
    solve(planner_kit::rootToNode(positions_, parent_, goal_));
  }
}

std::vector<std::string> FmtStar::checkInvariants() const {
  std::vector<std::string> errors;
  const auto report = [&](std::string message) {
    if (errors.size() < 5) {
      errors.push_back(std::move(message));
    }
  };
  std::size_t inTree = 0;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const bool visited = state_[i] != State::kUnvisited;
    inTree += visited ? 1 : 0;
    if (!visited) {
      if (std::isfinite(cost_[i]) || parent_[i] != TreeSnapshot::kNoParent) {
        report(fmt::format("unvisited node {} has cost {} and parent {}", i, cost_[i], parent_[i]));
      }
      continue;
    }
    if (i == start_) {
      if (cost_[i] != 0.0 || parent_[i] != TreeSnapshot::kNoParent) {
        report(fmt::format("the start has cost {} and parent {}", cost_[i], parent_[i]));
      }
      continue;
    }
    const std::int32_t p = parent_[i];
    if (p < 0 || state_[static_cast<std::size_t>(p)] == State::kUnvisited) {
      report(fmt::format("tree node {} has parent {} outside the tree", i, p));
      continue;
    }
    // A node joins V_open,new from an open y_min, and y_min closes only after x joined.
    const double expected = cost_[static_cast<std::size_t>(p)] +
                            (positions_[i] - positions_[static_cast<std::size_t>(p)]).norm();
    if (std::abs(cost_[i] - expected) > 1e-9 * (1.0 + expected)) {
      report(fmt::format("node {} costs {}, its parent {} gives {}", i, cost_[i], p, expected));
    }
    if (state_[static_cast<std::size_t>(p)] == State::kOpenNew) {
      report(fmt::format("node {} has a parent {} in V_open,new", i, p));
    }
  }
  if (inTree != treeSize_) {
    report(fmt::format("{} nodes are in the tree but treeSize() says {}", inTree, treeSize_));
  }
  for (Id x : openNew_) {
    if (state_[x] != State::kOpenNew) {
      report(fmt::format("node {} is listed in V_open,new but is not in it", x));
    }
  }
  return errors;
}

void FmtStar::observeTree(std::vector<ObservedNode>& out) const {
  // Every node FMT* has reached (open or closed), by its id; a batch planner blocks nothing.
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (state_[i] != State::kUnvisited) {
      out.push_back({static_cast<std::uint32_t>(i), positions_[i], parent_[i], false});
    }
  }
}

TreeSnapshot FmtStar::tree() const {
  // In draw order, as before the nodes were renumbered in cell order.
  TreeSnapshot snapshot;
  std::vector<std::int32_t> remap(positions_.size(), TreeSnapshot::kNoParent);
  for (Id d = 0; d < positions_.size(); ++d) {
    const Id i = grid_->cellOrderId(d);
    if (state_[i] != State::kUnvisited) {
      remap[i] = static_cast<std::int32_t>(snapshot.positions.size());
      snapshot.positions.push_back(positions_[i]);
      snapshot.costs.push_back(cost_[i]);
    }
  }
  for (Id d = 0; d < positions_.size(); ++d) {
    const Id i = grid_->cellOrderId(d);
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
