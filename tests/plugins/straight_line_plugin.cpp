// The test plugin (built as a MODULE by tests/plugins/CMakeLists.txt, with hidden visibility
// so that only RTPLAN_PLUGIN's symbol is exported): a planner that drives straight to the goal,
// its real-time twin whose tree grows by one node in every iteration (for `rtplan bench`'s
// settled case, which such a tree never gives), and a generator of empty rectangles. Both factories
// reject a parameter with a ConfigError thrown from the plugin's own code, which the host must
// catch as its ConfigError.
#include <memory>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/plugin.hpp"

namespace rtplan::test_plugin {
namespace {

class StraightLine final : public Planner {
 public:
  StraightLine(PlanningProblem problem, bool grows) : problem_(std::move(problem)), grows_(grows) {}

  void updateContext(const PlannerContext& /*context*/) override {}  // static worlds only

  IterationResult iterate() override {
    if (grows_ && checked_) {
      ++counters_.iterations;
      ++crumbs_;  // one more node at the start: the tree never stops growing
      return IterationResult::kWorked;
    }
    if (checked_) {
      return IterationResult::kIdle;
    }
    checked_ = true;
    ++counters_.iterations;
    ++counters_.collisionChecks;
    if (problem_.world->isSegmentFree(problem_.start, problem_.goal, problem_.robotRadius)) {
      path_ = {problem_.start, problem_.goal};
      plan_.status = PlanStatus::kSolved;
    } else {
      plan_.status = PlanStatus::kFailed;
      plan_.failureReason = "the straight line to the goal is blocked";
    }
    return IterationResult::kWorked;
  }

  void generatePath() override {
    if (!path_.empty()) {
      plan_.waypoints.assign(path_.begin() + static_cast<std::ptrdiff_t>(next_), path_.end());
      plan_.cost = next_ == 0 ? (path_[1] - path_[0]).norm() : 0.0;
    }
  }
  const Plan& currentPlan() const override { return plan_; }
  std::vector<std::string> checkInvariants() const override { return checkTreeSnapshot(tree()); }

  void handOverRoot(const Vec2& robot) override {
    if (next_ + 1 < path_.size() && (path_[next_] - robot).norm() < problem_.robotRadius) {
      ++next_;
    }
  }

  TreeSnapshot tree() const override {
    TreeSnapshot snapshot;
    snapshot.positions = path_;
    for (std::size_t i = 0; i < path_.size(); ++i) {
      snapshot.parents.push_back(static_cast<std::int32_t>(i) - 1);
      snapshot.costs.push_back(i == 0 ? 0.0 : (path_[i] - path_[0]).norm());
    }
    for (std::size_t i = 0; i < crumbs_ && !path_.empty(); ++i) {  // leaves of the root
      snapshot.positions.push_back(path_[0]);
      snapshot.parents.push_back(0);
      snapshot.costs.push_back(0.0);
    }
    snapshot.root = path_.empty() ? TreeSnapshot::kNoParent : 0;
    return snapshot;
  }
  std::size_t treeSize() const override { return path_.size() + crumbs_; }
  PlannerCounters counters() const override { return counters_; }

 private:
  PlanningProblem problem_;
  bool grows_ = false;
  std::size_t crumbs_ = 0;
  bool checked_ = false;
  std::vector<Vec2> path_;
  std::size_t next_ = 0;
  PlannerCounters counters_;
  Plan plan_;
};

PlannerEntry straightLineEntry(bool grows) {
  PlannerEntry e;
  e.name = grows ? "growing_line" : "straight_line";
  e.summary = grows ? "straight_line, real-time, its tree growing every iteration (the test plugin)"
                    : "drives straight to the goal (the test plugin)";
  e.capabilities.realTime = grows;
  e.schema.addReal("max_length", 1e6, 0.0, 1e6,
                   "refuse problems whose start-goal distance is longer");
  e.factory = [grows](const PlanningProblem& problem, const ParamSet& params, Rng /*rng*/) {
    const double length = (problem.goal - problem.start).norm();
    if (length > params.real("max_length")) {
      throw ConfigError(
          fmt::format("planner 'straight_line': max_length ({}) is shorter than "
                      "the start-goal distance ({})",
                      params.real("max_length"), length));
    }
    return std::make_unique<StraightLine>(problem, grows);
  };
  // A plugin cannot claim to be built in: the loader overwrites this.
  e.provenance.origin = "builtin";
  return e;
}

EnvironmentEntry openFieldEntry() {
  EnvironmentEntry e;
  e.name = "open_field";
  e.summary = "an empty rectangle, start and goal on its long axis (the test plugin)";
  e.schema.addReal("width", 20.0, 0.1, 1000.0, "length of the rectangle [m]")
      .addReal("height", 10.0, 0.1, 1000.0, "height of the rectangle [m]");
  e.factory = [](const ParamSet& params) {
    const double width = params.real("width");
    const double height = params.real("height");
    if (width <= 4.0 || height <= 2.0) {
      throw ConfigError(fmt::format(
          "scenario 'open_field': width ({}) must exceed 4 m and height ({}) 2 m", width, height));
    }
    Scenario s;
    s.name = "open_field";
    s.description = fmt::format("An empty {} x {} m rectangle.", width, height);
    s.world = std::make_shared<const StaticWorld>(Box{Vec2(0.0, 0.0), Vec2(width, height)},
                                                  std::vector<Box>{}, std::vector<Circle>{});
    s.start = Vec2(1.0, 0.5 * height);
    s.goal = Vec2(width - 1.0, 0.5 * height);
    s.robot = RobotSpec{0.5, 2.0};
    s.goalTolerance = 0.5;
    return s;
  };
  return e;
}

void registerTestPlugin(Registries& registries) {
  registries.planners.add(straightLineEntry(false));
  registries.planners.add(straightLineEntry(true));
  registries.environments.add(openFieldEntry());
}

}  // namespace
}  // namespace rtplan::test_plugin

RTPLAN_PLUGIN("test_plugin", "1.2.3", rtplan::test_plugin::registerTestPlugin);
