// ExpandFMT (Algorithm 2) as the authors' code runs it: refill and process in one call, one
// x per call, z closed in the call that empties X_near (rt-fmt.md 3.6).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rt_fmt/rt_fmt.hpp"

namespace rtplan::planners {

/// std::*_heap keep the largest on top; "after" in z's order puts the smallest (c, seq) there.
struct RtFmt::OpenAfter {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    return a.cost > b.cost || (a.cost == b.cost && a.seq > b.seq);
  }
};

void RtFmt::expandFmt() {
  if (finished_ || expansionSuspended_) {
    return;
  }
  if (xNear_.empty() && z_ != kNone) {  // X_near <- Near(z, V_unv)
    for (Id x : near(static_cast<Id>(z_))) {
      if (state_[x] == State::kUnvisited) {
        xNear_.push_back(x);
      }
    }
  }
  if (!xNear_.empty()) {
    const Id x = xNear_.back();  // PopLast
    xNear_.pop_back();
    if (state_[x] == State::kUnvisited) {
      // y_min <- argmin over Near(x, V_open) of c(y) + Cost(y, x); ties go to the last.
      const NeighborRange candidates = near(x);
      std::int32_t yMin = kNone;
      std::size_t yIndex = 0;
      double best = kInf;
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        const Id y = candidates[i];
        if (state_[y] != State::kOpen) {
          continue;
        }
        const double c = cost(y) + edge(x, y);
        if (yMin == kNone || c <= best) {
          best = c;
          yMin = static_cast<std::int32_t>(y);
          yIndex = i;
        }
      }
      // CollisionFree(y_min, x) and c(y_min) < inf (the dynamic-obstacle test).
      if (yMin != kNone && std::isfinite(cost(static_cast<Id>(yMin))) && edgeFree(x, yIndex)) {
        connect(x, static_cast<Id>(yMin));
      }
    }
  }
  if (xNear_.empty() && z_ != kNone) {
    closeZ();
  }
  if (z_ == kNone) {
    if (!toOpen_.empty()) {
      reopen();
    } else if (inTree_[goal_] == 0) {
      finished_ = true;
    }
  }
}

void RtFmt::connect(Id x, Id parent) {
  parent_[x] = static_cast<std::int32_t>(parent);
  children_.append(parent, x);
  cost_[x] = cost(parent) + edge(parent, x);  // the parent's cost is current and finite
  costStamp_[x] = costEpoch_;
  ++counters_.nodeUpdates;
  inTree_[x] = 1;
  state_[x] = State::kUndefined;  // V_open,new
  addedInContext_[x] = contextCount_;
  openNew_.push_back(x);
  ++treeSize_;
  noteChange();
  // A new leaf below them makes the ancestors worth a new greedy descent (rt-fmt.md 3.12).
  for (auto a = static_cast<std::int32_t>(parent); a != kNone; a = parent_[static_cast<Id>(a)]) {
    checkedPath_[static_cast<Id>(a)] = 0;
  }
}

void RtFmt::closeZ() {
  // Close(z): V_open <- (V_open ∪ V_open,new) \ {z}; V_closed <- V_closed ∪ {z}.
  const auto z = static_cast<Id>(z_);
  for (Id x : openNew_) {
    openNode(x);
  }
  openNew_.clear();
  state_[z] = State::kClosed;  // its entries in open_ and the heap are stale now
  // Record z for reopening when it still has an unvisited neighbour with a free edge.
  const bool mayRecord = params_.reopenRule == ReopenRule::kAnyUnvisited || blockedCount() > 0;
  if (mayRecord) {
    const NeighborRange list = near(z);
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (state_[list[i]] == State::kUnvisited && edgeFree(z, i)) {
        toOpen_.push_back(z);
        break;
      }
    }
  }
  selectZ();
}

void RtFmt::openNode(Id x) {
  state_[x] = State::kOpen;
  openSeq_[x] = ++nextOpenSeq_;
  const OpenEntry entry{cost(x), nextOpenSeq_, x};
  open_.push_back(entry);
  if (openHeapValid_) {
    openHeap_.push_back(entry);
    std::push_heap(openHeap_.begin(), openHeap_.end(), OpenAfter{});
  }
}

void RtFmt::selectZ() {
  // z <- argmin over V_open of c, the first minimum in insertion order (the code's linear
  // scan with strict <): the top of a heap ordered by (c, sequence).
  if (!openHeapValid_) {
    // Drop the stale entries (order kept), take every open node's current cost, heapify.
    const auto stale = [&](const OpenEntry& e) { return !isOpenEntry(e); };
    open_.erase(std::remove_if(open_.begin(), open_.end(), stale), open_.end());
    openScans_ += open_.size();
    for (OpenEntry& e : open_) {
      e.cost = cost(e.id);
    }
    openHeap_.assign(open_.begin(), open_.end());
    std::make_heap(openHeap_.begin(), openHeap_.end(), OpenAfter{});
    openHeapValid_ = true;
  }
  while (!openHeap_.empty() && !isOpenEntry(openHeap_.front())) {
    std::pop_heap(openHeap_.begin(), openHeap_.end(), OpenAfter{});
    openHeap_.pop_back();
  }
  z_ = openHeap_.empty() ? kNone : static_cast<std::int32_t>(openHeap_.front().id);
}

void RtFmt::reopen() {
  ++reopenPasses_;
  // The guard (a deviation from the authors' code): a reopen pass after which nothing at all
  // changed repeats the previous pass exactly, so K of them in a row is an endless cycle.
  fruitlessReopens_ = version_ == versionAtLastReopen_ ? fruitlessReopens_ + 1 : 0;
  versionAtLastReopen_ = version_;
  const bool waitForMotion =
      params_.reopenGuardMoving == ReopenGuardMoving::kWait && sensedMoving_ && inTree_[goal_] == 0;
  if (params_.reopenGuardPasses > 0 && fruitlessReopens_ >= params_.reopenGuardPasses &&
      !waitForMotion) {
    if (inTree_[goal_] == 0) {
      finished_ = true;
      failureReason_ =
          fmt::format("reopen cycle: {} reopen passes changed nothing", fruitlessReopens_);
    } else {
      expansionSuspended_ = true;  // harmless once the goal is in the tree: stop wasting time
    }
    return;
  }
  for (Id n : toOpen_) {  // Open(V_toOpen)
    if (state_[n] == State::kClosed) {
      openNode(n);
    }
  }
  toOpen_.clear();
  selectZ();
}

}  // namespace rtplan::planners
