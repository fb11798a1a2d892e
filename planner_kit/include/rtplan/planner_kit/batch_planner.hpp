#pragma once

#include <string>
#include <vector>

#include "rtplan/framework/planner.hpp"
#include "rtplan/planner_kit/paths.hpp"

namespace rtplan::planner_kit {

/// The base of batch planners (FMT*, RRT*, plain RRT): they plan in iterate() and, once done,
/// hand their one path to this class, which publishes it (kSolved) and follows it waypoint
/// by waypoint as the robot drives. A batch planner plans for the static world and the goal
/// it was set up with, so the context is ignored unless a subclass overrides updateContext.
class BatchPlanner : public Planner {
 public:
  void updateContext(const PlannerContext& context) override;
  void generatePath() final;
  const Plan& currentPlan() const final { return plan_; }
  void handOverRoot(const Vec2& robot) final;

 protected:
  /// A waypoint is passed once the robot is within `handOverRadius` of it (the RT-FMT root
  /// update rule with r = the robot radius, rt-fmt.md 3.13).
  explicit BatchPlanner(double handOverRadius) : handOverRadius_(handOverRadius) {}

  /// Planning is done: `path` runs from the start to the goal.
  void solve(std::vector<Vec2> path);
  /// Planning failed for good; the trial ends as planner_failed.
  void fail(std::string reason);
  /// solve() or fail() was called.
  bool finished() const { return status_ != PlanStatus::kPlanning; }

 private:
  double handOverRadius_;
  PlanStatus status_ = PlanStatus::kPlanning;
  std::string failureReason_;
  PathFollower follower_;
  Plan plan_;
};

}  // namespace rtplan::planner_kit
