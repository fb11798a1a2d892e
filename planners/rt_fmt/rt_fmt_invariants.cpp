// checkInvariants(): one message per violation (docs/rt-fmt.md, "Invariants").
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rt_fmt/rt_fmt_blocking.hpp"

namespace rtplan::planners {
namespace {

// Bit for bit on purpose (a cached cost must be the eager sum exactly): -0.0 is not 0.0.
// NOLINTNEXTLINE(bugprone-suspicious-memory-comparison): doubles have no padding bits
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

std::vector<std::string> RtFmt::checkInvariants() const {
  std::vector<std::string> errors;
  const auto fail = [&](std::string message) {
    if (errors.size() < 20) {
      errors.push_back(std::move(message));
    }
  };
  if (parent_[root_] != kNone || inTree_[root_] == 0) {
    fail(fmt::format("root {} has a parent or is not in the tree", root_));
  }
  std::size_t inTree = 0;
  std::vector<Id> chain;
  for (Id i = 0; i < nodeCount(); ++i) {
    if (inTree_[i] == 0) {
      continue;
    }
    ++inTree;
    // No cycles: the root is reached within |T| steps.
    chain.clear();
    auto a = static_cast<std::int32_t>(i);
    bool obstructedAncestor = false;
    while (a != kNone && chain.size() <= nodeCount()) {
      obstructedAncestor = obstructedAncestor || obstructed_[static_cast<Id>(a)] != 0;
      chain.push_back(static_cast<Id>(a));
      a = parent_[static_cast<Id>(a)];
    }
    if (a != kNone) {
      fail(fmt::format("node {} is on a cycle", i));
      continue;
    }
    // The cost, summed afresh from the root down, must be the (possibly cached) cost bit for
    // bit: the lazy costs stand in for the code's eager passes.
    double expected = obstructed_[chain.back()] != 0 ? kInf : 0.0;
    for (auto it = chain.rbegin() + 1; it != chain.rend(); ++it) {
      const Id p = *(it - 1);
      expected = obstructed_[*it] != 0 ? kInf : expected + edge(p, *it);
    }
    const double c = cost(i);
    if (!sameBits(c, expected)) {
      fail(fmt::format("node {}: cost {} but the sum along its root path is {}", i, c, expected));
    }
    if ((blocked_[i] != 0) != !std::isfinite(c)) {
      fail(fmt::format("node {}: blocked flag {} but cost {}", i, blocked_[i], c));
    }
    if ((blocked_[i] != 0) != obstructedAncestor) {
      fail(fmt::format("node {}: blocked {} but obstructed-or-below-obstructed {}", i, blocked_[i],
                       obstructedAncestor));
    }
    if (parent_[i] == kNone) {
      if (i != root_) {
        fail(fmt::format("node {} is in the tree without a parent", i));
      }
      continue;
    }
    const auto p = static_cast<Id>(parent_[i]);
    if (inTree_[p] == 0) {
      fail(fmt::format("node {} hangs below {}, which is not in the tree", i, p));
    }
    if (children_.count(p, i) != 1) {
      fail(fmt::format("node {} is not listed once among the children of {}", i, p));
    }
    if (!problem_.world->isSegmentFree(position_[p], position_[i], problem_.robotRadius)) {
      fail(fmt::format("tree edge {} -> {} collides with a static obstacle", p, i));
    }
  }
  const auto blocked = static_cast<std::size_t>(
      std::count_if(blocked_.begin(), blocked_.end(), [](std::uint8_t b) { return b != 0; }));
  if (blocked != blockedCount_) {
    fail(fmt::format("{} nodes are blocked but the count says {}", blocked, blockedCount_));
  }
  // Q_o's refill list: every blocked node in it, each node once, the marks saying which.
  std::vector<std::uint8_t> listed(blocked_.size(), 0);
  for (const Id x : blockedList_) {
    if (listed[x]++ != 0) {
      fail(fmt::format("node {} is in the blocked list more than once", x));
    }
  }
  for (std::size_t i = 0; i < blocked_.size(); ++i) {
    if ((listed[i] != 0) != (listed_[i] == listStamp_)) {
      fail(fmt::format("node {}: in the blocked list {} but marked {}", i, listed[i] != 0,
                       listed_[i] == listStamp_));
    }
    if (blocked_[i] != 0 && listed[i] == 0) {
      fail(fmt::format("node {} is blocked but not in the blocked list", i));
    }
  }
  if (inTree != treeSize_) {
    fail(fmt::format("tree size {} but {} nodes are in the tree", treeSize_, inTree));
  }
  // Obstructed = tree nodes within r_b of a sensed obstacle's centre or footprint, current or
  // predicted (rt_fmt_blocking.hpp; an exempt root excepted; nodes connected since the
  // last UpdateContext are only checked at the next one, as in the authors' code).
  for (Id i = 0; i < nodeCount(); ++i) {
    if (inTree_[i] == 0 || addedInContext_[i] == contextCount_) {
      continue;
    }
    if (params_.rootBlocking == RootBlocking::kExempt &&
        (i == root_ || static_cast<std::int32_t>(i) == contextRoot_)) {
      continue;  // exempt: the root now, or the root the last UpdateContext skipped
    }
    bool within = false;
    std::vector<Vec2> centres;
    for (std::size_t k = 0; k < sensedObstacles_.size(); ++k) {
      blockingCentresOf(k, centres);
      const double rb = blockingRadiusOf(k);
      for (const Vec2& c : centres) {
        within = within || obstructs(position_[i], c, sensedObstacles_[k].shape, params_, rb);
      }
    }
    if (within != (obstructed_[i] != 0)) {
      fail(fmt::format("node {}: obstructed {} but within r_b of an obstacle {}", i, obstructed_[i],
                       within));
    }
  }
  if (!path_.empty() && path_.front() != root_) {
    fail(fmt::format("the path starts at {}, not at the root {}", path_.front(), root_));
  }
  return errors;
}

}  // namespace rtplan::planners
