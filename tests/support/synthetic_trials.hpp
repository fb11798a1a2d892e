#pragma once

// Synthetic suite trials with known statistics, for the summary and claim-set tests. Header
// only, so that test_support itself does not depend on metrics/.

#include <string>
#include <vector>

#include "rtplan/metrics/suite_trial.hpp"

namespace rtplan::testing {

inline std::string syntheticLabel(const std::string& config) {
  return config == "rt_fmt" ? "RT-FMT" : config == "rt_rrt_star" ? "RT-RRT*" : config;
}

/// A suite trial with the fields the summary reads. `status` is a record status or "error".
inline metrics::SuiteTrial syntheticTrial(const std::string& scenario, int experiment,
                                          const std::string& config, std::size_t samples,
                                          int repetition, const std::string& status, double cost,
                                          double planningTime, double arrival) {
  metrics::SuiteTrial t;
  t.identity =
      metrics::TrialIdentity{"synthetic",
                             scenario + "/" + config + "/exp" + std::to_string(experiment) + "/n" +
                                 std::to_string(samples) + "/rep" + std::to_string(repetition),
                             config,
                             syntheticLabel(config),
                             repetition,
                             {}};
  TrialRecord& r = t.record;
  r.scenario = scenario;
  r.planner = config;
  r.experiment = experiment;
  r.samples = samples;
  r.seed = 1000 + static_cast<std::uint64_t>(repetition);
  if (status == "error") {
    t.error = "planner threw";
    return t;
  }
  const bool arrived = status == "reached_goal";
  r.status = arrived                      ? TrialStatus::kReachedGoal
             : status == "collision"      ? TrialStatus::kCollision
             : status == "planner_failed" ? TrialStatus::kPlannerFailed
                                          : TrialStatus::kTimeout;
  r.executedCost = cost;
  r.plannedCost = cost - 0.5;
  r.planningTimeS = planningTime;
  r.planningCpuS = planningTime / 10.0;
  r.arrivalTimeS = arrived ? std::optional<double>(arrival) : std::nullopt;
  r.firstMotionS = planningTime;
  r.tickCpuP99Us = 100.0 + repetition;
  return t;
}

/// maze only (mine is absent on purpose):
/// - Exp 1 at 500 and 4500, both planners, 10 repetitions. RT-FMT is cheaper and plans faster
///   in every repetition. At 4500, RT-RRT*'s repetition 9 collides and RT-FMT has an extra
///   repetition 10 that threw.
/// - Exp 2 at 4500, RT-FMT only: cost within 2 % of Exp 1, arrival 5 s earlier.
/// - Exp 3 at 4500: RT-FMT 10/10 reach the goal, RT-RRT* 2/10.
inline std::vector<metrics::SuiteTrial> syntheticTrials() {
  std::vector<metrics::SuiteTrial> trials;
  for (const std::size_t samples : {std::size_t{500}, std::size_t{4500}}) {
    for (int rep = 0; rep < 10; ++rep) {
      const double r = rep;
      trials.push_back(syntheticTrial("maze", 1, "rt_fmt", samples, rep, "reached_goal",
                                      10.0 + 0.1 * r, 1.0 + 0.01 * r, 20.0 + 0.1 * r));
      const bool collides = samples == 4500 && rep == 9;
      trials.push_back(syntheticTrial("maze", 1, "rt_rrt_star", samples, rep,
                                      collides ? "collision" : "reached_goal", 12.0 + 0.2 * r,
                                      2.0 + 0.02 * r, 22.0 + 0.1 * r));
    }
  }
  trials.push_back(syntheticTrial("maze", 1, "rt_fmt", 4500, 10, "error", 0, 0, 0));
  for (int rep = 0; rep < 10; ++rep) {
    const double r = rep;
    trials.push_back(syntheticTrial("maze", 2, "rt_fmt", 4500, rep, "reached_goal", 10.2 + 0.1 * r,
                                    1.0 + 0.01 * r, 15.0 + 0.1 * r));
    trials.push_back(syntheticTrial("maze", 3, "rt_fmt", 4500, rep, "reached_goal", 14.0 + 0.3 * r,
                                    1.0 + 0.01 * r, 18.0 + 0.2 * r));
    trials.push_back(syntheticTrial("maze", 3, "rt_rrt_star", 4500, rep,
                                    rep < 2 ? "reached_goal" : "collision", 15.0 + 0.1 * r,
                                    2.0 + 0.03 * r, 25.0));
  }
  return trials;
}

}  // namespace rtplan::testing
