#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "rtplan/builtin.hpp"
#include "rtplan/framework/obstacles.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/trial.hpp"

namespace rtplan::testing {

/// The built-in registries, built once per test process.
const Registries& builtins();

/// A built-in scenario by name.
Scenario scenario(const std::string& name);

/// A trial of `experiment` with `samples` samples and `seed`, the rest at its defaults.
TrialConfig trialConfig(Experiment experiment, std::size_t samples, std::uint64_t seed);

/// Experiment 1 (the robot waits for the global path) with `samples` samples and `seed`.
TrialConfig experimentOne(std::size_t samples, std::uint64_t seed);

/// `name` in the system's temporary folder, removed first if it exists (not created).
std::filesystem::path freshTempDir(const std::string& name);

/// Runs one trial of a built-in planner on a built-in scenario.
TrialResult runBuiltin(const std::string& scenarioName, const std::string& plannerName,
                       const TrialConfig& config);

/// Runs one trial tick by tick (TrialSimulation), calling `afterTick(planner, tick)` after
/// every tick (tick = ticks run so far).
TrialResult runTicked(const Scenario& scenario, const PlannerEntry& planner,
                      const TrialConfig& config,
                      const std::function<void(const Planner&, std::int64_t)>& afterTick);

/// An obstacle-free square world [-half, half]^2, for the motion models' tests.
StaticWorld openSquare(double half);

/// A scene in an open 20 x 20 m room: start (-8, 0), goal (8, 0), 16 m straight; robot radius
/// 0.5 m at 2 m/s, goal tolerance 0.5 m (the scheduler's tests drive planner doubles in it).
Scenario openRoom();

/// A disc obstacle named "test" that starts at `start` and moves by `motion`.
DynamicObstacleSpec discObstacle(const Vec2& start, MotionModel motion, double radius = 0.5);

/// generatePath(), then the plan: for tests that drive a planner by hand.
const Plan& generate(Planner& planner);

/// Ticks the planner by hand (no robot motion; updateContext, N_e = 32 iterations,
/// generatePath) until its plan reaches the goal, for at most `maxTicks` ticks. Returns
/// whether it does.
bool planUntilGlobalPath(Planner& planner, const PlannerContext& context,
                         std::int64_t maxTicks = 5000);

}  // namespace rtplan::testing
