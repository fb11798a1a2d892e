// RT-RRT*: views of the tree, resolved settings and invariant checks.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "rt_rrt_star/rt_rrt_star.hpp"
#include "rt_rrt_star/rt_rrt_star_detail.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::planners {
using namespace rt_rrt_star_detail;  // NOLINT(google-build-using-namespace): this planner's own
                                     // helpers

// ---------------------------------------------------------------------------------------------
// Views and invariant checks.

void RtRrtStar::observeTree(std::vector<ObservedNode>& out) const {
  for (std::size_t i = 0; i < position_.size(); ++i) {
    const Id p = parent_[i];
    out.push_back({static_cast<std::uint32_t>(i), position_[i],
                   p == kNone ? std::int64_t{-1} : static_cast<std::int64_t>(p), blocked_[i] != 0});
  }
}

TreeSnapshot RtRrtStar::tree() const {
  TreeSnapshot s;
  s.positions = position_;
  s.parents.reserve(parent_.size());
  for (Id p : parent_) {
    s.parents.push_back(p == kNone ? TreeSnapshot::kNoParent : static_cast<std::int32_t>(p));
  }
  // Exact costs by a breadth-first pass from the root (the lazy cache may be stale).
  s.costs.assign(position_.size(), kInf);
  std::vector<Id> queue{root_};
  s.costs[root_] = rootCost();
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Id x = queue[i];
    for (Id c : children_.of(x)) {
      s.costs[c] = blocked_[c] ? kInf : s.costs[x] + edge_[c];
      queue.push_back(c);
    }
  }
  s.root = static_cast<std::int32_t>(root_);
  return s;
}

std::vector<std::string> RtRrtStar::checkInvariants() const {
  std::vector<std::string> errors;
  const auto fail = [&errors](std::string message) {
    if (errors.size() < 20) {
      errors.push_back(std::move(message));
    }
  };
  const std::size_t n = position_.size();
  if (parent_[root_] != kNone) {
    fail(fmt::format("root {} has parent {}", root_, parent_[root_]));
  }
  // Parents and children agree; edges are free of static obstacles and have the right length.
  for (Id x = 0; x < n; ++x) {
    if (x == root_) {
      continue;
    }
    const Id p = parent_[x];
    if (p == kNone || p >= n) {
      fail(fmt::format("node {} has no parent", x));
      continue;
    }
    if (children_.count(p, x) != 1) {
      fail(fmt::format("node {} is not listed once among its parent {}'s children", x, p));
    }
    if (std::abs(edge_[x] - nodeDistance(x, p)) > 1e-9) {
      fail(fmt::format("node {}: stored edge length {} is not the distance", x, edge_[x]));
    }
    if (!problem_.world->isSegmentFree(position_[p], position_[x], robotRadius_)) {
      fail(fmt::format("edge {} -> {} hits a static obstacle", p, x));
    }
  }
  // No cycles: every node reaches the root within |tree| steps.
  std::vector<std::uint8_t> reaches(n, 0);  // 0 unknown, 1 reaches the root
  reaches[root_] = 1;
  for (Id x = 0; x < n; ++x) {
    std::vector<Id> walk;
    Id y = x;
    while (y != kNone && y < n && reaches[y] == 0 && walk.size() <= n) {
      walk.push_back(y);
      y = parent_[y];
    }
    if (y == kNone || y >= n || reaches[y] == 0) {
      fail(fmt::format("node {} does not reach the root (cycle or broken chain)", x));
      break;
    }
    for (Id w : walk) {
      reaches[w] = 1;
    }
  }
  // Costs: exact costs from the root; every cached cost that claims to be current agrees.
  const TreeSnapshot snapshot = tree();
  for (Id x = 0; x < n; ++x) {
    if (x != root_ && nodeStamp_[x] == costStamp_ && !sameCost(cost_[x], snapshot.costs[x])) {
      fail(fmt::format("node {}: cached cost {} but parent cost + edge gives {}", x, cost_[x],
                       snapshot.costs[x]));
    }
    if (blocked_[x] && !std::isinf(snapshot.costs[x])) {
      fail(fmt::format("blocked node {} has finite cost", x));
    }
  }
  // Blocking: exactly the rule (within r_b of a sensed obstacle, in its window with the grid),
  // the root exempt when configured.
  std::size_t listed = 0;
  for (Id x = 0; x < n; ++x) {
    const bool expected = blockedByRule(x) && !(params_.exemptRoot && x == root_);
    if (blocked_[x] != expected) {
      fail(fmt::format("node {}: blocked = {} but the blocking rule says {}", x, blocked_[x],
                       expected));
    }
    listed += blocked_[x] ? 1U : 0U;
  }
  if (listed != blockedList_.size() || !std::is_sorted(blockedList_.begin(), blockedList_.end())) {
    fail("the blocked list does not match the blocked flags");
  }
  if (goalNode_ != kNone && (position_[goalNode_] - goal_).norm() > kSamePoint) {
    fail(fmt::format("goal node {} is not at the goal", goalNode_));
  }
  return errors;
}

std::vector<std::pair<std::string, std::string>> RtRrtStar::resolvedSettings() const {
  const RtRrtStarParams& p = params_;
  return {
      {"preset", std::string(enumName(kRtRrtPresetNames, p.preset))},
      {"spatial_index", std::string(enumName(kRtRrtIndexNames, p.spatialIndex))},
      {"density_control", p.densityControl ? "true" : "false"},
      {"blocking_radius", fmt::format("{:.6g}", blockingRadius_)},
      {"ellipse_sampler", std::string(enumName(kEllipseSamplerNames, p.ellipseSampler))},
      {"mark_leaves", p.markLeaves ? "true" : "false"},
      {"outward_only_root_rewire", p.outwardOnlyRootRewire ? "true" : "false"},
  };
}

}  // namespace rtplan::planners
