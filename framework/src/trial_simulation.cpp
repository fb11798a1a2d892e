#include "rtplan/framework/trial_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "collision_analysis.hpp"
#include "rtplan/framework/cpu_clock.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/robot_motion.hpp"
#include "rtplan/framework/stats.hpp"

namespace rtplan {

TrialSimulation::TrialSimulation(const Scenario& scenario, const PlannerEntry& planner,
                                 TrialConfig config)
    : scenario_(scenario),
      plannerEntry_(planner),
      config_(std::move(config)),
      goals_(goalSequence(scenario)),
      robot_(scenario.start),
      minClearance_(std::numeric_limits<double>::infinity()) {
  validate(config_);
  shareStartCpuS_ = threadCpuSeconds();
  shareStartWallS_ = wallSeconds();
  wallStart_ = config_.wallClockCapS > 0.0 ? wallNow() : 0.0;
  if (!scenario_.world) {
    throw ConfigError(fmt::format("scenario '{}' has no world", scenario_.name));
  }
  if (!goals_.front().position.isApprox(scenario_.goal, 0.0)) {
    throw ConfigError(
        fmt::format("scenario '{}': goals[0] is not the scenario's goal", scenario_.name));
  }
  plannerParams_ = resolvePlannerParams(planner, scenario_, config_.plannerParams);
  const ParamSet& params = plannerParams_;

  TrialRecord& record = result_.record;
  record.scenario = scenario_.name;
  record.planner = planner.name;
  record.plannerOrigin = planner.provenance.origin;
  record.plannerVersion = planner.provenance.version;
  record.experiment = static_cast<int>(config_.experiment);
  record.samples = config_.samples;
  record.seed = config_.seed;
  record.plannerSeed = plannerStreamSeed(config_.seed);
  record.dt = config_.dt;
  record.budgetMode = std::string(toString(config_.budgetMode));
  record.iterationsPerTick = config_.iterationsPerTick;
  record.tickBudgetUs = config_.budgetMode == BudgetMode::kWallClock ? config_.tickBudgetUs : 0.0;
  record.tickClock = std::string(toString(config_.tickClock));
  record.timeLimitS = config_.timeLimitS;
  record.params = params.values();

  // Experiments 1 and 2 park the obstacles outside the arena (scenes.md 7): they have no
  // effect, so they are simply not simulated.
  if (config_.experiment == Experiment::kDynamic) {
    for (std::size_t i = 0; i < scenario_.dynamicObstacles.size(); ++i) {
      const DynamicObstacleSpec& spec = scenario_.dynamicObstacles[i];
      const std::uint64_t seed = obstacleStreamSeed(config_.seed, i, spec.seed);
      record.obstacleSeeds.push_back(seed);
      obstacles_.emplace_back(spec, seed, *scenario_.world);
    }
    result_.obstacleTracks.resize(obstacles_.size());
  }
  firstSensed_.resize(obstacles_.size());

  const PlanningProblem problem = planningProblem(scenario_, config_.samples);
  const double setupStart = clockSeconds();
  planner_ = planner.factory(problem, params, Rng(record.plannerSeed));
  record.setupCpuS = clockSeconds() - setupStart;
  plannerCpuS_ = record.setupCpuS;
  record.resolved = planner_->resolvedSettings();

  maxTicks_ = static_cast<std::int64_t>(std::ceil(config_.timeLimitS / config_.dt - 1e-9));
  tickCpuUs_.reserve(static_cast<std::size_t>(std::min<std::int64_t>(maxTicks_, 1 << 16)));
  result_.executedPath.push_back(robot_);
  LegRecord firstLeg;
  firstLeg.goal = goals_.front().position;
  record.legs.push_back(firstLeg);
  record.status = TrialStatus::kTimeout;
  finished_ = maxTicks_ <= 0;
}

TrialSimulation::~TrialSimulation() = default;

double TrialSimulation::clockSeconds() const {
  if (config_.cpuClock) {
    return config_.cpuClock();
  }
  return config_.tickClock == TickClock::kThreadCpu ? threadCpuSeconds() : wallSeconds();
}

double TrialSimulation::wallNow() const {
  return config_.wallClock ? config_.wallClock() : wallSeconds();
}

bool TrialSimulation::step() {
  if (finished_) {
    return false;
  }
  TrialRecord& record = result_.record;
  const StaticWorld& world = *scenario_.world;
  const std::int64_t tick = record.ticks;
  const double endTime = static_cast<double>(tick + 1) * config_.dt;

  PlannerContext context;
  context.goal = goals_[leg_].position;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacles_[i].advance(config_.dt, world);
    if ((obstacles_[i].position() - robot_).norm() < scenario_.sensingRange) {
      context.obstacles.push_back(obstacles_[i].observe());
      if (!firstSensed_[i]) {
        firstSensed_[i] = endTime;
      }
    }
    if (tick % 5 == 0) {
      result_.obstacleTracks[i].push_back(obstacles_[i].position());
    }
  }

