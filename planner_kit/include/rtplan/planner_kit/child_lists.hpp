#pragma once

// The children of every tree node, in the order they were added, as doubly linked lists in
// dense arrays indexed by node id. A subtree walk (blocking, unblocking, a cost refresh after
// a re-parent) reads these four arrays only; with a vector per node every node's children sat
// in a heap block of their own, one more cache miss per node visited. With ids in Morton order
// (morton_order.hpp) a subtree's nodes are near each other in memory too. Removing a child
// keeps the order of the others and takes O(1).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "rtplan/framework/errors.hpp"
#include "rtplan/planner_kit/reserve.hpp"

namespace rtplan::planner_kit {

class ChildLists {
 public:
  using Id = std::uint32_t;
  static constexpr Id kEnd = std::numeric_limits<Id>::max();

  /// Room for one more node (id = the number of nodes so far), with no children.
  void addNode() {
    first_.push_back(kEnd);
    last_.push_back(kEnd);
    next_.push_back(kEnd);
    prev_.push_back(kEnd);
  }

  /// Room for n nodes, claimed and touched now (reserve.hpp).
  void reserveTouched(std::size_t n) {
    planner_kit::reserveTouched(first_, n);
    planner_kit::reserveTouched(last_, n);
    planner_kit::reserveTouched(next_, n);
    planner_kit::reserveTouched(prev_, n);
  }

  /// The number of nodes.
  std::size_t size() const { return first_.size(); }

  /// Makes `child` (in no list) the last child of `parent`.
  void append(Id parent, Id child) {
    prev_[child] = last_[parent];
    next_[child] = kEnd;
    if (last_[parent] == kEnd) {
      first_[parent] = child;
    } else {
      next_[last_[parent]] = child;
    }
    last_[parent] = child;
  }

  /// Takes `child` out of `parent`'s list; the other children keep their order.
  void remove(Id parent, Id child) {
    const Id before = prev_[child];
    const Id after = next_[child];
    RTPLAN_ASSERT((before == kEnd ? first_[parent] : next_[before]) == child &&
                      (after == kEnd ? last_[parent] : prev_[after]) == child,
                  "ChildLists::remove: the child is not in that parent's list");
    (before == kEnd ? first_[parent] : next_[before]) = after;
    (after == kEnd ? last_[parent] : prev_[after]) = before;
    prev_[child] = kEnd;
    next_[child] = kEnd;
  }

  class Iterator {
   public:
    Iterator(const ChildLists* lists, Id at) : lists_(lists), at_(at) {}
    Id operator*() const { return at_; }
    Iterator& operator++() {
      at_ = lists_->next_[at_];
      return *this;
    }
    bool operator!=(const Iterator& other) const { return at_ != other.at_; }

   private:
    const ChildLists* lists_;
    Id at_;
  };

  class Range {
   public:
    Range(const ChildLists* lists, Id first) : lists_(lists), first_(first) {}
    Iterator begin() const { return {lists_, first_}; }
    Iterator end() const { return {lists_, kEnd}; }
    bool empty() const { return first_ == kEnd; }

   private:
    const ChildLists* lists_;
    Id first_;
  };

  /// `parent`'s children in order. Valid while no list changes.
  Range of(Id parent) const { return {this, first_[parent]}; }

  /// How many times `child` is in `parent`'s list (a walk of the list: for invariant checks).
  std::size_t count(Id parent, Id child) const {
    std::size_t n = 0;
    for (const Id c : of(parent)) {
      n += c == child ? 1U : 0U;
    }
    return n;
  }

 private:
  std::vector<Id> first_;
  std::vector<Id> last_;
  std::vector<Id> next_;
  std::vector<Id> prev_;
};

}  // namespace rtplan::planner_kit
