#pragma once

// An optional, read-only view of a planner's tree with stable node ids, for the replay page
// (docs/replay.md). A planner offers it by deriving from TreeObservable as well as Planner; the
// scheduler never calls it, so a trial without a replay pays nothing for it. Planners that do
// not offer it are replayed with their path and the robot only.

#include <cstdint>
#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/planner.hpp"

namespace rtplan {

/// One tree node as an observer sees it.
struct ObservedNode {
  std::uint32_t id = 0;  ///< the planner's own id: never reused while the planner lives
  Vec2 position{0.0, 0.0};
  std::int64_t parent = -1;  ///< the parent's id; -1 for the root (and a node without one)
  bool blocked = false;      ///< obstructed by a sensed obstacle (the planner's blocked flag)
};

class TreeObservable {
 public:
  virtual ~TreeObservable() = default;
  /// Appends every node of the tree to `out` (which the caller clears). It must not change the
  /// planner: no lazy cost updates, no counters, so observing never changes a trial.
  virtual void observeTree(std::vector<ObservedNode>& out) const = 0;
};

/// The planner's tree view, or nullptr when it offers none.
inline const TreeObservable* treeObservable(const Planner& planner) {
  return dynamic_cast<const TreeObservable*>(&planner);
}

}  // namespace rtplan
