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

}  // namespace
}  // namespace rtplan
