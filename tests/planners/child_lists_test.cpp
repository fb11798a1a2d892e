// planner_kit::ChildLists: the same lists, in the same order, as the vector per node it
// replaced in RT-FMT, RT-RRT* and RRT* (a child appended at the end, a removed child leaving
// the others in order), under a long random sequence of the planners' operations.
#include "rtplan/planner_kit/child_lists.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"

namespace rtplan {
namespace {

using planner_kit::ChildLists;
using ChildId = ChildLists::Id;

std::vector<ChildId> listOf(const ChildLists& lists, ChildId parent) {
  std::vector<ChildId> out;
  for (const ChildId c : lists.of(parent)) {
    out.push_back(c);
  }
  return out;
}

TEST(ChildLists, KeepsTheOrderOfAVectorPerNodeThroughAppendsRemovalsAndMoves) {
  constexpr ChildId kNodes = 200;
  ChildLists lists;
  std::vector<std::vector<ChildId>> model(kNodes);
  std::vector<ChildId> parent(kNodes, ChildLists::kEnd);
  for (ChildId i = 0; i < kNodes; ++i) {
    lists.addNode();
  }
  Rng rng(11);
  const auto pick = [&](ChildId n) { return static_cast<ChildId>(rng.uniformInt(0, n - 1)); };
  for (int step = 0; step < 20000; ++step) {
    const ChildId x = pick(kNodes);
    const ChildId p = pick(kNodes);
    if (x == p) {
      continue;
    }
    if (parent[x] != ChildLists::kEnd) {  // a re-parent, to the same parent or another one
      auto& siblings = model[parent[x]];
      siblings.erase(std::find(siblings.begin(), siblings.end(), x));
      lists.remove(parent[x], x);
    }
    model[p].push_back(x);
    lists.append(p, x);
    parent[x] = p;
    if (step % 997 == 0) {
      for (ChildId n = 0; n < kNodes; ++n) {
        ASSERT_EQ(listOf(lists, n), model[n]) << "node " << n << " after step " << step;
        ASSERT_EQ(lists.of(n).empty(), model[n].empty());
      }
    }
  }
  for (ChildId n = 0; n < kNodes; ++n) {
    EXPECT_EQ(listOf(lists, n), model[n]) << "node " << n;
    for (const ChildId c : model[n]) {
      EXPECT_EQ(lists.count(n, c), 1U);
    }
  }
  EXPECT_EQ(lists.size(), kNodes);
}

TEST(ChildLists, RemovesTheFirstTheLastAndTheOnlyChild) {
  ChildLists lists;
  for (int i = 0; i < 5; ++i) {
    lists.addNode();
  }
  for (ChildId c = 1; c <= 3; ++c) {
    lists.append(0, c);
  }
  lists.remove(0, 1);
  EXPECT_EQ(listOf(lists, 0), (std::vector<ChildId>{2, 3}));
  lists.remove(0, 3);
  EXPECT_EQ(listOf(lists, 0), (std::vector<ChildId>{2}));
  lists.append(0, 4);  // appends after a removal at the end
  EXPECT_EQ(listOf(lists, 0), (std::vector<ChildId>{2, 4}));
  lists.remove(0, 2);
  lists.remove(0, 4);
  EXPECT_TRUE(lists.of(0).empty());
  EXPECT_EQ(lists.count(0, 2), 0U);
  lists.append(0, 3);
  EXPECT_EQ(listOf(lists, 0), (std::vector<ChildId>{3}));
}

TEST(ChildLists, ReserveTouchedKeepsTheLists) {
  ChildLists lists;
  for (int i = 0; i < 3; ++i) {
    lists.addNode();
  }
  lists.append(0, 2);
  lists.append(0, 1);
  lists.reserveTouched(100000);
  EXPECT_EQ(lists.size(), 3U);
  EXPECT_EQ(listOf(lists, 0), (std::vector<ChildId>{2, 1}));
  lists.addNode();
  lists.append(3, 0);
  EXPECT_EQ(listOf(lists, 3), (std::vector<ChildId>{0}));
}

#ifndef NDEBUG  // RTPLAN_ASSERT is compiled out of Release builds
TEST(ChildListsDeathTest, RemovingAChildFromAParentWhoseListItIsNotInIsAnInternalError) {
  ChildLists lists;
  for (int i = 0; i < 4; ++i) {
    lists.addNode();
  }
  lists.append(0, 1);
  lists.append(2, 3);
  EXPECT_DEATH(lists.remove(2, 1), "not in that parent's list");  // 1 is the only child of 0
}
#endif

}  // namespace
}  // namespace rtplan
