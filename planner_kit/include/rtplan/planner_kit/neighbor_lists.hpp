#pragma once

// Every node's neighbour list, with one flag per entry (a planner's cached edge check), in one
// arena: the lists one after another in two dense arrays, and per node an (offset, size) pair.
// A planner that computes a node's list once, on first use, and reads it many times (RT-FMT's
// rewiring sweeps visit each node's list again and again once the tree has stopped growing)
// then reads one 8-byte entry and a run of the arena per visit; with a vector per node (and
// one for its flags) every visit loaded two separate heap blocks and their headers, more cache
// misses per node at tens of thousands of nodes. Lists are kept in the order they were given.
//
// A list usually stays as it was assigned. `append` (a new goal joins the lists of the nodes
// around it) extends the last list of the arena in place and moves any other list to the end
// first, leaving its old entries unused: rare, and bounded by the list's length.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "rtplan/framework/errors.hpp"
#include "rtplan/planner_kit/reserve.hpp"

namespace rtplan::planner_kit {

template <class Flag>
class NeighborLists {
 public:
  using Id = std::uint32_t;
  /// The most entries the arena can address (offsets are 32-bit; the largest marks "unknown").
  static constexpr std::size_t kMaxEntries = std::numeric_limits<std::uint32_t>::max() - 1;

  /// At most `maxEntries` entries in all (kMaxEntries; less in tests).
  explicit NeighborLists(std::size_t maxEntries = kMaxEntries)
      : maxEntries_(std::min(maxEntries, kMaxEntries)) {}

  /// A list's entries, valid until the next assign() or append() (the arena may move).
  class Range {
   public:
    Range(const Id* data, std::uint32_t size) : data_(data), size_(size) {}
    const Id* begin() const { return data_; }
    const Id* end() const { return data_ + size_; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    Id operator[](std::size_t i) const { return data_[i]; }

   private:
    const Id* data_;
    std::uint32_t size_;
  };

  /// Room for one more node (id = the number of nodes so far), whose list is not known yet.
  void addNode() { spans_.push_back({kUnknown, 0}); }

  /// Room for n nodes and for `entries` list entries in all, claimed and touched now.
  void reserveTouched(std::size_t nodes, std::size_t entries) {
    planner_kit::reserveTouched(spans_, nodes);
    planner_kit::reserveTouched(ids_, entries);
    planner_kit::reserveTouched(flags_, entries);
  }

  std::size_t size() const { return spans_.size(); }

  /// Whether x's list was assigned.
  bool known(Id x) const { return spans_[x].offset != kUnknown; }

  /// Sets x's list (once) to [first, last), every flag to Flag{}.
  template <class It>
  void assign(Id x, It first, It last) {
    RTPLAN_ASSERT(!known(x), "NeighborLists::assign: the list is known already");
    const std::size_t offset = ids_.size();
    checkRoom(static_cast<std::size_t>(std::distance(first, last)));
    ids_.insert(ids_.end(), first, last);
    flags_.resize(ids_.size(), Flag{});
    spans_[x] = {static_cast<std::uint32_t>(offset),
                 static_cast<std::uint32_t>(ids_.size() - offset)};
  }

  /// Adds `id` at the end of x's (known) list, with the flag Flag{}.
  void append(Id x, Id id) {
    RTPLAN_ASSERT(known(x), "NeighborLists::append: the list is not known");
    Span& span = spans_[x];
    const bool last = span.offset + span.size == ids_.size();
    checkRoom(last ? 1 : std::size_t{span.size} + 1);
    if (!last) {  // not the arena's last list: move it there
      const std::size_t offset = ids_.size();
      for (std::uint32_t i = 0; i < span.size; ++i) {
        ids_.push_back(ids_[span.offset + i]);
        flags_.push_back(flags_[span.offset + i]);
      }
      span.offset = static_cast<std::uint32_t>(offset);
    }
    ids_.push_back(id);
    flags_.push_back(Flag{});
    ++span.size;
  }

  /// x's (known) list.
  Range of(Id x) const {
    const Span span = spans_[x];
    return {ids_.data() + span.offset, span.size};
  }

  /// The flag of entry i of x's (known) list.
  Flag& flag(Id x, std::size_t i) { return flags_[spans_[x].offset + i]; }
  Flag flag(Id x, std::size_t i) const { return flags_[spans_[x].offset + i]; }

  /// Entries in the arena, including those that moved lists left unused.
  std::size_t arenaSize() const { return ids_.size(); }

 private:
  static constexpr std::uint32_t kUnknown = std::numeric_limits<std::uint32_t>::max();
  struct Span {
    std::uint32_t offset;
    std::uint32_t size;
  };
  /// Before adding n entries: a clear error where the 32-bit offsets would wrap.
  void checkRoom(std::size_t n) const {
    if (n > maxEntries_ - ids_.size()) {
      throw ConfigError("neighbour lists: more than " + std::to_string(maxEntries_) +
                        " entries in all (a neighbour radius too large for this many samples?)");
    }
  }

  std::size_t maxEntries_;
  std::vector<Span> spans_;
  std::vector<Id> ids_;
  std::vector<Flag> flags_;
};

}  // namespace rtplan::planner_kit
