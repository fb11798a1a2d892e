#include "ompl_planner.hpp"

#include <algorithm>
#include <mutex>
#include <variant>

#include <fmt/format.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>

#include "bridge_params.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/free_space.hpp"
#include "rtplan/planner_kit/sampling.hpp"

namespace rtplan::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
// OMPL planners recurse little, but BIT*'s and the roadmaps' containers live on the heap; 8 MiB
// is the size of a default thread stack.
constexpr std::size_t kStackBytes = std::size_t{8} << 20U;

/// OMPL's seed generator is one per process; planners and their helpers draw their RNG seeds
/// from it when they are constructed. Construction and set-up happen under this lock, right
/// after the generator is reseeded from the trial's seed.
std::mutex& seedGeneratorMutex() {
  static std::mutex mutex;
  return mutex;
}

std::uint64_t autoBudget(const OmplPlannerSpec& spec, std::size_t samples) {
  return spec.sampleBatch ? 50 * static_cast<std::uint64_t>(samples) + 1000 : samples;
}
}  // namespace

OmplPlanner::OmplPlanner(const PlanningProblem& problem, const OmplPlannerSpec& spec,
                         const ParamSet& params, Rng rng)
    : problem_(problem), spec_(spec), robot_(problem.start) {
  settings_ = bridgeSettings(params);
  omplParams_ = omplOverrides(params);
  seed_ = rng.nextBits();
  budget_ = settings_.iterations > 0 ? settings_.iterations
                                     : static_cast<std::int64_t>(autoBudget(spec, problem.samples));
  if (spec.sampleBatch) {
    if (omplParams_.count("num_samples") == 0) {
      omplParams_["num_samples"] = std::to_string(problem.samples);
    }
    freeMeasure_ = settings_.freeSpaceVolume;
    if (!(freeMeasure_ > 0.0)) {
      // mu(X_free) as rtplan's FMT* estimates it: rejection sampling of n free discs.
      const auto trials = static_cast<std::uint64_t>(problem.samples) * 1000U;
      const planner_kit::FreeSamples drawn = planner_kit::sampleFree(
          *problem.world, problem.robotRadius, problem.samples, trials, rng);
      freeMeasure_ =
          estimateFreeMeasure(drawn.trials, drawn.points.size(), problem.world->bounds().area(),
                              FreeMeasureEstimate::kWaldUpper);
    }
  }
  tree_.positions.push_back(problem.start);  // before the first solve: the start alone
  tree_.parents.push_back(TreeSnapshot::kNoParent);
  tree_.costs.push_back(0.0);
  tree_.root = 0;
  checks_ = std::make_shared<SceneChecks>(problem);
  si_ = makeSpaceInformation(problem.world->bounds(), deriveSeed(seed_, 0), checks_);
}

OmplPlanner::~OmplPlanner() {
  // Let a solve in progress see its termination condition and return, so that its stack
  // unwinds (OMPL frees what it allocated) before the coroutine's stack goes.
  if (coroutine_ && !coroutine_->done()) {
    stop_ = true;
    try {
      coroutine_->resume();
    } catch (...) {  // NOLINT(bugprone-empty-catch): the planner is going away
    }
  }
}

void OmplPlanner::updateContext(const PlannerContext& context) {
  sensed_ = context.obstacles;
  if (phase_ == Phase::kFollowing && settings_.replan && pathBlocked(sensed_)) {
    phase_ = Phase::kWaiting;  // the robot stops; the next iterate() starts a new solve
    follower_.setPath({});
    ++replans_;
  }
}

bool OmplPlanner::pathBlocked(const std::vector<ObstacleObservation>& obstacles) const {
  if (obstacles.empty()) {
    return false;
  }
  std::vector<Vec2> rest = follower_.remaining();
  rest.insert(rest.begin(), robot_);
  for (std::size_t i = 1; i < rest.size(); ++i) {
    for (const ObstacleObservation& o : obstacles) {
      if (sweepOverlaps(rest[i - 1], rest[i], problem_.robotRadius, o)) {
        return true;
      }
    }
  }
  return false;
}

