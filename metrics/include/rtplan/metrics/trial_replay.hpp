#pragma once

// The replay of one trial: a self-contained HTML page that animates it tick by tick
// (docs/replay.md). ReplayRecorder watches a TrialSimulation after every step and keeps what
// changed; renderReplayPage puts the data, the script and the style into one file.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/tree_observation.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/framework/trial_simulation.hpp"

namespace rtplan::metrics {

/// Fixed-point scales of the stored coordinates: integers = metres x scale.
inline constexpr double kReplayScale = 100.0;        ///< world, tree, paths, obstacles: 1 cm
inline constexpr double kReplayRobotScale = 1000.0;  ///< the robot's position: 1 mm

/// Records a trial's frames: one per tick, with the tree stored as changes (nodes added,
/// parents changed, blocked flags flipped, nodes removed), never whole.
class ReplayRecorder {
 public:
  explicit ReplayRecorder(const Scenario& scenario);
  /// Call after every TrialSimulation::step() that ran a tick.
  void observe(const TrialSimulation& simulation);
  /// The replay's data object (format "rtplan-replay/1", docs/replay.md).
  nlohmann::json data(const TrialResult& result) const;

 private:
  struct Node {
    std::int64_t parent = -1;
    bool blocked = false;
    bool present = true;
  };
  void observeTree(const Planner& planner, nlohmann::json& events);
  nlohmann::json pathFrame(const Vec2* begin, const Vec2* end);

  Scenario scenario_;  // a copy: the world itself is shared
  nlohmann::json frames_;
  std::vector<std::int64_t> robot_;
  std::vector<std::int64_t> previousPath_;
  Vec2 robotBefore_;
  const Planner* planner_ = nullptr;    // to see a planner replaced at a goal change
  std::vector<std::int64_t> replayId_;  // by the planner's node id; -1 = not in the replay
  std::vector<Node> nodes_;             // by replay id
  std::vector<std::uint32_t> seenStamp_;
  std::uint32_t stamp_ = 0;
  std::vector<ObservedNode> observed_;
  bool hasTree_ = false;
};

/// The page: `data` (from ReplayRecorder::data) inlined with the script and the style.
std::string renderReplayPage(const nlohmann::json& data);

/// The trial run as runTrial runs it (the record is the same: observing changes nothing) and
/// its replay page.
struct ReplayedTrial {
  TrialResult result;
  std::string page;
};
ReplayedTrial runTrialWithReplay(const Scenario& scenario, const PlannerEntry& planner,
                                 const TrialConfig& config);

}  // namespace rtplan::metrics
