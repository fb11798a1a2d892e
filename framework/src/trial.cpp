#include "rtplan/framework/trial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rtplan/framework/cpu_clock.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/stats.hpp"

namespace rtplan {

Experiment parseExperiment(std::int64_t number) {
  if (number < 1 || number > 3) {
    throw ConfigError(fmt::format("experiment: expected 1, 2 or 3, got {}", number));
  }
  return static_cast<Experiment>(number);
}

std::string_view toString(TrialStatus status) {
  switch (status) {
    case TrialStatus::kReachedGoal:
      return "reached_goal";
    case TrialStatus::kCollision:
      return "collision";
    case TrialStatus::kPlannerFailed:
      return "planner_failed";
    case TrialStatus::kTimeout:
      return "timeout";
  }
  return "unknown";
}

std::string_view toString(BudgetMode mode) {
  return mode == BudgetMode::kIterations ? "iterations" : "wall_clock";
}

std::uint64_t plannerStreamSeed(std::uint64_t trialSeed) {
  return deriveSeed(trialSeed, "planner");
}

std::uint64_t obstacleStreamSeed(std::uint64_t trialSeed, std::size_t index,
                                 std::uint64_t obstacleSeed) {
  return deriveSeed(deriveSeed(trialSeed, "obstacle", index), "scene_seed", obstacleSeed);
}

namespace {

void validate(const TrialConfig& config) {
  const auto require = [](bool ok, std::string_view field, std::string_view problem) {
    if (!ok) {
      throw ConfigError(fmt::format("{}: {}", field, problem));
    }
  };
  require(config.samples >= 1 && config.samples <= 10'000'000, "samples",
          "must be in [1, 10000000]");
  require(std::isfinite(config.dt) && config.dt > 0.0 && config.dt <= 1.0, "dt",
          "must be in (0, 1] seconds");
  require(config.iterationsPerTick >= 1 && config.iterationsPerTick <= 1'000'000, "n_e",
          "must be in [1, 1000000]");
  require(
      std::isfinite(config.tickBudgetUs) && config.tickBudgetUs > 0.0 && config.tickBudgetUs <= 1e7,
      "tick_budget_us", "must be in (0, 1e7] microseconds");
  require(std::isfinite(config.timeLimitS) && config.timeLimitS > 0.0 && config.timeLimitS <= 1e6,
          "time_limit_s", "must be in (0, 1e6] seconds");
}

/// Holonomic disc at constant speed toward the target; it stops within r/2 of the target
/// (rt-fmt.md 3.14) and never overshoots it. Static walls stop it, as the reference's physics
/// body is stopped: a blocked step slides along the tangent of the surface it touches, or
/// else advances as far as it can along its direction.
struct StepResult {
  Vec2 position;
  bool blocked = false;
};

StepResult steer(const Vec2& robot, const Vec2& target, const RobotSpec& spec, double dt,
                 const StaticWorld& world) {
  const Vec2 offset = target - robot;
  const double distance = offset.norm();
  if (distance <= 0.5 * spec.radius) {
    return {robot, false};
  }
  const Vec2 step = offset * (std::min(spec.speed * dt, distance) / distance);
  if (world.isSegmentFree(robot, robot + step, spec.radius)) {
    return {robot + step, false};
  }
  if (const auto contact = world.closestObstaclePoint(robot)) {
    const Vec2 away = robot - *contact;
    if (away.norm() > 0.0) {
      const Vec2 normal = away.normalized();
      const Vec2 tangent = step - std::min(0.0, step.dot(normal)) * normal;
      if (tangent.norm() > 0.0 && world.isSegmentFree(robot, robot + tangent, spec.radius)) {
        return {robot + tangent, true};
      }
    }
  }
  double lo = 0.0;  // the largest free fraction of the step, by bisection
  double hi = 1.0;
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (lo + hi);
    (world.isSegmentFree(robot, robot + mid * step, spec.radius) ? lo : hi) = mid;
  }
  return {robot + lo * step, true};
}

/// The planner's share of one tick: the plan it made and the CPU time it took.
struct TickWork {
  const Plan* plan;
  double cpuS;
};

TickWork planOneTick(Planner& planner, const PlannerContext& context, const TrialConfig& config) {
  const double start = threadCpuSeconds();
  planner.updateContext(context);
  if (config.budgetMode == BudgetMode::kIterations) {
    for (std::int64_t i = 0; i < config.iterationsPerTick; ++i) {
      if (planner.iterate() == IterationResult::kIdle) {
        break;
      }
    }
  } else {
    const double deadline = wallSeconds() + 1e-6 * config.tickBudgetUs;
    do {
      if (planner.iterate() == IterationResult::kIdle) {
        break;
      }
    } while (wallSeconds() < deadline);
  }
  const Plan& plan = planner.plan();  // GeneratePath runs exactly once per tick
  return {&plan, threadCpuSeconds() - start};
}

}  // namespace