void OmplPlanner::startSolve() {
  checks_->setObstacles(sensed_);
  pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
  ob::ScopedState<> start(si_);
  ob::ScopedState<> goal(si_);
  fromVec(robot_, start.get());
  fromVec(problem_.goal, goal.get());
  pdef_->setStartAndGoalStates(start, goal, problem_.goalTolerance);
  // A threshold no path meets: optimizing planners spend their whole budget, the others stop
  // at their first solution.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  objective->setCostThreshold(ob::Cost(0.0));
  pdef_->setOptimizationObjective(objective);
  {
    const std::lock_guard<std::mutex> lock(seedGeneratorMutex());
    ompl::RNG::setSeed(deriveSeed(seed_, 1000 + solves_));
    planner_ = spec_.allocate(si_, deriveSeed(seed_, 2000 + solves_));
    applyOmplParams(*planner_, omplParams_, "ompl." + spec_.name);
    // FMT* and BFMT* take mu(X_free) through their C++ API only (no OMPL parameter).
    if (auto* fmtStar = dynamic_cast<og::FMT*>(planner_.get())) {
      fmtStar->setFreeSpaceVolume(freeMeasure_);
    } else if (auto* bfmt = dynamic_cast<og::BFMT*>(planner_.get())) {
      bfmt->setFreeSpaceVolume(freeMeasure_);
    }
    planner_->setProblemDefinition(pdef_);
    planner_->setup();
  }
  ++solves_;
  solveEvaluations_ = 0;
  solveIterations_ = 0;
  stop_ = false;
  terminated_ = false;
  coroutine_ = std::make_unique<Coroutine>(
      [this] {
        const ob::PlannerTerminationCondition ptc([this] { return evaluateTermination(); });
        status_ = planner_->solve(ptc);
      },
      kStackBytes);
  phase_ = Phase::kSolving;
}

bool OmplPlanner::evaluateTermination() {
  if (!coroutine_->inside()) {  // a planner's own thread (PRM's solution checker)
    return terminated_ || stop_;
  }
  ++solveEvaluations_;
  // The budget-th iteration ends at this evaluation: the solve returns in the same iterate().
  if (stop_ || solveIterations_ >= budget_) {
    terminated_ = true;
    return true;
  }
  coroutine_->suspend();  // one iteration done: back to the tick loop
  if (stop_) {
    terminated_ = true;
  }
  return stop_;
}

IterationResult OmplPlanner::iterate() {
  if (phase_ == Phase::kFailed || phase_ == Phase::kFollowing) {
    return IterationResult::kIdle;
  }
  if (phase_ == Phase::kWaiting) {
    startSolve();
  }
  ++iterations_;
  ++solveIterations_;
  coroutine_->resume();
  if (coroutine_->done()) {
    finishSolve();
    // After a failed replan the robot waits for the next tick's obstacles.
    return phase_ == Phase::kSolving ? IterationResult::kWorked : IterationResult::kIdle;
  }
  return IterationResult::kWorked;
}

namespace {
/// The planner's graph as a tree: breadth-first from the start vertex over the edges in
/// either direction (RRT-family graphs are trees already; the roadmaps and bidirectional
/// planners' graphs get a spanning tree), with costs-to-come along it. Vertices the start
/// does not reach (a goal tree not yet connected, unconnected samples) are left out.
TreeSnapshot graphAsTree(const ob::PlannerData& data, const Vec2& start) {
  TreeSnapshot tree;
  const unsigned int n = data.numVertices();
  if (n == 0) {
    tree.positions.push_back(start);
    tree.parents.push_back(TreeSnapshot::kNoParent);
    tree.costs.push_back(0.0);
    tree.root = 0;
    return tree;
  }
  std::vector<std::vector<unsigned int>> adjacent(n);
  for (unsigned int v = 0; v < n; ++v) {
    std::vector<unsigned int> out;
    data.getEdges(v, out);
    for (unsigned int w : out) {
      adjacent[v].push_back(w);
      adjacent[w].push_back(v);
    }
  }
  unsigned int root = 0;
  if (data.numStartVertices() > 0) {
    root = data.getStartIndex(0);
  }
  std::vector<std::int32_t> index(n, -1);
  std::vector<unsigned int> queue{root};
  index[root] = 0;
  tree.positions.push_back(toVec(data.getVertex(root).getState()));
  tree.parents.push_back(TreeSnapshot::kNoParent);
  tree.costs.push_back(0.0);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const unsigned int v = queue[head];
    const auto vi = static_cast<std::size_t>(index[v]);
    for (unsigned int w : adjacent[v]) {
      if (index[w] >= 0) {
        continue;
      }
      index[w] = static_cast<std::int32_t>(tree.positions.size());
      const Vec2 p = toVec(data.getVertex(w).getState());
      tree.costs.push_back(tree.costs[vi] + (p - tree.positions[vi]).norm());
      tree.positions.push_back(p);
      tree.parents.push_back(static_cast<std::int32_t>(vi));
      queue.push_back(w);
    }
  }
  tree.root = 0;
  return tree;
}
}  // namespace

