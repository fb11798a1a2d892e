#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <utility>

namespace rtplan::planner_kit {

/// Sorts [first, last) ascending by insertion. For a grid query's few dozen ids, which come in
/// a few ascending runs (each cell's ids are in order), it does less work than std::sort's
/// set-up; the result is std::sort's for distinct values.
template <typename RandomIt>
void insertionSort(RandomIt first, RandomIt last) {
  if (first == last) {
    return;
  }
  for (RandomIt i = std::next(first); i != last; ++i) {
    auto value = std::move(*i);
    RandomIt j = i;
    for (; j != first && value < *std::prev(j); --j) {
      *j = std::move(*std::prev(j));
    }
    *j = std::move(value);
  }
}

/// Sorts [first, last) ascending: by insertion up to kInsertionSortMax elements, where that
/// is cheapest, and with std::sort beyond, where insertion's quadratic cost would show. The
/// same order for distinct values either way. A grid query's hits are usually a few dozen,
/// but where samples pile up (RT-RRT*'s ellipse along a straight path, without density
/// control) one cell of one query held hundreds, and insertion sorting them made 50 ms ticks.
inline constexpr std::ptrdiff_t kInsertionSortMax = 48;

template <typename RandomIt>
void sortIds(RandomIt first, RandomIt last) {
  if (std::distance(first, last) <= kInsertionSortMax) {
    insertionSort(first, last);
  } else {
    std::sort(first, last);
  }
}

}  // namespace rtplan::planner_kit