  // The planner's share of the tick, between two reads of the tick clock (thread CPU: a system
  // call here, 1.2 to 1.7 us; monotonic: about 25 ns): the previous tick's root hand-over (deferred
  // to here, see below), UpdateContext, the iterations, GeneratePath. The planner sees the same
  // calls in the same order as with the hand-over at the end of its own tick.
  const double planStart = clockSeconds();
  double lapStart = phaseTiming_ ? wallSeconds() : 0.0;
  const auto lap = [&](double& phase) {  // setPhaseTiming: the call just made, timed
    if (phaseTiming_) {
      const double now = wallSeconds();
      phase = now - lapStart;
      lapStart = now;
    }
  };
  if (handOverPending_) {
    planner_->handOverRoot(robot_);
    handOverPending_ = false;
  }
  lap(phases_.handOverS);
  planner_->updateContext(context);
  lap(phases_.contextS);
  if (config_.budgetMode == BudgetMode::kIterations) {
    for (std::int64_t i = 0; i < config_.iterationsPerTick; ++i) {
      if (planner_->iterate() == IterationResult::kIdle) {
        break;
      }
    }
  } else {
    iterateUntilDeadline();
  }
  lap(phases_.iterationsS);
  planner_->generatePath();  // GeneratePath runs exactly once per tick
  lap(phases_.pathS);
  const Plan& plan = planner_->currentPlan();
  const double tickCpu = clockSeconds() - planStart;

  record.ticks = tick + 1;
  if (!record.planningTimeS && plan.status == PlanStatus::kSolved) {
    record.planningTimeS = endTime;
    record.planningCpuS = plannerCpuS_ + tickCpu;
    record.planningIterations = planner_->counters().iterations;
    record.plannedCost = plan.cost;
    result_.plannedPath = plan.waypoints;
  }
  finishLegPlanning(plan, endTime, tickCpu);
  if (plan.status == PlanStatus::kFailed) {
    plannerCpuS_ += tickCpu;
    lastTickCpuS_ = tickCpu;
    tickCpuUs_.push_back(1e6 * tickCpu);
    record.status = TrialStatus::kPlannerFailed;
    record.failureReason = plan.failureReason;
    finished_ = true;
    return false;
  }

  // Experiment 1 waits for each leg's complete global path; nobody drives during a dwell.
  const bool dwelling = dwellTicksLeft_ > 0;
  const bool mayMove = config_.experiment != Experiment::kWaitForGlobalPath ||
                       record.legs.back().planningTimeS.has_value();
  const Vec2 robotBefore = robot_;
  if (mayMove && !dwelling && !plan.waypoints.empty()) {
    const RobotStep step =
        steerRobot(robot_, *plan.driveBegin(), scenario_.robot, config_.dt, world);
    const double moved = (step.position - robot_).norm();
    record.staticContacts += step.blocked ? 1 : 0;
    if (moved > 0.0) {
      record.executedCost += moved;
      robot_ = step.position;
      result_.executedPath.push_back(robot_);
      if (!record.firstMotionS) {
        record.firstMotionS = endTime;
      }
    }
  }
  // The root follows the robot only while the robot may move. The hand-over runs at the start
  // of the next tick's measured share (nothing reads the planner in between), or below when
  // the trial ends here.
  handOverPending_ = mayMove;
  plannerCpuS_ += tickCpu;
  lastTickCpuS_ = tickCpu;
  tickCpuUs_.push_back(1e6 * tickCpu);