void OmplPlanner::finishSolve() {
  ob::PlannerData data(si_);
  planner_->getPlannerData(data);
  tree_ = graphAsTree(data, robot_);
  const bool exact = status_ == ob::PlannerStatus::EXACT_SOLUTION && pdef_->hasExactSolution();
  if (exact) {
    const auto* geometric = pdef_->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Vec2> path;
    for (unsigned int i = 0; i < geometric->getStateCount(); ++i) {
      path.push_back(toVec(geometric->getState(i)));
    }
    // OMPL stops anywhere in the goal disc; the robot drives on to the goal point itself.
    if ((path.back() - problem_.goal).norm() > 0.0 &&
        checks_->motionFree(path.back(), problem_.goal)) {
      path.push_back(problem_.goal);
    }
    follower_.setPath(std::move(path));
    phase_ = Phase::kFollowing;
    return;
  }
  ++failedSolves_;
  if (solves_ == 1) {  // the first solve: the trial's planning failed
    failure_ = fmt::format("ompl.{}: {} after {} iterations", spec_.name, status_.asString(),
                           solveIterations_);
    phase_ = Phase::kFailed;
  } else {
    phase_ = Phase::kWaiting;  // a replan failed: try again with the next tick's obstacles
  }
}

void OmplPlanner::generatePath() {
  plan_ = Plan{};
  switch (phase_) {
    case Phase::kFollowing:
      plan_.status = PlanStatus::kSolved;
      plan_.waypoints = follower_.remaining();
      plan_.cost = follower_.remainingCost();
      break;
    case Phase::kFailed:
      plan_.status = PlanStatus::kFailed;
      plan_.failureReason = failure_;
      break;
    default:
      plan_.status = PlanStatus::kPlanning;  // no path: the robot stays where it is
      break;
  }
}

void OmplPlanner::handOverRoot(const Vec2& robot) {
  robot_ = robot;
  follower_.handOver(robot, problem_.robotRadius);
}

std::vector<std::string> OmplPlanner::checkInvariants() const {
  std::vector<std::string> errors = checkTreeSnapshot(tree());
  if (phase_ == Phase::kSolving && (!coroutine_ || coroutine_->done())) {
    errors.emplace_back("solving without a solve in progress");
  }
  if (solveIterations_ > budget_) {
    errors.push_back(fmt::format("{} iterations in a solve, budget {}", solveIterations_, budget_));
  }
  return errors;
}

std::vector<std::pair<std::string, std::string>> OmplPlanner::resolvedSettings() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("ompl_version", RTPLAN_OMPL_VERSION);
  out.emplace_back("iteration_budget", std::to_string(budget_));
  out.emplace_back("iteration",
                   "the planner's work up to its next evaluation of the termination condition");
  out.emplace_back("threads", spec_.threaded ? "planner thread of its own (work not in CPU time)"
                                             : "tick loop's thread only");
  out.emplace_back("deterministic", spec_.deterministic ? "yes" : "no");
  out.emplace_back("replan", settings_.replan ? "on" : "off");
  if (freeMeasure_ > 0.0) {
    out.emplace_back("free_space_volume", fmt::format("{}", freeMeasure_));
  }
  for (const auto& [key, value] : omplParams_) {
    out.emplace_back("ompl." + key, value);
  }
  return out;
}

TreeSnapshot OmplPlanner::tree() const { return tree_; }

PlannerCounters OmplPlanner::counters() const {
  PlannerCounters c;
  c.iterations = iterations_;
  c.collisionChecks = checks_->motionChecks();
  return c;
}

}  // namespace rtplan::ompl_bridge
