#include "test_support.hpp"

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::testing {

const Registries& builtins() {
  static const Registries registries = makeBuiltinRegistries();
  return registries;
}

Scenario scenario(const std::string& name) {
  return environments::resolveScenario(builtins().environments, name);
}

TrialResult runBuiltin(const std::string& scenarioName, const std::string& plannerName,
                       const TrialConfig& config) {
  return runTrial(scenario(scenarioName), builtins().planners.get(plannerName), config);
}

TrialResult runTicked(const Scenario& scenario, const PlannerEntry& planner,
                      const TrialConfig& config,
                      const std::function<void(const Planner&, std::int64_t)>& afterTick) {
  TrialSimulation simulation(scenario, planner, config);
  while (!simulation.finished()) {
    simulation.step();
    afterTick(simulation.planner(), simulation.ticks());
  }
  return simulation.result();
}

const Plan& generate(Planner& planner) {
  planner.generatePath();
  return planner.currentPlan();
}

bool planUntilGlobalPath(Planner& planner, const PlannerContext& context, std::int64_t maxTicks) {
  for (std::int64_t tick = 0; tick < maxTicks && !reachesGoal(generate(planner).status); ++tick) {
    planner.updateContext(context);
    for (int i = 0; i < 32; ++i) {
      planner.iterate();
    }
  }
  return reachesGoal(planner.currentPlan().status);
}

TrialConfig trialConfig(Experiment experiment, std::size_t samples, std::uint64_t seed) {
  TrialConfig config;
  config.experiment = experiment;
  config.samples = samples;
  config.seed = seed;
  return config;
}

TrialConfig experimentOne(std::size_t samples, std::uint64_t seed) {
  return trialConfig(Experiment::kWaitForGlobalPath, samples, seed);
}

std::filesystem::path freshTempDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

StaticWorld openSquare(double half) {
  return StaticWorld(Box{Vec2(-half, -half), Vec2(half, half)}, {}, {});
}

Scenario openRoom() {
  Scenario s;
  s.name = "room";
  s.world = std::make_shared<StaticWorld>(openSquare(10.0));
  s.start = {-8, 0};
  s.goal = {8, 0};
  s.robot = {0.5, 2.0};
  s.goalTolerance = 0.5;
  return s;
}

DynamicObstacleSpec discObstacle(const Vec2& start, MotionModel motion, double radius) {
  DynamicObstacleSpec spec;
  spec.name = "test";
  spec.shape = DiscShape{radius};
  spec.start = start;
  spec.motion = std::move(motion);
  return spec;
}

}  // namespace rtplan::testing