  bool collided = false;
  for (const DynamicObstacle& obstacle : obstacles_) {
    const double clearance = obstacle.surfaceDistance(robot_) - scenario_.robot.radius;
    minClearance_ = std::min(minClearance_, clearance);
    collided = collided || clearance <= 0.0;
  }
  if (collided) {
    record.status = TrialStatus::kCollision;
    finished_ = true;
  } else if (dwelling) {
    if (--dwellTicksLeft_ == 0) {
      startNextLeg(endTime);
    }
  } else if ((robot_ - goals_[leg_].position).norm() < scenario_.goalTolerance) {
    LegRecord& leg = record.legs.back();
    leg.arrivalTimeS = endTime - leg.startS;
    leg.executedCost = record.executedCost - legStartCost_;
    if (leg_ + 1 == goals_.size()) {
      record.status = TrialStatus::kReachedGoal;
      record.arrivalTimeS = endTime;
      finished_ = true;
    } else {
      dwellTicksLeft_ =
          static_cast<std::int64_t>(std::ceil(goals_[leg_].dwellS / config_.dt - 1e-9));
      if (dwellTicksLeft_ == 0) {
        startNextLeg(endTime);
      }
    }
  }
  if (!finished_ && record.ticks >= maxTicks_) {
    finished_ = true;  // status stays timeout
  } else if (!finished_ && config_.wallClockCapS > 0.0 &&
             wallNow() - wallStart_ >= config_.wallClockCapS) {
    record.failureReason = fmt::format("wall-clock cap of {} s reached", config_.wallClockCapS);
    finished_ = true;  // status stays timeout
  }
  if (finished_ && handOverPending_) {
    // The last tick's hand-over, so that the final tree and counters are as before; its CPU
    // time belongs to this tick (two more clock reads, once per trial).
    const double handOverStart = clockSeconds();
    planner_->handOverRoot(robot_);
    handOverPending_ = false;
    const double handOverCpu = clockSeconds() - handOverStart;
    plannerCpuS_ += handOverCpu;
    lastTickCpuS_ += handOverCpu;
    tickCpuUs_.back() += 1e6 * handOverCpu;
  }
  if (collided) {
    recordCollision(robotBefore, endTime);  // with the root handed over, as the planner sees it
  }
  return !finished_;
}

void TrialSimulation::iterateUntilDeadline() {
  // Wall-clock budget. Reading the clock after every iteration would cost as much as a short
  // iteration, so the clock is read every k iterations, k chosen from the iteration cost
  // measured so far in this tick: k iterations at that cost fill at most half of the time left
  // (k >= 1). With iterations of even cost the loop stops at the first check past the
  // deadline, as a check after every iteration would, with O(log(budget / cost)) reads instead
  // of budget / cost. An iteration much dearer than those before it can overrun the deadline
  // by up to the ones scheduled with it: k is capped to bound that.
  constexpr std::int64_t kMaxIterationsPerCheck = 64;
  const double start = wallNow();
  const double deadline = start + 1e-6 * config_.tickBudgetUs;
  std::int64_t done = 0;
  std::int64_t nextCheck = 1;
  while (true) {
    if (planner_->iterate() == IterationResult::kIdle) {
      return;
    }
    ++done;
    if (done < nextCheck) {
      continue;
    }
    const double now = wallNow();
    if (now >= deadline) {
      return;
    }
    const double perIteration = (now - start) / static_cast<double>(done);
    const double fit = perIteration > 0.0 ? 0.5 * (deadline - now) / perIteration
                                          : static_cast<double>(kMaxIterationsPerCheck);
    nextCheck = done + std::clamp(static_cast<std::int64_t>(std::min(fit, 1e9)), std::int64_t{1},
                                  kMaxIterationsPerCheck);
  }
}

