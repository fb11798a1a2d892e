#include "rtplan/planner_kit/small_sort.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"

namespace rtplan {
namespace {

TEST(SmallSort, InsertionSortGivesStdSortsOrder) {
  // Ascending runs as a grid query returns them, random lists, repeats and the empty list.
  Rng rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint32_t> values;
    const auto runs = rng.uniformInt(0, 9);
    for (std::int64_t r = 0; r < runs; ++r) {
      auto v = static_cast<std::uint32_t>(rng.uniformInt(0, 500));
      for (std::int64_t k = rng.uniformInt(0, 12); k > 0; --k) {
        values.push_back(v);
        v += static_cast<std::uint32_t>(rng.uniformInt(trial % 2, 40));  // odd trials: no repeats
      }
    }
    std::vector<std::uint32_t> expected = values;
    std::sort(expected.begin(), expected.end());
    planner_kit::insertionSort(values.begin(), values.end());
    ASSERT_EQ(values, expected) << "trial " << trial;
  }
  std::vector<int> part = {5, 9, 3, 1, 7};
  planner_kit::insertionSort(part.begin() + 2, part.end());  // a suffix only
  EXPECT_EQ(part, (std::vector<int>{5, 9, 1, 3, 7}));
}

/// An id that counts the comparisons made between ids.
struct CountedId {
  std::uint32_t id;
  static inline std::uint64_t comparisons = 0;
  friend bool operator<(const CountedId& a, const CountedId& b) {
    ++comparisons;
    return a.id < b.id;
  }
};

TEST(SmallSort, SortIdsGivesStdSortsOrderWithoutInsertionsQuadraticCost) {
  // Short lists go by insertion, long ones by std::sort: the same order at every length.
  Rng rng(5);
  for (const std::int64_t n : {0, 1, 7, 48, 49, 300, 2000}) {
    std::vector<std::uint32_t> values;
    for (std::int64_t i = 0; i < n; ++i) {
      values.push_back(static_cast<std::uint32_t>(rng.uniformInt(0, 1 << 20)));
    }
    std::vector<std::uint32_t> expected = values;
    std::sort(expected.begin(), expected.end());
    planner_kit::sortIds(values.begin(), values.end());
    ASSERT_EQ(values, expected) << "n " << n;
  }
  // 2000 ids in descending order (the worst case for insertion: about 2 million comparisons):
  // std::sort's n log n, a few tens of thousands.
  std::vector<CountedId> ids;
  for (std::uint32_t i = 2000; i > 0; --i) {
    ids.push_back({i});
  }
  CountedId::comparisons = 0;
  planner_kit::sortIds(ids.begin(), ids.end());
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_LT(CountedId::comparisons, 100000U);
}

}  // namespace
}  // namespace rtplan