PlanningProblem planningProblem(const Scenario& scenario, std::size_t samples) {
  PlanningProblem problem;
  problem.world = scenario.world;
  problem.start = scenario.start;
  problem.goal = scenario.goal;
  problem.robotRadius = scenario.robot.radius;
  problem.goalTolerance = scenario.goalTolerance;
  problem.samples = samples;
  problem.blockingRadius = scenario.blockingRadius;
  problem.sensingRange = scenario.sensingRange;
  return problem;
}

TrialResult runTrial(const Scenario& scenario, const PlannerEntry& entry,
                     const TrialConfig& config) {
  validate(config);
  if (!scenario.world) {
    throw ConfigError(fmt::format("scenario '{}' has no world", scenario.name));
  }
  const StaticWorld& world = *scenario.world;
  const ParamSet params = ParamSet::resolve(entry.schema, config.plannerParams,
                                            fmt::format("planner '{}'", entry.name));

  TrialResult result;
  TrialRecord& record = result.record;
  record.scenario = scenario.name;
  record.planner = entry.name;
  record.plannerOrigin = entry.provenance.origin;
  record.plannerVersion = entry.provenance.version;
  record.experiment = static_cast<int>(config.experiment);
  record.samples = config.samples;
  record.seed = config.seed;
  record.plannerSeed = plannerStreamSeed(config.seed);
  record.dt = config.dt;
  record.budgetMode = std::string(toString(config.budgetMode));
  record.iterationsPerTick = config.iterationsPerTick;
  record.tickBudgetUs = config.budgetMode == BudgetMode::kWallClock ? config.tickBudgetUs : 0.0;
  record.timeLimitS = config.timeLimitS;
  record.params = params.values();

  // Experiments 1 and 2 park the obstacles outside the arena (scenes.md 7): they have no
  // effect, so they are simply not simulated.
  std::vector<DynamicObstacle> obstacles;
  if (config.experiment == Experiment::kDynamic) {
    for (std::size_t i = 0; i < scenario.dynamicObstacles.size(); ++i) {
      const DynamicObstacleSpec& spec = scenario.dynamicObstacles[i];
      const std::uint64_t seed = obstacleStreamSeed(config.seed, i, spec.seed);
      record.obstacleSeeds.push_back(seed);
      obstacles.emplace_back(spec, seed, world);
    }
    result.obstacleTracks.resize(obstacles.size());
  }

  const PlanningProblem problem = planningProblem(scenario, config.samples);

  const double setupStart = threadCpuSeconds();
  std::unique_ptr<Planner> planner = entry.factory(problem, params, Rng(record.plannerSeed));
  record.setupCpuS = threadCpuSeconds() - setupStart;
  double plannerCpu = record.setupCpuS;
  record.resolved = planner->resolvedSettings();

  const auto maxTicks = static_cast<std::int64_t>(std::ceil(config.timeLimitS / config.dt - 1e-9));
  std::vector<double> tickCpuUs;
  tickCpuUs.reserve(static_cast<std::size_t>(std::min<std::int64_t>(maxTicks, 1 << 16)));
  Vec2 robot = scenario.start;
  result.executedPath.push_back(robot);
  double minClearance = std::numeric_limits<double>::infinity();
  record.status = TrialStatus::kTimeout;

  for (std::int64_t tick = 0; tick < maxTicks; ++tick) {
    const double endTime = static_cast<double>(tick + 1) * config.dt;
    PlannerContext context;
    context.robot = robot;
    context.goal = scenario.goal;
    context.time = static_cast<double>(tick) * config.dt;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      obstacles[i].advance(config.dt, world);
      if ((obstacles[i].position() - robot).norm() < scenario.sensingRange) {
        context.obstacles.push_back(obstacles[i].observe());
      }
      if (tick % 5 == 0) {
        result.obstacleTracks[i].push_back(obstacles[i].position());
      }
    }

    const TickWork work = planOneTick(*planner, context, config);
    const Plan& plan = *work.plan;
    double tickCpu = work.cpuS;
    record.ticks = tick + 1;
    if (!record.planningTimeS && plan.complete && plan.reachesGoal) {
      record.planningTimeS = endTime;
      record.planningCpuS = plannerCpu + tickCpu;
      record.planningIterations = planner->counters().iterations;
      record.plannedCost = plan.cost;
      result.plannedPath = plan.waypoints;
    }
    if (plan.failed) {
      plannerCpu += tickCpu;
      tickCpuUs.push_back(1e6 * tickCpu);
      record.status = TrialStatus::kPlannerFailed;
      record.failureReason = plan.failureReason;
      break;
    }

    const bool mayMove =
        config.experiment != Experiment::kWaitForGlobalPath || record.planningTimeS.has_value();
    if (mayMove && !plan.waypoints.empty()) {
      const StepResult step =
          steer(robot, plan.waypoints.front(), scenario.robot, config.dt, world);
      const double moved = (step.position - robot).norm();
      record.staticContacts += step.blocked ? 1 : 0;
      if (moved > 0.0) {
        record.executedCost += moved;
        robot = step.position;
        result.executedPath.push_back(robot);
        if (!record.firstMotionS) {
          record.firstMotionS = endTime;
        }
      }
    }
    if (mayMove) {  // the root follows the robot only while the robot may move
      const double handOverStart = threadCpuSeconds();
      planner->handOverRoot(robot);
      tickCpu += threadCpuSeconds() - handOverStart;
    }
    plannerCpu += tickCpu;
    tickCpuUs.push_back(1e6 * tickCpu);
    if (config.afterTick) {
      config.afterTick(*planner, tick);
    }

    bool collided = false;
    for (const DynamicObstacle& obstacle : obstacles) {
      const double clearance = obstacle.surfaceDistance(robot) - scenario.robot.radius;
      minClearance = std::min(minClearance, clearance);
      collided = collided || clearance <= 0.0;
    }
    if (collided) {
      record.status = TrialStatus::kCollision;
      break;
    }
    if ((robot - scenario.goal).norm() < scenario.goalTolerance) {
      record.status = TrialStatus::kReachedGoal;
      record.arrivalTimeS = endTime;
      break;
    }
  }

  record.durationS = static_cast<double>(record.ticks) * config.dt;
  const PlannerCounters counters = planner->counters();
  record.iterations = counters.iterations;
  record.collisionChecks = counters.collisionChecks;
  record.treeNodes = planner->treeSize();
  record.totalCpuS = plannerCpu;
  record.tickCpuP50Us = quantile(tickCpuUs, 0.50);
  record.tickCpuP99Us = quantile(tickCpuUs, 0.99);
  record.tickCpuMaxUs =
      tickCpuUs.empty() ? 0.0 : *std::max_element(tickCpuUs.begin(), tickCpuUs.end());
  if (!obstacles.empty()) {
    record.minClearance = minClearance;
  }
  result.finalTree = planner->tree();
  return result;
}

}  // namespace rtplan
