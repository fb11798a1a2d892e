#include "rtplan/planner_kit/batch_planner.hpp"

#include <utility>

namespace rtplan::planner_kit {

void BatchPlanner::updateContext(const PlannerContext& /*context*/) {}

void BatchPlanner::solve(std::vector<Vec2> path) {
  follower_.setPath(std::move(path));
  status_ = PlanStatus::kSolved;
}

void BatchPlanner::fail(std::string reason) {
  failureReason_ = std::move(reason);
  status_ = PlanStatus::kFailed;
}

void BatchPlanner::generatePath() {
  plan_.status = status_;
  if (status_ == PlanStatus::kSolved) {
    plan_.waypoints = follower_.remaining();
    plan_.cost = follower_.remainingCost();
  } else if (status_ == PlanStatus::kFailed) {
    plan_.failureReason = failureReason_;
  }
}

void BatchPlanner::handOverRoot(const Vec2& robot) { follower_.handOver(robot, handOverRadius_); }

}  // namespace rtplan::planner_kit
