#include "rtplan/planner_kit/paths.hpp"

#include <utility>

namespace rtplan::planner_kit {

void PathFollower::setPath(std::vector<Vec2> path) {
  path_ = std::move(path);
  next_ = 0;
}

std::vector<Vec2> PathFollower::remaining() const {
  return {path_.begin() + static_cast<std::ptrdiff_t>(next_), path_.end()};
}

double PathFollower::remainingCost() const { return pathLength(remaining()); }

void PathFollower::handOver(const Vec2& robot, double handOverRadius) {
  // Never pass the last waypoint: the goal is reached by driving onto it.
  while (next_ + 1 < path_.size() && (path_[next_] - robot).norm() < handOverRadius) {
    ++next_;
  }
}

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    length += (path[i] - path[i - 1]).norm();
  }
  return length;
}

std::vector<Vec2> rootToNode(const std::vector<Vec2>& positions,
                             const std::vector<std::int32_t>& parents, std::size_t node) {
  std::vector<Vec2> path;
  for (auto n = static_cast<std::int32_t>(node); n >= 0; n = parents[static_cast<std::size_t>(n)]) {
    path.push_back(positions[static_cast<std::size_t>(n)]);
  }
  return {path.rbegin(), path.rend()};
}

}  // namespace rtplan::planner_kit
