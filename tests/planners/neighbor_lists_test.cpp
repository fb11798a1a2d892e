// planner_kit::NeighborLists: the same lists and flags as the vector per node (and the vector
// of flags per node) it replaced in RT-FMT, under a random sequence of assignments, appends
// (which move a list to the arena's end unless it is the last one) and flag writes.
#include "rtplan/planner_kit/neighbor_lists.hpp"

#include <cstdint>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/rng.hpp"

namespace rtplan {
namespace {

using Lists = planner_kit::NeighborLists<std::uint8_t>;
using NodeId = Lists::Id;

std::vector<NodeId> idsOf(const Lists& lists, NodeId x) {
  const Lists::Range range = lists.of(x);
  return {range.begin(), range.end()};
}

std::vector<std::uint8_t> flagsOf(const Lists& lists, NodeId x) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < lists.of(x).size(); ++i) {
    out.push_back(lists.flag(x, i));
  }
  return out;
}

TEST(NeighborLists, KeepsTheListsAndFlagsOfAVectorPerNodeThroughAssignsAppendsAndFlagWrites) {
  constexpr NodeId kNodes = 300;
  Lists lists;
  std::vector<std::vector<NodeId>> ids(kNodes);
  std::vector<std::vector<std::uint8_t>> flags(kNodes);
  std::vector<bool> known(kNodes, false);
  for (NodeId i = 0; i < kNodes; ++i) {
    lists.addNode();
  }
  lists.reserveTouched(kNodes, 64);  // far too small: the arena grows past it
  Rng rng(5);
  const auto pick = [&](std::int64_t n) { return rng.uniformInt(0, n - 1); };
  int moved = 0;
  for (int step = 0; step < 20000; ++step) {
    const auto x = static_cast<NodeId>(pick(kNodes));
    if (!known[x]) {
      std::vector<NodeId> list(static_cast<std::size_t>(pick(12)));
      for (NodeId& y : list) {
        y = static_cast<NodeId>(pick(kNodes));
      }
      lists.assign(x, list.begin(), list.end());
      ids[x] = list;
      flags[x].assign(list.size(), 0);
      known[x] = true;
    } else if (pick(4) == 0) {  // a new goal joins x's list
      const auto y = static_cast<NodeId>(pick(kNodes));
      const std::size_t arenaBefore = lists.arenaSize();
      lists.append(x, y);
      moved += lists.arenaSize() > arenaBefore + 1 ? 1 : 0;
      ids[x].push_back(y);
      flags[x].push_back(0);
    } else if (!ids[x].empty()) {  // an edge check cached
      const auto i = static_cast<std::size_t>(pick(static_cast<std::int64_t>(ids[x].size())));
      const auto value = static_cast<std::uint8_t>(1 + pick(2));
      lists.flag(x, i) = value;
      flags[x][i] = value;
    }
    if (step % 991 == 0) {
      for (NodeId n = 0; n < kNodes; ++n) {
        ASSERT_EQ(lists.known(n), known[n]) << "node " << n << " after step " << step;
        if (known[n]) {
          ASSERT_EQ(idsOf(lists, n), ids[n]) << "node " << n << " after step " << step;
          ASSERT_EQ(flagsOf(lists, n), flags[n]) << "node " << n << " after step " << step;
        }
      }
    }
  }
  EXPECT_GT(moved, 100);  // the appends did move lists to the arena's end
  for (NodeId n = 0; n < kNodes; ++n) {
    ASSERT_TRUE(known[n]);
    EXPECT_EQ(idsOf(lists, n), ids[n]) << "node " << n;
    EXPECT_EQ(flagsOf(lists, n), flags[n]) << "node " << n;
  }
}

TEST(NeighborLists, AppendsToTheArenasLastListInPlaceAndMovesAnyOtherOnce) {
  Lists lists;
  for (int i = 0; i < 3; ++i) {
    lists.addNode();
  }
  const std::vector<NodeId> a{1, 2};
  const std::vector<NodeId> b{0};
  lists.assign(0, a.begin(), a.end());
  lists.assign(1, b.begin(), b.end());
  lists.flag(0, 1) = 7;
  lists.append(1, 2);  // the last list: extended in place
  EXPECT_EQ(lists.arenaSize(), 4U);
  lists.append(0, 0);  // not the last: moved (with its flags) to the end, then extended
  EXPECT_EQ(lists.arenaSize(), 7U);
  EXPECT_EQ(idsOf(lists, 0), (std::vector<NodeId>{1, 2, 0}));
  EXPECT_EQ(flagsOf(lists, 0), (std::vector<std::uint8_t>{0, 7, 0}));
  lists.append(0, 1);  // now the last: in place
  EXPECT_EQ(lists.arenaSize(), 8U);
  EXPECT_EQ(idsOf(lists, 1), (std::vector<NodeId>{0, 2}));
  EXPECT_FALSE(lists.known(2));
  const std::vector<NodeId> none;
  lists.assign(2, none.begin(), none.end());
  EXPECT_TRUE(lists.known(2));
  EXPECT_TRUE(lists.of(2).empty());
}

TEST(NeighborLists, MoreEntriesThanTheArenaCanAddressAreAClearErrorAndChangeNothing) {
  Lists lists(5);  // room for 5 entries in all (32-bit offsets in use: about 4.3 billion)
  for (int i = 0; i < 3; ++i) {
    lists.addNode();
  }
  const std::vector<NodeId> three{1, 2, 0};
  lists.assign(0, three.begin(), three.end());
  lists.assign(1, three.begin(), three.begin() + 1);
  EXPECT_THROW(
      {
        try {
          lists.assign(2, three.begin(), three.end());
        } catch (const ConfigError& e) {
          EXPECT_THAT(e.what(), ::testing::HasSubstr("more than 5 entries"));
          throw;
        }
      },
      ConfigError);
  EXPECT_FALSE(lists.known(2));
  lists.append(1, 2);                             // the arena's last list: one entry more fits
  EXPECT_THROW(lists.append(0, 1), ConfigError);  // moving list 0 would need 4 more
  EXPECT_EQ(idsOf(lists, 0), three);
  EXPECT_EQ(idsOf(lists, 1), (std::vector<NodeId>{1, 2}));
  EXPECT_EQ(lists.arenaSize(), 5U);
}

#ifndef NDEBUG  // RTPLAN_ASSERT is compiled out of Release builds
TEST(NeighborListsDeathTest, AssigningAKnownListOrAppendingToAnUnknownOneIsAnInternalError) {
  Lists lists;
  lists.addNode();
  lists.addNode();
  const std::vector<NodeId> list{1};
  lists.assign(0, list.begin(), list.end());
  EXPECT_DEATH(lists.assign(0, list.begin(), list.end()), "known already");
  EXPECT_DEATH(lists.append(1, 0), "not known");
}
#endif

}  // namespace
}  // namespace rtplan
