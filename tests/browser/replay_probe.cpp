// The browser tests' independent truth: runs a trial with TrialSimulation (no replay involved)
// and prints the robot's position after every tick, as one JSON object:
//   replay_probe SCENARIO PLANNER SAMPLES SEED EXPERIMENT
//   {"ticks": N, "positions": [[x, y] after tick 1, ..., [x, y] after tick N]}
#include <cstdlib>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial_simulation.hpp"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: replay_probe SCENARIO PLANNER SAMPLES SEED EXPERIMENT\n";
    return 2;
  }
  try {
    rtplan::Registries registries;
    rtplan::registerBuiltins(registries);
    const rtplan::Scenario scenario =
        rtplan::environments::resolveScenario(registries.environments, argv[1]);
    rtplan::TrialConfig config;
    config.samples = std::stoul(argv[3]);
    config.seed = std::stoull(argv[4]);
    config.experiment = rtplan::parseExperiment(std::stoll(argv[5]));
    rtplan::TrialSimulation simulation(scenario, registries.planners.get(argv[2]), config);
    nlohmann::json positions = nlohmann::json::array();
    while (!simulation.finished()) {
      simulation.step();
      positions.push_back({simulation.robot().x(), simulation.robot().y()});
    }
    std::cout << nlohmann::json{{"ticks", simulation.ticks()}, {"positions", positions}}.dump()
              << '\n';
  } catch (const std::exception& e) {
    std::cerr << "replay_probe: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
