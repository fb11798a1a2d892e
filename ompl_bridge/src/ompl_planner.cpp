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
  budget_ = settings_.iterations > 0
                ? settings_.iterations
                : static_cast<std::int64_t>(autoBudget(spec, problem.samples));
  if (spec.sampleBatch) {
    if (omplParams_.count("num_samples") == 0) {
      omplParams_["num_samples"] = std::to_string(problem.samples);
    }
    if (omplParams_.count("free_space_volume") == 0) {
      // mu(X_free) as rtplan's FMT* estimates it: rejection sampling of n free discs.
      const auto trials = static_cast<std::uint64_t>(problem.samples) * 1000U;
      const planner_kit::FreeSamples drawn =
          planner_kit::sampleFree(*problem.world, problem.robotRadius, problem.samples, trials, rng);
      freeMeasure_ = estimateFreeMeasure(drawn.trials, drawn.points.size(),
                                         problem.world->bounds().area(),
                                         FreeMeasureEstimate::kWaldUpper);
      omplParams_["free_space_volume"] = fmt::format("{}", freeMeasure_);
    }
  }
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
    path_.clear();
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
    planner_->setProblemDefinition(pdef_);
    planner_->setup();
  }
  ++solves_;
  solveEvaluations_ = 0;
  stop_ = false;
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
    return stop_;
  }
  if (stop_ || solveEvaluations_ >= budget_) {
    return true;
  }
  ++solveEvaluations_;
  ++evaluations_;
  coroutine_->suspend();  // one iteration done: back to the tick loop
  return stop_;
}

IterationResult OmplPlanner::iterate() {
  if (phase_ == Phase::kFailed || phase_ == Phase::kFollowing) {
    return IterationResult::kIdle;
  }
  if (phase_ == Phase::kWaiting) {
    startSolve();
  }
  coroutine_->resume();
  if (coroutine_->done()) {
    finishSolve();
    // After a failed replan the robot waits for the next tick's obstacles.
    return phase_ == Phase::kSolving ? IterationResult::kWorked : IterationResult::kIdle;
  }
  return IterationResult::kWorked;
}

void OmplPlanner::finishSolve() {
  ob::PlannerData data(si_);
  planner_->getPlannerData(data);
  graphVertices_ = std::max<std::size_t>(1, data.numVertices());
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
    path_ = path;
    follower_.setPath(std::move(path));
    phase_ = Phase::kFollowing;
    return;
  }
  ++failedSolves_;
  if (solves_ == 1) {  // the first solve: the trial's planning failed
    failure_ = fmt::format("ompl.{}: {} after {} iterations", spec_.name, status_.asString(),
                           solveEvaluations_);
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
  if (solveEvaluations_ > budget_) {
    errors.push_back(fmt::format("{} iterations in a solve, budget {}", solveEvaluations_, budget_));
  }
  return errors;
}

std::vector<std::pair<std::string, std::string>> OmplPlanner::resolvedSettings() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("ompl_version", RTPLAN_OMPL_VERSION);
  out.emplace_back("iteration_budget", std::to_string(budget_));
  out.emplace_back("iteration", "one evaluation of the planner's termination condition");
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

TreeSnapshot OmplPlanner::tree() const {
  // The path being followed, as a chain from the robot's start of it (OMPL's graphs are not
  // all trees; treeSize() counts the planner's vertices).
  TreeSnapshot snapshot;
  double cost = 0.0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    if (i > 0) {
      cost += (path_[i] - path_[i - 1]).norm();
    }
    snapshot.positions.push_back(path_[i]);
    snapshot.parents.push_back(static_cast<std::int32_t>(i) - 1);
    snapshot.costs.push_back(cost);
  }
  if (snapshot.positions.empty()) {
    snapshot.positions.push_back(robot_);
    snapshot.parents.push_back(TreeSnapshot::kNoParent);
    snapshot.costs.push_back(0.0);
  }
  snapshot.root = 0;
  return snapshot;
}

PlannerCounters OmplPlanner::counters() const {
  PlannerCounters c;
  c.iterations = evaluations_;
  c.collisionChecks = checks_->motionChecks();
  return c;
}

}  // namespace rtplan::ompl_bridge
