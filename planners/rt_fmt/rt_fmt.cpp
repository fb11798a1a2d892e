// RT-FMT: set-up (Algorithm 1, lines 1-5), neighbour lists, one iteration (lines 8-11) and
// the views. The steps themselves live in rt_fmt_expand.cpp, rt_fmt_rewire.cpp,
// rt_fmt_costs.cpp and rt_fmt_path.cpp.
#include "rt_fmt/rt_fmt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include <fmt/format.h>

#include "rtplan/planner_kit/morton_order.hpp"
#include "rtplan/planner_kit/reserve.hpp"
#include "rtplan/planner_kit/sampling.hpp"
#include "rtplan/planner_kit/small_sort.hpp"

using rtplan::planner_kit::FreeSamples;
using rtplan::planner_kit::sampleFree;

namespace rtplan::planners {

PlannerEntry RtFmt::entry() {
  PlannerEntry e;
  e.name = kName;
  e.summary = "RT-FMT (Silveira et al. 2023): real-time FMT* with rewiring, root at the robot";
  e.capabilities.realTime = true;
  e.capabilities.movesBeforeGlobalPath = true;
  e.capabilities.anytime = true;
  e.capabilities.supportsGoalChange = true;
  // Not yet: blocking a node still marks its whole subtree (the order of Q_o depends on it),
  // and the nodes within r_b grow with the sample density (docs/rt-fmt.md, "Bounded work");
  // density_cap bounds the density, and is off in every preset.
  e.capabilities.boundedIteration = false;
  e.schema = RtFmtParams::schema();
  e.factory = [](const PlanningProblem& problem, const ParamSet& set, Rng rng) {
    return std::make_unique<RtFmt>(problem, RtFmtParams::fromParamSet(set), rng);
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

RtFmt::RtFmt(PlanningProblem problem, const RtFmtParams& params, std::vector<Vec2> samples)
    : problem_(std::move(problem)), params_(params), index_(makeKdTreeIndex()) {
  const auto n = static_cast<std::uint64_t>(samples.size());
  setUp(std::move(samples), n, true);
}

void RtFmt::setUp(std::vector<Vec2> samples, std::uint64_t trials, bool complete) {
  robot_ = problem_.start;
  if (!complete) {
    setupFailure_ = fmt::format("drew only {} free samples of {} in {} trials", samples.size(),
                                problem_.samples, trials);
  }
  // mu(X_free) from every sample drawn; the density cap thins the set after that, so that
  // eq. (1) gives r_n for the samples the tree keeps.
  freeMeasure_ = freeMeasureOf(*problem_.world, trials, samples.size(), params_.freeMeasure);
  if (params_.densityCap > 0) {
    const double capDistance =
        params_.densityCapDistance > 0.0 ? params_.densityCapDistance : problem_.robotRadius;
    samples = planner_kit::thinToDensity(samples, capDistance,
                                         static_cast<std::size_t>(params_.densityCap));
  }
  const std::size_t n = samples.size();
  samplesKept_ = n;
  radius_ = params_.radiusOverride > 0.0
                ? params_.radiusOverride
                : prmStarRadius(n, freeMeasure_, params_.gammaS, params_.radiusLog);
  // The authors' ids are the samples in draw order, then the root, then the goal. Here the
  // samples are renumbered along a Morton curve, so that nodes near in space are near in
  // memory; drawId_ keeps the authors' ids for every order that decides a result.
  drawId_.resize(n);
  std::iota(drawId_.begin(), drawId_.end(), Id{0});
  planner_kit::sortAlongMortonCurve(samples, drawId_);
  std::vector<Vec2> renumbered;
  renumbered.reserve(n + 2);
  for (const Id draw : drawId_) {
    renumbered.push_back(samples[draw]);
  }
  samples = std::move(renumbered);
  samples.push_back(problem_.start);
  samples.push_back(problem_.goal);
  drawId_.push_back(static_cast<Id>(n));  // the root and the goal keep their ids
  drawId_.push_back(static_cast<Id>(n + 1));
  nodeOfDraw_.resize(drawId_.size());
  for (Id x = 0; x < drawId_.size(); ++x) {
    nodeOfDraw_[drawId_[x]] = x;
  }
  index_->build(samples);
  blockingGrid_.build(samples, params_.blockingRadius / 2.0, &nodeOfDraw_);  // the same scan order
  nearGrid_.build(samples, radius_ / 2.0, &nodeOfDraw_);  // cells in draw order: see near()
  for (const Vec2& p : samples) {
    addNode(p);
  }
  // Room for every neighbour list: n pi r_n^2 / mu(X_free) entries per node on average (fewer
  // along walls), claimed now rather than grown while the trial runs; at most
  // kReservedNeighborEntries, so that a radius far beyond eq. (1) costs no huge allocation
  // before the first tick (its lists grow as they are computed).
  constexpr double kReservedNeighborEntries = 1 << 26;
  const double perNode =
      std::ceil(static_cast<double>(n) * kPi * radius_ * radius_ / std::max(freeMeasure_, 1e-9));
  const double entries =
      std::min(perNode, static_cast<double>(n) + 1.0) * static_cast<double>(samples.size());
  near_.reserveTouched(samples.size(),
                       static_cast<std::size_t>(std::min(entries, kReservedNeighborEntries)));
  // The buffers that blocking and the rewiring queues fill, claimed and touched now for
  // every node: growing one inside a tick (a large subtree blocked at once) first touched its
  // new pages there, 10-20 page faults of about 9 us each, and made the trial's largest ticks.
  planner_kit::reserveTouched(bfsScratch_, samples.size());
  planner_kit::reserveTouched(blockedList_, samples.size());
  planner_kit::reserveTouched(qObstacles_, samples.size());
  planner_kit::reserveTouched(qRoot_, samples.size());
  root_ = static_cast<Id>(n);
  goal_ = static_cast<Id>(n + 1);
  goalPosition_ = problem_.goal;
  // T <- {x_s}; V_open <- {x_s}; z <- x_s (Algorithm 1, lines 1-5).
  inTree_[root_] = 1;
  openNode(root_);
  z_ = static_cast<std::int32_t>(root_);
  treeSize_ = 1;
}

RtFmt::Id RtFmt::addNode(const Vec2& position) {
  const auto id = static_cast<Id>(position_.size());
  position_.push_back(position);
  state_.push_back(State::kUnvisited);
  parent_.push_back(kNone);
  children_.addNode();
  inTree_.push_back(0);
  obstructed_.push_back(0);
  blocked_.push_back(0);
  checkedPath_.push_back(0);
  near_.addNode();
  addedInContext_.push_back(0);
  cost_.push_back(0.0);  // never read while the node is outside the tree
  costStamp_.push_back(0);
  visitedSweep_.push_back(0);
  listed_.push_back(0);
  sensedStamp_.push_back(0);
  openSeq_.push_back(0);
  return id;
}

RtFmt::Id RtFmt::addGoalNode(const Vec2& goal) {
  const Id id = index_->add(goal);
  addNode(goal);
  drawId_.push_back(id);  // a later goal keeps its id in both numberings
  nodeOfDraw_.push_back(id);
  blockingGrid_.add(id, goal);
  nearGrid_.add(id, goal);
  // Nodes that already cached their neighbour list learn about the new node, as the authors'
  // setGoal copies the goal into those lists (rt-fmt.md 3.5).
  std::vector<NeighborIndex::Neighbor> found;
  index_->withinRadius(goal, radius_, found);
  std::sort(found.begin(), found.end(),
            [&](const auto& a, const auto& b) { return drawBefore(a.id, b.id); });
  for (const auto& neighbor : found) {
    const Id other = neighbor.id;
    if (other == id) {
      continue;
    }
    if (near_.known(other)) {
      near_.append(other, id);
    }
    // A closed tree node next to the new goal must be expanded again to reach it.
    if (state_[other] == State::kClosed &&
        std::find(toOpen_.begin(), toOpen_.end(), other) == toOpen_.end()) {
      toOpen_.push_back(other);
    }
  }
  return id;
}

RtFmt::NeighborRange RtFmt::near(Id x) {
  if (!near_.known(x)) {
    // The same set as the shared index's withinRadius (the same strict squared-distance
    // test), in the authors' order: by draw id.
    ++counters_.neighborQueries;
    nearScratch_.clear();
    nearGrid_.appendWithin(position_[x], radius_, nearScratch_);
    nearScratch_.erase(std::remove(nearScratch_.begin(), nearScratch_.end(), x),
                       nearScratch_.end());
    // Sorted as draw ids, then mapped back: the grid lists each cell in draw order, so the
    // draw ids come in ascending runs.
    for (Id& y : nearScratch_) {
      y = drawId_[y];
    }
    planner_kit::sortIds(nearScratch_.begin(), nearScratch_.end());
    for (Id& y : nearScratch_) {
      y = nodeOfDraw_[y];
    }
    near_.assign(x, nearScratch_.begin(), nearScratch_.end());
  }
  return near_.of(x);
}

bool RtFmt::edgeFree(Id from, std::size_t nearIndex) {
  EdgeFlag& flag = near_.flag(from, nearIndex);
  if (flag == EdgeFlag::kUnknown) {
    ++counters_.collisionChecks;
    const bool free = problem_.world->isSegmentFree(
        position_[from], position_[near_.of(from)[nearIndex]], problem_.robotRadius);
    flag = free ? EdgeFlag::kFree : EdgeFlag::kBlocked;
  }
  return flag == EdgeFlag::kFree;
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

// ---------------------------------------------------------------------------------------
// Views

std::vector<std::pair<std::string, std::string>> RtFmt::resolvedSettings() const {
  const RtFmtParams& p = params_;
  std::vector<std::pair<std::string, std::string>> settings = {
      {"radius_log", std::string(enumName(kRadiusLogNames, p.radiusLog))},
      {"free_measure", std::string(enumName(kFreeMeasureEstimateNames, p.freeMeasure))},
      {"inner_order", std::string(enumName(kInnerOrderNames, p.innerOrder))},
      {"local_path", std::string(enumName(kLocalPathNames, p.localPath))},
      {"blocked_path", std::string(enumName(kBlockedPathNames, p.blockedPath))},
      {"reopen_rule", std::string(enumName(kReopenRuleNames, p.reopenRule))},
      {"root_hand_back", std::string(enumName(kRootHandBackNames, p.rootHandBack))},
      {"root_blocking", std::string(enumName(kRootBlockingNames, p.rootBlocking))},
      {"blocking_shape", std::string(enumName(kBlockingShapeNames, p.blockingShape))},
      {"blocking_radius_rule",
       std::string(enumName(kBlockingRadiusRuleNames, p.blockingRadiusRule))},
      {"predictive_blocking",
       std::string(enumName(kPredictiveBlockingNames, p.predictiveBlocking))},
      {"edge_guard", std::string(enumName(kEdgeGuardNames, p.edgeGuard))},
      {"evasion", std::string(enumName(kEvasionNames, p.evasion))},
      {"time_check", std::string(enumName(kTimeCheckNames, p.timeCheck))},
      {"shortcut", std::string(enumName(kShortcutNames, p.shortcut))},
      {"r_n", fmt::format("{:.6g}", radius_)},
      {"free_measure_m2", fmt::format("{:.6g}", freeMeasure_)},
  };
  if (p.densityCap > 0) {
    settings.emplace_back("samples_kept", std::to_string(samplesKept_));
  }
  return settings;
}

double RtFmt::costNear(const Vec2& p) const {
  const auto nearest = index_->nearest(p);
  return nearest ? cost(nearest->id) : std::numeric_limits<double>::infinity();
}

bool RtFmt::obstructedNear(const Vec2& p) const {
  const auto nearest = index_->nearest(p);
  return nearest && obstructed_[nearest->id] != 0;
}

void RtFmt::observeTree(std::vector<ObservedNode>& out) const {
  // The flags only: cost(i) may fill the lazy cost cache, which observing must not touch.
  // Nodes and parents in the authors' ids and order.
  for (const Id i : nodeOfDraw_) {
    if (inTree_[i] != 0) {
      const std::int32_t p = parent_[i];
      out.push_back({drawId_[i], position_[i],
                     p == kNone ? kNone : static_cast<std::int32_t>(drawId_[static_cast<Id>(p)]),
                     blocked_[i] != 0});
    }
  }
}

TreeSnapshot RtFmt::tree() const {
  TreeSnapshot snapshot;
  std::vector<std::int32_t> remap(nodeCount(), TreeSnapshot::kNoParent);
  for (const Id i : nodeOfDraw_) {  // in the authors' order
    if (inTree_[i] != 0) {
      remap[i] = static_cast<std::int32_t>(snapshot.positions.size());
      snapshot.positions.push_back(position_[i]);
      snapshot.costs.push_back(cost(i));
    }
  }
  for (const Id i : nodeOfDraw_) {
    if (inTree_[i] != 0) {
      snapshot.parents.push_back(parent_[i] == kNone ? TreeSnapshot::kNoParent
                                                     : remap[static_cast<std::size_t>(parent_[i])]);
    }
  }
  snapshot.root = remap[root_];
  return snapshot;
}

}  // namespace rtplan::planners