void TrialSimulation::finishLegPlanning(const Plan& plan, double time, double tickCpu) {
  LegRecord& leg = result_.record.legs.back();
  if (leg.planningTimeS || plan.status != PlanStatus::kSolved) {
    return;
  }
  leg.planningTimeS = time - leg.startS;
  leg.planningCpuS = plannerCpuS_ + tickCpu - legStartCpuS_;
  leg.planningIterations =
      planner_->counters().iterations + retiredCounters_.iterations - legStartIterations_;
}

void TrialSimulation::startNextLeg(double time) {
  ++leg_;
  TrialRecord& record = result_.record;
  LegRecord leg;
  leg.goal = goals_[leg_].position;
  leg.startS = time;
  leg.treeKept = plannerEntry_.capabilities.supportsGoalChange;
  legStartCost_ = record.executedCost;
  const double cpuAtStart = plannerCpuS_;
  if (!leg.treeKept) {
    // A planner that cannot change its goal starts afresh from where the robot stands, with
    // a stream of its own for this leg.
    const PlannerCounters old = planner_->counters();
    retiredCounters_.iterations += old.iterations;
    retiredCounters_.collisionChecks += old.collisionChecks;
    retiredCounters_.neighborQueries += old.neighborQueries;
    retiredCounters_.nodeUpdates += old.nodeUpdates;
    PlanningProblem problem = planningProblem(scenario_, config_.samples);
    problem.start = robot_;
    problem.goal = goals_[leg_].position;
    const double setupStart = clockSeconds();
    planner_ = plannerEntry_.factory(problem, plannerParams_,
                                     Rng(deriveSeed(record.plannerSeed, "leg", leg_)));
    plannerCpuS_ += clockSeconds() - setupStart;
  }
  legStartCpuS_ = cpuAtStart;  // a fresh planner's set-up counts to the leg's planning
  legStartIterations_ = planner_->counters().iterations + retiredCounters_.iterations;
  record.legs.push_back(leg);
}

void TrialSimulation::recordCollision(const Vec2& robotBefore, double time) {
  std::size_t hit = 0;
  double deepest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const double clearance = obstacles_[i].surfaceDistance(robot_);
    if (clearance < deepest) {
      deepest = clearance;
      hit = i;
    }
  }
  detail::ImpactTick impact;
  impact.time = time;
  impact.dt = config_.dt;
  impact.robotBefore = robotBefore;
  impact.robotAfter = robot_;
  impact.robotRadius = scenario_.robot.radius;
  impact.firstSensedTime = firstSensed_[hit];
  result_.record.collision = detail::analyseCollision(obstacles_[hit], hit, impact,
                                                      planner_->currentPlan(), planner_->tree());
}

TrialResult TrialSimulation::result() const {
  TrialResult result = result_;
  TrialRecord& record = result.record;
  record.durationS = static_cast<double>(record.ticks) * config_.dt;
  const PlannerCounters counters = planner_->counters();
  record.iterations = counters.iterations + retiredCounters_.iterations;
  record.collisionChecks = counters.collisionChecks + retiredCounters_.collisionChecks;
  if (!record.legs.empty() && !record.legs.back().arrivalTimeS) {
    record.legs.back().executedCost = record.executedCost - legStartCost_;
  }
  record.treeNodes = planner_->treeSize();
  record.totalCpuS = plannerCpuS_;
  record.tickCpuP50Us = quantile(tickCpuUs_, 0.50);
  record.tickCpuP99Us = quantile(tickCpuUs_, 0.99);
  record.tickCpuMaxUs =
      tickCpuUs_.empty() ? 0.0 : *std::max_element(tickCpuUs_.begin(), tickCpuUs_.end());
  if (!obstacles_.empty()) {
    record.minClearance = minClearance_;
  }
  const double wallSpan = wallSeconds() - shareStartWallS_;
  record.threadCpuShare =
      wallSpan > 0.0 ? std::clamp((threadCpuSeconds() - shareStartCpuS_) / wallSpan, 0.0, 1.0)
                     : 1.0;
  result.finalTree = planner_->tree();
  result.tickCpuUs = tickCpuUs_;
  return result;
}

}  // namespace rtplan
