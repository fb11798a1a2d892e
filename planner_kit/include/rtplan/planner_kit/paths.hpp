#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan::planner_kit {

/// Hands a fixed path over waypoint by waypoint, for the batch planners that have no tree
/// root to move: the robot steers to the first remaining waypoint, and the waypoint is
/// passed once the robot is within `handOverRadius` of it (the RT-FMT root-update rule with
/// r = robot radius, rt-fmt.md 3.13).
class PathFollower {
 public:
  void setPath(std::vector<Vec2> path);
  bool empty() const { return path_.empty(); }
  /// The remaining waypoints, the current one first.
  std::vector<Vec2> remaining() const;
  double remainingCost() const;
  void handOver(const Vec2& robot, double handOverRadius);

 private:
  std::vector<Vec2> path_;
  std::size_t next_ = 0;
};

/// Sum of segment lengths.
double pathLength(const std::vector<Vec2>& path);

/// The positions from the root (the node without a parent, -1) down to `node`, for trees
/// stored as parallel position and parent arrays.
std::vector<Vec2> rootToNode(const std::vector<Vec2>& positions,
                             const std::vector<std::int32_t>& parents, std::size_t node);

}  // namespace rtplan::planner_kit
