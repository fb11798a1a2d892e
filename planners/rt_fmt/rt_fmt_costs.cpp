// Cost-to-come and blocking. The paper keeps c(x) exact: "its children's costs are
// recursively updated" after a block, an unblock or a re-parent, and the authors' code
// recomputes every cost after a root change. Here a cost is computed when it is read, from
// the parent chain and summed from the root down in the same order as that recomputation, so
// every value is bit for bit the one the eager passes would hold; a root change or a context
// change only advances an epoch. The blocked flags stay eager (rt_fmt.hpp says why).
#include <algorithm>
#include <limits>

#include "rt_fmt/rt_fmt.hpp"

namespace rtplan::planners {

double RtFmt::computeCost(Id x) const {
  // Up to the first ancestor whose cost is current (or past the root) ...
  std::vector<Id>& chain = chainScratch_;
  chain.clear();
  auto a = static_cast<std::int32_t>(x);
  while (a != kNone && costStamp_[static_cast<Id>(a)] != costEpoch_ &&
         chain.size() <= nodeCount()) {
    chain.push_back(static_cast<Id>(a));
    a = parent_[static_cast<Id>(a)];
  }
  // ... and down again: c = inf at an obstructed node, 0 at the root, else c(parent) + edge.
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Id n = *it;
    const std::int32_t p = parent_[n];
    double c = cost_[n];  // a node outside the tree keeps its initial value
    if (obstructed_[n] != 0) {
      c = kInf;
    } else if (p != kNone) {
      c = cost_[static_cast<Id>(p)] + edge(static_cast<Id>(p), n);
    } else if (n == root_) {
      c = 0.0;
    }
    cost_[n] = c;
    costStamp_[n] = costEpoch_;
  }
  costsComputed_ += chain.size();
  return cost_[x];
}

void RtFmt::refreshSubtreeCosts(Id x) {
  // x's cost from its new parent, then the current part of its subtree, breadth-first (the
  // invariant in rt_fmt.hpp: a stale node has no current unobstructed descendants). An
  // obstructed child keeps c = inf and so does its subtree.
  const auto p = static_cast<Id>(parent_[x]);
  cost_[x] = cost(p) + edge(p, x);
  costStamp_[x] = costEpoch_;
  noteCostChange(x);
  std::vector<Id>& queue = bfsScratch_;
  queue.assign(1, x);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Id n = queue[head];
    for (Id c : children_.of(n)) {
      if (obstructed_[c] != 0 || costStamp_[c] != costEpoch_) {
        continue;
      }
      cost_[c] = cost_[n] + edge(n, c);  // inf + d = inf
      noteCostChange(c);
      ++counters_.nodeUpdates;
      queue.push_back(c);
    }
  }
}

void RtFmt::markBlocked(Id x) {
  if (blocked_[x] == 0) {
    blocked_[x] = 1;
    ++blockedCount_;
    // Q_o's refill takes the blocked nodes in the order they were first listed, so a node
    // listed since the last refill (blocked, unblocked, now blocked again) keeps its place:
    // the code appends it again, and the refill skipped the copy. The list then holds each
    // node once, not one entry per blocking (18 000 entries for 4502 nodes in a maze trial).
    if (listed_[x] != listStamp_) {
      listed_[x] = listStamp_;
      blockedList_.push_back(x);
    }
  }
}

void RtFmt::blockSubtree(Id x) {
  // Breadth-first over the subtree as the code propagates c = inf; obstructed nodes are
  // already blocked and their subtrees are not entered (rt-fmt.md 3.8). x is obstructed (or
  // the old root below an obstructed new root, just before every cost goes stale).
  markBlocked(x);
  cost_[x] = kInf;
  costStamp_[x] = costEpoch_;
  noteCostChange(x);
  std::vector<Id>& queue = bfsScratch_;
  queue.assign(1, x);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    for (Id c : children_.of(queue[head])) {
      if (obstructed_[c] != 0) {
        continue;
      }
      markBlocked(c);
      cost_[c] = kInf;  // a stale value stays stale (its parent may be stale)
      noteCostChange(c);
      ++counters_.nodeUpdates;
      queue.push_back(c);
    }
  }
}

void RtFmt::unblockSubtree(Id x) {
  const std::int32_t p = parent_[x];
  cost_[x] = p == kNone ? 0.0 : cost(static_cast<Id>(p)) + edge(static_cast<Id>(p), x);
  costStamp_[x] = costEpoch_;
  noteCostChange(x);
  std::vector<Id>& queue = bfsScratch_;
  queue.assign(1, x);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Id n = queue[head];
    if (blocked_[n] != 0) {
      blocked_[n] = 0;
      --blockedCount_;
    }
    for (Id c : children_.of(n)) {
      if (obstructed_[c] != 0) {
        continue;
      }
      if (costCurrent(c)) {  // then n is current too (the invariant in rt_fmt.hpp)
        cost_[c] = cost_[n] + edge(n, c);
        noteCostChange(c);
      }
      ++counters_.nodeUpdates;
      queue.push_back(c);
    }
  }
}

void RtFmt::setRootBlocking(Id oldRoot, Id newRoot) {
  // Blocked means "obstructed, or below an obstructed node": only an obstructed old or new
  // root changes who is blocked when the two swap places.
  if (obstructed_[newRoot] != 0) {
    if (obstructed_[oldRoot] == 0) {
      blockSubtree(oldRoot);  // the new root's own subtree is blocked already
    }
  } else if (obstructed_[oldRoot] != 0) {
    unblockSubtree(newRoot);  // the old root, now a child, keeps its side blocked
  }
}

}  // namespace rtplan::planners
